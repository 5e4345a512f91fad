"""``hydrowalk live`` end to end in a real Chromium: move the page's sliders, click its buttons,
read the per-step log, save a replay and open it as the replay test does."""

import json
import os
import queue
import socket
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest

from hydrowalk.scenario import load_scenario
from tests.test_replay import CHROMIUM, _screenshot

ROOT = Path(__file__).resolve().parents[1]
TIMEOUT = 240.0
"""Wall-clock limit of the whole test [s] (under a minute on an idle 2-core machine)."""


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("localhost", 0))
        return s.getsockname()[1]


def _require_browser():
    if CHROMIUM is None:
        if os.environ.get("HYDROWALK_REQUIRE_BROWSER"):
            pytest.fail("HYDROWALK_REQUIRE_BROWSER is set but chromium is not installed (apt-get install chromium)")
        pytest.skip("chromium not installed")
    try:
        from playwright.sync_api import sync_playwright
    except ImportError:
        if os.environ.get("HYDROWALK_REQUIRE_BROWSER"):
            pytest.fail("HYDROWALK_REQUIRE_BROWSER is set but playwright is not installed (pip install -e '.[dev]')")
        pytest.skip("playwright not installed")
    return sync_playwright


def _log(path: Path) -> list[dict]:
    if not path.exists():
        return []
    return [json.loads(line) for line in path.read_text().splitlines() if line.endswith("}")]


def _wait(condition, what: str, deadline: float, process: subprocess.Popen, log_path: Path | None = None) -> None:
    while not condition():
        fallen = [line for line in _log(log_path)[-1:] if line["status"] != "ok"] if log_path else []
        if fallen:  # the live run holds after a fall: no more steps will come
            pytest.fail(f"the walk {fallen[0]['status']} at {fallen[0]['time']:.2f} s while waiting for {what}: {fallen[0].get('reason')}")
        if process.poll() is not None:
            pytest.fail(f"hydrowalk live exited ({process.returncode}) while waiting for {what}")
        if time.monotonic() > deadline:
            pytest.fail(f"timed out waiting for {what}")
        time.sleep(0.2)


def _click_button(page, label: str) -> None:
    # A DOM click on the row's label: the controls panel can be taller than the viewport, and its
    # fixed "Close Controls" bar then covers the rows at the bottom from a pointer click.
    page.get_by_text(label, exact=True).dispatch_event("click")


def _set_slider(page, label: str, value: float) -> None:
    box = page.locator("li.cr", has_text=label).locator("input").first
    box.fill(str(value))
    box.press("Enter")


