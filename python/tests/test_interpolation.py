"""The interpolation toolkit over arrays: the notes' worked examples, the command line's
answers, broadcasting and the degenerate cases."""
import numpy as np
import pytest

import phong
from conftest import cli_json


def test_the_notes_worked_examples():
    r = phong.inverse_lerp([1, 0], [4, 1], [2, 1 / 3])
    assert r.alpha == pytest.approx(1 / 3, abs=1e-15)
    r = phong.inverse_lerp([1, 0], [4, 1], [0, 0])
    assert r.alpha == pytest.approx(-0.3, abs=1e-15)
    np.testing.assert_allclose(r.closest, [0.1, -0.3], atol=1e-15)
    assert r.degenerate == ""


@pytest.mark.parametrize("x1,x2,u", [("1,0", "4,1", "0,0"), ("1,0", "4,1", "2,0.3333333"),
                                     ("0,0,0", "1,2,3", "5,-1,2"), ("2", "2", "7"),
                                     ("1,2,3,4", "4,3,2,1", "0,0,0,0")])
def test_inverse_lerp_equals_the_command_line(x1, x2, u):
    expected = cli_json("inverse-lerp", x1, x2, u)
    vec = lambda s: [float(v) for v in s.split(",")]
    r = phong.inverse_lerp(vec(x1), vec(x2), vec(u))
    assert r.alpha == pytest.approx(expected["alpha"], rel=1e-6, abs=1e-7)
    np.testing.assert_allclose(r.closest, expected["closest"], rtol=1e-6, atol=1e-7)
    assert r.distance == pytest.approx(expected["distance"], rel=1e-6, abs=1e-7)
    assert str(r.degenerate) == expected.get("degenerate", "")


def test_lerp_and_barycentric_equal_the_command_line():
    expected = cli_json("lerp", "1,0", "4,1", "2")
    np.testing.assert_allclose(phong.lerp([1, 0], [4, 1], 2), expected["point"], rtol=1e-6)
    expected = cli_json("barycentric", "0,0", "4,0", "0,3", "1,1")
    r = phong.barycentric([0, 0], [4, 0], [0, 3], [1, 1])
    np.testing.assert_allclose(r.coords, expected["coords"], rtol=1e-6)
    assert bool(r.inside) == expected["inside"]
    np.testing.assert_allclose(r.point, expected["point"], rtol=1e-6, atol=1e-7)


def test_lerp_is_exact_at_both_ends_and_extrapolates():
    x1 = np.array([0.1, 0.7, 1e-8])
    x2 = np.array([0.3, -2.5, 3.0])
    assert (phong.lerp(x1, x2, 0) == x1).all()
    assert (phong.lerp(x1, x2, 1) == x2).all()
    np.testing.assert_allclose(phong.lerp(x1, x2, 2), 2 * x2 - x1)


def test_arguments_broadcast_like_numpy():
    rng = np.random.default_rng(0)
    x1 = rng.normal(size=(5, 1, 3))
    x2 = rng.normal(size=(4, 3))
    alpha = rng.normal(size=(5, 4))
    out = phong.lerp(x1, x2, alpha)
    assert out.shape == (5, 4, 3)
    np.testing.assert_allclose(out, (1 - alpha[..., None]) * x1 + alpha[..., None] * x2,
                               rtol=1e-12, atol=1e-12)
    u = rng.normal(size=(7, 2))
    r = phong.inverse_lerp([0, 0], [2, 0], u)
    assert r.alpha.shape == (7,) and r.closest.shape == (7, 2)
    np.testing.assert_allclose(r.alpha, u[:, 0] / 2)
    np.testing.assert_allclose(r.distance, np.abs(u[:, 1]))
    assert np.ndim(phong.lerp(1.0, 3.0, 0.25)) == 1  # a number is a 1-component vector


def test_degenerate_input_follows_the_cpp_rules():
    r = phong.inverse_lerp([[1, 1], [0, 0]], [[1, 1], [1, 0]], [[5, 5], [0.5, 2]])
    assert list(r.alpha) == [0, 0.5]
    np.testing.assert_array_equal(r.closest[0], [1, 1])
    assert r.degenerate[0] == "zero-length segment (x1 == x2)" and r.degenerate[1] == ""
    line = phong.barycentric([0, 0], [1, 1], [2, 2], [1, 0])
    assert "collinear" in str(line.degenerate)
    np.testing.assert_allclose(line.coords.sum(), 1)
    point = phong.barycentric([1, 1], [1, 1], [1, 1], [3, 0])
    np.testing.assert_array_equal(point.coords, [1, 0, 0])
    assert "coincide" in str(point.degenerate)


def test_barycentric_in_3d_projects_onto_the_plane():
    r = phong.barycentric([0, 0, 0], [1, 0, 0], [0, 1, 0], [[0.25, 0.25, 5], [2, 2, -1]])
    np.testing.assert_allclose(r.coords, [[0.5, 0.25, 0.25], [-3, 2, 2]], atol=1e-12)
    np.testing.assert_allclose(r.point, [[0.25, 0.25, 0], [2, 2, 0]], atol=1e-12)
    assert list(r.inside) == [True, False]


def test_mismatched_dimensions_are_the_librarys_message():
    with pytest.raises(ValueError, match="x2 has 3 components but x1 has 2"):
        phong.lerp([0, 0], [1, 1, 1], 0.5)
    with pytest.raises(ValueError, match="expected 2 to 3"):
        phong.barycentric([0], [1], [2], [3])
    with pytest.raises(ValueError, match="broadcast"):
        phong.lerp(np.zeros((3, 2)), np.zeros((4, 2)), 0.5)
