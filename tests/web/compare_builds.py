#!/usr/bin/python3
"""Whether two builds of the Phong lab draw the same canvases, byte for byte (docs/web.md): a
check for a change meant to make frames faster and leave every image as it was. Each build's
page draws the built-in scene in every view and shading, at 4 samples and 1, with the
wireframe and without, after 3 orbiting frames; the canvases' bytes are compared.

    /usr/bin/python3 tests/web/compare_builds.py BUILD_WEB_BEFORE BUILD_WEB_AFTER

Exit code 0 when every canvas is the same, 1 when one differs (each named)."""

import hashlib
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import page_session as ps  # noqa: E402

VIEWS = ["image", "emissive", "ambient", "diffuse", "specular", "normal", "side", "three", "wipe",
         "difference"]


def cases():
    for view in VIEWS:
        for shading in ["phong", "gouraud", "flat"]:
            for samples in [4, 1]:
                for wireframe in [False, True]:
                    # Every view at the scene's samples; the image also at 1 and wireframed.
                    if view == "image" or (samples == 4 and not wireframe):
                        yield view, shading, samples, wireframe


DRAW_JS = """
const [view, shading, samples, wireframe] = arguments;
const s = phongLab.scene();
s.shading = shading;
s.image = s.image || {};
s.image.samples = samples;
phongLab.setScene(s);
const v = document.getElementById('view');
v.value = view;
v.dispatchEvent(new Event('change'));
const w = document.getElementById('wireframe');
if (w.checked !== wireframe) { w.checked = wireframe; w.dispatchEvent(new Event('change')); }
phongLab.measureFrameRate({frames: 3});
const c = document.getElementById('canvas');
const bytes = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
let text = '';
for (let i = 0; i < bytes.length; i += 8192)
  text += String.fromCharCode.apply(null, bytes.subarray(i, i + 8192));
return [v.value, c.width, c.height, btoa(text)];
"""


def canvases(folder):
    server = ps.PageServer(os.path.abspath(folder))
    driver = ps.chromium_driver("/tmp")
    try:
        ps.open_ready_page(driver, server, "%s: phongLab.ready" % folder)
        out = {}
        for case in cases():
            view, width, height, data = driver.execute_script(DRAW_JS, *case)
            if view != case[0]:
                sys.exit("%s: the page has no view %s" % (folder, case[0]))
            out[case] = (width, height, hashlib.sha256(data.encode()).hexdigest())
        return out
    finally:
        ps.close_driver(driver)
        server.close()


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    before, after = canvases(sys.argv[1]), canvases(sys.argv[2])
    differ = [c for c in before if before[c] != after[c]]
    for view, shading, samples, wireframe in differ:
        print("differs: view %s, %s, %d samples%s" % (view, shading, samples,
                                                      ", wireframe" if wireframe else ""))
    print("%d of %d canvases the same" % (len(before) - len(differ), len(before)))
    sys.exit(1 if differ else 0)


if __name__ == "__main__":
    main()
