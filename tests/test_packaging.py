"""`pip install .` ships the YAML: the wheel holds the diagrams, environments, controllers and the model."""

import subprocess
import sys
import zipfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def test_wheel_ships_the_default_yaml(tmp_path):
    subprocess.run([sys.executable, "-m", "pip", "wheel", "--no-deps", "-q", "-w", str(tmp_path), str(ROOT)], check=True, capture_output=True)
    (wheel,) = tmp_path.glob("hydrowalk-*.whl")
    names = set(zipfile.ZipFile(wheel).namelist())
    assert "hydrowalk/model/bip.yaml" in names
    assert {"hydrowalk/model/bip.sdf", "hydrowalk/model/bip_control.yaml"} <= names
    examples = ROOT / "hydrowalk" / "examples"
    local_examples = {str(p.relative_to(ROOT)) for p in [*examples.glob("*.yaml"), *examples.glob("models/*")]}
    assert local_examples and local_examples <= names, f"examples: {sorted(local_examples - names)} not in the wheel"
    for kind in ("diagrams", "environments", "controllers"):
        shipped = {Path(n).name for n in names if n.startswith(f"hydrowalk/data/{kind}/")}
        local = {p.name for p in (ROOT / kind).glob("*.yaml")}
        assert local and local <= shipped, f"{kind}: {sorted(local - shipped)} not in the wheel"
    assert any(n.endswith("entry_points.txt") for n in names)
