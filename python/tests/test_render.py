"""phong.render and phong.explain against the command line's EXR, PNG and explain --json;
scenes carrying meshes as numpy arrays."""
import json
import os
import shutil
import subprocess

import numpy as np
import pytest

import phong
from conftest import SOURCE_DIR, cli_json, run_cli, write_scene

BUNNY = "/usr/share/glmark2/models/bunny.obj"

SCENE = {
    "image": {"width": 96, "height": 64, "background": [0.1, 0.2, 0.3]},
    "camera": {"eye": [0, 1.5, 4], "target": [0, 0.5, 0]},
    "lighting": {"profile": "opengl", "global_ambient": [0.1, 0.1, 0.1]},
    "materials": {"red": {"diffuse": [0.9, 0.1, 0.1], "specular": [1, 1, 1], "shininess": 20},
                  "floor": {"diffuse": [0.5, 0.5, 0.5], "emissive": [0.05, 0, 0]}},
    "lights": [{"type": "point", "position": [2, 3, 2], "diffuse": [2, 2, 2]},
               {"type": "spot", "position": [-1, 3, 1], "direction": [0.3, -1, -0.3],
                "cutoff_deg": 25, "exponent": 4}],
    "objects": [{"primitive": "sphere", "radius": 0.6, "material": "red",
                 "transform": {"translate": [0, 0.6, 0]}},
                {"primitive": "plane", "size": 6, "material": "floor"}],
}


def assert_equals_exr(image, exr_path, tmp_path):
    """Every float of image (H, W, 3, row 0 at the top) equals the EXR's: Python writes it as
    PFM (float32) and OpenImageIO's idiff compares the two with a threshold of 0."""
    if not shutil.which("idiff"):
        pytest.skip("idiff (openimageio-tools) is needed to read EXR")
    height, width, _ = image.shape
    pfm = tmp_path / (exr_path.stem + ".python.pfm")
    with open(pfm, "wb") as f:
        f.write(b"PF\n%d %d\n-1.0\n" % (width, height))  # -1: little-endian
        f.write(np.ascontiguousarray(image[::-1], dtype="<f4").tobytes())  # bottom row first
    result = subprocess.run(["idiff", "-fail", "0", "-failpercent", "0", "-warn", "0",
                             str(exr_path), str(pfm)], capture_output=True, text=True)
    assert result.returncode == 0, result.stdout + result.stderr


def read_png(path):
    import matplotlib.image
    return matplotlib.image.imread(str(path))[..., :3]


@pytest.mark.parametrize("shading", ["phong", "gouraud", "flat"])
def test_render_equals_the_command_lines_exr(tmp_path, shading):
    path = write_scene(tmp_path, SCENE)
    run_cli("render", path, "-q", "--shading", shading, "-o", tmp_path / "cli.exr")
    image = phong.render(SCENE, shading=shading)
    assert image.shape == (64, 96, 3) and image.dtype == np.float32
    assert image.max() > 1  # unclamped, as the EXR holds it
    assert_equals_exr(image, tmp_path / "cli.exr", tmp_path)


def test_render_clamped_and_rounded_equals_the_command_lines_png(tmp_path):
    path = write_scene(tmp_path, SCENE)
    run_cli("render", path, "-q", "-o", tmp_path / "cli.png")
    image = phong.render(str(path))
    as_png = np.floor(np.clip(image, 0, 1) * 255 + 0.5) / 255
    np.testing.assert_array_equal(as_png.astype(np.float32), read_png(tmp_path / "cli.png"))


def test_a_transparent_frame_is_rgba_as_the_command_lines_png(tmp_path):
    scene = json.loads(json.dumps(SCENE))
    scene["image"]["background"] = "transparent"
    scene["image"]["samples"] = 4
    scene["materials"]["red"]["alpha"] = 0.5  # blended: the floor shows through it
    # Clamped, as the PNG's colours are: the float frame otherwise averages and blends values
    # above 1 (the highlight's 2.1) that the PNG's clamped ones do not have.
    scene["lighting"]["clamp"] = True
    path = write_scene(tmp_path, scene)
    run_cli("render", path, "-q", "-o", tmp_path / "cli.png")
    image = phong.render(str(path))
    assert image.shape == (64, 96, 4) and image.dtype == np.float32
    alpha = image[..., 3]
    assert alpha.min() == 0 and alpha.max() == 1  # the sky, and the floor
    assert ((alpha > 0) & (alpha < 1)).any()  # the sphere's edge against the sky
    import matplotlib.image
    png = matplotlib.image.imread(str(tmp_path / "cli.png"))
    assert png.shape == (64, 96, 4)
    as_png = np.floor(np.clip(image, 0, 1) * 255 + 0.5) / 255
    np.testing.assert_array_equal(as_png.astype(np.float32), png)


