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
    with pytest.raises(phong.InputError, match="is not perspective or orthographic"):
        phong.render(SCENE, camera={"projection": "fisheye"})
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


def orthographic_sphere(distance, projection="orthographic"):
    """A sphere of radius 0.5 seen from `distance` along +z by a camera 2 units tall."""
    return {"image": {"width": 120, "height": 100, "samples": 1},
            "camera": {"eye": [0, 0, distance], "target": [0, 0, 0], "projection": projection,
                       "ortho_height": 2, "fov_y_deg": 30, "near": 0.1,
                       "far": distance + 5},
            "lights": [{"type": "directional", "direction": [0, 0, -1]}],
            "objects": [{"primitive": "sphere", "radius": 0.5, "segments": 256}]}


def silhouette_radius(scene):
    """The radius in pixels of a circle with the area the sphere covers (pixel centres counted:
    an edge pixel is in as often as out)."""
    _, aovs = phong.render(scene, aovs=["depth"])
    covered = aovs["depth"] > 0
    return np.sqrt(covered.sum() / np.pi)


def test_an_orthographic_spheres_silhouette_keeps_its_radius_at_any_distance():
    # 100 pixels for 2 units: a radius of 0.5 is 25 pixels, the same 2 or 40 units away. (Whole
    # pixels counted: the circle's area is known to about its perimeter, 157 pixels, times the
    # mean half-pixel error, so to a fraction of a pixel in the radius.)
    radii = [silhouette_radius(orthographic_sphere(d)) for d in (2, 6, 40)]
    np.testing.assert_allclose(radii, 25, atol=0.25)
    assert max(radii) - min(radii) < 0.05, radii
    # A perspective camera shrinks it with distance: what the test would see if the projection
    # were not applied.
    near, far = (silhouette_radius(orthographic_sphere(d, "perspective")) for d in (2, 6))
    assert near > 2 * far


def test_an_orthographic_depth_is_the_distance_along_the_view_axis():
    scene = orthographic_sphere(6)
    _, aovs = phong.render(dict(scene, image={"width": 120, "height": 100}), aovs=["depth"])
    # The sphere's nearest point is 5.5 from the eye, at the image centre.
    assert abs(aovs["depth"][49:51, 59:61].min() - 5.5) < 1e-3
    x = (np.arange(120) - 59.5) / 50
    y = (np.arange(100) - 49.5) / 50
    r2 = x[None, :] ** 2 + y[:, None] ** 2
    inside = r2 < 0.2  # well inside the silhouette: the tessellation is within 1e-4 of it
    expected = 6 - np.sqrt(0.25 - r2[inside])
    np.testing.assert_allclose(aovs["depth"][inside], expected, atol=2e-3)


def test_the_orthographic_probe_equals_the_render():
    scene = orthographic_sphere(3)
    scene["lighting"] = {"clamp": True}
    scene["lights"] = [{"type": "point", "position": [1, 2, 3]}]
    image = phong.render(scene)
    for x, y in [(60, 50), (45, 38), (70, 64), (84, 50), (5, 5)]:
        explained = phong.explain(scene, x, y)
        if not explained["covered"]:
            assert (x, y) == (5, 5)
            continue
        np.testing.assert_array_equal(np.float32(explained["pixel_color"]), image[y, x])


def test_an_orthographic_camera_goes_in_and_comes_back():
    scene = orthographic_sphere(6)
    image, camera = phong.render(scene, with_camera=True)
    assert camera["projection"] == "orthographic" and camera["ortho_height"] == 2
    assert camera["fx"] == camera["fy"] == 50  # pixels per world unit: 100 / 2
    # The affine K maps a camera-space point without dividing by its depth.
    pose = camera["world_from_camera"]
    point = np.linalg.inv(pose) @ np.array([0.5, 0.25, 0, 1])
    u, v, _ = camera["K"] @ np.append(point[:2], 1)
    assert (u, v) == (59.5 + 25, 49.5 - 12.5)
    again = phong.render(orthographic_sphere(6, "perspective"), camera=camera)
    difference = np.max(np.abs(again - image), axis=-1)
    assert np.mean(difference > 1e-4) < 0.01
    # ortho_height and K both make one; they must agree.
    wide = phong.render(scene, camera={"projection": "orthographic", "ortho_height": 4})
    assert (wide.max(axis=-1) > 0.2).sum() < (image.max(axis=-1) > 0.2).sum() / 3
    with pytest.raises(phong.InputError, match="needs its extent"):
        phong.render(SCENE, camera={"projection": "orthographic"})
    with pytest.raises(phong.InputError, match="ortho_height 3.* and fy disagree"):
        phong.render(scene, camera={"ortho_height": 3, "K": camera["K"]})
    with pytest.raises(phong.InputError, match="ortho_height is for"):
        phong.render(SCENE, camera={"ortho_height": 3})
