"""Schema fuzzer: random diagram, environment and controller files, valid and broken.

Each example starts from a shipped file and applies a few random mutations (a value replaced by
a wrong type, NaN, an infinity, a negative or huge number, a list of the wrong length; a key
deleted or added; the whole document replaced; the text truncated, a line doubled, a byte that
is not UTF-8). The loader must either accept the file or raise ConfigError with one line that
names a file: never another exception.

``make test`` runs a few hundred examples; ``HYDROWALK_FUZZ=long`` runs many thousands.
"""

import os
import tempfile
from collections import Counter
from pathlib import Path
from typing import Any

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from hydrowalk.control.reference import load_reference
from hydrowalk.control.reference_set import load_variant
from hydrowalk.environment import load_environment
from hydrowalk.errors import ConfigError
from hydrowalk.scenario import load_scenario
from hydrowalk.yaml_io import Tagged, dump_yaml, read_yaml_file

ROOT = Path(__file__).resolve().parents[1]
EXAMPLES = {"default": 60, "long": 2000}[os.environ.get("HYDROWALK_FUZZ", "default")]
FUZZ = settings(max_examples=EXAMPLES, deadline=None, suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])

SOURCES = {
    "diagram": [ROOT / "diagrams" / f"{n}.yaml" for n in ("paper", "standing", "paper_start", "coros2010_simbicon", "stand_in_water")],
    "environment": sorted((ROOT / "environments").glob("*.yaml")),
    "controller": [ROOT / "controllers" / "bip_walk_simbicon.yaml"],
    "variant": [ROOT / "controllers" / "walk_v0.7_h0.50.yaml"],
}
LOADERS = {"diagram": load_scenario, "environment": load_environment, "controller": load_reference, "variant": load_variant}
DOCUMENTS = {kind: [read_yaml_file(p) for p in paths] for kind, paths in SOURCES.items()}

ODD_VALUES = st.sampled_from(
    [
        float("nan"),
        float("inf"),
        float("-inf"),
        -1,
        -1e-9,
        0,
        0.0,
        1e300,
        2**70,
        -(2**40),
        "",
        "x",
        "standing",
        True,
        None,
        [],
        [1.0],
        [1.0, 2.0],
        [1.0, 2.0, 3.0, 4.0, 5.0],
        [[1.0]],
        ["a", "b"],
        {},
        {"unknown": 1},
        Tagged("NoSuchBlock", {}),
        Tagged("StandingPd", {"pose": 3}),
        Tagged("LiquidForces", {"element_size": -1.0}),
    ]
)
VALUES = st.one_of(ODD_VALUES, st.floats(allow_nan=True, allow_infinity=True), st.integers(-(10**12), 10**12), st.text(max_size=8))


def _paths(node: Any, prefix: tuple = ()) -> list[tuple]:
    """Every location in a parsed YAML tree (mapping keys, list indices, tagged blocks' fields)."""
    out = [prefix]
    if isinstance(node, Tagged):
        node = node.value
    if isinstance(node, dict):
        for k, v in node.items():
            out += _paths(v, (*prefix, k))
    elif isinstance(node, list):
        for i, v in enumerate(node):
            out += _paths(v, (*prefix, i))
    return out


def _container(root: Any, path: tuple) -> Any:
    node = root
    for step in path:
        node = node.value[step] if isinstance(node, Tagged) else node[step]
    return node.value if isinstance(node, Tagged) else node


def _copy(node: Any) -> Any:
    """A deep copy: mutations never touch the shipped documents or the strategies' sample values."""
    if isinstance(node, Tagged):
        return Tagged(node.tag, _copy(node.value))
    if isinstance(node, dict):
        return {k: _copy(v) for k, v in node.items()}
    if isinstance(node, list):
        return [_copy(v) for v in node]
    return node


@st.composite
def documents(draw, kind: str) -> bytes:
    doc = _copy(draw(st.sampled_from(DOCUMENTS[kind])))
    for _ in range(draw(st.integers(0, 3))):
        locations = _paths(doc)
        where = draw(st.sampled_from(locations))
        action = draw(st.sampled_from(["replace", "replace", "replace", "delete", "add", "root"]))
        if action == "root" or not where:
            if action == "root":
                doc = _copy(draw(VALUES))
            continue
        parent = _container(doc, where[:-1])
        key = where[-1]
        if action == "replace":
            parent[key] = _copy(draw(VALUES))
        elif action == "delete":
            del parent[key]
        elif action == "add" and isinstance(parent, dict):
            parent[draw(st.sampled_from(["extra", "blocks", "base", "liquid", "time", "gains", "schedule"]))] = _copy(draw(VALUES))
        elif action == "add" and isinstance(parent, list):
            parent.append(_copy(draw(VALUES)))
    data = dump_yaml(doc).encode()
    corruption = draw(st.sampled_from(["none", "none", "none", "truncate", "double_line", "bad_byte"]))
    if corruption == "truncate" and data:
        data = data[: draw(st.integers(0, len(data) - 1))]
    elif corruption == "double_line":
        lines = data.splitlines(keepends=True)
        if lines:
            i = draw(st.integers(0, len(lines) - 1))
            lines.insert(i, lines[i])
            data = b"".join(lines)
    elif corruption == "bad_byte":
        i = draw(st.integers(0, len(data)))
        data = data[:i] + draw(st.sampled_from([b"\xff", b"\x89", b"\x00", b"\xc3"])) + data[i:]
    return data


def _check(kind: str, data: bytes) -> str:
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "fuzzed.yaml"
        path.write_bytes(data)
        try:
            LOADERS[kind](path)
        except ConfigError as e:
            message = str(e)
            assert message and "\n" not in message, message
            assert ".yaml" in message, message
            return "refused"
    return "accepted"


@pytest.mark.parametrize("kind", sorted(LOADERS))
def test_the_loaders_accept_a_file_or_give_one_line(kind):
    outcomes = Counter()

    @FUZZ
    @given(documents(kind))
    def check(data):
        outcomes[_check(kind, data)] += 1

    check()
    # a fuzzer that only ever produced broken (or only valid) files would prove little
    assert outcomes["accepted"] and outcomes["refused"], outcomes
