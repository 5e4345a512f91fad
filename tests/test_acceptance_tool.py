"""tools/acceptance.py: which runs ``--only`` picks."""

from tests.tools_loader import load_tool


def test_only_matches_whole_numbers_and_every_run_when_empty():
    tool = load_tool("acceptance")
    names = [r["name"] for r in tool.suite_runs("speeds", 60.0)]
    picked = {n for n in names if tool.name_matches(n, "water 0.25 m at 0.2")}
    assert picked == {"water 0.25 m at 0.2 m/s"}
    assert {n for n in names if tool.name_matches(n, "water 0.2")} == set()
    assert {n for n in names if tool.name_matches(n, "at 1.0 m/s")} == {"water 0.0 m at 1.0 m/s", "water 0.25 m at 1.0 m/s"}
    assert all(tool.name_matches(n, "") for n in names)
    heights = [r["name"] for r in tool.suite_runs("heights", 60.0)]
    assert {n for n in heights if tool.name_matches(n, "water 0.5")} == {"water 0.5 m"}
    assert {n for n in heights if tool.name_matches(n, "water")} == set(heights)


def test_the_cache_key_changes_with_the_run_and_with_a_trial_grid_file(tmp_path):
    tool = load_tool("acceptance")
    grid = tmp_path / "grid"
    grid.mkdir()
    (grid / "walk_v0.7_h1.00.yaml").write_text("name: a\n")
    overlay = f"blocks: {{combiner: !ReferenceCombiner {{directory: {grid}}}}}"
    assert tool.trial_directories(["target: {sagittal_speed: 0.6}", overlay]) == [grid]
    run = {"name": "water 1.0 m at 0.8 m/s", "diagram": "paper", "environment": "water_1.0", "set": [overlay], "seed": 0, "duration": 60.0}
    key = tool.run_fingerprint(run, "code0")
    assert tool.run_fingerprint(dict(run), "code0") == key
    assert tool.run_fingerprint(run, "code1") != key
    assert tool.run_fingerprint({**run, "seed": 1}, "code0") != key
    assert tool.run_fingerprint({**run, "set": [overlay, "blocks: {pd: !PdTracking {}}"]}, "code0") != key
    (grid / "walk_v0.7_h1.00.yaml").write_text("name: b\n")
    assert tool.run_fingerprint(run, "code0") != key