def test_drive_the_live_page_from_chromium(tmp_path):
    sync_playwright = _require_browser()
    deadline = time.monotonic() + TIMEOUT
    log_path = tmp_path / "live.jsonl"
    env = {**os.environ, "PYTHONPATH": f"{ROOT}{os.pathsep}{os.environ.get('PYTHONPATH', '')}"}
    command = [sys.executable, "-m", "hydrowalk.cli", "live", "--port", str(_free_port()), "--rate", "0", "--duration", "120", "--log", str(log_path)]
    process = subprocess.Popen(command, cwd=tmp_path, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    lines: queue.Queue[str] = queue.Queue()
    output: list[str] = []
    threading.Thread(target=lambda: [lines.put(line) for line in process.stdout], daemon=True).start()

    def said(prefix: str) -> str | None:
        while not lines.empty():
            output.append(lines.get())
        return next((line for line in output if line.startswith(prefix)), None)

    try:
        first = lines.get(timeout=60)
        output.append(first)
        assert first.startswith("meshcat: http://localhost:"), f"first line: {first!r}"
        url = first.split(" ", 1)[1].strip()
        with sync_playwright() as p:
            browser = p.chromium.launch(
                executable_path=CHROMIUM,
                args=["--no-sandbox", "--enable-unsafe-swiftshader", "--use-angle=swiftshader", "--disable-gpu"],
            )
            # Half the device pixels per CSS pixel: SwiftShader renders on the CPU at a cost per pixel,
            # and each of Playwright's round trips waits for the frame under way (at scale 1 a slider
            # change took 30-40 s on a loaded 2-core machine, at 0.5 about 4 s). The page and its
            # controls are laid out as at scale 1.
            page = browser.new_page(viewport={"width": 640, "height": 720}, device_scale_factor=0.5)
            page.set_default_timeout(120_000)
            page.goto(url)
            page.get_by_text("Open Controls").click()
            page.locator("li.cr", has_text="Sagittal speed [m/s]").wait_for()
            # Let it walk at the diagram's speed for as long as its start is made to (start.approach_time:
            # `hydrowalk run paper --speed S` walks in that long) before changing anything.
            settled = load_scenario("paper", []).start.approach_time
            _wait(lambda: _log(log_path)[-1:] and _log(log_path)[-1]["time"] >= settled, f"{settled:g} s of walking", deadline, process, log_path)
            start_speed = _log(log_path)[-1]["target_sagittal_speed"]
            assert start_speed == pytest.approx(0.6)
            # The slowest ball: the test is of the page's click reaching the simulation, and the paper
            # diagram slowing from 0.6 to 0.3 m/s can be tipped over by a faster one (docs/LIVE.md#controls).
            _set_slider(page, "Ball speed [m/s]", 2.0)
            _set_slider(page, "Sagittal speed [m/s]", 0.3)
            # Steps are counted from when the browser has sent the new value (the Enter key's handler
            # sends it), not from before the browser was asked: a page rendered on the CPU answers each
            # of Playwright's round trips only between two frames, so an action can take seconds.
            before = len(_log(log_path))
            _wait(lambda: len(_log(log_path)) >= before + 10, "10 steps after the speed change", deadline, process, log_path)
            # The target leaves 0.6 within one step (the step that was under way may end first), then
            # ramps at the diagram's target.max_speed_rate: 0.6 - rate (t - t_change) until it is 0.3.
            # The change reached the controls between the last line logged at the old target and the
            # first at a new one, so each later target lies between the ramps from those two times.
            rate = load_scenario("paper", []).target.max_speed_rate
            log = _log(log_path)
            targets = [line["target_sagittal_speed"] for line in log]
            moved = next(i for i, target in enumerate(targets) if target < 0.6 - 1e-9)  # the wait above saw 0.6
            assert moved <= before + 1, f"target first below 0.6 {moved - before} steps after the change: {targets[before:]}"
            earliest, latest = log[moved - 1]["time"], log[moved]["time"]
            for line in log[moved:]:
                t, target = line["time"], line["target_sagittal_speed"]
                low, high = (max(0.3, 0.6 - rate * (t - t0)) for t0 in (earliest, latest))
                assert low - 1e-9 <= target <= high + 1e-9, f"target {target} at {t:.2f} s outside the ramp [{low:.4f}, {high:.4f}]: {targets[before:]}"
            after, targets = log[before:], targets[before:]
            changed = next((i for i, target in enumerate(targets) if target == pytest.approx(0.3)), None)
            assert changed is not None, f"logged targets after the change: {targets}"
            within = [i for i, line in enumerate(after[changed:]) if abs(line["step_sagittal_speed"] - 0.3) <= 0.05]
            speeds = [round(x["step_sagittal_speed"], 3) for x in after]
            assert within and within[0] < 10, f"no step within 0.05 m/s of 0.3 in the 10 steps after the change: {speeds}"
            # Then the water and the ball, once the speed change is judged: the slowdown
            # with deeper water and a ball on top can tip the walk over (docs/LIVE.md#known-problems).
            _set_slider(page, "Water height [m]", 0.8)
            _click_button(page, "Throw ball left")
            # The ball is judged on the steps logged after the click was sent, as the target is on
            # those after its slider: the simulation may log many steps while the page takes the click.
            clicked = len(_log(log_path))
            _wait(lambda: len(_log(log_path)) >= clicked + 3, "3 steps after the click", deadline, process, log_path)
            log = _log(log_path)
            assert log[-1]["water_height"] == pytest.approx(0.8)
            thrown = [line["balls_thrown"] for line in log]
            # No ball before the click, one within a step of the click (the step under way may end first).
            assert thrown[: before + 10] == [0] * (before + 10) and thrown[clicked + 1 :] == [1] * (len(log) - clicked - 1), f"balls thrown by step: {thrown}, click sent after step {clicked}"
            assert all(line["status"] == "ok" for line in log), [line.get("reason") for line in log if line["status"] != "ok"]
            assert set(log[0]) >= {
                "time", "step", "target_sagittal_speed", "target_coronal_speed", "step_sagittal_speed", "step_coronal_speed",
                "water_height", "density", "viscosity", "balls_thrown", "recovery_steps", "status", "real_time_rate",
            }  # fmt: skip
            _click_button(page, "Save replay")
            _wait(lambda: said("saved replay: ") is not None, "the saved replay", deadline, process)
            _click_button(page, "Stop")
            browser.close()
        process.wait(timeout=max(5.0, deadline - time.monotonic()))
        assert process.returncode == 0
    finally:
        if process.poll() is None:
            process.kill()
            process.wait()
    replay = tmp_path / said("saved replay: ").split(": ", 1)[1].strip()
    assert replay.exists() and replay.stat().st_size > 100_000
    # The replay test's check (its screenshot helper): a real browser renders the saved HTML with the character in view.
    shot = tmp_path / "replay.png"
    _screenshot(replay, shot)
    import matplotlib.image
    import numpy as np

    rgb = (matplotlib.image.imread(shot)[:, :, :3] * 255).astype(int)
    h, w, _ = rgb.shape
    centre = rgb[h // 6 : 5 * h // 6, w // 4 : 3 * w // 4]
    r, g, b = centre[..., 0], centre[..., 1], centre[..., 2]
    # The Bip's dark blue shirt; the water is blue too, but light (red above 90 where it is lit).
    shirt = (b > r + 40) & (b > g + 15) & (r < 90)
    assert np.count_nonzero(shirt) > 300, f"only {np.count_nonzero(shirt)} shirt-blue pixels near the centre"
