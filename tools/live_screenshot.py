"""Screenshot of the live page (docs/live.png), taken by Chromium through Playwright.

    python tools/live_screenshot.py [--out docs/live.png] [--seconds 4] [--water-height 0.8]

Runs the live simulation of ``paper`` in ``live_pool`` in this process, with the Water height
slider at ``--water-height`` and a ball thrown from the left half-way, for ``--seconds`` of
simulated time; then holds it (a still page, so even a browser rendering on a busy CPU answers),
opens the page, opens the controls and captures it. Needs Chromium at /usr/bin/chromium and the
pip package playwright (no browser download).
"""

import argparse
import sys
from pathlib import Path

import msgpack
from playwright.sync_api import sync_playwright
from pydrake.geometry import Meshcat

from hydrowalk.environment import load_environment
from hydrowalk.live.controls import THROW, WATER_HEIGHT
from hydrowalk.live.simulation import LiveOptions, LiveSimulation
from hydrowalk.scenario import load_scenario, resolve_resource

ROOT = Path(__file__).resolve().parents[1]


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default=str(ROOT / "docs" / "live.png"))
    parser.add_argument("--seconds", type=float, default=4.0, help="simulated time before the screenshot [s]")
    parser.add_argument("--water-height", type=float, default=0.8, help="Water height slider [m]")
    args = parser.parse_args()
    meshcat = Meshcat()
    environment = load_environment(resolve_resource("live_pool", "environments"))
    live = LiveSimulation(load_scenario("paper", []), environment, meshcat, LiveOptions(rate=0.0), None, out=sys.stderr)
    meshcat.SetSliderValue(WATER_HEIGHT, args.water_height)
    thrown = False
    while live.time < args.seconds and live.status == "ok":
        if not thrown and live.time > 0.5 * args.seconds:
            meshcat._InjectWebsocketMessage(msgpack.packb({"type": "button", "name": THROW["left"]}))  # as the page sends a click
            thrown = True
        live.advance()
        live.pace()
    live.draw(force=True)
    live.update_readout()
    with sync_playwright() as p:
        browser = p.chromium.launch(
            executable_path="/usr/bin/chromium",
            args=["--no-sandbox", "--enable-unsafe-swiftshader", "--use-angle=swiftshader", "--disable-gpu"],
        )
        page = browser.new_page(viewport={"width": 1280, "height": 860})
        page.set_default_timeout(300_000)
        page.goto(meshcat.web_url())
        page.get_by_text("Open Controls").click()
        page.locator("li.cr", has_text="Status:").wait_for()
        page.wait_for_timeout(3000)
        page.screenshot(path=args.out)
        browser.close()
    print(f"wrote {args.out} at {live.time:.2f} s, status {live.status}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
