"""The data-set images of render(aovs=...): depth and window depth, coverage, object, instance and
material ids, camera-space normals, on scenes whose values are known, and the command line's EXRs."""
import base64
import json
import shutil
import subprocess

import numpy as np
import pytest

import phong
from conftest import run_cli, write_scene
from test_render import assert_equals_exr

# 80 x 60 pixels of 0.05 world units each, seen from z = 5 along -z by an orthographic camera.
CAMERA = {"eye": [0, 0, 5], "target": [0, 0, 0], "projection": "orthographic",
          "ortho_height": 3, "near": 1, "far": 11}
MATERIALS = {"red": {"diffuse": [0.8, 0.1, 0.1]}, "blue": {"diffuse": [0.1, 0.1, 0.8]}}


def plane(x, z, size, material):
    """A square plane of side `size` facing +z, centred at (x, 0, z)."""
    return {"primitive": "plane", "size": size, "material": material,
            "transform": {"rotate_deg": [90, 0, 0], "translate": [x, 0, z]}}


def scene(objects, samples=1, **camera):
    return {"image": {"width": 80, "height": 60, "samples": samples},
            "camera": dict(CAMERA, **camera), "materials": MATERIALS,
            "lights": [{"type": "directional", "direction": [0, 0, -1]}], "objects": objects}


def test_a_plane_at_a_known_distance_has_that_depth_and_window_depth():
    for projection in ["orthographic", "perspective"]:
        _, aovs = phong.render(scene([plane(0, -1, 40, "red")], projection=projection),
                               aovs=["depth", "window_depth"])
        n, f, d = 1.0, 11.0, 6.0
        window = ((d - n) / (f - n) if projection == "orthographic"
                  else ((f + n - 2 * f * n / d) / (f - n) + 1) / 2)
        assert aovs["depth"].shape == aovs["window_depth"].shape == (60, 80)
        np.testing.assert_allclose(aovs["depth"], d, atol=2e-5)
        np.testing.assert_allclose(aovs["window_depth"], window, atol=1e-6)


def test_two_objects_have_their_ids_and_materials():
    objects = [plane(-0.8, 0, 1, "blue"), plane(0.8, -1, 1, "red")]
    _, aovs = phong.render(scene(objects, samples=4), aovs=["object_id", "material_id"])
    ids, materials = aovs["object_id"], aovs["material_id"]
    assert ids.dtype == materials.dtype == np.uint32 and ids.shape == (60, 80)
    # Pixel (x, y) is centred at world ((x - 39.5) / 20, (29.5 - y) / 20).
    assert ids[30, 24] == 1 and ids[30, 56] == 2 and ids[30, 40] == 0 and ids[2, 24] == 0
    names = aovs["material_names"]
    assert names[materials[30, 24] - 1] == "blue" and names[materials[30, 56] - 1] == "red"
    assert materials[30, 40] == 0
    # Each square is 1 unit (20 pixels) a side: 400 pixels of each id, the edges' pixels going
    # to the object covering most of their samples.
    assert abs(int((ids == 1).sum()) - 400) <= 40 and abs(int((ids == 2).sum()) - 400) <= 40


