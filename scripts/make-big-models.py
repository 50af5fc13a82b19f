#!/usr/bin/env python3
"""Writes the big models that docs/performance.md measures the loaders and renders with.

A bumpy torus, closed and indexed: `torus.ply` (binary little-endian PLY, float x y z and uchar
int faces, 2.55M vertices and 5.1M triangles, 97 MB), `torus.stl` (binary STL, 10M
triangles, 500 MB) and `torus.glb` (glTF 2.0 binary, positions, normals and 32-bit indices,
500k vertices and 1M triangles, 18 MB). They are too big to keep in the repository and are the same bytes on every
run, so a figure made with them can be reproduced.

    python3 scripts/make-big-models.py OUTPUT_FOLDER [--only ply|stl|glb]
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


def write_glb(path, positions, triangles):
    """One mesh, one node, one material; smooth normals from the faces (area-weighted)."""
    import json
    import struct

    corners = positions[triangles]
    face = np.cross(corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0])
    normals = np.zeros_like(positions)
    for k in range(3):
        np.add.at(normals, triangles[:, k], face)
    normals /= np.linalg.norm(normals, axis=1, keepdims=True)
    binary = (positions.astype("<f4").tobytes() + normals.astype("<f4").tobytes()
              + triangles.astype("<u4").tobytes())
    n, size = len(positions), len(positions) * 12
    asset = {
        "asset": {"version": "2.0", "generator": "phong scripts/make-big-models.py"},
        "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1}, "indices": 2,
                                    "material": 0}]}],
        "materials": [{"name": "torus", "pbrMetallicRoughness": {
            "baseColorFactor": [0.7, 0.55, 0.3, 1], "metallicFactor": 0.2, "roughnessFactor": 0.4}}],
        "buffers": [{"byteLength": len(binary)}],
        "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": size},
                        {"buffer": 0, "byteOffset": size, "byteLength": size},
                        {"buffer": 0, "byteOffset": 2 * size, "byteLength": triangles.size * 4}],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": n, "type": "VEC3",
             "min": positions.min(axis=0).tolist(), "max": positions.max(axis=0).tolist()},
            {"bufferView": 1, "componentType": 5126, "count": n, "type": "VEC3"},
            {"bufferView": 2, "componentType": 5125, "count": int(triangles.size), "type": "SCALAR"}],
    }
    text = json.dumps(asset).encode()
    text += b" " * (-len(text) % 4)
    binary += b"\0" * (-len(binary) % 4)
    with open(path, "wb") as out:
        out.write(struct.pack("<4sII", b"glTF", 2, 12 + 8 + len(text) + 8 + len(binary)))
        out.write(struct.pack("<I4s", len(text), b"JSON") + text)
        out.write(struct.pack("<I4s", len(binary), b"BIN\0") + binary)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("output", type=pathlib.Path)
    parser.add_argument("--only", choices=["ply", "stl", "glb"])
    args = parser.parse_args()
    args.output.mkdir(parents=True, exist_ok=True)
    if args.only in (None, "ply"):
        write_ply(args.output / "torus.ply", *torus(1275, 2000))
    if args.only in (None, "stl"):
        write_stl(args.output / "torus.stl", *torus(2000, 2500))
    if args.only in (None, "glb"):
        write_glb(args.output / "torus.glb", *torus(1000, 500))


if __name__ == "__main__":
    main()
