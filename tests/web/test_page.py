#!/usr/bin/python3
"""Browser tests of the Phong lab (docs/web.md): the page of build-web/ in headless Chromium,
served on 127.0.0.1 by this test, checked against the command line.

    /usr/bin/python3 tests/web/test_page.py --build-web build-web --phong build/apps/phong/phong \
        --out build/web-test

Screenshots of the page go to --out, beside the images the command line rendered for the
comparisons; look at them."""

import argparse
import json
import math
import re
import os
import struct
import sys
import tempfile
import time
import unittest
import zlib

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import page_session as ps  # noqa: E402

from selenium.webdriver.common.by import By  # noqa: E402
from selenium.webdriver.common.action_chains import ActionChains  # noqa: E402
from selenium.webdriver.common.keys import Keys  # noqa: E402
from selenium.webdriver.support.ui import Select, WebDriverWait  # noqa: E402

ARGS = None
SIZE = (640, 360)


def write_checker_png(path):
    """A 16x16 RGB PNG, 4x4 texels a square of two colours, written with zlib alone."""
    a, b = bytes([230, 200, 40]), bytes([30, 60, 200])
    rows = b"".join(b"\0" + b"".join(a if (x // 4 + y // 4) % 2 == 0 else b for x in range(16))
                    for y in range(16))

    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))
    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", 16, 16, 8, 2, 0, 0, 0))
                + chunk(b"IDAT", zlib.compress(rows)) + chunk(b"IEND", b""))
    return path


def numbers_close(a, b, tol, path="$"):
    """Same JSON shape, same strings and booleans, numbers within tol; returns the first
    difference as text, or None."""
    if isinstance(a, bool) or isinstance(b, bool):
        return None if a == b else "%s: %r != %r" % (path, a, b)
    if isinstance(a, (int, float)) and isinstance(b, (int, float)):
        return None if math.isclose(a, b, rel_tol=0, abs_tol=tol) else "%s: %r != %r" % (path, a, b)
    if isinstance(a, dict) and isinstance(b, dict):
        if set(a) != set(b):
            return "%s: keys %s != %s" % (path, sorted(a), sorted(b))
        for k in a:
            d = numbers_close(a[k], b[k], tol, path + "/" + k)
            if d:
                return d
        return None
    if isinstance(a, list) and isinstance(b, list):
        if len(a) != len(b):
            return "%s: %d != %d items" % (path, len(a), len(b))
        for i, (x, y) in enumerate(zip(a, b)):
            d = numbers_close(x, y, tol, "%s/%d" % (path, i))
            if d:
                return d
        return None
    return None if a == b else "%s: %r != %r" % (path, a, b)


