"""phong.shade as numpy users call it: broadcasting shapes, integer arrays, per-point materials,
NaN rows named or propagated, Ctrl-C during a long call, and the GIL released through a large one."""
import _thread
import os
import threading
import time

import numpy as np
import pytest

import phong

SCENE = {"camera": {"eye": [0, 1.5, 4], "target": [0, 0.3, 0]},
         "lighting": {"profile": "opengl"},
         "materials": {"base": {"diffuse": [0.8, 0.2, 0.1], "specular": [0.6, 0.6, 0.6],
                                "shininess": 32}},
         "lights": [{"type": "point", "position": [2, 3, 2]},
                    {"type": "spot", "position": [0, 4, 0], "direction": [0, -1, 0.2],
                     "cutoff_deg": 35, "exponent": 6.5},
                    {"type": "directional", "direction": [-1, -2, -0.5]}]}
EYE = [0, 2, 4]


def queries(n, seed=0):
    rng = np.random.default_rng(seed)
    return rng.uniform(-1.5, 1.5, (n, 3)), rng.normal(size=(n, 3))


def test_one_point_gives_one_colour():
    points, normals = queries(1)
    one = phong.shade(SCENE, points[0], normals[0], EYE)
    assert one.shape == (3,) and one.dtype == np.float32
    np.testing.assert_array_equal(one, phong.shade(SCENE, points, normals, EYE)[0])


def test_rows_of_one_broadcast_against_rows_of_n():
    points, normals = queries(40)
    got = phong.shade(SCENE, points[:1], normals, [EYE])
    np.testing.assert_array_equal(got, phong.shade(SCENE, np.tile(points[:1], (40, 1)), normals,
                                                   np.tile(EYE, (40, 1))))


def test_an_image_of_points_gives_an_image_of_colours():
    points, normals = queries(6 * 5)
    image = phong.shade(SCENE, points.reshape(6, 5, 3), normals.reshape(6, 5, 3), EYE)
    assert image.shape == (6, 5, 3)
    np.testing.assert_array_equal(image.reshape(-1, 3), phong.shade(SCENE, points, normals, EYE))
    # A column of normals broadcast along the rows (not one stride: read from a copy).
    column = normals.reshape(6, 5, 3)[:, :1]
    np.testing.assert_array_equal(
        phong.shade(SCENE, points.reshape(6, 5, 3), column, EYE),
        phong.shade(SCENE, points.reshape(6, 5, 3), np.repeat(column, 5, axis=1), EYE))


@pytest.mark.parametrize("dtype", [np.int8, np.int32, np.int64, np.uint16, np.float16])
def test_integer_and_other_dtypes_give_what_their_values_give(dtype):
    rng = np.random.default_rng(4)
    low = 0 if np.dtype(dtype).kind == "u" else -3
    points = rng.integers(low, 4, (50, 3))
    normals = rng.integers(low, 3, (50, 3))
    np.testing.assert_array_equal(
        phong.shade(SCENE, points.astype(dtype), normals.astype(dtype), np.array(EYE, dtype)),
        phong.shade(SCENE, points.astype(np.float32), normals.astype(np.float32), EYE))


def test_byte_swapped_and_strided_arrays_are_read_as_their_values():
    points, normals = queries(30)
    expected = phong.shade(SCENE, points, normals, EYE)
    np.testing.assert_array_equal(phong.shade(SCENE, points.astype(">f8"), normals, EYE), expected)
    wide = np.zeros((30, 6))
    wide[:, ::2] = points
    np.testing.assert_array_equal(phong.shade(SCENE, wide[:, ::2], normals, EYE), expected)
    np.testing.assert_array_equal(
        phong.shade(SCENE, points[::-1], normals[::-1], EYE), expected[::-1])


