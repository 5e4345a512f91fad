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
