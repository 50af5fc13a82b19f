"""The examples run: the matplotlib contact sheet, and the Dask turntable on a 2-worker
LocalCluster, with a worker killed mid-frame, giving the frames a single worker gives."""
import os
import subprocess
import sys

import numpy as np

from conftest import SOURCE_DIR

EXAMPLES = SOURCE_DIR / "examples" / "python"


def plain_file_mode():
    """What open() gives a new file here: 0644 under the usual umask 022."""
    umask = os.umask(0)
    os.umask(umask)
    return 0o666 & ~umask


def run_example(name, *args):
    result = subprocess.run([sys.executable, str(EXAMPLES / name), *map(str, args)],
                            capture_output=True, text=True, timeout=300, env=os.environ.copy())
    assert result.returncode == 0, result.stdout + result.stderr
    return result


def test_sweep_writes_a_contact_sheet(tmp_path):
    import matplotlib.image
    out = tmp_path / "sweep.png"
    run_example("sweep.py", "-o", out, "--size", 48, "--shininess", 4, 64)
    sheet = matplotlib.image.imread(str(out))
    assert sheet.ndim == 3 and sheet.shape[0] > 100 and sheet.shape[1] > 100
    assert sheet[..., :3].std() > 0.05  # spheres and labels, not a blank page
    assert [p.name for p in tmp_path.iterdir()] == ["sweep.png"]  # no temporary left behind
    assert out.stat().st_mode & 0o777 == plain_file_mode()  # not mkstemp's 0600


def test_dask_sweep_survives_a_dead_worker_and_matches_one_worker(tmp_path):
    one, two = tmp_path / "one", tmp_path / "two"
    run_example("dask_sweep.py", one, "--frames", 4, "--size", 40, "--workers", 1)
    run_example("dask_sweep.py", two, "--frames", 4, "--size", 40, "--workers", 2,
                "--crash-once", 2)
    assert (two / ".crashed-frame_0002.png").exists()  # the worker did die on frame 2
    frames = sorted(p.name for p in one.iterdir())
    assert frames == [f"frame_{i:04d}.png" for i in range(4)]
    assert sorted(p.name for p in two.iterdir() if not p.name.startswith(".")) == frames
    assert [p for p in two.iterdir() if p.name.startswith(".frame")] == []
    for name in frames:
        assert (two / name).stat().st_mode & 0o777 == plain_file_mode(), name  # not mkstemp's 0600
        assert (one / name).read_bytes() == (two / name).read_bytes(), name
    import matplotlib.image
    first, second = (matplotlib.image.imread(str(one / f)) for f in frames[:2])
    assert not np.array_equal(first, second)  # the turntable turns