def test_aovs_are_the_command_lines_term_images(tmp_path):
    path = write_scene(tmp_path, SCENE)
    run_cli("render", path, "-q", "--aov", "diffuse,specular,depth", "-o", tmp_path / "cli.exr")
    image, aovs = phong.render(SCENE, aovs=("diffuse", "specular", "depth"))
    assert sorted(aovs) == ["depth", "diffuse", "specular"]
    for name in ["diffuse", "specular"]:
        assert aovs[name].shape == (64, 96, 3)
        assert_equals_exr(aovs[name], tmp_path / f"cli.{name}.exr", tmp_path)
    assert aovs["depth"].shape == (64, 96)
    assert_equals_exr(np.repeat(aovs["depth"][..., None], 3, axis=2),
                      tmp_path / "cli.depth.exr", tmp_path)
    assert (aovs["depth"][0, 0] == 0) and aovs["depth"].max() > 0


def test_the_image_is_the_same_for_every_thread_count():
    one = phong.render(SCENE, width=160, height=90, threads=1)
    two = phong.render(SCENE, width=160, height=90, threads=2)
    np.testing.assert_array_equal(one, two)


@pytest.mark.skipif(not os.path.isdir("/proc/self/task"), reason="counts threads in /proc")
def test_a_small_frame_is_drawn_on_the_calling_thread_and_a_large_one_on_more():
    from test_shade_numpy import most_threads_during

    def small_frames():  # 640x360 at 4 samples: under 2^20 samples a frame
        for _ in range(5):
            phong.render(SCENE, width=640, height=360, samples=4)

    assert most_threads_during(small_frames) == 0
    if (os.cpu_count() or 1) > 1:  # the count can see threads: a larger frame's workers

        def large_frames():  # 0.05 s or more each
            for _ in range(3):
                phong.render(SCENE, width=1920, height=1080, samples=16)

        # The counting thread competes for the cores with the frame's two threads and, in CI,
        # with the other tests: it can miss a whole call (seen once in several runs beside a
        # build). A frame drawn on the calling thread alone shows no thread in any attempt.
        assert any(most_threads_during(large_frames) >= 1 for _ in range(5))


def test_size_and_samples_override_the_scenes():
    image = phong.render(SCENE, width=33, height=17, samples=4)
    assert image.shape == (17, 33, 3)


@pytest.mark.parametrize("shading,pixel", [("phong", (48, 30)), ("gouraud", (50, 28)),
                                           ("flat", (45, 33)), ("phong", (2, 2))])
def test_explain_equals_the_command_line(tmp_path, shading, pixel):
    path = write_scene(tmp_path, SCENE)
    expected = cli_json("explain", path, *pixel, "--shading", shading)
    assert phong.explain(SCENE, *pixel, shading=shading) == expected
    assert phong.explain(path, *pixel, shading=shading) == expected


def test_a_mesh_given_as_arrays_renders_as_the_same_mesh_from_its_file():
    from_file = dict(SCENE, objects=[{"mesh": BUNNY, "material": "red",
                                      "transform": {"scale": 8, "translate": [0, -0.3, 0]}}])
    mesh = phong.load_mesh(BUNNY, crease_angle_deg=60)
    from_arrays = dict(SCENE, objects=[{"mesh": mesh, "material": "red",
                                        "transform": {"scale": 8, "translate": [0, -0.3, 0]}}])
    image = phong.render(from_arrays)
    np.testing.assert_array_equal(image, phong.render(from_file))
    assert (image != np.float32(0.1)).any()
    explained = phong.explain(from_arrays, 48, 40)
    assert explained["covered"] and explained["object_source"] == "arrays"


