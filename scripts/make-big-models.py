#!/usr/bin/env python3
"""Writes the big models that docs/performance.md measures the loaders and renders with.

A bumpy torus, closed and indexed: `torus.ply` (binary little-endian PLY, float x y z and uchar
int faces, 2.55M vertices and 5.1M triangles, 97 MB) and `torus.stl` (binary STL, 10M
triangles, 500 MB). They are too big to keep in the repository and are the same bytes on every
run, so a figure made with them can be reproduced.

    python3 scripts/make-big-models.py OUTPUT_FOLDER [--only ply|stl]
"""
import argparse
import pathlib

import numpy as np


def torus(rings, segments):
    """Positions (rings * segments, 3) and counter-clockwise triangles (2 * rings * segments, 3)."""
    u = np.linspace(0, 2 * np.pi, rings, endpoint=False)[:, None]
    v = np.linspace(0, 2 * np.pi, segments, endpoint=False)[None, :]
    tube = 0.35 * (1 + 0.04 * np.sin(9 * u) * np.sin(13 * v))
    radial = 1 + tube * np.cos(v)
    positions = np.stack(
        [radial * np.cos(u), tube * np.sin(v) * np.ones_like(u), -radial * np.sin(u)], axis=-1
    ).reshape(-1, 3).astype(np.float32)
    i = np.arange(rings)[:, None]
    j = np.arange(segments)[None, :]
    a = i * segments + j
    b = ((i + 1) % rings) * segments + j
    c = ((i + 1) % rings) * segments + (j + 1) % segments
    d = i * segments + (j + 1) % segments
    first = np.stack([a, b, c], axis=-1).reshape(-1, 3)
    second = np.stack([a, c, d], axis=-1).reshape(-1, 3)
    triangles = np.stack([first, second], axis=1).reshape(-1, 3).astype(np.int32)
    return positions, triangles


def write_ply(path, positions, triangles):
    header = (
        "ply\nformat binary_little_endian 1.0\n"
        "comment a bumpy torus written by scripts/make-big-models.py\n"
        f"element vertex {len(positions)}\n"
        "property float x\nproperty float y\nproperty float z\n"
        f"element face {len(triangles)}\n"
        "property list uchar int vertex_indices\nend_header\n"
    )
    faces = np.empty(len(triangles), dtype=[("count", "u1"), ("indices", "<i4", (3,))])
    faces["count"] = 3
    faces["indices"] = triangles
    with open(path, "wb") as out:
        out.write(header.encode("ascii"))
        out.write(positions.astype("<f4").tobytes())
        out.write(faces.tobytes())


def write_stl(path, positions, triangles):
    corners = positions[triangles]  # (n, 3, 3)
    normals = np.cross(corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0])
    lengths = np.linalg.norm(normals, axis=1, keepdims=True)
    normals = np.divide(normals, lengths, out=np.zeros_like(normals), where=lengths > 0)
    records = np.zeros(
        len(triangles),
        dtype=[("normal", "<f4", (3,)), ("corners", "<f4", (3, 3)), ("attributes", "<u2")],
    )
    records["normal"] = normals
    records["corners"] = corners
    with open(path, "wb") as out:
        out.write(b"binary STL: a bumpy torus written by scripts/make-big-models.py".ljust(80))
        out.write(np.uint32(len(triangles)).astype("<u4").tobytes())
        out.write(records.tobytes())


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("output", type=pathlib.Path)
    parser.add_argument("--only", choices=["ply", "stl"])
    args = parser.parse_args()
    args.output.mkdir(parents=True, exist_ok=True)
    if args.only in (None, "ply"):
        write_ply(args.output / "torus.ply", *torus(1275, 2000))
    if args.only in (None, "stl"):
        write_stl(args.output / "torus.stl", *torus(2000, 2500))


if __name__ == "__main__":
    main()
