"""render's camera= (intrinsics and a pose, OpenCV or OpenGL axes) and with_camera=True."""
import numpy as np
import pytest

import phong

WIDTH, HEIGHT = 160, 120
SCENE = {"image": {"width": WIDTH, "height": HEIGHT},
         "camera": {"eye": [0.5, 1, 3], "target": [0, 0, 0], "fov_y_deg": 40},
         "lights": [{"type": "point", "position": [1, 2, 3]}],
         "objects": [{"primitive": "sphere", "radius": 0.6},
                     {"primitive": "cube", "size": 0.3, "transform": {"translate": [0.8, 0, 0]}}]}


def opencv_pose(eye, target, up=(0, 1, 0)):
    """world_from_camera with OpenCV's axes: x right, y down, z forward."""
    eye, target = np.asarray(eye, float), np.asarray(target, float)
    forward = (target - eye) / np.linalg.norm(target - eye)
    right = np.cross(forward, up)
    right /= np.linalg.norm(right)
    down = np.cross(forward, right)
    pose = np.eye(4)
    pose[:3, 0], pose[:3, 1], pose[:3, 2], pose[:3, 3] = right, down, forward, eye
    return pose


def intrinsics(fov_y_deg, width=WIDTH, height=HEIGHT):
    f = height / 2 / np.tan(np.radians(fov_y_deg) / 2)
    return np.array([[f, 0, (width - 1) / 2], [0, f, (height - 1) / 2], [0, 0, 1]])


def test_a_point_is_drawn_where_k_and_the_pose_project_it():
    point = np.array([0.45, -0.3, 0.2])
    pose = opencv_pose([0.3, 0.4, 2.5], [0, 0, 0])
    K = intrinsics(35)
    scene = dict(SCENE, objects=[{"primitive": "sphere", "radius": 0.02, "segments": 32,
                                  "transform": {"translate": point.tolist()}}])
    _, aovs = phong.render(scene, aovs=["depth"], samples=16,
                           camera={"K": K, "world_from_camera": pose, "convention": "opencv"})
    rows, cols = np.nonzero(aovs["depth"] > 0)
    assert 5 < len(rows) < 200
    x_camera = np.linalg.inv(pose) @ np.append(point, 1)
    u, v, w = K @ x_camera[:3]
    # Pixel centres are integer coordinates (OpenCV's): pixel (col, row) is centred at (col, row).
    assert abs(cols.mean() - u / w) < 0.5 and abs(rows.mean() - v / w) < 0.5, (cols.mean(), u / w,
                                                                               rows.mean(), v / w)


def test_opengl_axes_are_opencvs_with_y_and_z_negated():
    pose = opencv_pose([0.3, 0.4, 2.5], [0, 0.1, 0])
    K = intrinsics(30)
    cv = phong.render(SCENE, camera={"K": K, "world_from_camera": pose, "convention": "opencv"})
    gl = phong.render(SCENE, camera={"fx": K[0, 0], "fy": K[1, 1], "cx": K[0, 2], "cy": K[1, 2],
                                     "world_from_camera": pose @ np.diag([1, -1, -1, 1]),
                                     "convention": "opengl"})
    np.testing.assert_array_equal(cv, gl)


@pytest.mark.parametrize("convention", ["opencv", "opengl"])
def test_the_camera_returned_renders_the_same_frame(convention):
    image, camera = phong.render(SCENE, with_camera=True,
                                 camera={"convention": convention})
    assert camera["convention"] == convention and camera["projection"] == "perspective"
    assert (camera["width"], camera["height"]) == (WIDTH, HEIGHT)
    np.testing.assert_allclose(camera["K"], intrinsics(40), rtol=1e-6)
    np.testing.assert_allclose(camera["world_from_camera"][:3, 3], [0.5, 1, 3])
    forward = camera["world_from_camera"][:3, 2] * (1 if convention == "opencv" else -1)
    np.testing.assert_allclose(forward, -np.array([0.5, 1, 3]) / np.linalg.norm([0.5, 1, 3]),
                               atol=1e-6)
    again = phong.render(SCENE, camera=camera)
    # The camera read back differs from the scene's in float rounding only (its target is one
    # unit along the view, its up made orthogonal), so the view matrix and the viewer direction
    # differ in their last bits: colours by about 1e-7, and a pixel on an edge may flip.
    difference = np.max(np.abs(again - image), axis=-1)
    assert np.mean(difference > 1e-4) < 0.01, np.mean(difference > 1e-4)
    assert np.mean(difference) < 1e-4


def test_with_camera_and_aovs_return_all_three():
    image, aovs, camera = phong.render(SCENE, aovs=["depth"], with_camera=True)
    assert image.shape == (HEIGHT, WIDTH, 3) and aovs["depth"].shape == (HEIGHT, WIDTH)
    assert camera["convention"] == "opencv"


def test_cameras_the_projection_cannot_draw_are_refused():
    K = intrinsics(40)
    off = K.copy()
    off[0, 2] = 70
    with pytest.raises(phong.InputError, match=r"cx, cy: 70, 59\.5 is not the image centre"):
        phong.render(SCENE, camera={"K": off})
    skewed = K.copy()
    skewed[1, 1] *= 1.2
    with pytest.raises(phong.InputError, match="pixels are square"):
        phong.render(SCENE, camera={"K": skewed})
    with pytest.raises(phong.InputError, match="orthographic.*perspective only"):
        phong.render(SCENE, camera={"projection": "orthographic"})
    with pytest.raises(phong.InputError, match="needs its convention named"):
        phong.render(SCENE, camera={"world_from_camera": np.eye(4)})
    with pytest.raises(phong.InputError, match="not orthonormal"):
        phong.render(SCENE, camera={"world_from_camera": np.diag([2, 1, 1, 1]),
                                    "convention": "opencv"})
    with pytest.raises(phong.InputError, match=r'unknown key "focal"'):
        phong.render(SCENE, camera={"focal": 100})
    with pytest.raises(ValueError, match=r"camera\['K'\]: expected shape \(3, 3\)"):
        phong.render(SCENE, camera={"K": np.eye(4)})
    with pytest.raises(phong.InputError, match="width 320 is not the image's"):
        phong.render(SCENE, camera={"width": 320})
