"""phong.render of a model path, as `phong render bunny.obj` draws it: the same framing, rig,
view and up, and set= as --set; all compared with the command line's EXR."""
import numpy as np
import pytest

import phong
from conftest import run_cli
from test_render import BUNNY, assert_equals_exr

# A Z-up wedge: its tip is at +z, so "up" decides which way it points in the image.
WEDGE_OBJ = """v -1 -1 0
v 1 -1 0
v 1 1 0
v -1 1 0
v 0 0 2
f 1 2 5
f 2 3 5
f 3 4 5
f 4 1 5
f 4 3 2 1
"""


@pytest.fixture
def wedge(tmp_path):
    path = tmp_path / "wedge.obj"
    path.write_text(WEDGE_OBJ)
    return path


def cli_exr(tmp_path, *args):
    out = tmp_path / "cli.exr"
    run_cli("render", *args, "-q", "-o", out)
    return out


def test_a_model_path_renders_as_the_command_line_renders_it(tmp_path):
    image = phong.render(BUNNY, width=96, height=72)
    assert image.shape == (72, 96, 3)
    assert image.std() > 0.01  # the bunny, not the background alone
    assert_equals_exr(image, cli_exr(tmp_path, BUNNY, "--size", "96x72"), tmp_path)


def test_the_bare_model_dict_is_the_model(tmp_path):
    scene = {"objects": [{"mesh": BUNNY}]}
    np.testing.assert_array_equal(phong.render(scene, width=80, height=60),
                                  phong.render(BUNNY, width=80, height=60))


@pytest.mark.parametrize("view", ["front", "top", "iso"])
def test_view_frames_the_model_as_the_command_line_does(tmp_path, view):
    image = phong.render(BUNNY, width=64, height=48, view=view)
    assert_equals_exr(image, cli_exr(tmp_path, BUNNY, "--size", "64x48", "--view", view),
                      tmp_path)
    assert not np.array_equal(image, phong.render(BUNNY, width=64, height=48))


def test_up_turns_the_model_as_the_command_line_does(tmp_path, wedge):
    image = phong.render(wedge, width=64, height=64, view="front", up="+Z")
    assert_equals_exr(image, cli_exr(tmp_path, wedge, "--size", "64x64", "--view", "front",
                                     "--up", "+Z"), tmp_path)
    assert not np.array_equal(image, phong.render(wedge, width=64, height=64, view="front"))


def test_set_edits_the_made_scene_as_dash_dash_set_does(tmp_path):
    edits = {"/materials/model/shininess": 64, "/materials/model/diffuse": [0.9, 0.2, 0.1],
             "/image/background": np.array([0.2, 0.3, 0.4])}
    image = phong.render(BUNNY, width=64, height=48, set=edits)
    assert_equals_exr(image, cli_exr(tmp_path, BUNNY, "--size", "64x48",
                                     "--set", "/materials/model/shininess=64",
                                     "--set", "/materials/model/diffuse=[0.9,0.2,0.1]",
                                     "--set", "/image/background=[0.2,0.3,0.4]"), tmp_path)
    np.testing.assert_allclose(image[0, 0], [0.2, 0.3, 0.4], rtol=1e-6)


def test_set_edits_a_scene_dict_and_the_built_in_scene():
    scene = {"image": {"width": 32, "height": 32}, "camera": {"eye": [0, 0, 4]},
             "lights": [{"type": "point", "position": [0, 0, 4]}],
             "objects": [{"primitive": "sphere"}]}
    plain = phong.render(scene)
    edited = phong.render(scene, set={"/lights/0/diffuse": [0, 0, 0],
                                      "/lights/0/specular": [0, 0, 0]})
    assert edited[16, 16].sum() < plain[16, 16].sum()
    assert phong.render(set={"/image/width": 40, "/image/height": 30}).shape == (30, 40, 3)


def test_explain_takes_the_same_model_arguments():
    probe = phong.explain(BUNNY, 32, 24, width=64, height=48, view="front")
    assert probe["covered"]


