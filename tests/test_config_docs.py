"""Every user-facing config field states its unit (numeric fields) and its default in its docstring,
and the stated default is the field's real one."""

import ast
import dataclasses
import functools
import inspect
import itertools
import math
import re
import textwrap
import typing

import pytest

from hydrowalk.environment import Environment
from hydrowalk.registry import REGISTRY
from hydrowalk.scenario import Scenario

NUMERIC = (int, float)


@functools.cache
def field_docstrings(cls: type) -> dict[str, str]:
    """The string literal after each annotated field in the class body (and its bases')."""
    docs: dict[str, str] = {}
    for klass in reversed(cls.__mro__):
        if klass is object or not dataclasses.is_dataclass(klass):
            continue
        try:
            source = textwrap.dedent(inspect.getsource(klass))
        except (OSError, TypeError):
            continue
        body = ast.parse(source).body[0].body
        for node, after in itertools.pairwise(body):
            if isinstance(node, ast.AnnAssign) and isinstance(node.target, ast.Name):
                if isinstance(after, ast.Expr) and isinstance(after.value, ast.Constant) and isinstance(after.value.value, str):
                    docs[node.target.id] = " ".join(after.value.value.split())
    return docs


def config_dataclasses() -> list[type]:
    """Registered block configs, the Scenario and Environment schemas, and every dataclass they nest."""
    seen: list[type] = []
    todo = [*REGISTRY.config_types(), Scenario, Environment]
    while todo:
        cls = todo.pop()
        if cls in seen:
            continue
        seen.append(cls)
        for f in dataclasses.fields(cls):
            for t in _leaf_types(typing.get_type_hints(cls)[f.name]):
                if dataclasses.is_dataclass(t) and t not in seen:
                    todo.append(t)
    return sorted(seen, key=lambda c: (c.__module__, c.__name__))


def _leaf_types(t) -> list:
    args = typing.get_args(t)
    return [x for a in args for x in _leaf_types(a)] if args else [t]


def is_numeric(t) -> bool:
    leaves = [x for x in _leaf_types(t) if x is not type(None)]
    return bool(leaves) and all(x in NUMERIC for x in leaves) and str not in leaves


def default_of(f: dataclasses.Field):
    if f.default is not dataclasses.MISSING:
        return f.default
    if f.default_factory is not dataclasses.MISSING:
        return f.default_factory()
    return dataclasses.MISSING


def states_default(doc: str, value) -> bool:
    """True when one of the docstring's "Default ..." phrases names ``value``."""
    phrases = re.findall(r"\bDefault(?: is|:)?\s+(.*?)(?:\.\s|\.$|;|$)", doc)
    return any(_names(said.strip().lower(), value) for said in phrases)


def _numbers(text: str) -> list[float]:
    return [float(x) for x in re.findall(r"[-+]?(?:\d+\.?\d*|\.\d+)(?:e[-+]?\d+)?", text)]


def _names(said: str, value) -> bool:
    if isinstance(value, bool):
        return said.startswith(("true", "on", "yes") if value else ("false", "off", "no"))
    if value is None:
        return said.startswith(("none", "null", "off"))
    if isinstance(value, NUMERIC):
        if isinstance(value, float) and math.isinf(value):
            return said.startswith(("inf", "unbounded", "no bound"))
        numbers = _numbers(said)
        return bool(numbers) and math.isclose(numbers[0], value, rel_tol=1e-9, abs_tol=1e-12)
    if isinstance(value, str):
        return said.startswith(("empty", "''", '""', "none")) if value == "" else value.lower() in said
    if isinstance(value, (list, tuple)):
        if not value:
            return said.startswith(("none", "empty", "[]", "no "))
        flat = [x for v in value for x in (v if isinstance(v, (list, tuple)) else [v])]
        if all(isinstance(x, NUMERIC) for x in flat):
            numbers = _numbers(said)
            return len(numbers) >= len(flat) and all(math.isclose(a, b, abs_tol=1e-12) for a, b in zip(numbers, flat, strict=False))
        return all(str(x).lower() in said for x in flat)
    if isinstance(value, dict):
        if not value:
            return said.startswith(("none", "empty", "{}"))
        flat = [float(x) for v in value.values() for x in (v if isinstance(v, (list, tuple)) else [v])]
        return all(str(k).lower() in said for k in value) and _numbers(said) == flat
    return bool(said)


FIELDS = [(cls, f) for cls in config_dataclasses() for f in dataclasses.fields(cls) if not f.name.startswith("_")]


@pytest.mark.parametrize("cls, field", FIELDS, ids=[f"{c.__name__}.{f.name}" for c, f in FIELDS])
def test_field_docstring_states_its_unit_and_default(cls, field):
    doc = field_docstrings(cls).get(field.name, "")
    assert doc, f"{cls.__name__}.{field.name}: no docstring"
    hint = typing.get_type_hints(cls)[field.name]
    if is_numeric(hint):
        assert re.search(r"\[[^\]]+\]", doc), f"{cls.__name__}.{field.name}: no unit in brackets ([m], [s], [-] ...): {doc!r}"
    value = default_of(field)
    if value is not dataclasses.MISSING and not dataclasses.is_dataclass(value):
        assert states_default(doc, value), f"{cls.__name__}.{field.name}: docstring does not state the default {value!r}: {doc!r}"


def test_docstrings_are_reference_lines_not_notes():
    """History and tuning notes live in docs/PARAMETERS.md; a field's docstring stays short."""
    long = [f"{c.__name__}.{f.name} ({len(d)})" for c, f in FIELDS if len(d := field_docstrings(c).get(f.name, "")) > 300]
    assert not long, long


def test_the_walk_covers_the_schema():
    names = {c.__name__ for c in config_dataclasses()}
    assert {"Scenario", "Environment", "Liquid", "Target", "PdTracking", "LiquidForces"} <= names
    assert len(FIELDS) > 150
