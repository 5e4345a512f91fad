"""Bad input and unwritable outputs, as a hostile but realistic user makes them.

Every mistake here gives exit 2 and one line naming the file or flag and the key before any
simulation runs (the simulator is replaced by one that fails the test if it is reached); the
physically unreasonable but legal runs end with a status and a reason; outputs are checked
before the run and replaced whole or not at all; Ctrl-C exits 130 with one line.
"""

import errno
import json
import os
from pathlib import Path

import pytest

import hydrowalk.runner
from hydrowalk.cli import EXIT_BAD_INPUT, EXIT_ERROR, EXIT_FELL, EXIT_INTERRUPTED, EXIT_OK, main
from hydrowalk.environment import Environment, load_environment
from hydrowalk.errors import ConfigError
from hydrowalk.liquid.medium import Liquid, LiquidChange
from hydrowalk.outputs import write_atomic
from hydrowalk.runner import liquid_at_start

ROOT = Path(__file__).resolve().parents[1]
PNG_BYTES = b"\x89PNG\x00\x1a\n"


def run_cli(argv: list[str]) -> int:
    try:
        return main(argv)
    except SystemExit as e:
        return int(e.code)


@pytest.fixture
def no_simulation(monkeypatch):
    """Fail the test if a run gets as far as building or simulating."""

    def refuse(*args, **kwargs):
        raise AssertionError("the run started although its input or outputs are bad")

    monkeypatch.setattr(hydrowalk.runner, "run_scenario", refuse)
    monkeypatch.setattr(hydrowalk.runner, "build_diagram", refuse)


def one_line_exit_2(argv: list[str], capsys, needles: list[str]) -> str:
    code = run_cli(argv)
    err = capsys.readouterr().err.strip()
    assert code == EXIT_BAD_INPUT, err
    assert len(err.splitlines()) == 1, err
    for needle in needles:
        assert needle in err, err
    return err


@pytest.mark.parametrize("kind", ["diagram", "environment"])
def test_a_binary_file_is_one_line_not_a_traceback(tmp_path, capsys, no_simulation, kind):
    bad = tmp_path / "b.yaml"
    bad.write_bytes(PNG_BYTES)
    argv = ["run", str(bad)] if kind == "diagram" else ["run", "standing", "--environment", str(bad)]
    one_line_exit_2(argv, capsys, ["b.yaml", "not UTF-8", "0x89"])


def test_a_binary_reference_controller_is_one_line(tmp_path):
    from hydrowalk.control.reference import load_reference

    path = tmp_path / "b.yaml"
    path.write_bytes(b"name: x\x00\n")
    with pytest.raises(ConfigError, match=r"b\.yaml: holds a NUL byte"):
        load_reference(path)
    path.write_bytes(PNG_BYTES)
    with pytest.raises(ConfigError, match=r"b\.yaml: not UTF-8"):
        load_reference(path)


@pytest.mark.parametrize(
    "overlay,needles",
    [
        ("seed: -1", ["seed", "-1", "[0, 2147483647]"]),
        ("plant: {stiction_tolerance: -1}", ["plant.stiction_tolerance", "-1"]),
        ("fall: {pelvis_height: .nan}", ["fall.pelvis_height", "nan"]),
        ("fall: {pelvis_height: -5}", ["fall.pelvis_height", "-5"]),
        ("blocks: {controller: {gains: {hip: [.nan, 1]}}}", ["blocks.controller.gains.hip[0]", "nan", "not a finite number"]),
        ("plant: {contact_model: hydroelastic}", ["plant.contact_model", "no hydroelastic properties", "point"]),
        ("plant: {contact_surface_representation: quads}", ["plant.contact_surface_representation", "'quads'", "polygon, triangle"]),
        ("plant: {time_stepp: 0.001}", ["plant.time_stepp", "unknown key", "time_step", "contact_model"]),
        ("simulator: {integration_scheme: euler}", ["simulator.integration_scheme", "'euler'", "runge_kutta3", "explicit_euler"]),
        ("simulator: {target_realtime_rate: -1}", ["simulator.target_realtime_rate", "-1"]),
        ("simulator: {start_time: 2}", ["simulator.start_time", "allowed: 0"]),
        ("visualization: {publish_period: 0}", ["visualization.publish_period", "0"]),
        ("visualization: {publish_inertia: true}", ["visualization.publish_inertia", "allowed: false"]),
        ("visualization: {publish_contacts: maybe}", ["visualization.publish_contacts", "true or false", "maybe"]),
        ("duration: 3\nduration: 4", ["duplicate key 'duration'"]),
    ],
)
def test_bad_diagram_values_are_one_line(capsys, no_simulation, overlay, needles):
    one_line_exit_2(["run", "standing", "--set", overlay], capsys, needles)


