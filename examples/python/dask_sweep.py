#!/usr/bin/python3
"""A turntable rendered on a dask.distributed cluster, one frame per task.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/dask_sweep.py out/ --frames 36
    /usr/bin/python3 examples/python/dask_sweep.py out/ --scheduler tcp://host:8786

Without --scheduler it starts a LocalCluster of --workers processes on this machine; with it,
the same script runs on your cluster (every worker needs `import phong` and a shared out/).
Each frame is written atomically (a temporary file in the same folder, then a rename), so a
reader never sees half a frame. Dask redoes the task of a worker that dies. A frame depends on
nothing but its index and phong's renderer gives the same image for every thread count, so the
frames are the same, byte for byte, whatever the number of workers.
"""
import argparse
import os
import sys
import tempfile
import time

import numpy as np


def turntable_scene(frame, frames, size):
    angle = 360.0 * frame / frames
    return {
        "image": {"width": size, "height": size, "background": [0.05, 0.05, 0.08]},
        "camera": {"eye": [0, 1.6, 3.6], "target": [0, 0.4, 0]},
        "lighting": {"profile": "opengl"},
        "materials": {"brass": {"ambient": [0.33, 0.22, 0.03], "diffuse": [0.78, 0.57, 0.11],
                                "specular": [0.99, 0.94, 0.81], "shininess": 28},
                      "floor": {"diffuse": [0.4, 0.4, 0.45]}},
        "lights": [{"type": "point", "position": [2, 3, 2]},
                   {"type": "spot", "position": [-2, 3, 1], "direction": [2, -3, -1],
                    "cutoff_deg": 30, "exponent": 10, "diffuse": [0.5, 0.5, 0.8]}],
        "objects": [{"primitive": "torus", "radius": 0.7, "minor_radius": 0.25, "segments": 48,
                     "material": "brass",
                     "transform": {"translate": [0, 0.6, 0], "rotate_deg": [60, angle, 0]}},
                    {"primitive": "plane", "size": 6, "material": "floor"}],
    }


def readable_by_others():
    """The mode a plain open() would give a new file: 0666 less the umask (0644 by default)."""
    umask = os.umask(0)
    os.umask(umask)
    return 0o666 & ~umask


def render_frame(scene, path, crash=False):
    """Runs on a worker: renders one scene dict and writes it atomically; returns its path."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.image

    import phong

    out_dir, name = os.path.split(path)
    if crash:
        marker = os.path.join(out_dir, ".crashed-" + name)
        if not os.path.exists(marker):
            open(marker, "w").close()
            os._exit(1)  # the worker dies mid-task; the scheduler gives the frame to another
    image = phong.render(scene, threads=1)
    pixels = np.floor(np.clip(image, 0, 1) * 255 + 0.5).astype(np.uint8)
    fd, temporary = tempfile.mkstemp(dir=out_dir, prefix="." + name + "-", suffix=".png")
    os.close(fd)
    try:
        os.chmod(temporary, readable_by_others())  # mkstemp makes it 0600
        matplotlib.image.imsave(temporary, pixels, format="png")
        os.replace(temporary, path)
    except BaseException:
        os.unlink(temporary)
        raise
    return path


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("out_dir", help="folder for frame_NNNN.png (created if missing)")
    parser.add_argument("--frames", type=int, default=36)
    parser.add_argument("--size", type=int, default=256, help="frame width and height")
    parser.add_argument("--scheduler", help="address of a running Dask scheduler "
                                            "(default: a LocalCluster here)")
    parser.add_argument("--workers", type=int, default=os.cpu_count() or 1,
                        help="LocalCluster worker processes (default: one per core)")
    parser.add_argument("--crash-once", type=int, metavar="FRAME",
                        help="for testing: the worker rendering FRAME exits the first time, "
                             "to show that Dask redoes the frame")
    args = parser.parse_args()
    if args.frames < 1 or args.size < 1 or args.workers < 1:
        parser.error("--frames, --size and --workers must be at least 1")
    os.makedirs(args.out_dir, exist_ok=True)
    out_dir = os.path.abspath(args.out_dir)

    from dask.distributed import Client, LocalCluster, wait

    start = time.monotonic()
    if args.scheduler:
        client, cluster = Client(args.scheduler), None
    else:
        cluster = LocalCluster(n_workers=args.workers, threads_per_worker=1, processes=True,
                               dashboard_address=None)
        client = Client(cluster)
    try:
        # One task per scene dict. pure=False: each call is its own task; a task lost with its
        # worker is run again.
        scenes = [turntable_scene(i, args.frames, args.size) for i in range(args.frames)]
        paths = [os.path.join(out_dir, f"frame_{i:04d}.png") for i in range(args.frames)]
        crashes = [i == args.crash_once for i in range(args.frames)]
        futures = client.map(render_frame, scenes, paths, crashes, pure=False,
                             key=[f"frame-{i}" for i in range(args.frames)])
        wait(futures)
        paths = client.gather(futures)
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
    print(f"wrote {len(paths)} frames to {out_dir} in {time.monotonic() - start:.1f} s")


if __name__ == "__main__":
    sys.exit(main())
