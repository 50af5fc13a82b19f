"""phong.shade against `phong shade --json`, point by point, under each profile and rule."""
import itertools

import numpy as np
import pytest

import phong
from conftest import cli_json, vec_arg, write_scene

MATERIALS = {
    "plastic": {"ambient": [0.2, 0.05, 0.05], "diffuse": [0.8, 0.2, 0.1],
                "specular": [0.6, 0.6, 0.6], "emissive": [0.01, 0.02, 0.03], "shininess": 32},
    "metal": {"ambient": 0.1, "diffuse": 0.3, "specular": [0.9, 0.8, 0.5], "shininess": 7.5},
}
LIGHTS = [
    {"type": "point", "position": [2, 3, 2], "ambient": [0.1, 0.1, 0.1],
     "attenuation": {"constant": 1, "linear": 0.05, "quadratic": 0.01}},
    {"type": "directional", "direction": [-1, -2, -0.5], "diffuse": [0.4, 0.5, 0.6]},
    {"type": "spot", "position": [0, 4, 0], "direction": [0, -1, 0.2], "cutoff_deg": 35,
     "exponent": 8, "ambient": [0.05, 0.05, 0.05], "specular": [1, 0.9, 0.8]},
]
# Every rule the scene file can set, each on its own over the profile.
RULES = [{}, {"specular": "phong"}, {"fresnel": "schlick"}, {"fresnel": "schlick-view"},
         {"viewer": "infinite"}, {"viewer": "local"}, {"two_sided": True},
         {"spot_on_ambient": True}, {"strict_cone_edge": True}, {"clamp": False},
         {"global_ambient": [0.3, 0.1, 0.0]}]
PROFILES = ["notes", "opengl", "mesa"]


def scene_with(rules):
    return {"camera": {"eye": [0, 1.5, 4], "target": [0, 0.3, 0]},
            "lighting": dict(rules), "materials": MATERIALS, "lights": LIGHTS}


def random_queries(n, seed):
    rng = np.random.default_rng(seed)
    points = rng.uniform(-1.5, 1.5, (n, 3)).astype(np.float32)
    normals = rng.normal(size=(n, 3)).astype(np.float32)
    eyes = rng.uniform(-4, 4, (n, 3)).astype(np.float32)
    return points, normals, eyes


def assert_close(python_value, json_value, where):
    if json_value is None:  # d of a directional light: at infinity
        assert np.isinf(python_value), where
        return
    np.testing.assert_allclose(np.asarray(python_value, dtype=np.float64),
                               np.asarray(json_value, dtype=np.float64),
                               rtol=1e-6, atol=1e-6, err_msg=where)


def compare_point(terms, i, expected, where):
    for key in ["color", "unclamped", "emissive", "global_ambient", "n", "v"]:
        assert_close(terms[key][i], expected[key], f"{where} {key}")
    assert bool(terms["normal_flipped"][i]) == expected["normal_flipped"], where
    assert terms["options"] == expected["options"], where
    assert terms["material"] == expected["material"], where
    assert len(terms["lights"]) == len(expected["lights"])
    for light, want in zip(terms["lights"], expected["lights"]):
        assert set(light) == set(want), where
        for key, value in want.items():
            if key in ("index", "type"):
                assert light[key] == value, where
            else:
                assert_close(light[key][i], value, f"{where} light {want['index']} {key}")


@pytest.mark.parametrize("profile,rules", list(itertools.product(PROFILES, RULES)))
def test_shade_equals_the_command_line_point_by_point(tmp_path, profile, rules):
    scene = scene_with(rules)
    path = write_scene(tmp_path, scene)
    points, normals, eyes = random_queries(6, seed=len(str(rules)) + len(profile))
    material = "metal" if "fresnel" in rules else "plastic"
    terms = phong.shade(scene, points, normals, eyes, material=material, profile=profile,
                        terms=True)
    colors = phong.shade(str(path), points, normals, eyes, material, profile)
    np.testing.assert_array_equal(colors, terms["color"])
    for i in range(len(points)):
        expected = cli_json("shade", path, "--point", vec_arg(points[i]),
                            "--normal", vec_arg(normals[i]), "--eye", vec_arg(eyes[i]),
                            "--material", material, "--profile", profile)
        compare_point(terms, i, expected, f"{profile} {rules} point {i}")


def test_shade_of_the_builtin_scene_equals_the_command_line():
    expected = cli_json("shade", "--point", "0.1,0.2,0.3", "--normal", "0,1,0.5",
                        "--eye", "1,2,3")
    terms = phong.shade(None, [[0.1, 0.2, 0.3]], [0.0, 1, 0.5], [1.0, 2, 3], terms=True)
    compare_point(terms, 0, expected, "built-in")


def test_one_eye_broadcasts_to_every_point():
    points, normals, eyes = random_queries(1000, seed=1)
    scene = scene_with({})
    one = phong.shade(scene, points, normals, eyes[0])
    tiled = phong.shade(scene, points, normals, np.tile(eyes[0], (len(points), 1)))
    np.testing.assert_array_equal(one, tiled)
    one_normal = phong.shade(scene, points, normals[0], eyes)
    tiled_normal = phong.shade(scene, points, np.tile(normals[0], (len(points), 1)), eyes)
    np.testing.assert_array_equal(one_normal, tiled_normal)


def test_float64_input_gives_what_its_float32_rounding_gives():
    points, normals, eyes = random_queries(500, seed=2)
    scene = scene_with({"specular": "phong"})
    from32 = phong.shade(scene, points, normals, eyes)
    from64 = phong.shade(scene, points.astype(np.float64), normals.astype(np.float64),
                         eyes.astype(np.float64))
    assert from32.dtype == np.float32 and from32.shape == (500, 3)
    np.testing.assert_array_equal(from32, from64)


def test_result_does_not_depend_on_how_the_points_are_split_among_threads():
    points, normals, eyes = random_queries(200_000, seed=3)
    scene = scene_with({"fresnel": "schlick"})
    whole = phong.shade(scene, points, normals, eyes, "metal")
    pieces = np.concatenate([phong.shade(scene, p, n, e, "metal") for p, n, e in
                             zip(np.array_split(points, 7), np.array_split(normals, 7),
                                 np.array_split(eyes, 7))])
    np.testing.assert_array_equal(whole, pieces)


def test_terms_sum_to_the_unclamped_colour():
    points, normals, eyes = random_queries(300, seed=4)
    t = phong.shade(scene_with({"clamp": False}), points, normals, eyes, terms=True)
    total = t["emissive"] + t["global_ambient"]
    for light in t["lights"]:
        total = total + light["ambient"] + light["diffuse"] + light["specular"]
    np.testing.assert_allclose(total, t["unclamped"], rtol=1e-5, atol=1e-6)
    np.testing.assert_array_equal(t["unclamped"], t["color"])


def test_non_contiguous_and_list_inputs_are_read_correctly():
    points, normals, eyes = random_queries(50, seed=5)
    scene = scene_with({})
    wide = np.zeros((50, 6), dtype=np.float64)
    wide[:, ::2] = points
    strided = phong.shade(scene, wide[:, ::2], normals, eyes)
    np.testing.assert_array_equal(strided, phong.shade(scene, points, normals, eyes))
    from_lists = phong.shade(scene, points.tolist(), normals.tolist(), eyes[0].tolist())
    np.testing.assert_array_equal(from_lists, phong.shade(scene, points, normals, eyes[0]))