@pytest.mark.parametrize(
    "text,needles",
    [
        ("ground: {size: [10.0]}", ["ground.size", "[10.0]", "2 numbers"]),
        ("ground: {color: [1, 0, 0]}", ["ground.color", "4 numbers", "alpha"]),
        ("pool: {enabled: true, x_range: [1.0]}", ["pool.x_range", "2 numbers"]),
        ("pool: {x_range: [10, -2]}", ["pool.x_range", "start < end"]),
        ("pool: {wall_thickness: -0.1}", ["pool.wall_thickness", "-0.1", "must be"]),
        ("pool: {width: 0}", ["pool.width", "> 0"]),
        ("liquid: {height: 0.5, schedule: [{time: -1.0, density: 1500}]}", ["liquid.schedule[0].time", "-1.0", ">= 0"]),
        ("liquid: {density: .inf}", ["liquid.density", "inf", "finite"]),
        ("- 1\n- 2", ["expected a mapping"]),
        ("liquid: {height: 0.5}\nliquid: {height: 0.7}", ["duplicate key 'liquid'", "line 3"]),
    ],
)
def test_bad_environment_values_are_one_line(tmp_path, capsys, no_simulation, text, needles):
    path = tmp_path / "env.yaml"
    path.write_text(text if text.startswith("-") else f"name: env\n{text}\n")
    one_line_exit_2(["run", "standing", "--environment", str(path)], capsys, ["env.yaml", *needles])


def test_a_diagram_holding_a_list_is_named_as_such(tmp_path, capsys, no_simulation):
    path = tmp_path / "list.yaml"
    path.write_text("- blocks\n- duration\n")
    one_line_exit_2(["run", str(path)], capsys, ["list.yaml", "expected a mapping", "list"])


def test_a_gain_for_a_joint_that_does_not_exist_is_refused(capsys):
    # checked when the block is built, before the simulator exists
    one_line_exit_2(["run", "standing", "--set", "blocks: {controller: {gains: {nosejoint: [1, 1]}}}"], capsys, ["gains.nosejoint", "no such joint", "knee"])


@pytest.mark.parametrize(
    "flag,value,needles",
    [
        ("--metrics", "{dir}", ["--metrics", "is a folder"]),
        ("--metrics", "{file}/m.json", ["--metrics", "is a file, not a folder"]),
        ("--metrics", "/proc/m.json", ["--metrics", "cannot write in /proc"]),
        ("--metrics", "", ["--metrics", "empty path"]),
        ("--metrics", "{dir}/m.txt", ["--metrics", ".txt", ".json"]),
        ("--record", "{dir}", ["--record", "is a folder"]),
        ("--plot", "{dir}/p.xyz", ["--plot", ".xyz", ".png"]),
    ],
)
def test_unwritable_outputs_fail_before_the_run(tmp_path, capsys, no_simulation, flag, value, needles):
    (tmp_path / "plain").write_text("a file")
    value = value.format(dir=tmp_path, file=tmp_path / "plain")
    one_line_exit_2(["run", "standing", flag, value], capsys, needles)


def test_an_output_that_clashes_with_another_is_refused(tmp_path, capsys, no_simulation):
    same = str(tmp_path / "m")
    one_line_exit_2(["run", "standing", "--metrics", same + ".json", "--plot", same + ".json"], capsys, ["--plot", ".json"])