@pytest.mark.parametrize("terms", [False, True])
def test_per_point_materials_equal_the_scenes_materials_point_by_point(terms):
    variants = [([0.9, 0.1, 0.1], [1, 1, 1], 40.5), ([0.1, 0.7, 0.2], [0.3, 0.3, 0.3], 8),
                ([0.5, 0.5, 0.5], [0.9, 0.8, 0.2], 0)]
    points, normals = queries(3000, seed=5)
    which = np.random.default_rng(6).integers(0, 3, 3000)
    diffuse = np.array([variants[k][0] for k in which])
    specular = np.array([variants[k][1] for k in which])
    shininess = np.array([variants[k][2] for k in which])
    got = phong.shade(SCENE, points, normals, EYE, diffuse=diffuse, specular=specular,
                      shininess=shininess, terms=terms)
    for k, (d, s, f) in enumerate(variants):
        scene = dict(SCENE, materials={"v": {"diffuse": d, "specular": s, "shininess": f}})
        rows = which == k
        expected = phong.shade(scene, points[rows], normals[rows], EYE, terms=terms)
        if terms:
            np.testing.assert_array_equal(got["color"][rows], expected["color"])
            np.testing.assert_array_equal(got["lights"][1]["specular"][rows],
                                          expected["lights"][1]["specular"])
        else:
            np.testing.assert_array_equal(got[rows], expected)


def test_one_material_value_for_every_point_replaces_the_materials():
    points, normals = queries(100)
    scene = dict(SCENE, materials={"v": {"diffuse": [0.2, 0.3, 0.4], "specular": [0.6, 0.6, 0.6],
                                         "shininess": 12.25}})
    np.testing.assert_array_equal(
        phong.shade(SCENE, points, normals, EYE, diffuse=[0.2, 0.3, 0.4], shininess=12.25),
        phong.shade(scene, points, normals, EYE))


def test_the_first_bad_row_is_named_with_its_own_index():
    points, normals = queries(20)
    points[7, 0] = np.nan
    normals[3, 2] = np.inf
    with pytest.raises(ValueError, match=r"^normals\[3\]: is not finite"):
        phong.shade(SCENE, points, normals, EYE)
    image = points.reshape(4, 5, 3).copy()
    with pytest.raises(ValueError, match=r"^points\[1, 2\]: is not finite"):
        phong.shade(SCENE, image, np.ones((4, 5, 3)), EYE)
    with pytest.raises(ValueError, match=r"^shininess\[2\]: -1 is outside \[0, 10000\]"):
        phong.shade(SCENE, queries(5)[0], [0, 1, 0], EYE, shininess=[1, 2, -1, 3, 4])
    with pytest.raises(ValueError, match=r"^diffuse: is not finite"):
        phong.shade(SCENE, queries(5)[0], [0, 1, 0], EYE, diffuse=[0, np.nan, 0])


def test_the_first_bad_row_of_a_threaded_call_is_the_first_in_the_array():
    points, normals = queries(100_000, seed=8)
    points[90_000, 1] = np.nan
    points[70_000, 2] = np.nan
    for threads in (1, 2):
        with pytest.raises(ValueError, match=r"^points\[70000\]: is not finite"):
            phong.shade(SCENE, points, normals, EYE, threads=threads)


@pytest.mark.parametrize("terms", [False, True])
def test_nan_policy_propagate_gives_nan_rows_and_the_others_as_they_are(terms):
    points, normals = queries(50)
    clean = phong.shade(SCENE, points, normals, EYE, terms=terms)
    points[[4, 20], 1] = np.nan
    normals[31, 0] = -np.inf
    got = phong.shade(SCENE, points, normals, EYE, terms=terms, nan_policy="propagate")
    bad = np.zeros(50, bool)
    bad[[4, 20, 31]] = True
    colors, expected = (got["color"], clean["color"]) if terms else (got, clean)
    assert np.isnan(colors[bad]).all()
    np.testing.assert_array_equal(colors[~bad], expected[~bad])
    if terms:
        assert np.isnan(got["lights"][0]["d"][bad]).all()
    with pytest.raises(phong.InputError, match=r'^nan_policy: "omit" is not one of'):
        phong.shade(SCENE, points, normals, EYE, nan_policy="omit")