class PhongLabPage(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        os.makedirs(ARGS.out, exist_ok=True)
        cls.downloads = tempfile.mkdtemp(prefix="phong-lab-downloads-")
        cls.server = ps.PageServer(ARGS.build_web)
        cls.driver = ps.chromium_driver(cls.downloads)

    @classmethod
    def tearDownClass(cls):
        ps.close_driver(cls.driver)
        cls.server.close()

    def setUp(self):
        self.driver.get(self.server.url + "index.html")
        error = ps.wait_ready(self.driver)
        self.assertIsNone(error, "phongLab.ready rejected")
        self.driver.get_log("browser")  # start each test with an empty console

    def tearDown(self):
        self.screenshot(self.id().split(".")[-1])
        severe = [e for e in self.driver.get_log("browser") if e["level"] == "SEVERE"]
        self.assertEqual(severe, [], "console errors")

    def screenshot(self, name):
        self.driver.save_screenshot(os.path.join(ARGS.out, name + ".png"))

    def element_screenshot(self, element_id, name):
        """A figure of docs/web.md: one part of the page, as web-NAME.png in --out."""
        element = self.driver.find_element(By.ID, element_id)
        self.driver.execute_script("arguments[0].scrollIntoView({block: 'start'})", element)
        element.screenshot(os.path.join(ARGS.out, "web-%s.png" % name))

    def out(self, name):
        return os.path.join(ARGS.out, name)

    def cli(self, *args):
        r = ps.run_cli(ARGS.phong, *args)
        self.assertEqual(r.returncode, 0, r.stderr)
        return r.stdout

    def error_text(self):
        box = self.driver.find_element(By.ID, "error")
        return box.text if box.is_displayed() else ""

    def assert_matches_cli(self, rgba, width, height, cli_args, name):
        png = self.out(name + ".cli.png")
        self.cli("render", *cli_args, "--size", "%dx%d" % (width, height), "-q", "-o", png)
        w, h, cli_rgb = ps.read_png_rgb(png)
        self.assertEqual((w, h), (width, height))
        share = ps.share_within_one(ps.rgba_to_rgb(rgba), cli_rgb)
        self.assertGreaterEqual(share, 0.999, "share of pixels within 1/255 of `phong render`")
        return share

    def click_canvas_pixel(self, x, y):
        c = self.driver.find_element(By.ID, "canvas")
        rect = self.driver.execute_script(
            "const r = arguments[0].getBoundingClientRect(); return [r.width, r.height, arguments[0].width, arguments[0].height];", c)
        kx, ky = rect[0] / rect[2], rect[1] / rect[3]
        dx = int(round((x + 0.5) * kx - rect[0] / 2))
        dy = int(round((y + 0.5) * ky - rect[1] / 2))
        ActionChains(self.driver).move_to_element_with_offset(c, dx, dy).click().perform()

    # ------------------------------------------------------------------ the tests
    def test_loads_with_nothing_from_the_network(self):
        resources = self.driver.execute_script(
            "return performance.getEntriesByType('resource').map(e => e.name).concat([location.href]);")
        for url in resources:
            self.assertTrue(url.startswith(self.server.url), url)
        # The WebAssembly is its own file, not base64 inside the script.
        sizes = dict(self.driver.execute_script(
            "return performance.getEntriesByType('resource').map(e => [e.name.split('/').pop(), e.encodedBodySize])"))
        self.assertGreater(sizes["phong_lab.wasm"], 500000)
        self.assertLess(sizes["phong_lab.js"], 300000)
        self.assertIn("Ready", self.driver.find_element(By.ID, "status").text)
        self.assertEqual(self.error_text(), "")

    def test_default_view_equals_phong_render(self):
        w, h, rgba = ps.page_render(self.driver, width=SIZE[0], height=SIZE[1])
        self.assertEqual((w, h), SIZE)
        rgb = ps.rgba_to_rgb(rgba)
        colours = {rgb[i:i + 3] for i in range(0, len(rgb), 3 * 97)}
        self.assertGreater(len(colours), 200, "the default view looks blank")
        self.assert_matches_cli(rgba, w, h, [], "default")

    def test_diffuse_zero_makes_the_diffuse_term_black(self):
        d = self.driver
        Select(d.find_element(By.ID, "view")).select_by_value("diffuse")
        d.execute_script("phongLab.render({})")
        _, _, before = ps.canvas_rgba(d)
        self.assertGreater(max(ps.rgba_to_rgb(before)), 50, "the diffuse term is black already")
        materials = Select(d.find_element(By.ID, "material-choice"))
        for i in range(len(materials.options)):
            Select(d.find_element(By.ID, "material-choice")).select_by_index(i)
            # The rho_d slider of the material, from the keyboard: Home is its minimum, 0.
            rho_d = d.find_element(By.XPATH, "//div[@id='material-controls']//label[contains(., 'diffuse reflectance')]")
            slider = d.find_element(By.ID, rho_d.get_attribute("for"))
            slider.send_keys(Keys.HOME)
        d.execute_script("phongLab.render({})")
        _, _, after = ps.canvas_rgba(d)
        self.assertEqual(max(ps.rgba_to_rgb(after)), 0, "the diffuse term is not black")
        for m in d.execute_script("return Object.values(phongLab.scene().materials)"):
            self.assertEqual(m["diffuse"], [0, 0, 0])

    def test_clicking_a_pixel_explains_it_as_phong_explain(self):
        d = self.driver
        d.execute_script("phongLab.render({width: %d, height: %d})" % SIZE)
        aim = (330, 230)  # on the teapot
        self.click_canvas_pixel(*aim)
        probe = d.find_element(By.ID, "probe-body").text
        # The pixel the click landed on (Selenium's offsets are whole CSS pixels from the centre).
        m = re.match(r"pixel \((\d+), (\d+)\)", probe)
        self.assertIsNotNone(m, probe[:200])
        x, y = int(m.group(1)), int(m.group(2))
        self.assertLessEqual(max(abs(x - aim[0]), abs(y - aim[1])), 1)
        self.assertIn("red_plastic", probe)
        self.assertIn("l.n = ", probe)
        page = d.execute_script("return phongLab.explain(%d, %d)" % (x, y))
        cli = json.loads(self.cli("explain", str(x), str(y), "--size", "%dx%d" % SIZE, "--json"))
        self.assertTrue(cli["covered"])
        diff = numbers_close(page, cli, 1e-5)
        self.assertIsNone(diff, "phongLab.explain differs from `phong explain --json`")
        # Gouraud too, where the probe shows the vertex colours.
        d.execute_script("phongLab.render({shading: 'gouraud'})")
        page = d.execute_script("return phongLab.explain(%d, %d)" % (x, y))
        cli = json.loads(self.cli("explain", str(x), str(y), "--size", "%dx%d" % SIZE, "--shading", "gouraud", "--json"))
        self.assertIsNone(numbers_close(page, cli, 1e-5))

    def test_interpolation_presets_show_the_notes_values(self):
        d = self.driver
        d.find_element(By.CSS_SELECTOR, "[data-preset='inverse-third']").click()
        text = d.find_element(By.ID, "inverse-out").text
        self.assertIn("α = 0.333333", text)
        d.find_element(By.CSS_SELECTOR, "[data-preset='inverse-origin']").click()
        text = d.find_element(By.ID, "inverse-out").text
        self.assertIn("α = -0.3", text)
        self.assertIn("closest point = (0.1, -0.3)", text)
        d.find_element(By.CSS_SELECTOR, "[data-preset='lerp']").click()
        self.assertIn("x(α) = (2, 0.333333)", d.find_element(By.ID, "lerp-out").text)
        d.find_element(By.CSS_SELECTOR, "[data-preset='bary']").click()
        text = d.find_element(By.ID, "bary-out").text
        self.assertIn("p = inside", text)
        # The scripting interface gives the command line's objects.
        for call, cli in [("phongLab.inverseLerp([1,0],[4,1],[0,0])", ["inverse-lerp", "1,0", "4,1", "0,0"]),
                          ("phongLab.lerp([1,0],[4,1],2)", ["lerp", "1,0", "4,1", "2"]),
                          ("phongLab.barycentric([0,0],[4,0],[0,3],[1,1])", ["barycentric", "0,0", "4,0", "0,3", "1,1"]),
                          ("phongLab.inverseLerp([1,1],[1,1],[0,0])", ["inverse-lerp", "1,1", "1,1", "0,0"])]:
            page = d.execute_script("return " + call)
            self.assertIsNone(numbers_close(page, json.loads(self.cli(*cli, "--json")), 1e-12), call)
        self.assertAlmostEqual(d.execute_script("return phongLab.inverseLerp([1,0],[4,1],[2,1/3]).alpha"), 1 / 3, places=6)
        d.execute_script("document.getElementById('interpolation').scrollIntoView()")

    def test_an_obj_opened_through_the_file_input_renders(self):
        d = self.driver
        model = os.path.join(ARGS.assimp_models, "OBJ", "WusonOBJ.obj")
        before = d.execute_script("return phongLab.render({}).rgba.length")
        d.find_element(By.ID, "model-file").send_keys(model)
        WebDriverWait(d, 60).until(lambda drv: "Opened WusonOBJ.obj" in drv.find_element(By.ID, "status").text
                                   or self.error_text())
        self.assertEqual(self.error_text(), "")
        scene = d.execute_script("return phongLab.scene()")
        self.assertEqual(scene["objects"][0]["mesh"], "WusonOBJ.obj")
        w, h, rgba = ps.page_render(d)
        self.assertEqual(len(rgba), before)
        rgb = ps.rgba_to_rgb(rgba)
        background = rgb[:3]
        covered = sum(1 for i in range(0, len(rgb), 3) if rgb[i:i + 3] != background)
        self.assertGreater(covered / (w * h), 0.05, "the model covers almost nothing")
        # The command line renders the same scene, with the model beside the saved file.
        folder = tempfile.mkdtemp(prefix="phong-lab-model-")
        os.symlink(model, os.path.join(folder, "WusonOBJ.obj"))
        with open(os.path.join(folder, "scene.json"), "w") as f:
            f.write(d.execute_script("return phongLab.savedSceneText()"))
        self.assert_matches_cli(rgba, w, h, [os.path.join(folder, "scene.json")], "wuson")

    # The spider of assimp-testmodels: an OBJ, its MTL (five materials, each with a map_Kd
    # written with Windows separators, ".\\SpiderTex.jpg") and the five JPEGs.
    SPIDER_IMAGES = ["wal67ar_small.jpg", "wal69ar_small.jpg", "SpiderTex.jpg", "drkwood2.jpg",
                     "engineflare1.jpg"]

    def spider_files(self, images):
        folder = os.path.join(ARGS.assimp_models, "OBJ")
        files = [os.path.join(folder, n) for n in ["spider.obj", "spider.mtl"] + images]
        if not all(os.path.exists(f) for f in files):
            self.skipTest("the spider of assimp-testmodels is not installed")
        return files

    def open_files(self, files, status):
        d = self.driver
        d.execute_script("document.getElementById('status').textContent = ''")  # not the last open's
        d.find_element(By.ID, "model-file").send_keys("\n".join(files))
        WebDriverWait(d, 60).until(lambda drv: status in drv.find_element(By.ID, "status").text
                                   or self.error_text())
        self.assertEqual(self.error_text(), "")

    def drop_files(self, files, status):
        """Drops the files on the image as a user does: File objects from a file input of the
        test's own (no handler of the page's), in a DataTransfer, on the viewer's drop handler."""
        d = self.driver
        d.execute_script(
            "const i = document.createElement('input'); i.type = 'file'; i.multiple = true;"
            "i.id = 'test-drop-source'; i.hidden = true; document.body.append(i);"
            "document.getElementById('status').textContent = '';")
        d.find_element(By.ID, "test-drop-source").send_keys("\n".join(files))
        d.execute_script(
            "const dt = new DataTransfer();"
            "for (const f of document.getElementById('test-drop-source').files) dt.items.add(f);"
            "document.getElementById('viewer').dispatchEvent("
            "  new DragEvent('drop', {dataTransfer: dt, bubbles: true, cancelable: true}));"
            "document.getElementById('test-drop-source').remove();")
        WebDriverWait(d, 60).until(lambda drv: status in drv.find_element(By.ID, "status").text
                                   or self.error_text())
        self.assertEqual(self.error_text(), "")

    def warnings_shown(self):
        return [li.text for li in self.driver.find_elements(By.CSS_SELECTOR, "#warnings li")]

    def cli_beside(self, files, name):
        """The page's saved scene beside links to the files, as `phong render` reads them."""
        folder = tempfile.mkdtemp(prefix="phong-lab-%s-" % name)
        for f in files:
            os.symlink(f, os.path.join(folder, os.path.basename(f)))
        with open(os.path.join(folder, "scene.json"), "w") as f:
            f.write(self.driver.execute_script("return phongLab.savedSceneText()"))
        return os.path.join(folder, "scene.json")

    def test_a_gltf_dropped_with_its_buffer_and_image_is_drawn_textured(self):
        d = self.driver
        folder = os.path.join(ARGS.assimp_models, "glTF2", "BoxTextured-glTF")
        files = [os.path.join(folder, n) for n in
                 ["BoxTextured.gltf", "BoxTextured0.bin", "CesiumLogoFlat.png"]]
        if not all(os.path.exists(f) for f in files):
            self.skipTest("the glTF box of assimp-testmodels is not installed")
        self.drop_files(files, "Opened BoxTextured.gltf")
        self.assertEqual([w for w in self.warnings_shown() if "image" in w or "texture" in w], [])
        w, h, rgba = ps.page_render(d, width=SIZE[0], height=SIZE[1])
        self.assert_matches_cli(rgba, w, h, [self.cli_beside(files, "box")], "box")
        rgb = ps.rgba_to_rgb(rgba)
        colours = {tuple(rgb[i:i + 3]) for i in range(0, len(rgb), 3)}
        self.assertGreater(len(colours), 100, "the box is not textured")

    def test_an_obj_dropped_with_its_mtl_and_images_is_drawn_textured(self):
        d = self.driver
        files = self.spider_files(self.SPIDER_IMAGES)
        self.drop_files(files, "Opened spider.obj")
        # The loader's own warning (the spider's normals are generated) stays; none of a map.
        self.assertEqual([w for w in self.warnings_shown() if "image" in w or "texture" in w], [])
        w, h, rgba = ps.page_render(d, width=SIZE[0], height=SIZE[1])
        scene = self.cli_beside(files, "spider")
        share = self.assert_matches_cli(rgba, w, h, [scene], "spider")
        _, _, cli_rgb = ps.read_png_rgb(self.out("spider.cli.png"))
        rgb = ps.rgba_to_rgb(rgba)
        same = sum(1 for i in range(0, len(rgb), 3) if rgb[i:i + 3] == cli_rgb[i:i + 3])
        print("\n  textured spider: %.4f of pixels within 1/255 of `phong render`, %.4f identical"
              % (share, same / (w * h)))
        # The probe on textured pixels: the command line's texture coordinates, level of detail
        # and texel (the page names the map's image and the model by their paths in the module's
        # file system; the command line by their paths on disk).
        bg = rgb[:3]
        probed = 0
        for y in range(40, h, 37):
            for x in range(20, w, 41):
                if rgb[3 * (y * w + x):3 * (y * w + x) + 3] == bg:
                    continue
                page = d.execute_script("return phongLab.explain(%d, %d)" % (x, y))
                if not page.get("diffuse_map"):
                    continue
                cli = json.loads(self.cli("explain", scene, str(x), str(y), "--size", "%dx%d" % SIZE, "--json"))
                self.assertEqual(os.path.basename(cli["diffuse_map"]["image"]),
                                 os.path.basename(page["diffuse_map"]["image"]))
                cli["diffuse_map"]["image"] = page["diffuse_map"]["image"]
                self.assertEqual(os.path.basename(cli["object_source"]), os.path.basename(page["object_source"]))
                cli["object_source"] = page["object_source"]
                self.assertIsNone(numbers_close(page, cli, 1e-5), (x, y))
                probed += 1
        self.assertGreater(probed, 5, "too few textured pixels probed")
        # The same model without its images: the materials' own colours, a different picture.
        self.open_files(files[:2], "Opened spider.obj")
        _, _, plain = ps.page_render(d)
        plain_rgb = ps.rgba_to_rgb(plain)
        changed = sum(1 for i in range(0, len(rgb), 3) if rgb[i:i + 3] != plain_rgb[i:i + 3])
        self.assertGreater(changed / (w * h), 0.05, "the textures changed almost nothing")

    def test_a_map_whose_image_was_not_opened_is_a_warning_naming_its_line(self):
        d = self.driver
        files = self.spider_files([n for n in self.SPIDER_IMAGES if n != "SpiderTex.jpg"])
        self.open_files(files, "Opened spider.obj")
        with open(files[1]) as f:
            line = next(i for i, text in enumerate(f, 1) if "SpiderTex.jpg" in text)
        warnings = [w for w in self.warnings_shown() if "image" in w or "texture" in w]
        self.assertEqual(len(warnings), 1, warnings)
        self.assertIn("spider.mtl:%d" % line, warnings[0])
        self.assertIn("SpiderTex.jpg", warnings[0])
        self.assertTrue(d.find_element(By.ID, "warnings").is_displayed())
        # That material keeps its own colour, as the command line draws it without the file
        # (which warns of the same line).
        w, h, rgba = ps.page_render(d, width=SIZE[0], height=SIZE[1])
        scene = self.cli_beside(files, "spider-missing")
        r = ps.run_cli(ARGS.phong, "render", scene, "--size", "%dx%d" % (w, h),
                       "-o", self.out("spider-missing.cli.png"))
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("spider.mtl:%d" % line, r.stderr)
        _, _, cli_rgb = ps.read_png_rgb(self.out("spider-missing.cli.png"))
        self.assertGreaterEqual(ps.share_within_one(ps.rgba_to_rgb(rgba), cli_rgb), 0.999)
        # The image opened alone afterwards: the warning goes, and the map is drawn.
        spider_tex = os.path.join(os.path.dirname(files[0]), "SpiderTex.jpg")
        self.open_files([spider_tex], "Opened 1 image")
        self.assertEqual([w for w in self.warnings_shown() if "image" in w], [])
        _, _, textured = ps.page_render(d)
        self.assertNotEqual(textured, rgba)
        self.assert_matches_cli(textured, w, h, [self.cli_beside(self.spider_files(self.SPIDER_IMAGES), "spider-late")],
                                "spider-late")

    def test_an_image_opened_alone_serves_a_scene_materials_diffuse_map(self):
        # A PNG (decoded by the browser, where the command line uses libpng) named in another
        # letter case than the file, on every material of the built-in scene.
        d = self.driver
        folder = tempfile.mkdtemp(prefix="phong-lab-checker-")
        png = write_checker_png(os.path.join(folder, "Checker.PNG"))
        self.open_files([png], "Opened 1 image")
        d.execute_script(
            "const s = phongLab.scene();"
            "for (const m of Object.values(s.materials))"
            "  m.diffuse_map = {image: 'checker.png', filter: 'nearest', scale: [4, 4]};"
            "phongLab.setScene(s);")
        self.assertEqual([w for w in self.warnings_shown() if "image" in w or "texture" in w], [])
        w, h, rgba = ps.page_render(d, width=SIZE[0], height=SIZE[1])
        os.symlink(png, os.path.join(folder, "checker.png"))
        scene = os.path.join(folder, "scene.json")
        with open(scene, "w") as f:
            f.write(d.execute_script("return phongLab.savedSceneText()"))
        self.assert_matches_cli(rgba, w, h, [scene], "checker")
        d.execute_script(
            "const s = phongLab.scene();"
            "for (const m of Object.values(s.materials)) delete m.diffuse_map;"
            "phongLab.setScene(s);")
        _, _, plain = ps.page_render(d)
        self.assertNotEqual(plain, rgba, "the map changed nothing")

    def test_a_scene_file_dropped_with_its_image_is_drawn_textured(self):
        d = self.driver
        folder = tempfile.mkdtemp(prefix="phong-lab-scene-image-")
        png = write_checker_png(os.path.join(folder, "checker.png"))
        scene = d.execute_script("return phongLab.scene()")
        for m in scene["materials"].values():
            m["diffuse_map"] = {"image": "checker.png", "scale": [3, 3]}
        path = os.path.join(folder, "textured.json")
        with open(path, "w") as f:
            json.dump(scene, f)
        self.drop_files([path, png], "Opened textured.json")
        self.assertEqual([w for w in self.warnings_shown() if "image" in w or "texture" in w], [])
        w, h, rgba = ps.page_render(d, width=SIZE[0], height=SIZE[1])
        self.assert_matches_cli(rgba, w, h, [path], "scene-image")

    def test_a_malformed_obj_shows_its_error_and_keeps_the_scene(self):
        d = self.driver
        _, _, before = ps.page_render(d)
        folder = tempfile.mkdtemp(prefix="phong-lab-bad-")
        bad = os.path.join(folder, "broken.obj")
        with open(bad, "w") as f:
            f.write("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n")
        d.find_element(By.ID, "model-file").send_keys(bad)
        WebDriverWait(d, 30).until(lambda drv: self.error_text())
        message = self.error_text()
        scene = os.path.join(folder, "scene.json")
        with open(scene, "w") as f:
            json.dump({"objects": [{"mesh": "broken.obj"}]}, f)
        cli = ps.run_cli(ARGS.phong, "render", scene, "-o", os.path.join(folder, "x.png"))
        self.assertEqual(cli.returncode, 2)
        # The loader's message, place and reason, as the command line prints it.
        place = re.search(r"broken\.obj:4:\d+: [^(]*", cli.stderr).group(0).strip()
        self.assertIn(place, message)
        _, _, after = ps.page_render(d)
        self.assertEqual(before, after, "the previous scene did not stay")
        # A scene with a bad value: the loader's JSON pointer, and the scene stays.
        error = d.execute_script(
            "const s = phongLab.scene(); s.lights[0].cutoff_deg = 135; s.lights[0].type = 'spot';"
            "try { phongLab.setScene(s); return null; } catch (e) { return e.message; }")
        self.assertIn("/lights/0/cutoff_deg", error)
        self.assertIn("/lights/0/cutoff_deg", self.error_text())
        _, _, again = ps.page_render(d)
        self.assertEqual(before, again)

    def test_a_saved_scene_renders_the_same_through_the_command_line(self):
        d = self.driver
        canvas = d.find_element(By.ID, "canvas")
        canvas.send_keys(Keys.ARROW_LEFT, Keys.ARROW_LEFT, Keys.ARROW_UP, "+")  # orbit and zoom
        d.find_element(By.CSS_SELECTOR, "input[name=shading][value=gouraud]").click()
        Select(d.find_element(By.CSS_SELECTOR, "[data-rule=specular]")).select_by_value("phong")
        Select(d.find_element(By.ID, "light-choice")).select_by_index(1)
        d.find_element(By.CSS_SELECTOR, "#light-controls input[type=checkbox]").click()  # light 1 off
        w, h, rgba = ps.page_render(d)
        d.find_element(By.ID, "save-scene").click()
        saved = os.path.join(self.downloads, "phong-lab-scene.json")
        deadline = time.time() + 20
        while not os.path.exists(saved) and time.time() < deadline:
            time.sleep(0.1)
        self.assertTrue(os.path.exists(saved), "the Save button wrote no file")
        with open(saved) as f:
            scene = json.load(f)
        self.assertEqual(scene["shading"], "gouraud")
        self.assertEqual(len(scene["lights"]), 3)
        self.assert_matches_cli(rgba, w, h, [saved], "saved")

    def test_a_bad_size_or_shading_gives_the_command_lines_message(self):
        # The library checks the page's overrides as it checks --size and --shading (and
        # Python's keyword arguments): the same words, and the page keeps what it had.
        d = self.driver
        _, _, before = ps.page_render(d)
        for call, flags in [("{width: 0, height: 10}", ["--size", "0x10"]),
                            ("{width: 10, height: 65537}", ["--size", "10x65537"]),
                            ("{shading: 'toon'}", ["--shading", "toon"])]:
            error = d.execute_script(
                "try { phongLab.render(%s); return null; } catch (e) { return e.message; }" % call)
            cli = ps.run_cli(ARGS.phong, "render", "-q", "-o", self.out("refused.png"), *flags)
            self.assertEqual(cli.returncode, 2, cli.stderr)
            self.assertEqual(error, cli.stderr.strip()[len("phong: "):], call)
        _, _, after = ps.page_render(d)
        self.assertEqual(before, after, "a refused size changed the page")

    def test_controls_show_the_librarys_defaults(self):
        # A material and a spot light that leave everything out: the controls show what the
        # library draws with (scene_defaults_json), not numbers of the page's own.
        d = self.driver
        d.execute_script("phongLab.setScene({materials: {plain: {}}, lights: [{type: 'spot'}],"
                         " objects: [{primitive: 'sphere', material: 'plain'}]})")
        rho_d = d.find_element(By.XPATH, "//div[@id='material-controls']//label[contains(., 'diffuse reflectance')]")
        self.assertAlmostEqual(float(d.find_element(By.ID, rho_d.get_attribute("for")).get_attribute("value")), 0.8)
        k_c = d.find_element(By.CSS_SELECTOR, "#light-controls input[aria-label='k_c constant attenuation']")
        self.assertEqual(float(k_c.get_attribute("value")), 1)
        no_cone = d.find_element(By.XPATH, "//div[@id='light-controls']//label[contains(., 'no cone')]")
        self.assertIn("cutoff 180", no_cone.text)
        self.assertTrue(no_cone.find_element(By.TAG_NAME, "input").is_selected())

    def test_views_and_frame_time_are_shown(self):
        d = self.driver
        for view in ["side", "wipe", "difference", "normal", "specular"]:
            Select(d.find_element(By.ID, "view")).select_by_value(view)
            d.execute_script("phongLab.render({})")
            self.screenshot("view-" + view)
            self.assertIn("ms", d.find_element(By.ID, "frame-time").text)
        Select(d.find_element(By.ID, "view")).select_by_value("difference")
        d.execute_script("phongLab.render({})")
        _, _, diff = ps.canvas_rgba(d)
        self.assertGreater(max(ps.rgba_to_rgb(diff)), 0, "Gouraud and Phong do not differ anywhere")

    # ------------------------------------------------------------------ teaching: nothing misleads
    def rect_of(self, element):
        return self.driver.execute_script(
            "const r = arguments[0].getBoundingClientRect();"
            "return {left: r.left, top: r.top, right: r.right, bottom: r.bottom, width: r.width,"
            "        height: r.height, inner_height: innerHeight, inner_width: innerWidth};", element)

    def change_last_control_of_the_panel(self):
        """Scrolls the last light's last slider (the spot's exponent) into view and moves it from
        the keyboard, as a user does."""
        d = self.driver
        lights = Select(d.find_element(By.ID, "light-choice"))
        lights.select_by_index(len(lights.options) - 1)  # the default scene's spotlight
        slider = d.find_elements(By.CSS_SELECTOR, "#light-controls input[type=range]")[-1]
        d.execute_script("arguments[0].scrollIntoView({block: 'end'})", slider)
        slider.send_keys(Keys.ARROW_RIGHT, Keys.ARROW_RIGHT)
        time.sleep(0.3)  # the frame and the probe after it
        return slider

    def assert_image_in_view(self):
        canvas = self.rect_of(self.driver.find_element(By.ID, "canvas"))
        self.assertGreaterEqual(canvas["top"], 0, "the image scrolled above the window")
        self.assertLessEqual(canvas["bottom"], canvas["inner_height"] + 0.5, "the image is below the window")
        return canvas

    def test_the_image_stays_in_view_while_the_controls_change(self):
        d = self.driver
        try:
            for size in [(1400, 900), (800, 600)]:
                d.set_window_size(*size)
                d.get(self.server.url + "index.html")
                self.assertIsNone(ps.wait_ready(d))
                box = self.change_last_control_of_the_panel()
                self.assertEqual(d.execute_script("return phongLab.scene().lights[3].exponent"), 22)
                self.screenshot("web-in-view-%dx%d" % size)
                canvas = self.assert_image_in_view()
                # Nothing widens the page past the window (which would scroll the image sideways).
                self.assertLessEqual(d.execute_script("return document.documentElement.scrollWidth"),
                                     d.execute_script("return document.documentElement.clientWidth"), size)
                # The control changed is not under the image either.
                r = self.rect_of(box)
                under = d.execute_script("return document.elementFromPoint(arguments[0], arguments[1])",
                                         (r["left"] + r["right"]) / 2, (r["top"] + r["bottom"]) / 2)
                self.assertEqual(under, box, "the control is hidden at %dx%d" % size)
                if size == (800, 600):
                    # One column: the controls under the image and as wide as the window; the
                    # image as large as its share of the window's height (45%) allows.
                    controls = self.rect_of(d.find_element(By.ID, "controls"))
                    self.assertLess(controls["left"], canvas["left"] + 40, "the columns did not collapse")
                    self.assertGreater(controls["width"], 0.9 * canvas["inner_width"] - 40)
                    self.assertAlmostEqual(canvas["height"], 0.45 * canvas["inner_height"], delta=1)
        finally:
            d.set_window_size(1500, 1500)

    def test_the_barycentric_swatch_and_triangle_show_the_interpolated_colour(self):
        d = self.driver
        d.find_element(By.CSS_SELECTOR, "[data-preset='bary']").click()
        handle = d.find_element(By.CSS_SELECTOR, "#fig-bary [data-point='p']")
        for keys in [[], [Keys.ARROW_RIGHT] * 7 + [Keys.ARROW_UP] * 4]:
            if keys:
                handle.send_keys(*keys)
            p = d.execute_script("return [+arguments[0].getAttribute('cx'), -arguments[0].getAttribute('cy')]", handle)
            coords = d.execute_script("return phongLab.barycentric([0,0],[4,0],[0,3],arguments[0]).coords", p)
            colours = {"a": [1, 0.15, 0.1], "b": [0.1, 0.85, 0.2], "c": [0.15, 0.3, 1]}
            expected = [round(255 * max(0, min(1, sum(w * colours[k][i] for w, k in zip(coords, "abc")))))
                        for i in range(3)]
            fill = d.execute_script("return getComputedStyle(document.getElementById('bary-swatch')).fill")
            self.assertEqual(fill, "rgb(%d, %d, %d)" % tuple(expected), p)
            # And it is the colour seen at p: the ring between p's handle (radius 0.13, its
            # stroke to 0.145) and the swatch's white stroke (0.2 to 0.24, the element's box).
            swatch = d.find_element(By.ID, "bary-swatch")
            d.execute_script("arguments[0].blur(); arguments[1].scrollIntoView({block: 'center'})", handle, swatch)
            png = self.out("bary-swatch.png")
            swatch.screenshot(png)
            w, h, rgb = ps.read_png_rgb(png)
            for dx, dy in [(1, 0), (-1, 0), (0, 1), (0, -1)]:
                x = int(w / 2 + dx * 0.72 * w / 2)
                y = int(h / 2 + dy * 0.72 * h / 2)
                seen = rgb[3 * (y * w + x):3 * (y * w + x) + 3]
                self.assertLessEqual(max(abs(a - b) for a, b in zip(seen, expected)), 2, (p, dx, dy, list(seen)))
        # The triangle itself is drawn in the interpolated colours: many, from a's red to c's blue.
        fills = set(d.execute_script(
            "return [...document.querySelectorAll('#fig-bary .gouraud-triangle polygon')].map(e => getComputedStyle(e).fill)"))
        self.assertGreater(len(fills), 50)
        self.element_screenshot("fig-bary", "barycentric")

    def cli_text(self, x, y, *flags):
        return self.cli("explain", str(x), str(y), "--size", "%dx%d" % SIZE, *flags)

    def probe_text(self):
        return self.driver.execute_script("return document.getElementById('probe-text').textContent")

    def test_the_probe_text_is_phong_explains(self):
        d = self.driver
        d.execute_script("phongLab.render({width: %d, height: %d})" % SIZE)
        for shading in ["phong", "gouraud", "flat"]:
            d.find_element(By.CSS_SELECTOR, "input[name=shading][value=%s]" % shading).click()
            for x, y in [(330, 230), (100, 330), (5, 5)]:  # the teapot, the floor, the background
                self.click_canvas_pixel(x, y)
                m = re.match(r"pixel \((\d+), (\d+)\)", self.probe_text())
                self.assertIsNotNone(m, self.probe_text()[:100])
                px, py = int(m.group(1)), int(m.group(2))
                self.assertEqual(self.probe_text(), self.cli_text(px, py, "--shading", shading), (shading, px, py))
        # Flat shading says why the terms at the pixel's own normal do not add up to the colour drawn.
        self.click_canvas_pixel(330, 230)
        self.assertIn("flat: the triangle's colour (lit once at its centroid) is", self.probe_text())
        self.element_screenshot("probe", "probe-flat")

    def test_the_probe_gives_every_value_in_full_on_demand(self):
        # The text rounds the table's digits to six; the fold under it has each value as
        # `phong explain --json` has it, closed until asked for.
        d = self.driver
        d.execute_script("phongLab.render({width: %d, height: %d})" % SIZE)
        self.click_canvas_pixel(330, 230)
        px, py = self.probed_pixel()
        fold = d.find_element(By.ID, "probe-full")
        self.assertEqual(fold.tag_name, "details")
        self.assertFalse(d.execute_script("return arguments[0].open", fold))
        fold.find_element(By.TAG_NAME, "summary").click()
        self.assertTrue(d.execute_script("return arguments[0].open", fold))
        cli = json.loads(self.cli("explain", str(px), str(py), "--size", "%dx%d" % SIZE, "--json"))
        # Each light's table: its rows' symbols and values as shown.
        tables = d.execute_script(
            "return [...arguments[0].querySelectorAll('h4')].filter(h => h.textContent.startsWith('Light '))"
            ".map(h => Object.fromEntries([...h.nextElementSibling.rows].map(r => [r.cells[0].textContent, r.cells[1].textContent])))",
            fold)
        page = d.execute_script("return phongLab.explain(%d, %d)" % (px, py))
        self.assertIsNone(numbers_close(page, cli, 1e-5))
        lights = page["lighting"]["lights"]
        self.assertEqual(len(tables), len(lights))
        rows = {"n_dot_l": "l·n", "S": "S (attenuation)", "SP": "SP (spot factor)",
                "specular_power": "(h·n)^f or (r·v)^f", "beta": "β (Fresnel)"}
        for light, shown in zip(lights, tables):
            for key, row in rows.items():
                # The number as the library's JSON has it: every digit.
                full = d.execute_script("return String(arguments[0])", light[key])
                self.assertEqual(shown[row], full, (light["index"], key))
        # The colour, which the text's table rounds to six digits, in full.
        colour = d.execute_script(
            "const t = [...arguments[0].querySelectorAll('table')].find(t => [...t.rows].some(r => r.cells[0].textContent === 'colour (clamped)'));"
            "return [...t.rows].find(r => r.cells[0].textContent === 'colour (clamped)').cells[1].textContent", fold)
        full = d.execute_script("return '(' + arguments[0].map(String).join(', ') + ')'", page["lighting"]["color"])
        self.assertEqual(colour, full)
        rounded = [x for x in full.strip("()").split(", ") if x not in self.probe_text()]
        self.assertTrue(rounded, "the text shows the colour in full already: %s" % full)
        self.element_screenshot("probe", "probe-full")

    def test_the_probe_text_of_a_textured_pixel_shows_its_uv_level_and_texel(self):
        d = self.driver
        folder = tempfile.mkdtemp(prefix="phong-lab-probe-texture-")
        png = write_checker_png(os.path.join(folder, "checker.png"))
        self.open_files([png], "Opened 1 image")
        d.execute_script(
            "const s = phongLab.scene();"
            "for (const m of Object.values(s.materials)) m.diffuse_map = {image: 'checker.png', scale: [4, 4]};"
            "phongLab.setScene(s); phongLab.render({width: %d, height: %d});" % SIZE)
        scene = os.path.join(folder, "scene.json")
        with open(scene, "w") as f:
            f.write(d.execute_script("return phongLab.savedSceneText()"))
        self.click_canvas_pixel(330, 230)
        text = self.probe_text()
        px, py = map(int, re.match(r"pixel \((\d+), (\d+)\)", text).groups())
        cli = self.cli("explain", scene, str(px), str(py), "--size", "%dx%d" % SIZE)
        # The map's image is named by its path: in the module's file system, and on disk.
        same_path = lambda t: re.sub(r"diffuse map \S*checker\.png:", "diffuse map checker.png:", t)
        self.assertIn("interpolated uv", text)
        self.assertRegex(text, r"diffuse map \S*checker\.png: st .*, level of detail .*, texel T = ")
        self.assertEqual(same_path(text), same_path(cli))

    def test_lamp_markers_follow_their_lights(self):
        d = self.driver
        lamp = (1, 0.85, 0.6)

        def lamp_pixel(light):
            pos = d.execute_script("return phongLab.scene().lights[%d].position" % light)
            x, y = d.execute_script("return phongLab.project([arguments[0]])[0]", pos)
            self.assertTrue(0 <= x < SIZE[0] and 0 <= y < SIZE[1], (light, x, y))
            _, _, rgba = ps.page_render(d)
            i = 4 * (int(y) * SIZE[0] + int(x))
            return rgba[i:i + 3]

        d.execute_script("phongLab.render({width: %d, height: %d})" % SIZE)
        self.assertEqual(tuple(lamp_pixel(1)), tuple(round(255 * c) for c in lamp))
        Select(d.find_element(By.ID, "light-choice")).select_by_index(1)
        x_box = d.find_element(By.CSS_SELECTOR, "#light-controls input[aria-label='p position x']")
        x_box.clear()
        x_box.send_keys("-1.2", Keys.TAB)
        self.assertEqual(tuple(lamp_pixel(1)), tuple(round(255 * c) for c in lamp), "the marker stayed behind")
        markers = [o for o in d.execute_script("return phongLab.scene().objects") if o.get("material") == "lamp"]
        self.assertIn([-1.2, 2.1, 1.6], [o["transform"]["translate"] for o in markers])
        self.assertEqual(len(markers), 2)
        # A light turned off takes its marker with it.
        d.find_element(By.CSS_SELECTOR, "#light-controls input[type=checkbox]").click()
        markers = [o for o in d.execute_script("return phongLab.scene().objects") if o.get("material") == "lamp"]
        self.assertEqual(len(markers), 1)
        # The one-primitive scenes show the lamps of their lights.
        Select(d.find_element(By.ID, "scene-choice")).select_by_value("sphere")
        for light in [1, 2]:
            self.assertEqual(tuple(lamp_pixel(light)), tuple(round(255 * c) for c in lamp), light)

    def selected_material(self):
        return Select(self.driver.find_element(By.ID, "material-choice")).first_selected_option.text

    def test_the_material_controls_follow_the_object_clicked(self):
        d = self.driver
        self.assertEqual(self.selected_material(), "red_plastic")  # the teapot, probed at the start
        Select(d.find_element(By.ID, "scene-choice")).select_by_value("gouraud-test")
        self.assertEqual(self.selected_material(), "blue_gloss", "the controls do not edit the sphere drawn")
        self.click_canvas_pixel(40, 350)
        self.assertEqual(d.execute_script("return phongLab.explain(40, 350).material"), "floor")
        self.assertEqual(self.selected_material(), "floor")
        # An edit there changes the object clicked.
        _, _, before = ps.page_render(d)
        rho_d = d.find_element(By.XPATH, "//div[@id='material-controls']//label[contains(., 'diffuse reflectance')]")
        d.find_element(By.ID, rho_d.get_attribute("for")).send_keys(Keys.HOME)
        _, _, after = ps.page_render(d)
        self.assertNotEqual(before, after)
        self.assertEqual(d.execute_script("return phongLab.scene().materials.floor.diffuse"), [0, 0, 0])

    def test_the_fresnel_scene_shows_fresnel(self):
        d = self.driver
        Select(d.find_element(By.ID, "scene-choice")).select_by_value("fresnel")
        self.assertIn("Fresnel schlick", d.find_element(By.ID, "rules-in-force").text)
        _, _, schlick = ps.page_render(d, width=SIZE[0], height=SIZE[1])
        self.element_screenshot("viewer", "fresnel-schlick")
        Select(d.find_element(By.CSS_SELECTOR, "[data-rule=fresnel]")).select_by_value("none")
        _, _, none = ps.page_render(d)
        self.element_screenshot("viewer", "fresnel-none")
        a, b = ps.rgba_to_rgb(schlick), ps.rgba_to_rgb(none)
        largest = max(abs(x - y) for x, y in zip(a, b))
        changed = sum(1 for i in range(0, len(a), 3) if max(abs(a[i + k] - b[i + k]) for k in range(3)) > 8) / (len(a) // 3)
        print("\n  Fresnel scene: largest change %d/255, %.3f of pixels changed by more than 8/255" % (largest, changed))
        self.assertGreater(largest, 60)
        self.assertGreater(changed, 0.05)

    def probed_pixel(self):
        """The pixel the probe explains (a click lands on a whole CSS pixel near the one aimed at)."""
        return tuple(map(int, re.match(r"pixel \((\d+), (\d+)\)", self.probe_text()).groups()))

    def test_a_click_leaves_a_mark_on_the_image(self):
        d = self.driver
        cursor = d.find_element(By.ID, "cursor")
        self.click_canvas_pixel(200, 100)
        x, y = self.probed_pixel()
        self.assertTrue(cursor.is_displayed())
        c = self.rect_of(d.find_element(By.ID, "canvas"))
        m = self.rect_of(cursor)
        k = c["width"] / SIZE[0]
        # The mark's centre is the probed pixel's centre.
        self.assertLessEqual(abs((m["left"] + m["right"]) / 2 - (c["left"] + (x + 0.5) * k)), 0.75)
        self.assertLessEqual(abs((m["top"] + m["bottom"]) / 2 - (c["top"] + (y + 0.5) * k)), 0.75)

    # ------------------------------------------------------------------ teaching: vectors and curves
    def test_the_arrows_end_where_the_probes_vectors_project(self):
        d = self.driver
        d.execute_script("phongLab.render({width: %d, height: %d})" % SIZE)
        self.click_canvas_pixel(330, 230)
        px, py = self.probed_pixel()
        e = d.execute_script("return phongLab.explain(%d, %d)" % (px, py))
        self.assertTrue(e["covered"])
        lines = d.execute_script(
            "return [...document.querySelectorAll('#vectors line')].map(l => ({vector: l.dataset.vector,"
            " light: l.dataset.light, length: +l.dataset.length, x1: +l.getAttribute('x1'), y1: +l.getAttribute('y1'),"
            " x2: +l.getAttribute('x2'), y2: +l.getAttribute('y2'), label: l.nextElementSibling.textContent,"
            " label_x: +l.nextElementSibling.getAttribute('x'), label_y: +l.nextElementSibling.getAttribute('y')}))")
        lights = e["lighting"]["lights"]
        self.assertEqual(len(lines), 2 + 2 * len(lights))
        subscript = lambda i: "".join("₀₁₂₃₄₅₆₇₈₉"[int(c)] for c in i)
        for line in lines:
            # Labelled with the notes' symbol (a light's with its index), beside the arrow's head.
            self.assertEqual(line["label"], line["vector"] + subscript(line["light"]), line)
            self.assertAlmostEqual(line["label_x"], line["x2"] + 4, delta=1e-6)
            self.assertAlmostEqual(line["label_y"], line["y2"] - 4, delta=1e-6)
        for line in lines:
            # Every arrow starts at the probed point, which the camera puts on the pixel's centre.
            self.assertAlmostEqual(line["x1"], px + 0.5, delta=0.02)
            self.assertAlmostEqual(line["y1"], py + 0.5, delta=0.02)
            vector = (e["lighting"][line["vector"]] if line["light"] == ""
                      else lights[int(line["light"])][line["vector"]])
            end = [p + line["length"] * v for p, v in zip(e["position"], vector)]
            x, y = d.execute_script("return phongLab.project([arguments[0]])[0]", end)
            self.assertAlmostEqual(line["x2"], x, delta=1e-3, msg=line)
            self.assertAlmostEqual(line["y2"], y, delta=1e-3, msg=line)
        self.assertEqual(sorted({l["vector"] for l in lines}), ["h", "l", "n", "v"])
        # A light's arrows toggled off (Blinn's h, the default rule: the figure of docs/web.md).
        shown = lambda: d.execute_script("return [...document.querySelectorAll('#vectors line')].map(l => l.dataset.vector + l.dataset.light)")
        d.find_element(By.CSS_SELECTOR, "#vector-toggles input[data-light='1']").click()
        self.assertFalse([v for v in shown() if v.endswith("1")], shown())
        self.assertIn("h0", shown())
        self.element_screenshot("viewer", "vectors")
        # The notes' r under Phong's rule; light 1's arrows stay hidden.
        Select(d.find_element(By.CSS_SELECTOR, "[data-rule=specular]")).select_by_value("phong")
        self.click_canvas_pixel(330, 230)
        self.assertIn("r0", shown())
        self.assertNotIn("h0", shown())
        self.assertFalse([v for v in shown() if v.endswith("1")], shown())
        self.screenshot("vectors")

    def test_each_curve_marks_the_probes_value(self):
        d = self.driver
        d.execute_script("phongLab.render({width: %d, height: %d})" % SIZE)
        Select(d.find_element(By.CSS_SELECTOR, "[data-rule=fresnel]")).select_by_value("schlick")
        self.click_canvas_pixel(330, 230)
        px, py = self.probed_pixel()
        e = d.execute_script("return phongLab.explain(%d, %d)" % (px, py))
        curves = d.execute_script("return phongLab.curves(%d, %d)" % (px, py))
        blinn = e["lighting"]["options"]["specular"] == "blinn"
        marked = 0
        for light, per_light in zip(e["lighting"]["lights"], curves):
            by_name = {c["name"]: c for c in per_light}
            expected = {"fresnel": light["beta"]}
            if light["n_dot_l"] > 0:
                expected["blinn lobe" if blinn else "phong lobe"] = light["specular_power"]
            if light["type"] != "directional":
                expected["attenuation"] = light["S"]
                self.assertAlmostEqual(by_name["attenuation"]["mark"][0], light["d"], places=5)
            if light["type"] == "spot":
                expected["spot"] = light["SP"]
            self.assertIsNone(by_name["phong lobe" if blinn else "blinn lobe"]["mark"])
            for name, value in expected.items():
                mark = by_name[name]["mark"]
                self.assertIsNotNone(mark, (light["index"], name))
                self.assertEqual(mark[1], value, (light["index"], name))
                # The mark is on the curve: the library's value of the curve at the mark's x.
                self.assertAlmostEqual(by_name[name]["curve_at_mark"], value, delta=1e-4 + 1e-4 * abs(value))
                marked += 1
        self.assertGreaterEqual(marked, 8)
        # The page draws each light's marks at those values.
        for i in range(len(curves)):
            Select(d.find_element(By.ID, "curve-light")).select_by_value(str(i))
            drawn = d.execute_script(
                "return [...document.querySelectorAll('#curve-plots svg')].map(s => [s.dataset.curve,"
                " s.querySelector('circle.mark') ? +s.querySelector('circle.mark').dataset.y : null])")
            self.assertEqual(drawn, [[c["name"], c["mark"][1] if c["mark"] else None] for c in curves[i]])
        Select(d.find_element(By.ID, "curve-light")).select_by_value("2")
        self.element_screenshot("curves", "curves")

    def drawn_curves(self):
        """What the page plots for the light chosen: per curve its name, the mark's value, the
        cutoff line's angle and the caption."""
        return self.driver.execute_script(
            "return [...document.querySelectorAll('#curve-plots figure')].map(f => {"
            " const s = f.querySelector('svg'), m = s.querySelector('circle.mark'), c = s.querySelector('line.cutoff');"
            " return {name: s.dataset.curve, mark: m ? +m.dataset.y : null, cutoff: c ? +c.dataset.x : null,"
            "         caption: f.querySelector('figcaption').textContent}; })")

    def test_the_curves_follow_the_controls(self):
        # Live: the lobes for the material's current f, the spot factor for the light's cutoff
        # and exponent, and the marks the probe's values after an edit.
        d = self.driver
        d.execute_script("phongLab.render({width: %d, height: %d})" % SIZE)
        self.click_canvas_pixel(330, 230)
        px, py = self.probed_pixel()
        self.assertEqual(d.execute_script("return phongLab.explain(%d, %d).material" % (px, py)), "red_plastic")
        spot_index = 3  # the default scene's spot: cutoff 24 degrees, exponent 20

        def check(f, c):
            curves = d.execute_script("return phongLab.curves(%d, %d)" % (px, py))
            e = d.execute_script("return phongLab.explain(%d, %d)" % (px, py))
            light = e["lighting"]["lights"][spot_index]
            self.assertEqual(light["type"], "spot")
            by_name = {k["name"]: k for k in curves[spot_index]}
            for x, y in by_name["blinn lobe"]["samples"]:
                self.assertAlmostEqual(y, math.cos(math.radians(x / 2)) ** f, delta=1e-5, msg=("blinn", f, x))
            for x, y in by_name["phong lobe"]["samples"]:
                self.assertAlmostEqual(y, max(0, math.cos(math.radians(x))) ** f, delta=1e-5, msg=("phong", f, x))
            spot = by_name["spot"]
            self.assertAlmostEqual(spot["cutoff_deg"], 24, delta=1e-4)
            self.assertEqual(spot["exponent"], c)
            for x, y in spot["samples"]:
                if x < 24 - 0.1:
                    self.assertAlmostEqual(y, math.cos(math.radians(x)) ** c, delta=1e-5, msg=("spot", c, x))
                elif x > 24 + 0.1:
                    self.assertEqual(y, 0, ("spot beyond the cutoff", x))
            if light["n_dot_l"] > 0:
                self.assertEqual(by_name["blinn lobe"]["mark"][1], light["specular_power"])
            self.assertEqual(spot["mark"][1], light["SP"])
            # What the page draws: the marks at those values, the cutoff line at psi, c named.
            Select(d.find_element(By.ID, "curve-light")).select_by_value(str(spot_index))
            drawn = self.drawn_curves()
            self.assertEqual([(k["name"], k["mark"]) for k in drawn],
                             [(k["name"], k["mark"][1] if k["mark"] else None) for k in curves[spot_index]])
            spot_drawn = next(k for k in drawn if k["name"] == "spot")
            self.assertAlmostEqual(spot_drawn["cutoff"], 24, delta=1e-4)
            self.assertIn("Cutoff ψ = 24°, exponent c = %g." % c, spot_drawn["caption"])
            return light
        before = check(48, 20)  # red_plastic's f, the spot's c
        for field, value in [("#material-controls input[aria-label='f shininess']", "8")]:
            box = d.find_element(By.CSS_SELECTOR, field)
            box.clear()
            box.send_keys(value, Keys.TAB)
        Select(d.find_element(By.ID, "light-choice")).select_by_index(spot_index)
        box = d.find_element(By.CSS_SELECTOR, "#light-controls input[aria-label='c spot exponent']")
        box.clear()
        box.send_keys("5", Keys.TAB)
        self.assertEqual(d.execute_script("return phongLab.scene().materials.red_plastic.shininess"), 8)
        self.assertEqual(d.execute_script("return phongLab.scene().lights[%d].exponent" % spot_index), 5)
        # The probe is explained again after the frame: the page's curves follow.
        WebDriverWait(d, 10).until(lambda drv: any("exponent c = 5." in k["caption"] for k in self.drawn_curves()))
        after = check(8, 5)
        self.assertNotEqual(before["SP"], after["SP"])
        self.element_screenshot("curves", "curves-spot")

    # ------------------------------------------------------------------ teaching: entry, undo, links
    def test_a_colour_is_entered_exactly(self):
        d = self.driver
        for i, x in enumerate(["0.6", "0.3", "0.1"]):
            f = d.find_element(By.CSS_SELECTOR, "#material-controls input[aria-label='ρ_d diffuse reflectance %s']" % "RGB"[i])
            f.clear()
            f.send_keys(x, Keys.TAB)
        self.assertEqual(d.execute_script("return phongLab.scene().materials.red_plastic.diffuse"), [0.6, 0.3, 0.1])
        rho_d = d.find_element(By.XPATH, "//div[@id='material-controls']//label[contains(., 'diffuse reflectance')]")
        self.assertEqual(float(d.find_element(By.ID, rho_d.get_attribute("for")).get_attribute("value")), 0.6)

    def test_every_colour_and_vector_has_three_number_fields(self):
        d = self.driver

        def fields(box, name, axes):
            return [d.find_element(By.CSS_SELECTOR, "#%s input[type=number][aria-label='%s %s']" % (box, name, a))
                    for a in axes]

        def enter(boxes, values):
            for f, x in zip(boxes, values):
                f.send_keys(Keys.CONTROL, "a", Keys.NULL, x, Keys.TAB)  # NULL lets go of CONTROL
        for name in ["ρ_a ambient reflectance", "ρ_d diffuse reflectance", "ρ_s specular reflectance", "I_e emissive"]:
            self.assertEqual(len(fields("material-controls", name, "RGB")), 3)
        enter(fields("material-controls", "ρ_s specular reflectance", "RGB"), ["0.25", "0.5", "0.75"])
        enter(fields("material-controls", "I_e emissive", "RGB"), ["0.01", "0.02", "0.03"])
        m = d.execute_script("return phongLab.scene().materials.red_plastic")
        self.assertEqual((m["specular"], m["emissive"]), ([0.25, 0.5, 0.75], [0.01, 0.02, 0.03]))
        # The spotlight: its position and direction, and its three intensities.
        Select(d.find_element(By.ID, "light-choice")).select_by_index(3)
        enter(fields("light-controls", "p position", "xyz"), ["0.5", "4.5", "1.25"])
        enter(fields("light-controls", "s direction (travel)", "xyz"), ["0", "-1", "-0.2"])
        for name, values in [("I_a ambient intensity", ["0.1", "0.2", "0.3"]),
                             ("I_d diffuse intensity", ["0.6", "0.3", "0.1"]),
                             ("I_s specular intensity", ["1.5", "1.25", "1"])]:
            enter(fields("light-controls", name, "RGB"), values)
        light = d.execute_script("return phongLab.scene().lights[3]")
        self.assertEqual([light[k] for k in ["position", "direction", "ambient", "diffuse", "specular"]],
                         [[0.5, 4.5, 1.25], [0, -1, -0.2], [0.1, 0.2, 0.3], [0.6, 0.3, 0.1], [1.5, 1.25, 1]])
        # The global ambient too.
        enter(fields("global-ambient", "I_a,global global ambient", "RGB"), ["0.05", "0.1", "0.15"])
        self.assertEqual(d.execute_script("return phongLab.scene().lighting.global_ambient"), [0.05, 0.1, 0.15])
        self.element_screenshot("controls", "exact-entry")

    def test_undo_and_reset_restore_the_pixels(self):
        d = self.driver
        _, _, opened = ps.page_render(d)
        d.find_element(By.CSS_SELECTOR, "input[name=shading][value=gouraud]").click()
        time.sleep(0.5)  # a new burst of edits
        d.find_element(By.ID, "canvas").send_keys(Keys.ARROW_LEFT)
        _, _, edited = ps.page_render(d)
        self.assertNotEqual(opened, edited)
        d.find_element(By.ID, "undo").click()
        self.assertEqual(d.execute_script("return phongLab.scene().shading"), "gouraud")
        d.find_element(By.ID, "undo").click()
        _, _, undone = ps.page_render(d)
        self.assertEqual(undone, opened)
        d.find_element(By.CSS_SELECTOR, "input[name=shading][value=flat]").click()
        d.find_element(By.ID, "reset").click()
        _, _, reset = ps.page_render(d)
        self.assertEqual(reset, opened)
        # A view undone takes the probe with it: on Phong's half of the side-by-side view, then
        # on the same pixel of the image.
        d.execute_script("phongLab.render({width: %d, height: %d})" % SIZE)
        Select(d.find_element(By.ID, "view")).select_by_value("side")
        # (No phongLab.render here: it commits, and on a loaded machine more than 0.4 s after the
        # change of view it would be an undo step of its own.)
        WebDriverWait(d, 10).until(lambda drv: drv.execute_script("return document.getElementById('canvas').width") == 2 * SIZE[0])
        self.click_canvas_pixel(SIZE[0] + 330, 230)
        px, py = self.probed_pixel()
        self.assert_probe_marked(SIZE[0] + px, py)
        d.find_element(By.ID, "undo").click()
        self.assertEqual(Select(d.find_element(By.ID, "view")).first_selected_option.get_attribute("value"), "image")
        d.execute_script("phongLab.render({})")
        self.assertEqual(self.probed_pixel(), (px, py))
        self.assert_probe_marked(px, py)

    def test_a_link_reproduces_the_whole_state(self):
        d = self.driver
        Select(d.find_element(By.ID, "scene-choice")).select_by_value("gouraud-test")
        eye = d.execute_script("return phongLab.scene().camera.eye")
        d.find_element(By.ID, "canvas").send_keys(Keys.ARROW_LEFT, Keys.ARROW_UP, "+")  # the scene's own view, moved
        self.assertNotEqual(d.execute_script("return phongLab.scene().camera.eye"), eye)
        d.find_element(By.CSS_SELECTOR, "input[name=shading][value=gouraud]").click()
        Select(d.find_element(By.CSS_SELECTOR, "[data-rule=specular]")).select_by_value("phong")
        d.find_element(By.CSS_SELECTOR, "#material-controls input[aria-label='ρ_d diffuse reflectance R']").send_keys(Keys.CONTROL, "a", Keys.NULL, "0.55", Keys.TAB)
        self.assertEqual(d.execute_script("return phongLab.scene().materials.blue_gloss.diffuse[0]"), 0.55)
        Select(d.find_element(By.ID, "view")).select_by_value("side")
        d.execute_script("phongLab.render({})")
        _, _, before = ps.canvas_rgba(d)
        scene_before = d.execute_script("return phongLab.savedSceneText()")
        d.find_element(By.ID, "make-link").click()
        link = d.find_element(By.ID, "link").get_attribute("value")
        self.assertTrue(link.startswith(self.server.url + "index.html#lab="), link[:80])
        d.get("about:blank")
        d.get(link)
        self.assertIsNone(ps.wait_ready(d))
        d.execute_script("phongLab.render({})")
        _, _, after = ps.canvas_rgba(d)
        self.assertEqual(d.execute_script("return phongLab.savedSceneText()"), scene_before)
        self.assertEqual(Select(d.find_element(By.ID, "view")).first_selected_option.get_attribute("value"), "side")
        self.assertEqual(len(after), len(before))
        self.assertTrue(after == before, "the link's page draws other pixels")

    def open_link(self):
        d = self.driver
        d.find_element(By.ID, "make-link").click()
        link = d.find_element(By.ID, "link").get_attribute("value")
        d.get("about:blank")
        d.get(link)
        self.assertIsNone(ps.wait_ready(d))

    def overlay_state(self):
        """What is drawn over the image and beside it: the arrows, the probe's text, the curves."""
        return self.driver.execute_script(
            "return {arrows: [...document.querySelectorAll('#vectors line')].map(l => [l.dataset.vector, l.dataset.light,"
            "  l.getAttribute('x1'), l.getAttribute('y1'), l.getAttribute('x2'), l.getAttribute('y2')]),"
            " probe: document.getElementById('probe-text').textContent,"
            " curveLight: document.getElementById('curve-light').value,"
            " wireframe: document.getElementById('wireframe').checked,"
            " lights: [...document.getElementById('light-choice').options].map(o => o.textContent)}")

    def test_a_link_carries_the_lights_off_the_wireframe_and_the_probe(self):
        # A teacher's exercise: a light off, the wireframe on, |Gouraud - Phong| at x16, the probe
        # on a pixel with one light's arrows hidden and another light's curves shown.
        d = self.driver
        d.execute_script("phongLab.render({width: %d, height: %d})" % SIZE)
        Select(d.find_element(By.ID, "light-choice")).select_by_index(1)
        d.find_element(By.CSS_SELECTOR, "#light-controls input[type=checkbox]").click()  # light 1 off
        d.find_element(By.ID, "wireframe").click()
        Select(d.find_element(By.ID, "view")).select_by_value("difference")
        d.execute_script("const s = document.getElementById('diff-scale'); s.value = 16; s.dispatchEvent(new Event('input'))")
        d.execute_script("phongLab.render({})")
        self.click_canvas_pixel(330, 230)
        d.find_element(By.CSS_SELECTOR, "#vector-toggles input[data-light='0']").click()
        Select(d.find_element(By.ID, "curve-light")).select_by_value("2")
        _, _, before = ps.canvas_rgba(d)
        state = self.overlay_state()
        self.assertEqual(state["lights"][1], "1: point (off)")
        self.assertFalse([a for a in state["arrows"] if a[1] == "0"])
        self.open_link()
        d.execute_script("phongLab.render({})")
        _, _, after = ps.canvas_rgba(d)
        self.assertTrue(after == before, "the link's page draws other pixels")
        self.assertEqual(self.overlay_state(), state)
        self.assertEqual(d.execute_script("return document.getElementById('diff-scale').value"), "16")

    # ------------------------------------------------------------------ teaching: comparisons, dragging
    def test_flat_gouraud_phong_side_by_side_with_labels(self):
        d = self.driver
        Select(d.find_element(By.ID, "view")).select_by_value("three")
        d.execute_script("phongLab.render({width: %d, height: %d})" % SIZE)
        w, h, rgba = ps.canvas_rgba(d)
        self.assertEqual((w, h), (3 * SIZE[0], SIZE[1]))
        for k, shading in enumerate(["flat", "gouraud", "phong"]):
            _, _, cli_rgb = (None, None, None)
            png = self.out("three-%s.cli.png" % shading)
            self.cli("render", "--size", "%dx%d" % SIZE, "--shading", shading, "-q", "-o", png)
            _, _, cli_rgb = ps.read_png_rgb(png)
            third = b"".join(rgba[4 * (y * w + k * SIZE[0]):4 * (y * w + (k + 1) * SIZE[0])] for y in range(h))
            self.assertGreaterEqual(ps.share_within_one(ps.rgba_to_rgb(third), cli_rgb), 0.999, shading)
        labels = [e.text for e in d.find_elements(By.CSS_SELECTOR, "#panel-labels .panel-label")]
        self.assertEqual(labels, ["flat", "Gouraud", "Phong"])
        self.element_screenshot("viewer", "three")
        # A click on a third explains it under that third's shading.
        self.click_canvas_pixel(SIZE[0] + 330, 230)
        self.assertIn("gouraud shading", self.probe_text())
        px, py = self.probed_pixel()
        self.assert_probe_marked(SIZE[0] + px, py)
        # Another view keeps the probe on that pixel: in the half that shows its shading (the
        # mark and the arrows there), or in the image, explained as the image's shading.
        Select(d.find_element(By.ID, "view")).select_by_value("side")
        d.execute_script("phongLab.render({})")
        labels = [e.text for e in d.find_elements(By.CSS_SELECTOR, "#panel-labels .panel-label")]
        self.assertEqual(labels, ["Gouraud", "Phong"])
        self.assertEqual(self.probed_pixel(), (px, py))
        self.assertIn("gouraud shading", self.probe_text())
        self.assert_probe_marked(px, py)
        self.element_screenshot("viewer", "side")
        Select(d.find_element(By.ID, "view")).select_by_value("image")
        d.execute_script("phongLab.render({})")
        self.assertEqual(self.probed_pixel(), (px, py))
        self.assertIn("phong shading", self.probe_text())
        self.assert_probe_marked(px, py)

    def assert_probe_marked(self, x, y):
        """The probe's mark is centred on canvas pixel (x, y), and its arrows start there."""
        d = self.driver
        c = self.rect_of(d.find_element(By.ID, "canvas"))
        m = self.rect_of(d.find_element(By.ID, "cursor"))
        k = c["width"] / d.execute_script("return document.getElementById('canvas').width")
        self.assertLessEqual(abs((m["left"] + m["right"]) / 2 - (c["left"] + (x + 0.5) * k)), 0.75)
        self.assertLessEqual(abs((m["top"] + m["bottom"]) / 2 - (c["top"] + (y + 0.5) * k)), 0.75)
        starts = d.execute_script("return [...document.querySelectorAll('#vectors line')].map(l => [+l.getAttribute('x1'), +l.getAttribute('y1')])")
        self.assertTrue(starts)
        for sx, sy in starts:
            self.assertAlmostEqual(sx, x + 0.5, delta=0.02)
            self.assertAlmostEqual(sy, y + 0.5, delta=0.02)

    def test_the_tessellation_slider_shrinks_gourauds_miss(self):
        d = self.driver
        Select(d.find_element(By.ID, "scene-choice")).select_by_value("gouraud-test")
        slider = d.find_element(By.ID, "tessellation")
        self.assertTrue(slider.is_displayed())
        Select(d.find_element(By.ID, "view")).select_by_value("difference")

        def miss():
            """|Gouraud - Phong| summed over the sphere's disc on the image (the floor's own
            miss under the spot does not change)."""
            d.execute_script("phongLab.render({width: %d, height: %d})" % SIZE)
            (cx, cy), (tx, ty) = d.execute_script("return phongLab.project([[0, 1, 0], [0, 2, 0]])")
            r = 0.9 * math.hypot(tx - cx, ty - cy)
            _, _, rgba = ps.canvas_rgba(d)
            return sum(sum(rgba[4 * (y * SIZE[0] + x):4 * (y * SIZE[0] + x) + 3])
                       for y in range(SIZE[1]) for x in range(SIZE[0])
                       if math.hypot(x + 0.5 - cx, y + 0.5 - cy) < r)
        coarse = miss()
        self.element_screenshot("viewer", "weak-spot-12")
        d.execute_script("const s = arguments[0]; s.value = 64; s.dispatchEvent(new Event('input'))", slider)
        self.assertEqual(d.execute_script("return phongLab.scene().objects[1].segments"), 64)
        fine = miss()
        self.element_screenshot("viewer", "weak-spot-64")
        self.assertLess(fine, coarse / 2, "more segments did not shrink |Gouraud - Phong|")

    def drag_light_and_check_it_follows(self):
        """Drags light 1 by (40, -20) CSS pixels from where it is drawn; its projection must
        move by as many image pixels."""
        d = self.driver
        before = d.execute_script("return phongLab.project([phongLab.scene().lights[1].position])[0]")
        c = d.find_element(By.ID, "canvas")
        r = self.rect_of(c)
        k = r["width"] / SIZE[0]
        ox = int(round(before[0] * k - r["width"] / 2))
        oy = int(round(before[1] * k - r["height"] / 2))
        ActionChains(d).move_to_element_with_offset(c, ox, oy).click_and_hold() \
            .move_by_offset(10, 0).move_by_offset(30, -20).release().perform()
        d.execute_script("phongLab.render({})")
        after = d.execute_script("return phongLab.project([phongLab.scene().lights[1].position])[0]")
        self.assertAlmostEqual(after[0] - before[0], 40 / k, delta=1.5)
        self.assertAlmostEqual(after[1] - before[1], -20 / k, delta=1.5)

    def test_a_light_dragged_in_the_image_follows_the_pointer(self):
        d = self.driver
        d.execute_script("phongLab.render({width: %d, height: %d})" % SIZE)
        self.drag_light_and_check_it_follows()
        # Its lamp marker went with it; the camera did not move.
        markers = [o["transform"]["translate"] for o in d.execute_script("return phongLab.scene().objects")
                   if o.get("material") == "lamp"]
        self.assertIn(d.execute_script("return phongLab.scene().lights[1].position"), markers)
        self.assertEqual(d.execute_script("return phongLab.scene().camera.eye"), [0, 2.2, 6.2])

    def test_a_light_dragged_under_an_orthographic_camera_follows_the_pointer(self):
        d = self.driver
        d.execute_script("const s = phongLab.scene(); s.camera.projection = 'orthographic';"
                         "s.camera.ortho_height = 5; phongLab.setScene(s);"
                         "phongLab.render({width: %d, height: %d})" % SIZE)
        self.drag_light_and_check_it_follows()

    def test_the_wireframe_is_drawn_where_the_edges_are_in_front(self):
        d = self.driver
        Select(d.find_element(By.ID, "scene-choice")).select_by_value("cube")
        _, _, plain = ps.page_render(d, width=SIZE[0], height=SIZE[1])
        _, _, canvas_plain = ps.canvas_rgba(d)
        d.find_element(By.ID, "wireframe").click()
        _, _, image = ps.page_render(d)
        self.assertEqual(image, plain, "the overlay changed the image itself")
        _, _, wired = ps.canvas_rgba(d)

        def share_drawn(a, b):
            points = [[a[k] + (b[k] - a[k]) * (0.15 + 0.7 * i / 40) for k in range(3)] for i in range(41)]
            placed = d.execute_script("return phongLab.project(arguments[0])", points)
            drawn = [wired[4 * (int(y) * SIZE[0] + int(x)):4 * (int(y) * SIZE[0] + int(x)) + 3]
                     != canvas_plain[4 * (int(y) * SIZE[0] + int(x)):4 * (int(y) * SIZE[0] + int(x)) + 3]
                     for x, y in placed]
            return sum(drawn) / len(drawn), placed
        # The cube of the scene (size 1.4, on the floor, turned 35 degrees about y): its corners,
        # for either sense of the turn; the one whose top edges are drawn is the scene's.
        cube = d.execute_script("return phongLab.scene().objects[1]")
        self.assertEqual((cube["size"], cube["transform"]["rotate_deg"]), (1.4, [0, 35, 0]))

        def corners(sense):
            a = math.radians(35) * sense
            return {(sx, sy, sz): [0.7 * sx * math.cos(a) + 0.7 * sz * math.sin(a), 0.7 + 0.7 * sy,
                                   -0.7 * sx * math.sin(a) + 0.7 * sz * math.cos(a)]
                    for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)}
        top = lambda c: [(c[(x, 1, z)], c[(x2, 1, z2)]) for (x, z), (x2, z2) in
                         [((-1, -1), (1, -1)), ((1, -1), (1, 1)), ((1, 1), (-1, 1)), ((-1, 1), (-1, -1))]]
        c = max([corners(1), corners(-1)], key=lambda c: sum(share_drawn(a, b)[0] for a, b in top(c)))
        for a, b in top(c):
            self.assertGreater(share_drawn(a, b)[0], 0.8, "a top edge of the cube is not drawn")
        # The bottom edge farthest from the camera is behind the cube: not drawn.
        bottom = [(c[(x, -1, z)], c[(x2, -1, z2)]) for (x, z), (x2, z2) in
                  [((-1, -1), (1, -1)), ((1, -1), (1, 1)), ((1, 1), (-1, 1)), ((-1, 1), (-1, -1))]]
        back = min(bottom, key=lambda e: e[0][2] + e[1][2])
        hidden, placed = share_drawn(*back)
        for x, y in placed[::10]:
            self.assertEqual(d.execute_script("return phongLab.explain(%d, %d).object" % (int(x), int(y))), 1)
        print("\n  wireframe: %.2f of the cube's hidden back bottom edge drawn" % hidden)
        self.assertLess(hidden, 0.2)
        self.element_screenshot("viewer", "wireframe")


def main():
    global ARGS
    parser = argparse.ArgumentParser()
    parser.add_argument("--build-web", required=True)
    parser.add_argument("--phong", required=True)
    parser.add_argument("--out", required=True)
    parser.add_argument("--assimp-models", default="/usr/share/assimp/models")
    ARGS, rest = parser.parse_known_args()
    ARGS.build_web = os.path.abspath(ARGS.build_web)
    ARGS.phong = os.path.abspath(ARGS.phong)
    unittest.main(argv=[sys.argv[0]] + rest, verbosity=2)


if __name__ == "__main__":
    main()
