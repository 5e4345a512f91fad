"""The Meshcat replay: self-contained HTML that a real browser renders with the character in view."""

import os
import re
import shutil
import subprocess
import tempfile
from pathlib import Path

import numpy as np
import pytest

from hydrowalk.environment import Environment
from hydrowalk.runner import run_scenario
from hydrowalk.scenario import load_scenario

CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")


@pytest.fixture(scope="module")
def replay(tmp_path_factory) -> Path:
    from pydrake.geometry import Meshcat

    meshcat = Meshcat()
    run_scenario(load_scenario("standing", ["duration: 0.5"]), Environment(name="dry"), meshcat=meshcat, record=True, progress=False)
    path = tmp_path_factory.mktemp("replay") / "replay.html"
    path.write_text(meshcat.StaticHtml())
    return path


def test_replay_needs_no_network(replay):
    html = replay.read_text()
    assert len(html) > 100_000, "the viewer's scripts must be inlined"
    # Nothing is fetched when the page loads: no external scripts, styles or images.
    assert not re.search(r"<(script|link|img)[^>]+(src|href)=[\"']?https?://", html)
    assert "animation" in html


def _screenshot(html: Path, out: Path) -> None:
    flags = [
        "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
        "--disable-background-networking", "--disable-component-update", "--disable-sync",
        f"--user-data-dir={tempfile.mkdtemp()}", "--enable-unsafe-swiftshader", "--use-angle=swiftshader",
        "--window-size=1024,768", "--timeout=8000", f"--screenshot={out}",
    ]
    # --timeout (8 s of wall clock, then the screenshot), not --virtual-time-budget: on a loaded
    # 2-core machine Chromium 156 with SwiftShader ran past 60 s without a screenshot in 7 of 15
    # tries with a virtual budget of 0.5-8 s (CI stop 14 timed out twice at 120 s), while --timeout
    # took 5-6 s in 18 of 18.
    # Headless Chromium now and then hangs on exit after writing the screenshot: keep a
    # screenshot it wrote, else try once more.
    for attempt in range(2):
        try:
            subprocess.run([CHROMIUM, *flags, html.as_uri()], check=True, timeout=90, capture_output=True)
            return
        except subprocess.TimeoutExpired:
            if out.exists() and out.stat().st_size > 0:
                return
            if attempt == 1:
                raise


def test_real_browser_shows_the_character(replay, tmp_path):
    if CHROMIUM is None:
        if os.environ.get("HYDROWALK_REQUIRE_BROWSER"):
            pytest.fail("HYDROWALK_REQUIRE_BROWSER is set but chromium is not installed (apt-get install chromium)")
        pytest.skip("chromium not installed")
    shot = tmp_path / "shot.png"
    _screenshot(replay, shot)
    import matplotlib.image

    rgb = (matplotlib.image.imread(shot)[:, :, :3] * 255).astype(int)
    h, w, _ = rgb.shape
    centre = rgb[h // 6 : 5 * h // 6, w // 4 : 3 * w // 4]
    r, g, b = centre[..., 0], centre[..., 1], centre[..., 2]
    shirt = (b > r + 40) & (b > g + 15)  # the Bip's blue torso; floor and sky are grey
    assert np.count_nonzero(shirt) > 300, f"only {np.count_nonzero(shirt)} shirt-blue pixels near the centre"