def test_results_do_not_depend_on_the_thread_count_with_per_point_materials():
    points, normals = queries(70_000, seed=9)
    shininess = np.random.default_rng(10).uniform(0, 100, 70_000)
    one = phong.shade(SCENE, points, normals, EYE, shininess=shininess, threads=1)
    np.testing.assert_array_equal(one, phong.shade(SCENE, points, normals, EYE,
                                                   shininess=shininess, threads=2))


def test_ctrl_c_interrupts_a_long_call():
    # 8M points under 64 spot lights with fractional exponents: about 1.7 s on two cores of the
    # Zen 5 machine, so the call is surely still running when Ctrl-C comes after 0.3 s.
    n = 8_000_000
    points = np.broadcast_to(np.float32([0.1, 0.2, 0.3]), (n, 3))
    shininess = np.broadcast_to(np.float32([40.5, 7.0]), (n // 2, 2)).reshape(n)
    lights = [{"type": "spot", "position": [np.cos(a), 3, np.sin(a)], "direction": [0, -1, 0],
               "cutoff_deg": 60, "exponent": 6.5} for a in np.linspace(0, 6, 64)]
    scene = dict(SCENE, lights=lights)
    sent = []

    def interrupt():
        time.sleep(0.3)
        sent.append(time.monotonic())
        _thread.interrupt_main()

    threading.Thread(target=interrupt).start()
    returned = False
    start = time.monotonic()
    with pytest.raises(KeyboardInterrupt):
        phong.shade(scene, points, [0, 1, 0], EYE, shininess=shininess)
        returned = True  # the call ended before Ctrl-C came: it lands in the sleep instead
        time.sleep(5)
    raised = time.monotonic()
    assert not returned and sent and raised - start > 0.3
    # The documented bound is 100 ms; a loaded test machine gets a wider margin.
    assert raised - sent[0] < 0.5, raised - sent[0]


def test_another_thread_runs_while_a_large_call_converts_and_shades():
    # The GIL is released for the whole call, input conversion included: a Python thread keeps
    # running throughout. Converting these 4M strided float64 rows while holding the GIL (on
    # one thread, with temporaries, as the module once did: about 0.3 s) would stop it for
    # longer than the bound; a loaded machine's scheduling gaps measure about 20 ms.
    wide = np.random.default_rng(4).uniform(-1, 1, (4_000_000, 6))
    points = wide[:, :3]
    span = []

    def call():
        start = time.monotonic()
        phong.shade(SCENE, points, [0, 1, 0], EYE, threads=1)
        span.extend([start, time.monotonic()])

    worker = threading.Thread(target=call)
    ticks = []
    worker.start()
    while worker.is_alive():
        ticks.append(time.monotonic())
    worker.join()
    start, end = span
    inside = [t for t in ticks if start <= t <= end]
    longest = float(np.diff([start, *inside, end]).max())
    assert longest < 0.2, f"this thread stopped for {longest:.3f} s of a {end - start:.3f} s call"


def most_threads_during(call):
    """The most threads this process had beside its own while call ran on a new one (/proc)."""
    before = len(os.listdir("/proc/self/task"))
    worker = threading.Thread(target=call)
    worker.start()
    most = before + 1
    while worker.is_alive():
        most = max(most, len(os.listdir("/proc/self/task")))
    worker.join()
    return most - before - 1


@pytest.mark.skipif(not os.path.isdir("/proc/self/task"), reason="counts threads in /proc")
def test_a_small_call_starts_no_threads_and_a_large_one_does():
    points, normals = queries(20_000, seed=11)  # under 2 x 16384 rows: the calling thread

    def small_calls():
        for _ in range(200):
            phong.shade(SCENE, points, normals, EYE)

    assert most_threads_during(small_calls) == 0
    if (os.cpu_count() or 1) > 1:  # the count can see threads: a large call's workers
        many, normals = queries(2_000_000, seed=12)
        assert most_threads_during(lambda: phong.shade(SCENE, many, normals, EYE)) >= 2
