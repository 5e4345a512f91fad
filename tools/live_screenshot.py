"""Screenshot of the live page (docs/live.png): start ``hydrowalk live``, open the page in Chromium
with Playwright, raise the water, throw a ball, and capture the page with its controls open.

    python tools/live_screenshot.py [--out docs/live.png] [--seconds 6] [--rate 1]

Needs Chromium at /usr/bin/chromium and the pip package playwright (no browser download).
"""

import argparse
import subprocess
import sys
import time
from pathlib import Path

from playwright.sync_api import sync_playwright

ROOT = Path(__file__).resolve().parents[1]


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default=str(ROOT / "docs" / "live.png"))
    parser.add_argument("--seconds", type=float, default=6.0, help="simulated time before the screenshot [s]")
    parser.add_argument("--rate", default="1", help="hydrowalk live --rate")
    parser.add_argument("--water-height", type=float, default=0.8, help="water height set on the page [m]")
    args = parser.parse_args()
    command = [sys.executable, "-m", "hydrowalk.cli", "live", "--rate", args.rate, "--log", "/dev/stdout"]
    process = subprocess.Popen(command, cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
    try:
        url = process.stdout.readline().split(" ", 1)[1].strip()
        with sync_playwright() as p:
            browser = p.chromium.launch(
                executable_path="/usr/bin/chromium",
                args=["--no-sandbox", "--enable-unsafe-swiftshader", "--use-angle=swiftshader", "--disable-gpu"],
            )
            page = browser.new_page(viewport={"width": 1280, "height": 860})
            page.goto(url)
            page.get_by_text("Open Controls").click(timeout=180_000)
            box = page.locator("li.cr", has_text="Water height [m]").locator("input").first
            box.wait_for(timeout=120_000)
            box.fill(str(args.water_height))
            box.press("Enter")
            thrown = False
            for line in process.stdout:  # one JSON line per step
                if not line.startswith("{"):
                    continue
                t = float(line.split('"time": ', 1)[1].split(",", 1)[0])
                if not thrown and t > 0.5 * args.seconds:
                    page.get_by_text("Throw ball left", exact=True).click()
                    thrown = True
                if t >= args.seconds:
                    break
            time.sleep(1.0)  # the readout refreshes twice a second
            page.screenshot(path=args.out)
            page.get_by_text("Stop", exact=True).click()
            browser.close()
        process.wait(timeout=30)
    finally:
        if process.poll() is None:
            process.kill()
    print(f"wrote {args.out}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