def test_bad_model_arguments_name_the_argument(wedge):
    with pytest.raises(phong.InputError, match=r'view: "sideways" is not one of three-quarter'):
        phong.render(wedge, view="sideways")
    with pytest.raises(phong.InputError, match=r'up: "W" is not one of'):
        phong.render(wedge, up="W")
    with pytest.raises(phong.InputError, match="view: frames a model"):
        phong.render(None, view="front")
    with pytest.raises(phong.InputError, match="set"):
        phong.render(wedge, set={"/materials/model/shininess": "shiny"})
    with pytest.raises(phong.InputError, match="set"):
        phong.render(wedge, set={"no-slash": 1})
    with pytest.raises(TypeError, match="set: expected a dict"):
        phong.render(wedge, set=["/image/width=4"])
    with pytest.raises(phong.InputError, match="missing.obj"):
        phong.render("missing.obj")


def test_confine_refuses_a_model_that_names_a_file_outside_the_folder(tmp_path):
    (tmp_path / "upload").mkdir()
    (tmp_path / "red.mtl").write_text("newmtl red\nKd 1 0 0\n")
    model = tmp_path / "upload" / "m.obj"
    model.write_text("mtllib ..\\red.mtl\n" + WEDGE_OBJ.replace("f 1 2 5", "usemtl red\nf 1 2 5"))
    # Without confine the sibling folder's library is read, as Blender and three.js read it.
    assert phong.load_mesh(model, None)["positions"].shape == (5, 3)
    image = phong.render(model, width=32, height=24, up="+Z")
    assert image.shape == (24, 32, 3)
    refused = r'material library "\.\.\\red\.mtl" resolves to .*red\.mtl", outside the confined folder'
    with pytest.raises(phong.InputError, match=refused):
        phong.render(model, width=32, height=24, confine=tmp_path / "upload")
    with pytest.raises(phong.InputError, match=refused):
        phong.explain(model, 1, 1, width=32, height=24, confine=tmp_path / "upload")
    with pytest.raises(phong.InputError, match=refused):
        phong.load_mesh(model, confine=tmp_path / "upload")
    assert phong.load_mesh(model, None, confine=tmp_path)["positions"].shape == (5, 3)
    # A scene's paths are held to the folder too: the built-in scene names none.
    assert phong.render(None, width=16, height=9, confine=tmp_path).shape == (9, 16, 3)
    (tmp_path / "outside.obj").write_text(WEDGE_OBJ)
    scene = {"objects": [{"mesh": str(tmp_path / "outside.obj")}]}
    assert phong.render(scene, width=16, height=9, confine=tmp_path).shape == (9, 16, 3)
    with pytest.raises(phong.InputError, match=r'outside\.obj", outside the confined folder'):
        phong.render(scene, width=16, height=9, confine=tmp_path / "upload")
    with pytest.raises(phong.InputError, match="is not a folder"):
        phong.render(model, confine=tmp_path / "red.mtl")


GLTF2 = "/usr/share/assimp/models/glTF2"


@pytest.mark.parametrize("model", ["BoxTextured-glTF-Binary/BoxTextured.glb",
                                   "cameras/Cameras.gltf"])
def test_a_gltf_asset_renders_as_the_command_line_renders_it(tmp_path, model):
    path = f"{GLTF2}/{model}"
    image = phong.render(path, width=64, height=48)
    assert image.std() > 0.01
    assert_equals_exr(image, cli_exr(tmp_path, path, "--size", "64x48"), tmp_path)


def test_load_mesh_reads_a_glb_with_its_texture_coordinates():
    mesh = phong.load_mesh(f"{GLTF2}/BoxTextured-glTF-Binary/BoxTextured.glb")
    assert mesh["positions"].shape == (24, 3)
    assert mesh["indices"].shape == (12, 3)
    assert mesh["uvs"].shape == (24, 2)
    # glTF's v runs down the picture; phong's t up: t = 1 - v stays within [0, 1] here.
    assert mesh["uvs"][:, 1].min() >= 0 and mesh["uvs"][:, 1].max() <= 1