def test_a_model_file_edited_between_renders_is_read_again(tmp_path):
    # The module keeps the models it has read (a sweep over one model reads it once), but a
    # kept copy must never outlive an edit of its file.
    model = tmp_path / "shape.obj"
    model.write_text("v -1 0 0\nv 1 0 0\nv 0 1.5 0\nf 1 2 3\n")
    scene = dict(SCENE, objects=[{"mesh": str(model), "material": "red"}])
    triangle = phong.render(scene)
    np.testing.assert_array_equal(phong.render(scene), triangle)
    model.write_text("v -1 0 0\nv 1 0 0\nv 1 1.5 0\nv -1 1.5 0\nf 1 2 3 4\n")
    quad = phong.render(scene)
    assert (quad != triangle).any()
    model.unlink()
    with pytest.raises(phong.InputError, match="shape.obj"):
        phong.render(scene)


def test_load_mesh_returns_checked_arrays():
    mesh = phong.load_mesh(BUNNY)
    assert mesh["positions"].dtype == np.float32 and mesh["positions"].shape[1] == 3
    assert mesh["indices"].dtype == np.uint32 and mesh["indices"].shape == (69_666, 3)
    assert mesh["indices"].max() < len(mesh["positions"])
    np.testing.assert_allclose(np.linalg.norm(mesh["normals"], axis=1), 1, atol=1e-5)
    raw = phong.load_mesh(BUNNY, crease_angle_deg=None)
    assert raw["normals"] is None and len(raw["positions"]) == 34_835


def test_a_hand_made_mesh_gets_generated_normals_and_its_material():
    quad = {"positions": np.array([[-1, 0, -1], [1, 0, -1], [1, 0, 1], [-1, 0, 1]], np.float32),
            "indices": np.array([[0, 2, 1], [0, 3, 2]])}
    scene = dict(SCENE, objects=[{"mesh": quad, "material": "floor"}])
    explained = phong.explain(scene, 48, 50)
    assert explained["covered"] and explained["material"] == "floor"
    np.testing.assert_allclose(explained["normal"], [0, 1, 0], atol=1e-6)
    assert explained["object_source"] == "arrays"


def write_png(path, rows):
    """An 8-bit RGB PNG of rows (H, W, 3) uint8, top row first, written with zlib alone so the
    test does not read its input through the code it tests."""
    import struct
    import zlib
    rows = np.asarray(rows, np.uint8)
    height, width, _ = rows.shape
    raw = b"".join(b"\0" + rows[y].tobytes() for y in range(height))  # filter type 0 per row

    def chunk(kind, data):
        return (struct.pack(">I", len(data)) + kind + data
                + struct.pack(">I", zlib.crc32(kind + data) & 0xffffffff))
    path.write_bytes(b"\x89PNG\r\n\x1a\n"
                     + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0))
                     + chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b""))
    return path


