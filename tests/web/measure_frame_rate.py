#!/usr/bin/python3
"""The Phong lab's frame rate in headless Chromium (docs/web.md): a measurement, not a test.
Orbits the camera as a drag does and renders each frame with the library, as the page does:
the built-in scene, the same with its model's largest image on every material, then a textured
model opened with its MTL and images as a user drops them (the spider of assimp-testmodels by
default), and the same model without its images. With --load-runs N, first: N fresh loads of
the page (the browser's cache off), each its time to "ready" and the rate of its first 20
frames after it (the built-in scene, 640x360, 4 samples, Phong). Beside each rate, the page's
main thread's CPU time a frame and its layouts a frame (Chromium's Performance metrics
ThreadTime and LayoutCount over the same frames): on a machine that others load, the wall
time swings with them, the CPU time much less.

    /usr/bin/python3 tests/web/measure_frame_rate.py --build-web build-web [--frames 60] \\
        [--load-runs 5] [--model spider.obj spider.mtl *.jpg]"""

import argparse
import glob
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import page_session as ps  # noqa: E402

from selenium.webdriver.common.by import By  # noqa: E402
from selenium.webdriver.support.ui import WebDriverWait  # noqa: E402

SPIDER = "/usr/share/assimp/models/OBJ/spider"
IMAGE_EXTENSIONS = (".png", ".jpg", ".jpeg", ".gif", ".webp", ".bmp")


def page_metrics(driver):
    return {m["name"]: m["value"] for m in driver.execute_cdp_cmd("Performance.getMetrics", {})["metrics"]}


def timed_frames(driver, request):
    """phongLab.measureFrameRate(request) with the main thread's CPU ms and layouts a frame."""
    before = page_metrics(driver)
    r = driver.execute_script("return phongLab.measureFrameRate(arguments[0])", request)
    after = page_metrics(driver)
    r["cpu_ms_per_frame"] = round(1000 * (after["ThreadTime"] - before["ThreadTime"]) / r["frames"], 1)
    r["layouts_per_frame"] = round((after["LayoutCount"] - before["LayoutCount"]) / r["frames"], 2)
    return r


def measure(driver, args, label, cases):
    for name, case in cases:
        for shading in ["phong", "gouraud"]:
            driver.execute_script(
                "const s = phongLab.scene(); s.shading = arguments[0];"
                "s.image = s.image || {};"
                "if (arguments[1]) s.image.samples = arguments[1];"
                "phongLab.setScene(s); phongLab.render({width: 640, height: 360});",
                shading, case["samples"])
            best = None
            for _ in range(args.repeats):
                r = timed_frames(driver, {"frames": args.frames, "small": case["small"]})
                if best is None or r["fps"] > best["fps"]:
                    best = r
            print("%-22s %-32s %-8s %s" % (label, name, shading, json.dumps(best)))


def measure_loads(driver, server, runs):
    driver.execute_cdp_cmd("Network.enable", {})
    driver.execute_cdp_cmd("Network.setCacheDisabled", {"cacheDisabled": True})
    for i in range(runs):
        driver.get("about:blank")
        driver.get(server.url + "index.html")
        error = ps.wait_ready(driver)
        if error:
            sys.exit("phongLab.ready: " + error)
        # Right after "ready": the first 20 frames, as a user's first drag draws them.
        first = timed_frames(driver, {"frames": 20})
        ready_ms = driver.execute_script("return phongLab.readyAt")
        sizes = driver.execute_script(
            "return performance.getEntriesByType('resource').filter(e => /phong_lab/.test(e.name))"
            ".map(e => [e.name.split('/').pop(), e.encodedBodySize])")
        print("load %d: ready at %.0f ms, first 20 frames %.1f fps (median %.1f ms, renderer %.1f ms, "
              "CPU %.1f ms a frame) at %dx%d, %d samples; %s"
              % (i + 1, ready_ms, first["fps"], first["median_ms"], first["median_renderer_ms"],
                 first["cpu_ms_per_frame"], first["width"], first["height"], first["samples"], sizes))
    driver.execute_cdp_cmd("Network.setCacheDisabled", {"cacheDisabled": False})


def open_files(driver, files):
    models = [f for f in files if not f.lower().endswith(IMAGE_EXTENSIONS)]
    name = os.path.basename(models[0]) if models else "%d image" % len(files)
    driver.execute_script("document.getElementById('status').textContent = ''")
    driver.find_element(By.ID, "model-file").send_keys("\n".join(os.path.abspath(f) for f in files))
    WebDriverWait(driver, 120).until(
        lambda d: "Opened " + name in d.find_element(By.ID, "status").text
        or d.find_element(By.ID, "error").text)
    error = driver.find_element(By.ID, "error").text
    if error:
        sys.exit(name + ": " + error)
    warnings = [li.text for li in driver.find_elements(By.CSS_SELECTOR, "#warnings li")]
    print("opened %s (%d files), warnings: %s" % (name, len(files), warnings or "none"))


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--build-web", required=True)
    parser.add_argument("--frames", type=int, default=60)
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--load-runs", type=int, default=0)
    parser.add_argument("--model", nargs="*", help="a model with its MTL and images "
                        "(default: the spider of assimp-testmodels, when installed)")
    args = parser.parse_args()
    model = args.model
    if model is None and os.path.exists(SPIDER + ".obj"):
        model = [SPIDER + ".obj", SPIDER + ".mtl"] + sorted(glob.glob(os.path.dirname(SPIDER) + "/*.jpg"))
    server = ps.PageServer(os.path.abspath(args.build_web))
    driver = ps.chromium_driver("/tmp")
    try:
        ps.open_ready_page(driver, server)
        driver.execute_cdp_cmd("Performance.enable", {"timeDomain": "threadTicks"})
        print("user agent:", driver.execute_script("return navigator.userAgent"))
        if args.load_runs:
            measure_loads(driver, server, args.load_runs)
        measure(driver, args, "built-in scene",
                [("640x360, 4 samples", {"samples": 4, "small": False}),
                 ("640x360, 1 sample", {"samples": 1, "small": False}),
                 ("dragging: 320x180, 1 sample", {"samples": 4, "small": True})])
        images = [f for f in model or [] if f.lower().endswith(IMAGE_EXTENSIONS)]
        if images:
            # Every pixel textured: the built-in scene with the largest of the model's images
            # as every material's diffuse map (trilinear, repeat), opened as a user opens it.
            image = max(images, key=os.path.getsize)
            open_files(driver, [image])
            driver.execute_script(
                "const s = phongLab.scene();"
                "for (const m of Object.values(s.materials)) m.diffuse_map = arguments[0];"
                "phongLab.setScene(s);", os.path.basename(image))
            measure(driver, args, "built-in, textured",
                    [("640x360, 4 samples", {"samples": 4, "small": False}),
                     ("640x360, 1 sample", {"samples": 1, "small": False})])
        if model:
            cases = [("640x360, the scene's samples", {"samples": None, "small": False}),
                     ("640x360, 1 sample", {"samples": 1, "small": False})]
            open_files(driver, model)
            measure(driver, args, "textured model", cases)
            open_files(driver, [f for f in model if not f.lower().endswith(IMAGE_EXTENSIONS)])
            measure(driver, args, "model, no images", cases)
    finally:
        ps.close_driver(driver)
        server.close()


if __name__ == "__main__":
    main()
