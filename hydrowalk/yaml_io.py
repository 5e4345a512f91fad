"""Typed YAML loading with overlays and one-line error messages.

Files are read with PyYAML (keeping ``!Tag`` nodes), merged with optional overlay
strings (``--set 'target: {sagittal_speed: 0.7}'``), then loaded into the schema
dataclass by ``pydrake.common.yaml.yaml_load_typed``. When that fails, the data is
walked against the schema to name the file, the key and what is allowed.
"""

import copy
import dataclasses
import functools
import math
import re
import types
import typing
from pathlib import Path
from typing import Any

import yaml
from pydrake.common.yaml import yaml_load_typed

from hydrowalk.errors import ConfigError


@dataclasses.dataclass
class Tagged:
    """A YAML node with a ``!Tag``: the tag's name and its (mapping) value."""

    tag: str
    value: Any


class _Loader(yaml.SafeLoader):
    def construct_mapping(self, node: yaml.MappingNode, deep: bool = False) -> dict:
        # PyYAML keeps the last of two equal keys; a repeated key is almost always a mistake.
        seen: set = set()
        for key_node, _ in node.value:
            if key_node.tag == "tag:yaml.org,2002:merge":
                continue
            key = self.construct_object(key_node, deep=True)
            if not isinstance(key, typing.Hashable):
                continue
            if key in seen:
                raise yaml.constructor.ConstructorError(
                    None, None, f"duplicate key {key!r} (each key may appear once in a mapping)", key_node.start_mark
                )
            seen.add(key)
        return super().construct_mapping(node, deep=deep)


# YAML 1.1 reads "1e-3" as a string; accept the exponent forms people write.
_Loader.add_implicit_resolver(
    "tag:yaml.org,2002:float",
    re.compile(r"^[-+]?(?:[0-9][0-9_]*)(?:\.[0-9_]*)?[eE][-+]?[0-9]+$"),
    list("-+0123456789"),
)


def _construct_tagged(loader: yaml.SafeLoader, suffix: str, node: yaml.Node) -> Tagged:
    if isinstance(node, yaml.MappingNode):
        return Tagged(suffix, loader.construct_mapping(node, deep=True))
    if isinstance(node, yaml.ScalarNode) and node.value == "":
        return Tagged(suffix, {})
    raise yaml.constructor.ConstructorError(None, None, f"tag !{suffix} must be followed by a mapping {{...}}", node.start_mark)


_Loader.add_multi_constructor("!", _construct_tagged)


class _Dumper(yaml.SafeDumper):
    pass


def _represent_tagged(dumper: yaml.SafeDumper, data: Tagged) -> yaml.Node:
    return dumper.represent_mapping("!" + data.tag, data.value or {})


_Dumper.add_representer(Tagged, _represent_tagged)


def parse_yaml(text: str, where: str) -> Any:
    try:
        return yaml.load(text, Loader=_Loader)
    except yaml.YAMLError as e:
        mark = getattr(e, "problem_mark", None)
        loc = f" (line {mark.line + 1}, column {mark.column + 1})" if mark else ""
        problem = getattr(e, "problem", None) or str(e).splitlines()[0]
        raise ConfigError(f"{where}: YAML syntax error{loc}: {problem}") from None


def merge(base: Any, overlay: Any) -> Any:
    """Deep-merge ``overlay`` into ``base``: mappings merge key by key; a tagged node
    with the same tag merges its fields, anything else replaces."""
    if isinstance(base, dict) and isinstance(overlay, dict):
        out = dict(base)
        for k, v in overlay.items():
            out[k] = merge(base[k], v) if k in base else v
        return out
    if isinstance(base, Tagged) and isinstance(overlay, Tagged) and base.tag == overlay.tag:
        return Tagged(base.tag, merge(base.value or {}, overlay.value or {}))
    if isinstance(base, Tagged) and isinstance(overlay, dict):
        return Tagged(base.tag, merge(base.value or {}, overlay))
    return overlay


def dump_yaml(data: Any) -> str:
    return yaml.dump(data, Dumper=_Dumper, sort_keys=False, default_flow_style=False)


