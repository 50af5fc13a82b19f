#!/usr/bin/python3
"""Where the Phong lab's frame time goes (docs/web.md, "Frame rate"): Chromium's CPU profiler
over orbiting frames of the built-in scene (640x360, its 4 samples, the scene's shading), the
self time of each function, the functions V8 inlined counted in their caller. A measurement,
not a test. The module's functions have their names only in a build linked with them:

    ./scripts/build-web.sh -DCMAKE_EXE_LINKER_FLAGS=--profiling-funcs
    /usr/bin/python3 tests/web/profile_frames.py --build-web build-web [--frames 60] [--top 25]"""

import argparse
import collections
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import page_session as ps  # noqa: E402


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--build-web", required=True)
    parser.add_argument("--frames", type=int, default=60)
    parser.add_argument("--top", type=int, default=25)
    args = parser.parse_args()
    server = ps.PageServer(os.path.abspath(args.build_web))
    driver = ps.chromium_driver("/tmp")
    try:
        ps.open_ready_page(driver, server)
        driver.execute_script("phongLab.measureFrameRate({frames: 20})")  # past the tier-up
        driver.execute_cdp_cmd("Profiler.enable", {})
        driver.execute_cdp_cmd("Profiler.setSamplingInterval", {"interval": 200})  # microseconds
        driver.execute_cdp_cmd("Profiler.start", {})
        frames = driver.execute_script("return phongLab.measureFrameRate({frames: %d})" % args.frames)
        profile = driver.execute_cdp_cmd("Profiler.stop", {})["profile"]
    finally:
        ps.close_driver(driver)
        server.close()
    print("frames:", json.dumps(frames))
    nodes = {n["id"]: n for n in profile["nodes"]}
    self_samples = collections.Counter()
    for node_id, count in collections.Counter(profile["samples"]).items():
        frame = nodes[node_id]["callFrame"]
        self_samples[frame["functionName"] or "(anonymous) " + frame["url"].split("/")[-1]] += count
    total = sum(self_samples.values())
    print("%d samples; self time:" % total)
    for name, count in self_samples.most_common(args.top):
        print("%6.1f%%  %s" % (100 * count / total, name[:160]))


if __name__ == "__main__":
    main()
