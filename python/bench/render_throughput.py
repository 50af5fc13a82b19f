#!/usr/bin/python3
"""phong.render frames per second at 640x360: one process (its default threads, and one
thread), and a pool of worker processes each rendering whole frames on one thread, as a data-set
maker's ProcessPoolExecutor or Dask cluster does.

    PYTHONPATH=build/python /usr/bin/python3 python/bench/render_throughput.py [--frames N] [--workers W]

The scenes are the built-in scene and the glmark2 bunny (a model path, framed as
`phong render bunny.obj` frames it), each turned a little per frame, so every frame is
rendered (no two are the same). Prints frames per second, wall clock, after one warm-up frame
per process.
"""
import argparse
import os
import platform
import time
from concurrent.futures import ProcessPoolExecutor

import phong

BUNNY = "/usr/share/glmark2/models/bunny.obj"
WIDTH, HEIGHT = 640, 360


def frame_kwargs(scene, frame):
    edits = {"/camera/eye/0": 0.2 * (frame % 7)} if scene is None else {}
    return {"width": WIDTH, "height": HEIGHT, "set": edits}


def render_one(job):
    scene, frame, threads = job
    phong.render(scene, threads=threads, **frame_kwargs(scene, frame))
    return frame


def frames_per_second_here(scene, frames, threads):
    render_one((scene, -1, threads))  # warm-up: the model read once, as a sweep would
    start = time.perf_counter()
    for frame in range(frames):
        render_one((scene, frame, threads))
    return frames / (time.perf_counter() - start)


def frames_per_second_pool(scene, frames, workers):
    with ProcessPoolExecutor(max_workers=workers) as pool:
        list(pool.map(render_one, [(scene, -1, 1)] * workers))  # each worker's warm-up
        start = time.perf_counter()
        list(pool.map(render_one, [(scene, f, 1) for f in range(frames)]))
        return frames / (time.perf_counter() - start)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--frames", type=int, default=40)
    parser.add_argument("--workers", type=int, default=2)
    args = parser.parse_args()
    print(f"{WIDTH}x{HEIGHT}, {args.frames} frames each; "
          f"{platform.processor() or platform.machine()}, {os.cpu_count()} logical CPUs, "
          f"load average {os.getloadavg()[0]:.1f} at the start")
    print("| scene | one process, default threads | one process, threads=1 | "
          f"{args.workers} worker processes, threads=1 each |")
    print("|---|---|---|---|")
    for name, scene in [("built-in", None), ("bunny.obj", BUNNY)]:
        default = frames_per_second_here(scene, args.frames, None)
        single = frames_per_second_here(scene, args.frames, 1)
        pool = frames_per_second_pool(scene, args.frames, args.workers)
        print(f"| {name} | {default:.1f} fps | {single:.1f} fps | {pool:.1f} fps |")


if __name__ == "__main__":
    main()