def _read_text(path: Path) -> str:
    try:
        raw = path.read_bytes()
    except FileNotFoundError:
        raise ConfigError(f"{path}: no such file") from None
    except IsADirectoryError:
        raise ConfigError(f"{path}: is a folder, not a YAML file") from None
    except OSError as e:
        raise ConfigError(f"{path}: cannot read ({e.strerror})") from None
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as e:
        raise ConfigError(f"{path}: not UTF-8 text (byte {e.start} is 0x{raw[e.start]:02x}); a YAML file is UTF-8 text") from None
    if "\x00" in text:
        raise ConfigError(f"{path}: holds a NUL byte; a YAML file is text") from None
    return text


def read_yaml_file(path: Path) -> Any:
    data = parse_yaml(_read_text(path), str(path))
    return {} if data is None else data


@functools.lru_cache(maxsize=256)
def _load_typed_text(schema: type, where: str, text: str) -> Any:
    data = parse_yaml(text, where)
    return load_typed(schema, {} if data is None else data, where)


def load_typed(schema: type, data: Any, where: str) -> Any:
    """Load already-parsed ``data`` into ``schema`` (a dataclass, which may nest Drake's config structs) or raise ConfigError."""
    if not isinstance(data, dict):
        raise ConfigError(f"{where}: expected a mapping of keys ({', '.join(f.name for f in dataclasses.fields(schema))}), got {_short(data)}")
    problem = diagnose(schema, data, "")
    if problem is not None:
        raise ConfigError(f"{where}: {problem}")
    try:
        loaded = yaml_load_typed(schema=schema, data=dump_yaml(data)) if data else schema()
    except Exception as e:
        raise ConfigError(f"{where}: {str(e).splitlines()[0]}") from None
    problem = non_finite(loaded, "")
    if problem is not None:
        raise ConfigError(f"{where}: {problem}")
    return loaded


def non_finite(value: Any, path: str) -> str | None:
    """'key.path: value is not a finite number' for the first NaN or infinity in a loaded config,
    or None. An infinity is allowed in a number field whose own default is infinite (an explicit
    'no limit')."""
    if dataclasses.is_dataclass(value) and not isinstance(value, type):
        for f in dataclasses.fields(value):
            v = getattr(value, f.name)
            if isinstance(v, float) and math.isinf(v) and f.default is not dataclasses.MISSING and f.default == v:
                continue
            problem = non_finite(v, _join(path, f.name))
            if problem:
                return problem
        return None
    if _is_drake_config(type(value)):
        for f in type(value).__fields__:
            problem = non_finite(getattr(value, f.name), _join(path, f.name))
            if problem:
                return problem
        return None
    if isinstance(value, dict):
        for k, v in value.items():
            problem = non_finite(v, _join(path, str(k)))
            if problem:
                return problem
        return None
    if isinstance(value, (list, tuple)):
        for i, v in enumerate(value):
            problem = non_finite(v, f"{path}[{i}]")
            if problem:
                return problem
        return None
    if isinstance(value, float) and not math.isfinite(value):
        return f"{path or 'value'}: {value} is not a finite number (allowed: a finite value)"
    return None


def load_typed_file(schema: type, path: Path, overlay: str | list[str] | None = None) -> Any:
    overlays = [overlay] if isinstance(overlay, str) else (overlay or [])
    if not overlays:
        # A file read again (each block loads the scenario's reference controller) is parsed once
        # per process: keyed by its text, so an edited file is read anew.
        return copy.deepcopy(_load_typed_text(schema, str(path), _read_text(path)))
    data = read_yaml_file(path)
    for i, text in enumerate(overlays):
        extra = parse_yaml(text, f"overlay {i + 1} ({text!r})")
        if extra is not None and not isinstance(extra, dict):
            raise ConfigError(f"overlay {text!r}: must be a YAML mapping such as 'key: value'")
        data = merge(data, extra or {})
    return load_typed(schema, data, str(path))


def _short(value: Any) -> str:
    if isinstance(value, Tagged):
        return f"!{value.tag} {{...}}"
    text = repr(value)
    return text if len(text) <= 40 else text[:37] + "..."


def _type_name(t: Any) -> str:
    origin = typing.get_origin(t)
    if origin in (list, typing.List):  # noqa: UP006
        return f"a list of {_type_name(typing.get_args(t)[0])}"
    if origin in (dict, typing.Dict):  # noqa: UP006
        return "a mapping"
    if t is float:
        return "a number"
    if t is int:
        return "an integer"
    if t is bool:
        return "true or false"
    if t is str:
        return "a string"
    if dataclasses.is_dataclass(t) or _is_drake_config(t):
        return f"a mapping for {t.__name__}"
    return getattr(t, "__name__", str(t))


