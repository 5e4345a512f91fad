"""The snippet of docs/LIQUID.md, copied into a fresh interpreter, floats a model hydrowalk did not build."""

import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


def _snippet() -> str:
    text = (ROOT / "docs" / "LIQUID.md").read_text()
    match = re.search(r"<!-- snippet: own-model -->\s*```python\n(.*?)```", text, re.S)
    assert match, "docs/LIQUID.md lost its own-model snippet"
    return match.group(1)


def test_the_docs_snippet_floats_drakes_can_at_its_archimedes_volume(tmp_path):
    code = _snippet()
    assert "hydrowalk.model" not in code and "hydrowalk.builder" not in code, "the snippet must not use hydrowalk's own model"
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    result = subprocess.run([sys.executable, "-c", code], cwd=tmp_path, env=env, capture_output=True, text=True, timeout=300)
    assert result.returncode == 0, result.stderr
    volume = float(re.search(r"immersed volume \[m\^3\]: (\S+)", result.stdout).group(1))
    # The can of Drake's examples: 0.088 kg in water of 1000 kg/m^3 floats displacing m / rho.
    assert volume == pytest.approx(0.088 / 1000.0, rel=0.03)
