"""A picture of the panel during a real flight: `b720 fly scenarios/approach.yaml --panel 0` flown
fast to a distance from the threshold, slowed to real time for the last 3,000 ft, frozen there,
and the page the binary serves captured by headless Chromium at 1280 x 800 (docs/panel.png).

    /usr/bin/python3 tests/realtime/screenshot.py BUILD/b720 OUT.png [--along-ft -20796]

Every wait is bounded; 127.0.0.1 only.
"""
import argparse
import base64
import os
import pathlib
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import test_fly  # noqa: E402
from conftest import Page, find_chromium  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("b720")
    ap.add_argument("out")
    ap.add_argument("--along-ft", type=float, default=-20796.0, help="where to freeze: ft past the threshold (negative before it)")
    a = ap.parse_args()
    test_fly.B720 = os.path.abspath(a.b720)
    chrome = find_chromium()
    if not chrome:
        sys.exit("screenshot.py: no chromium")
    work = pathlib.Path(tempfile.mkdtemp(prefix="b720shot"))
    f = test_fly.Fly(work, "--panel", "0", "--time-scale", "50")
    try:
        f.wait_for(lambda s: s["ils"]["along_ft"] > a.along_ft - 3000, timeout=300)
        f.api("/api/time_scale", {"time_scale": 1})
        f.wait_for(lambda s: s["ils"]["along_ft"] > a.along_ft, timeout=60)
        f.api("/api/freeze", {"frozen": True})
        time.sleep(0.3)
        state = f.state()
        page = Page(chrome, work / "profile", f.port)
        try:
            page.browser.call("Emulation.setDeviceMetricsOverride", width=1280, height=800, deviceScaleFactor=1, mobile=False)
            page.wait_for("window.b720panel && b720panel.state() && b720panel.state().t_s === %r" % state["t_s"])
            time.sleep(1.0)  # the map's next redraw
            png = page.browser.call("Page.captureScreenshot", format="png")["data"]
        finally:
            page.close()
    finally:
        f.stop()
    with open(a.out, "wb") as out:
        out.write(base64.b64decode(png))
    print("%s: t %.2f s, %.0f ft past the threshold" % (a.out, state["t_s"], state["ils"]["along_ft"]))


if __name__ == "__main__":
    main()
