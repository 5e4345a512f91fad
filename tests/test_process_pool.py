"""process_pool workers exit when their parent is killed (SIGKILL skips every shutdown hook)."""

import os
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import pytest

SCRIPT = textwrap.dedent(
    """
    import os, sys, time
    from hydrowalk.process_pool import process_pool

    def work(path):
        Path = __import__("pathlib").Path
        Path(path + ".tmp").write_text(str(os.getpid()))
        os.replace(path + ".tmp", path)
        time.sleep(120)

    if __name__ == "__main__":
        pool = process_pool(1)
        pool.submit(work, sys.argv[1])
        time.sleep(120)
    """
)


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    try:  # a zombie (exited, not yet reaped by init) counts as gone
        return Path(f"/proc/{pid}/stat").read_text().split(") ")[1][0] != "Z"
    except (FileNotFoundError, IndexError):
        return False


@pytest.mark.skipif(sys.platform != "linux", reason="reads /proc")
def test_workers_exit_within_seconds_of_a_sigkilled_parent(tmp_path: Path) -> None:
    script = tmp_path / "pool_parent.py"
    script.write_text(SCRIPT)
    pid_file = tmp_path / "worker.pid"
    parent = subprocess.Popen([sys.executable, str(script), str(pid_file)], env={**os.environ, "PYTHONPATH": str(Path(__file__).resolve().parents[1])})
    try:
        deadline = time.monotonic() + 60
        while not pid_file.exists():
            assert parent.poll() is None, "the parent script ended early"
            assert time.monotonic() < deadline, "the worker never started"
            time.sleep(0.1)
        worker = int(pid_file.read_text())
        assert _alive(worker)
        parent.send_signal(signal.SIGKILL)
        parent.wait(10)
        deadline = time.monotonic() + 5  # the watch polls every 0.5 s; without it the worker sleeps on for 2 minutes
        while _alive(worker):
            assert time.monotonic() < deadline, f"worker {worker} outlived its parent by 5 s"
            time.sleep(0.1)
    finally:
        if parent.poll() is None:
            parent.kill()
