"""Output files: checked before any work starts, written whole or not at all.

``output_path`` turns a command-line path into the file that will be written: its folder
exists (or is created) and accepts a new file, the path is not a folder, and its suffix is one
the writer knows (a missing suffix gets the default one, and the caller prints the real name).
``write_atomic`` writes to a temporary file in the same folder and renames it over the target,
so an existing file is either replaced whole or left as it was (a full disk, an error or Ctrl-C
half way leave no truncated file).
"""

import contextlib
import os
import tempfile
from pathlib import Path

from hydrowalk.errors import ConfigError


def output_path(text: str | None, flag: str, suffixes: tuple[str, ...], default_suffix: str | None = None) -> Path:
    """The file ``text`` names, checked for writing; ConfigError (one line) if it cannot be written."""
    if text is None or not str(text).strip():
        raise ConfigError(f"{flag}: empty path; give a file such as out/result{suffixes[0]}")
    path = Path(text).expanduser()
    if path.is_dir():
        raise ConfigError(f"{flag} {text}: is a folder; give a file inside it, e.g. {path / ('result' + suffixes[0])}")
    suffix = path.suffix.lower()
    if not suffix and default_suffix:
        path = path.with_name(path.name + default_suffix)
        suffix = default_suffix
        if path.is_dir():
            raise ConfigError(f"{flag} {path}: is a folder; give a file name")
    if suffix not in suffixes:
        raise ConfigError(f"{flag} {text}: unknown file type {suffix or '(no suffix)'}; allowed: {', '.join(suffixes)}")
    folder = path.parent
    blocker = next((p for p in (folder, *folder.parents) if p.exists() and not p.is_dir()), None)
    if blocker is not None:
        raise ConfigError(f"{flag} {text}: {blocker} is a file, not a folder")
    try:
        folder.mkdir(parents=True, exist_ok=True)
        with tempfile.NamedTemporaryFile(dir=folder, prefix=f".{path.name}.", suffix=".check"):
            pass
    except OSError as e:
        raise ConfigError(f"{flag} {text}: cannot write in {folder} ({e.strerror or e})") from None
    return path


def write_atomic(path: Path | str, data: str | bytes) -> Path:
    """Write ``data`` to ``path`` through a temporary file in the same folder and a rename."""
    path = Path(path)
    payload = data.encode() if isinstance(data, str) else data
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(payload)
            f.flush()
            os.fsync(f.fileno())
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)
        os.replace(tmp, path)
    except BaseException:
        with contextlib.suppress(OSError):
            os.unlink(tmp)
        raise
    return path
