"""Bad input: phong.InputError with the command line's message; shape and dtype errors that
name the argument."""
import json

import numpy as np
import pytest

import phong
from conftest import SOURCE_DIR, run_cli, write_scene

POINTS = np.zeros((4, 3), np.float32)
NORMALS = np.tile(np.float32([0, 1, 0]), (4, 1))
EYE = np.float32([0, 2, 4])


def cli_message(*args):
    result = run_cli(*args, check=False)
    assert result.returncode == 2, result.stderr
    line = result.stderr.strip().splitlines()[-1]
    assert line.startswith("phong: ")
    return line[len("phong: "):]


def test_input_error_is_a_value_error():
    assert issubclass(phong.InputError, ValueError)


def test_a_bad_scene_file_raises_the_command_lines_message():
    bad = SOURCE_DIR / "tests" / "scenes_bad" / "cutoff_135.json"
    expected = cli_message("shade", bad)
    with pytest.raises(phong.InputError) as e:
        phong.shade(str(bad), POINTS, NORMALS, EYE)
    assert str(e.value) == expected
    assert "/lights/0/cutoff_deg" in expected


def test_a_bad_scene_dict_names_the_json_pointer():
    with pytest.raises(phong.InputError, match=r"^scene /lights/0/cutoff_deg: 135 is outside"):
        phong.render({"lights": [{"type": "spot", "cutoff_deg": 135}]})
    with pytest.raises(phong.InputError, match=r"^scene /objects/1: needs exactly one of"):
        phong.render({"objects": [{"primitive": "cube"}, {"material": "x"}]})
    with pytest.raises(phong.InputError, match=r"/materials/red/shininess"):
        phong.render({"materials": {"red": {"shininess": -1}}})


def test_the_same_message_for_a_dict_as_for_its_file(tmp_path):
    scene = {"camera": {"eye": [0, 0, 0], "target": [0, 0, 0]}}
    path = write_scene(tmp_path, scene, "same.json")
    expected = cli_message("render", path, "-o", tmp_path / "x.png")
    with pytest.raises(phong.InputError) as e:
        phong.render(scene)
    assert str(e.value) == expected.replace(str(path), "scene", 1)


def test_a_missing_file_and_a_bad_model_file(tmp_path):
    with pytest.raises(phong.InputError, match="no_such_scene.json"):
        phong.render("no_such_scene.json")
    bad = tmp_path / "bad.obj"
    bad.write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n")
    with pytest.raises(phong.InputError, match=r"bad.obj:4:"):
        phong.load_mesh(bad)


def test_unknown_material_profile_shading_and_aov():
    with pytest.raises(phong.InputError, match=r'^material: no material named "unobtainium"'):
        phong.shade(None, POINTS, NORMALS, EYE, material="unobtainium")
    with pytest.raises(phong.InputError, match=r'^profile: "directx" is not one of'):
        phong.shade(None, POINTS, NORMALS, EYE, profile="directx")
    with pytest.raises(phong.InputError, match=r'^shading: "toon"'):
        phong.render(None, 8, 8, shading="toon")
    with pytest.raises(phong.InputError, match=r'^aovs: "roughness" is not one of'):
        phong.render(None, 8, 8, aovs=["roughness"])
    with pytest.raises(phong.InputError, match=r"^x: 8 is not a pixel in \[0, 7\]"):
        phong.explain(None, 8, 0, width=8, height=8)


@pytest.mark.parametrize("flags,kwargs", [
    (["--size", "0x10"], {"width": 0, "height": 10}),
    (["--size", "10x65537"], {"width": 10, "height": 65537}),
    (["--size", "99999999999x10"], {"width": 99999999999, "height": 10}),
    (["--size", "10000x10000"], {"width": 10000, "height": 10000}),
    (["--samples", "0"], {"samples": 0}),
    (["--samples", "65"], {"samples": 65}),
    (["--shading", "toon"], {"shading": "toon"}),
])
def test_size_samples_and_shading_give_the_command_lines_message(flags, kwargs, tmp_path):
    # One check in the library for the three front ends (the page's test says the same).
    expected = cli_message("render", "-o", tmp_path / "x.png", *flags)
    with pytest.raises(phong.InputError) as e:
        phong.render(None, **kwargs)
    assert str(e.value) == expected
    with pytest.raises(phong.InputError) as e:
        phong.explain(None, 0, 0, **kwargs)
    assert str(e.value) == expected
    if "width" in kwargs and kwargs["width"] == 0:
        assert expected == "width: 0 is outside [1, 65536]"


@pytest.mark.parametrize("argument,bad,error,message", [
    ("points", np.zeros((4, 2)), ValueError,
     r"^points: expected shape \(3,\), \(N, 3\) or \(\.\.\., 3\), got \(4, 2\)"),
    ("points", np.float64(1.0), ValueError, r"^points: expected shape .*, got \(\)"),
    ("points", np.zeros((4, 3), bool), TypeError,
     r"^points: expected a float or integer array, got dtype bool"),
    ("normals", np.zeros((5, 3)), ValueError,
     r"^normals: shape \(5, 3\) does not broadcast with points \(4, 3\)"),
    ("normals", np.zeros((4, 3), complex), TypeError, r"^normals: .*got dtype complex128"),
    ("eye", np.zeros((2, 2, 3)), ValueError,
     r"^eye: shape \(2, 2, 3\) does not broadcast with points, normals \(4, 3\)"),
    ("eye", np.float32([0, np.nan, 1]), ValueError, r"^eye: is not finite"),
    ("points", "not numbers", TypeError, r"^points:"),
])
def test_shape_and_dtype_errors_name_the_argument(argument, bad, error, message):
    args = {"points": POINTS, "normals": NORMALS, "eye": EYE}
    args[argument] = bad
    with pytest.raises(error, match=message):
        phong.shade(None, **args)


def test_a_non_finite_point_names_its_row():
    points = POINTS.copy()
    points[2, 1] = np.inf
    with pytest.raises(ValueError, match=r"^points\[2\]: is not finite"):
        phong.shade(None, points, NORMALS, EYE)


def test_bad_mesh_arrays():
    positions = np.zeros((3, 3), np.float32)
    with pytest.raises(phong.InputError, match=r"^scene /objects/0/mesh \(arrays\): triangle 0: "
                                               r"index 3 out of range"):
        phong.render({"objects": [{"mesh": {"positions": positions, "indices": [[0, 1, 3]]}}]})
    with pytest.raises(ValueError, match=r"\['indices'\]\[0\]: index -1"):
        phong.render({"objects": [{"mesh": {"positions": positions, "indices": [[0, 1, -1]]}}]})
    with pytest.raises(ValueError, match=r"\['normals'\]: has 2 rows but positions has 3"):
        phong.render({"objects": [{"mesh": {"positions": positions, "indices": [[0, 1, 2]],
                                            "normals": np.zeros((2, 3))}}]})
    with pytest.raises(ValueError, match=r"needs \"positions\""):
        phong.render({"objects": [{"mesh": {"positions": positions}}]})
    with pytest.raises(TypeError, match=r"^scene:"):
        phong.render(42)


def test_scene_warnings_become_python_warnings():
    with pytest.warns(UserWarning, match="unknown key"):
        phong.render({"image": {"width": 8, "height": 8, "colour": 1}})
