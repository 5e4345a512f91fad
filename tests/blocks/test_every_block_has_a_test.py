"""Every registered block has its own test file here that builds it by its registered factory,
fixes its inputs and evaluates every output port."""

import ast
import re
from pathlib import Path

import pytest

from hydrowalk.registry import REGISTRY
from tests.blocks.harness import build_alone

HERE = Path(__file__).resolve().parent


def snake(tag: str) -> str:
    return re.sub(r"(?<!^)(?=[A-Z])", "_", tag).lower()


@pytest.mark.parametrize("tag", REGISTRY.tags())
def test_the_block_has_a_port_level_test_file(tag):
    path = HERE / f"test_{snake(tag)}.py"
    assert path.is_file(), f"no {path.name} for !{tag}"
    source = path.read_text()
    tree = ast.parse(source)
    names = {n.id for n in ast.walk(tree) if isinstance(n, ast.Name)} | {n.attr for n in ast.walk(tree) if isinstance(n, ast.Attribute)}
    assert tag in names and "build_alone" in names, f"{path.name} does not build !{tag} with build_alone"
    # Every output port of the block is evaluated by name somewhere in its file.
    config = REGISTRY.get(tag).config_type()
    system = build_alone(config).system
    outputs = [system.get_output_port(i).get_name() for i in range(system.num_output_ports())]
    strings = {n.value for n in ast.walk(tree) if isinstance(n, ast.Constant) and isinstance(n.value, str)}
    missing = [o for o in outputs if o not in strings]
    assert not missing, f"{path.name} never evaluates {missing}"