def checker_png(tmp_path, name="checker.png"):
    """An 8x8 checkerboard of two colours, 2x2 texels a square."""
    a, b = [230, 200, 40], [30, 60, 200]
    rows = [[a if (x // 2 + y // 2) % 2 == 0 else b for x in range(8)] for y in range(8)]
    return write_png(tmp_path / name, rows)


def textured_scene(image):
    scene = json.loads(json.dumps(SCENE))
    scene["materials"]["floor"]["diffuse_map"] = {"image": str(image), "filter": "nearest",
                                                  "scale": [3, 3]}
    scene["materials"]["red"]["diffuse_map"] = str(image)
    return scene


def test_a_textured_scene_equals_the_command_lines_exr(tmp_path):
    scene = textured_scene(checker_png(tmp_path))
    path = write_scene(tmp_path, scene)
    run_cli("render", path, "-q", "-o", tmp_path / "cli.exr")
    image = phong.render(scene)
    assert_equals_exr(image, tmp_path / "cli.exr", tmp_path)
    # The map shows: the floor under the checker's two colours is no longer one grey.
    plain = phong.render(SCENE)
    changed = (image != plain).any(axis=2)
    assert changed.mean() > 0.5, "the texture changed few pixels"
    floor = image[56:64, :, :]
    assert (floor[..., 2] > floor[..., 0]).any() and (floor[..., 0] > floor[..., 2]).any()
    explained = phong.explain(scene, 48, 60)
    assert explained["material"] == "floor"
    assert explained["diffuse_map"]["image"].endswith("checker.png")


def test_a_map_whose_image_is_missing_warns_and_keeps_the_colour(tmp_path):
    missing = tmp_path / "nowhere.png"
    scene = json.loads(json.dumps(SCENE))
    scene["materials"]["floor"]["diffuse_map"] = str(missing)
    with pytest.warns(UserWarning, match="nowhere.png"):
        image = phong.render(scene)
    np.testing.assert_array_equal(image, phong.render(SCENE))


QUAD_OBJ = """v -2 0 2
v 2 0 2
v 2 0 -2
v -2 0 -2
vt 0 0
vt 1 0
vt 1 1
vt 0 1
f 1/1 2/2 3/3 4/4
"""


def test_load_mesh_returns_the_uvs_and_arrays_take_them(tmp_path):
    model = tmp_path / "quad.obj"
    model.write_text(QUAD_OBJ)
    mesh = phong.load_mesh(model)
    assert mesh["uvs"].dtype == np.float32 and mesh["uvs"].shape == (len(mesh["positions"]), 2)
    # Each vertex keeps its own (s, t): the corner at x = 2, z = -2 is (1, 1).
    corner = np.flatnonzero((mesh["positions"][:, 0] == 2) & (mesh["positions"][:, 2] == -2))
    np.testing.assert_array_equal(mesh["uvs"][corner], [[1, 1]] * len(corner))
    assert phong.load_mesh(BUNNY)["uvs"] is None
    # A textured material on the arrays samples at their uvs, as on the file.
    scene = textured_scene(checker_png(tmp_path))
    from_file = dict(scene, objects=[{"mesh": str(model), "material": "floor"}])
    from_arrays = dict(scene, objects=[{"mesh": mesh, "material": "floor"}])
    image = phong.render(from_arrays)
    np.testing.assert_array_equal(image, phong.render(from_file))
    without_uvs = dict(mesh, uvs=None)
    untextured = phong.render(dict(scene, objects=[{"mesh": without_uvs, "material": "floor"}]))
    assert (image != untextured).any(), "the uvs changed nothing"


def test_uvs_of_the_wrong_shape_are_refused():
    quad = {"positions": np.zeros((3, 3), np.float32), "indices": np.array([[0, 1, 2]]),
            "uvs": np.zeros((3, 3), np.float32)}
    with pytest.raises(ValueError, match=r"\['uvs'\]: expected shape \(N, 2\), got \(3, 3\)"):
        phong.render(dict(SCENE, objects=[{"mesh": quad}]))
    quad["uvs"] = np.zeros((2, 2), np.float32)
    with pytest.raises(ValueError, match=r"\['uvs'\]: has 2 rows but positions has "):
        phong.render(dict(SCENE, objects=[{"mesh": quad}]))
    quad["uvs"] = np.array([[0, 0], [1, 0], [np.nan, 1]], np.float32)
    with pytest.raises(ValueError, match=r"\['uvs'\]\[2\]: is not finite"):
        phong.render(dict(SCENE, objects=[{"mesh": quad}]))


def test_ctrl_c_interrupts_a_long_render():
    # 64 samples a pixel of a 4000x4000 frame of the built-in scene: about 0.9 s on two cores
    # of the Zen 5 machine (docs/python.md), so the frame is still being drawn when Ctrl-C
    # comes after 0.15 s, and stops at the next tiles.
    import _thread
    import threading
    import time

    sent = []

    def interrupt():
        time.sleep(0.15)
        sent.append(time.monotonic())
        _thread.interrupt_main()

    threading.Thread(target=interrupt).start()
    returned = False
    start = time.monotonic()
    with pytest.raises(KeyboardInterrupt):
        phong.render(None, width=4000, height=4000, samples=64)
        returned = True  # the frame ended before Ctrl-C came: it lands in the sleep instead
        time.sleep(10)
    raised = time.monotonic()
    assert not returned and sent and raised - start > 0.15
    # The documented bound is 100 ms; a loaded test machine gets a wider margin.
    assert raised - sent[0] < 0.5, raised - sent[0]
    # The module renders again after it.
    assert phong.render(None, width=32, height=18).shape == (18, 32, 3)
