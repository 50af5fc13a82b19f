"""phong in other processes, as data-set tools run it: arrays and functions that went through
pickle (multiprocessing, concurrent.futures, Dask), and errors coming back from a worker."""
import pickle
from concurrent.futures import ProcessPoolExecutor

import numpy as np
import pytest

import phong

SCENE = {"camera": {"eye": [0, 1, 3], "target": [0, 0, 0]},
         "image": {"width": 32, "height": 24},
         "lights": [{"type": "point", "position": [1, 2, 2]}],
         "materials": {"m": {"diffuse": [0.8, 0.3, 0.2], "specular": 0.5, "shininess": 20}},
         "objects": [{"primitive": "sphere", "radius": 0.8, "material": "m"}]}


def scene_turned(angle):
    scene = dict(SCENE)
    scene["objects"] = [dict(SCENE["objects"][0], transform={"rotate_deg": [0, angle, 0]}),
                        {"primitive": "cube", "size": 0.4, "material": "m",
                         "transform": {"translate": [1.0, 0, 0], "rotate_deg": [0, angle, 0]}}]
    return scene


def through_pickle(value):
    return pickle.loads(pickle.dumps(value))


def test_pickled_arrays_are_read_as_the_arrays_they_were():
    points = np.random.default_rng(1).uniform(-1, 1, (50, 3))
    for dtype in (np.float64, np.float32):
        a = points.astype(dtype)
        b = through_pickle(a)
        assert b.dtype == a.dtype and b.dtype is not np.dtype(dtype)  # what used to be refused
        expected = phong.shade(None, a, [0, 1, 0], [0, 2, 4])
        np.testing.assert_array_equal(phong.shade(None, b, through_pickle(np.array([0., 1, 0])),
                                                  through_pickle(np.array([0., 2, 4]))), expected)


def test_pickled_mesh_arrays_render_like_the_originals():
    mesh = {"positions": np.array([[-1, -1, 0], [1, -1, 0], [0, 1, 0]], dtype=np.float64),
            "indices": np.array([[0, 1, 2]], dtype=np.uint32)}
    scene = dict(SCENE, objects=[{"mesh": mesh, "material": "m"}])
    np.testing.assert_array_equal(phong.render(through_pickle(scene)), phong.render(scene))


def test_module_functions_pickle_by_name():
    for name in ("shade", "render", "explain", "load_mesh", "lerp", "inverse_lerp",
                 "barycentric"):
        function = getattr(phong, name)
        assert through_pickle(function) is function, name
        assert function.__doc__ and function.__doc__.startswith(name + "("), name


def test_a_process_pool_renders_and_shades_what_this_process_does():
    scenes = [scene_turned(a) for a in (0, 30, 60)]
    points = np.random.default_rng(2).uniform(-1, 1, (3, 100, 3))
    with ProcessPoolExecutor(max_workers=2) as pool:
        images = list(pool.map(phong.render, scenes))
        colors = list(pool.map(phong.shade, [None] * 3, points, [[0, 1, 0]] * 3,
                               [[0, 2, 4]] * 3))
    for scene, image in zip(scenes, images):
        np.testing.assert_array_equal(image, phong.render(scene))
    assert not np.array_equal(images[0], images[1])
    for p, c in zip(points, colors):
        np.testing.assert_array_equal(c, phong.shade(None, p, [0, 1, 0], [0, 2, 4]))


def test_an_error_in_a_worker_comes_back_as_input_error():
    bad = dict(SCENE, lights=[{"type": "spot", "position": [0, 1, 0], "direction": [0, -1, 0],
                               "cutoff_deg": 135}])
    with ProcessPoolExecutor(max_workers=1) as pool:
        with pytest.raises(phong.InputError, match="cutoff_deg"):
            pool.submit(phong.render, bad).result()


def test_a_dask_local_cluster_maps_render_over_scene_dicts():
    distributed = pytest.importorskip("distributed")
    scenes = [scene_turned(a) for a in (0, 45, 90, 135)]
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster, \
            distributed.Client(cluster) as client:
        images = client.gather(client.map(phong.render, scenes, threads=1))
        # Arrays scattered to the workers arrive there through pickle.
        points = client.scatter(np.random.default_rng(3).uniform(-1, 1, (200, 3)))
        colors = client.submit(phong.shade, None, points, [0, 1, 0], [0, 2, 4]).result()
        local_points = client.gather(points)
    for scene, image in zip(scenes, images):
        np.testing.assert_array_equal(image, phong.render(scene))
    np.testing.assert_array_equal(colors, phong.shade(None, local_points, [0, 1, 0], [0, 2, 4]))