def _is_drake_config(t: Any) -> bool:
    """A Drake config struct (``MultibodyPlantConfig``, ``SimulatorConfig`` ...): fields listed in ``__fields__``."""
    return isinstance(t, type) and isinstance(getattr(t, "__fields__", None), tuple)


def _join(path: str, key: str) -> str:
    return f"{path}.{key}" if path else key


def diagnose(schema: Any, data: Any, path: str) -> str | None:
    """First mismatch of ``data`` against ``schema`` as 'key.path: problem', or None."""
    label = path or "top level"
    origin = typing.get_origin(schema)
    if origin is typing.Union or origin is types.UnionType:
        options = typing.get_args(schema)
        if data is None and type(None) in options:
            return None
        concrete = [o for o in options if o is not type(None)]
        if len(concrete) == 1:
            return diagnose(concrete[0], data, path)
        names = [o.__name__ for o in concrete if dataclasses.is_dataclass(o)]
        if isinstance(data, Tagged):
            for o in concrete:
                if dataclasses.is_dataclass(o) and o.__name__ == data.tag:
                    return diagnose(o, data.value or {}, path)
            return f"{label}: unknown tag !{data.tag}; allowed tags: {', '.join('!' + n for n in sorted(names))}"
        if names:
            return f"{label}: needs a tag such as '!{sorted(names)[0]} {{...}}'; allowed tags: {', '.join('!' + n for n in sorted(names))}"
        return None
    if isinstance(data, Tagged) and not (dataclasses.is_dataclass(schema) and schema.__name__ == data.tag):
        return f"{label}: unexpected tag !{data.tag} here (expected {_type_name(schema)})"
    if isinstance(data, Tagged):
        data = data.value or {}
    if dataclasses.is_dataclass(schema) or _is_drake_config(schema):
        if not isinstance(data, dict):
            return f"{label}: expected {_type_name(schema)}, got {_short(data)}"
        if _is_drake_config(schema):
            hints = {f.name: f.type for f in schema.__fields__}
            fields = dict(hints)
        else:
            fields = {f.name: f for f in dataclasses.fields(schema)}
            hints = typing.get_type_hints(schema)
        for key, value in data.items():
            if key not in fields:
                return f"{_join(path, str(key))}: unknown key; allowed keys: {', '.join(fields)}"
            problem = diagnose(hints[key], value, _join(path, str(key)))
            if problem:
                return problem
        return None
    if origin in (list, typing.List):  # noqa: UP006
        if not isinstance(data, list):
            return f"{label}: expected {_type_name(schema)}, got {_short(data)}"
        (item,) = typing.get_args(schema)
        for i, value in enumerate(data):
            problem = diagnose(item, value, f"{label}[{i}]")
            if problem:
                return problem
        return None
    if origin in (dict, typing.Dict):  # noqa: UP006
        if not isinstance(data, dict):
            return f"{label}: expected a mapping, got {_short(data)}"
        _, item = typing.get_args(schema)
        for key, value in data.items():
            problem = diagnose(item, value, _join(path, str(key)))
            if problem:
                return problem
        return None
    if schema is float:
        if isinstance(data, bool) or not isinstance(data, (int, float)):
            return f"{label}: expected a number, got {_short(data)}"
        return None
    if schema is int:
        if isinstance(data, bool) or not isinstance(data, int):
            return f"{label}: expected an integer, got {_short(data)}"
        return None
    if schema is bool:
        if not isinstance(data, bool):
            return f"{label}: expected true or false, got {_short(data)}"
        return None
    if schema is str:
        if not isinstance(data, str):
            return f"{label}: expected a string, got {_short(data)}"
        return None
    return None


def require_finite(where: str, key: str, value: float, low: float = -math.inf, high: float = math.inf) -> None:
    if math.isnan(value) or math.isinf(value):
        raise ConfigError(f"{where}: {key}: {value} is not a finite number")
    if not low <= value <= high:
        raise ConfigError(f"{where}: {key}: {value} must lie in [{low}, {high}]")