def test_a_write_that_fails_half_way_leaves_the_old_file_whole(tmp_path, monkeypatch):
    target = tmp_path / "m.json"
    target.write_text('{"old": true}\n')
    real_fdopen = os.fdopen

    class FullDisk:
        def __init__(self, f):
            self.f = f

        def __enter__(self):
            return self

        def __exit__(self, *exc):
            self.f.close()

        def write(self, data):
            self.f.write(data[: len(data) // 2])
            raise OSError(errno.ENOSPC, "No space left on device")

    monkeypatch.setattr(os, "fdopen", lambda fd, mode: FullDisk(real_fdopen(fd, mode)))
    with pytest.raises(OSError, match="No space"):
        write_atomic(target, json.dumps({"new": list(range(1000))}))
    assert target.read_text() == '{"old": true}\n'
    assert [p.name for p in tmp_path.iterdir()] == ["m.json"]  # no temporary file left behind


def test_a_run_whose_disk_fills_up_exits_1_and_keeps_the_old_metrics(tmp_path, capsys, monkeypatch):
    target = tmp_path / "m.json"
    target.write_text('{"old": true}\n')

    def full(path, data):
        raise OSError(errno.ENOSPC, "No space left on device", str(path))

    monkeypatch.setattr("hydrowalk.outputs.write_atomic", full)
    code = run_cli(["run", "standing", "--duration", "0.05", "--metrics", str(target), "--quiet"])
    err = capsys.readouterr().err
    assert code == EXIT_ERROR
    assert "No space left on device" in err and "left as they were" in err
    assert target.read_text() == '{"old": true}\n'


def test_a_plot_without_suffix_gets_png_and_says_so(tmp_path, capsys):
    code = run_cli(["run", "standing", "--duration", "0.05", "--plot", str(tmp_path / "out" / "plotfile"), "--quiet"])
    err = capsys.readouterr().err
    assert code == EXIT_OK
    written = tmp_path / "out" / "plotfile.png"
    assert written.read_bytes()[:4] == b"\x89PNG"
    assert f"wrote {written}" in err
    assert not (tmp_path / "out" / "plotfile").exists()


def test_resume_without_a_checkpoint_is_refused(tmp_path, capsys, monkeypatch):
    monkeypatch.chdir(tmp_path)
    argv = ["optimize", "paper", "--speed", "0.6", "--water-height", "0.5", "--out", "controllers/x.yaml", "--resume"]
    one_line_exit_2(argv, capsys, ["--resume", "no checkpoint", "checkpoint.pkl"])


def test_ctrl_c_while_building_exits_130_with_one_line(capsys, monkeypatch):
    def interrupted(*args, **kwargs):
        raise KeyboardInterrupt

    monkeypatch.setattr(hydrowalk.runner, "build_diagram", interrupted)
    code = run_cli(["run", "standing", "--quiet"])
    err = capsys.readouterr().err.strip()
    assert code == EXIT_INTERRUPTED
    assert err.splitlines() == ["hydrowalk: interrupted (Ctrl-C) during 'run'"]


def test_ctrl_c_during_the_simulation_writes_the_metrics_so_far(tmp_path, capsys, monkeypatch):
    real = hydrowalk.runner.Simulator

    class InterruptedSimulator(real):
        def AdvanceTo(self, t):
            if self.get_context().get_time() >= 0.2:
                raise KeyboardInterrupt
            return super().AdvanceTo(t)

    monkeypatch.setattr(hydrowalk.runner, "Simulator", InterruptedSimulator)
    metrics = tmp_path / "m.json"
    code = run_cli(["run", "standing", "--duration", "2", "--metrics", str(metrics), "--quiet"])
    err = capsys.readouterr().err
    assert code == EXIT_INTERRUPTED
    data = json.loads(metrics.read_text())
    assert data["status"] == "interrupted" and data["fall_time"] == pytest.approx(0.25)
    assert data["sim_time"] == pytest.approx(0.25)
    assert "interrupted at 0.25 s" in err


def test_the_metrics_report_the_liquid_in_force_at_the_start_and_the_schedule():
    liquid = Liquid(
        height=0.5,
        density=1000.0,
        schedule=[LiquidChange(time=0.0, density=1500.0), LiquidChange(time=4.0, height=0.8, viscosity=3.0)],
    )
    m = liquid_at_start(Environment(liquid=liquid))
    assert (m["water_height"], m["density"], m["viscosity"]) == (0.5, 1500.0, 1.0)
    assert m["liquid_schedule"] == [
        {"time": 0.0, "water_height": 0.5, "density": 1500.0, "viscosity": 1.0},
        {"time": 4.0, "water_height": 0.8, "density": 1500.0, "viscosity": 3.0},
    ]
    # a profiled pool reports its deepest point, shifted by a scheduled height change
    env = load_environment(ROOT / "environments" / "pool_ramp.yaml")
    deepest = max(h for _, h in env.liquid.profile)
    assert liquid_at_start(env)["water_height"] == pytest.approx(deepest)


def test_a_body_lifted_out_of_deep_dense_liquid_ends_launched_not_ok(tmp_path, capsys):
    metrics = tmp_path / "m.json"
    argv = ["run", "stand_in_water", "--water-height", "3", "--density", "100000", "--duration", "1.5", "--metrics", str(metrics), "--quiet"]
    code = run_cli(argv)
    data = json.loads(metrics.read_text())
    assert code == EXIT_FELL
    assert data["status"] == "launched", data["reason"]
    assert "left the ground" in data["reason"]


def test_a_block_period_drake_would_reject_is_one_line(capsys, no_simulation):
    one_line_exit_2(["run", "paper", "--set", "blocks: {gait_phase: {period: 0.0}}"], capsys, ["blocks.gait_phase.period", "0.0", "[1e-05, 1.0]"])
