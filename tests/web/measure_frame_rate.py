#!/usr/bin/python3
"""The Phong lab's frame rate in headless Chromium (docs/web.md): a measurement, not a test.
Orbits the camera as a drag does and renders each frame with the library, as the page does.

    /usr/bin/python3 tests/web/measure_frame_rate.py --build-web build-web [--frames 60]"""

import argparse
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import page_session as ps  # noqa: E402


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--build-web", required=True)
    parser.add_argument("--frames", type=int, default=60)
    parser.add_argument("--repeats", type=int, default=3)
    args = parser.parse_args()
    server = ps.PageServer(os.path.abspath(args.build_web))
    driver = ps.chromium_driver("/tmp")
    try:
        driver.get(server.url + "index.html")
        error = ps.wait_ready(driver)
        if error:
            sys.exit("phongLab.ready: " + error)
        print("user agent:", driver.execute_script("return navigator.userAgent"))
        cases = [("640x360, the scene's 4 samples", {"samples": None, "small": False}),
                 ("640x360, 1 sample", {"samples": 1, "small": False}),
                 ("dragging: 320x180, 1 sample", {"samples": None, "small": True})]
        for name, case in cases:
            for shading in ["phong", "gouraud"]:
                driver.execute_script(
                    "const s = phongLab.scene(); s.shading = arguments[0];"
                    "if (arguments[1]) s.image.samples = arguments[1]; else s.image.samples = 4;"
                    "phongLab.setScene(s); phongLab.render({width: 640, height: 360});",
                    shading, case["samples"])
                best = None
                for _ in range(args.repeats):
                    r = driver.execute_script("return phongLab.measureFrameRate(arguments[0])",
                                              {"frames": args.frames, "small": case["small"]})
                    if best is None or r["fps"] > best["fps"]:
                        best = r
                print("%-32s %-8s %s" % (name, shading, json.dumps(best)))
    finally:
        ps.close_driver(driver)
        server.close()


if __name__ == "__main__":
    main()