def square_placed_twice(tmp_path):
    """A glTF asset whose one mesh, a unit square facing +z, two nodes place at x = -0.8 and 0.8."""
    xyz = np.array([[-0.5, -0.5, 0], [0.5, -0.5, 0], [0.5, 0.5, 0], [-0.5, 0.5, 0]], "<f4")
    indices = np.array([0, 1, 2, 0, 2, 3], "<u2")
    data = xyz.tobytes() + indices.tobytes()
    asset = {
        "asset": {"version": "2.0"},
        "buffers": [{"byteLength": len(data), "uri": "data:application/octet-stream;base64,"
                     + base64.b64encode(data).decode()}],
        "bufferViews": [{"buffer": 0, "byteLength": xyz.nbytes},
                        {"buffer": 0, "byteOffset": xyz.nbytes, "byteLength": indices.nbytes}],
        "accessors": [{"bufferView": 0, "componentType": 5126, "type": "VEC3", "count": 4,
                       "min": [-0.5, -0.5, 0], "max": [0.5, 0.5, 0]},
                      {"bufferView": 1, "componentType": 5123, "type": "SCALAR", "count": 6}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
        "nodes": [{"mesh": 0, "translation": [-0.8, 0, 0]},
                  {"mesh": 0, "translation": [0.8, 0, 0]}],
        "scenes": [{"nodes": [0, 1]}]}
    path = tmp_path / "twice.gltf"
    path.write_text(json.dumps(asset))
    return path


def instanced_scene(tmp_path):
    """The glTF's two squares (object 1) and a scene plane above them (object 2)."""
    return scene([{"mesh": str(square_placed_twice(tmp_path))}, plane(0, 0, 0.6, "red") | {
        "transform": {"rotate_deg": [90, 0, 0], "translate": [0, 1.1, 0]}}])


def test_a_mesh_two_nodes_place_is_one_object_and_two_instances(tmp_path):
    _, aovs = phong.render(instanced_scene(tmp_path),
                           aovs=["object_id", "instance_id", "material_id"])
    objects, instances, materials = aovs["object_id"], aovs["instance_id"], aovs["material_id"]
    assert objects.dtype == instances.dtype == materials.dtype == np.uint32
    # The left square, the right one, the plane, the background between them.
    at = [(30, 24), (30, 56), (7, 40), (30, 40)]
    assert [objects[p] for p in at] == [1, 1, 2, 0]
    assert [instances[p] for p in at] == [1, 2, 3, 0]
    assert aovs["instance_objects"] == [1, 1, 2]  # each instance's object id
    assert aovs["instance_nodes"] == ["/nodes/0", "/nodes/1", None]  # and its glTF node
    assert materials[at[0]] == materials[at[1]] != materials[at[2]]
    assert aovs["material_names"][materials[at[2]] - 1] == "red" and materials[at[3]] == 0
    # Each square is 20 x 20 pixels, the plane 12 x 12.
    assert [int((instances == k).sum()) for k in (1, 2, 3)] == [400, 400, 144]


def test_a_half_covered_edge_pixel_has_half_coverage():
    # The plane's left edge at x = -0.5 + 1/40: the middle of pixel column 30 (x from -0.5 to
    # -0.45). 4 samples (the rotated grid) put two each side of a pixel's middle.
    objects = [plane(0.5 + 1 / 40, 0, 2, "red")]
    _, aovs = phong.render(scene(objects, samples=4), aovs=["coverage", "depth"])
    coverage = aovs["coverage"]
    np.testing.assert_array_equal(coverage[10:50, 30], 0.5)
    np.testing.assert_array_equal(coverage[10:50, 31:70], 1)
    np.testing.assert_array_equal(coverage[10:50, :30], 0)
    np.testing.assert_allclose(aovs["depth"][10:50, 30], 5, atol=2e-5)  # not half of it


def test_camera_normals_are_the_normals_in_camera_axes():
    # From 45 degrees to the right of a plane facing +z: its normal leans to the image's left,
    # half towards the viewer (the camera's x right, y up, z backwards).
    _, aovs, camera = phong.render(scene([plane(0, 0, 3, "red")], eye=[5, 0, 5]),
                                   aovs=["normal", "camera_normal"], with_camera=True,
                                   camera={"convention": "opengl"})
    rotation = camera["world_from_camera"][:3, :3]
    np.testing.assert_allclose(aovs["camera_normal"], aovs["normal"] @ rotation, atol=1e-6)
    np.testing.assert_allclose(aovs["normal"][30, 40], [0, 0, 1], atol=1e-6)
    np.testing.assert_allclose(aovs["camera_normal"][30, 40], [-np.sqrt(0.5), 0, np.sqrt(0.5)],
                               atol=1e-6)
    assert not aovs["camera_normal"][0, 0].any()  # nothing drawn there


def read_uint_exr(path):
    """The one UINT channel of an EXR as OpenImageIO's oiiotool reads it, (H, W) uint32."""
    if not shutil.which("oiiotool"):
        pytest.skip("oiiotool (openimageio-tools) is needed to read EXR")
    info = subprocess.run(["oiiotool", "--info", "-v", str(path)], capture_output=True,
                          text=True, check=True).stdout
    assert "uint" in info and "id" in info, info  # the file's type, not a conversion
    dump = subprocess.run(["oiiotool", "--dumpdata", str(path)], capture_output=True, text=True,
                          check=True).stdout
    pixels = {}
    for line in dump.splitlines():
        line = line.strip()
        if line.startswith("Pixel ("):
            where, value = line[len("Pixel ("):].split("):")
            x, y = map(int, where.split(","))
            pixels[y, x] = int(value.split()[0])
    height, width = max(pixels)[0] + 1, max(x for _, x in pixels) + 1
    out = np.zeros((height, width), np.uint32)
    for (y, x), value in pixels.items():
        out[y, x] = value
    return out


def test_the_data_images_are_the_command_lines_exrs(tmp_path):
    s = instanced_scene(tmp_path)
    s["image"]["samples"] = 4
    floats = ["window_depth", "coverage", "camera_normal"]
    ids = ["object_id", "instance_id", "material_id"]
    path = write_scene(tmp_path, s)
    run_cli("render", path, "-q", "--aov", ",".join(floats + ids), "-o", tmp_path / "cli.exr")
    _, aovs = phong.render(s, aovs=floats + ids)
    for name in floats:
        image = aovs[name]
        if image.ndim == 2:
            image = np.repeat(image[..., None], 3, axis=2)
        assert_equals_exr(image, tmp_path / f"cli.{name}.exr", tmp_path)
    for name in ids:
        np.testing.assert_array_equal(read_uint_exr(tmp_path / f"cli.{name}.exr"), aovs[name])
