"""The command line: exit codes, one-line errors, files written."""

import json

import pytest

from hydrowalk.cli import EXIT_BAD_INPUT, EXIT_OK, main
from tests.test_run import METRIC_KEYS


@pytest.mark.parametrize(
    "argv,needles",
    [
        (["run", "standing", "--speed", "fast"], ["--speed", "fast", "not a number"]),
        (["run", "standing", "--water-height", "nan"], ["--water-height", "finite"]),
        (["run", "standing", "--density", "-5"], ["--density", "[0.0"]),
        (["run", "standing", "--duration", "inf"], ["--duration", "finite"]),
        (["run", "standing", "--set", "duration: [1"], ["--set", "YAML syntax error"]),
        (["run", "standing", "--set", "durations: 1"], ["durations", "unknown key", "duration"]),
        (["run", "standing", "--environment", "no_such_pool"], ["no_such_pool", "available environments"]),
        (["run", "no_such_diagram"], ["no_such_diagram", "available diagrams", "standing"]),
        (["run", "standing", "--set", "blocks: {controller: !Standing {}}"], ["!Standing", "!StandingPd"]),
        (["graph", "standing", "--out", "out/x.pdf"], ["--out", ".pdf", ".svg"]),
        (["frobnicate"], ["invalid choice", "run"]),
        (["envelope", "--workers", "0"], ["--workers", "integer in [1,", "hydrowalk envelope --help"]),
        (["envelope", "--seeds", "0", "-1"], ["--seeds", "-1"]),
        (["optimize", "paper", "--speed", "0.6", "--water-height", "0", "--workers", "two"], ["--workers", "'two' is not an integer"]),
        (
            ["optimize", "paper_optimize", "--start", "walk_v0.3_h0.50", "--speed", "0.3", "--water-height", "0.5", "--score",
             "--set", "blend: {partner: walk_v0.7_h0.50, speeds: [0.9]}"],
            ["blend.speeds", "0.9", "[0.3, 0.7]"],
        ),
        (
            ["optimize", "paper_optimize", "--speed", "0.3", "--water-height", "0.5", "--score", "--set", "blend: {speeds: [0.5]}"],
            ["blend.speeds", "needs blend.partner"],
        ),
        (["run", "standing", "--seed", "-2"], ["--seed", "-2"]),
        (["report", "--results", "no_results_here"], ["no_results_here", "performance.json", "hydrowalk bench"]),
    ],
)
def test_bad_input_is_one_line_and_exit_2(argv, needles, capsys, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    code = run_cli(argv)
    err = capsys.readouterr().err.strip()
    assert code == EXIT_BAD_INPUT
    assert len(err.splitlines()) == 1, err
    for needle in needles:
        assert needle in err, err


def run_cli(argv: list[str]) -> int:
    """Exit code of the CLI, whether it returns or exits (argparse exits)."""
    try:
        return main(argv)
    except SystemExit as e:
        return int(e.code)


def test_run_writes_metrics_and_plot(tmp_path, capsys):
    metrics = tmp_path / "m.json"
    plot = tmp_path / "p.png"
    code = main(["run", "standing", "--environment", "dry", "--duration", "0.5", "--seed", "3", "--metrics", str(metrics), "--plot", str(plot), "--quiet"])
    assert code == EXIT_OK
    data = json.loads(metrics.read_text())
    assert METRIC_KEYS <= set(data)
    assert data["seed"] == 3 and data["sim_time"] == pytest.approx(0.5)
    assert plot.stat().st_size > 10_000


def test_environment_overrides_reach_the_metrics(tmp_path):
    metrics = tmp_path / "m.json"
    main(["run", "standing", "--environment", "dry", "--duration", "0.1", "--water-height", "0.4", "--density", "1200", "--viscosity", "2", "--metrics", str(metrics), "--quiet"])
    data = json.loads(metrics.read_text())
    assert (data["water_height"], data["density"], data["viscosity"]) == (0.4, 1200.0, 2.0)
    # the environment's name, shown in plot titles, says what the command line changed in the file's liquid
    assert data["environment"] == "dry (water height 0.4 m, density 1200 kg/m^3, viscosity x2)"


def test_graph_names_every_block(tmp_path):
    out = tmp_path / "g.dot"
    assert main(["graph", "standing", "--out", str(out)]) == EXIT_OK
    dot = out.read_text()
    for name in ("plant", "controller", "telemetry", "targets", "scene_graph"):
        assert name in dot
