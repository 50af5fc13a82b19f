#!/usr/bin/python3
"""Writes examples/pbr-grid.gltf: a grid of spheres, metallic 0 to 1 down the rows and roughness
0.1 to 1 across the columns, one base colour, lit by a KHR_lights_punctual directional light
and a point light, seen through the file's camera. docs/lighting.md shows how phong maps the
grid's materials to the Phong model:

    scripts/make-pbr-grid.py
    build/apps/phong/phong render examples/pbr-grid.gltf --size 900x760 -o docs/images/gltf-pbr-grid.png
"""
import base64
import json
import math
import pathlib
import struct

METALLIC = [0.0, 0.25, 0.5, 0.75, 1.0]
ROUGHNESS = [0.1, 0.3, 0.5, 0.7, 1.0]
BASE = [0.8, 0.35, 0.1, 1.0]
SEGMENTS = 48


def sphere(segments):
    """Unit sphere: positions (= normals), triangle indices, counter-clockwise from outside."""
    rings = segments // 2
    points = []
    for i in range(rings + 1):
        theta = math.pi * i / rings
        for j in range(segments + 1):
            phi = 2 * math.pi * j / segments
            points.append((math.sin(theta) * math.cos(phi), math.cos(theta),
                           -math.sin(theta) * math.sin(phi)))
    indices = []
    row = segments + 1
    for i in range(rings):
        for j in range(segments):
            a, b = i * row + j, (i + 1) * row + j
            indices += [a, b, a + 1, a + 1, b, b + 1]
    return points, indices


def main():
    points, indices = sphere(SEGMENTS)
    flat = [c for p in points for c in p]
    positions = struct.pack(f"<{len(flat)}f", *flat)
    index_bytes = struct.pack(f"<{len(indices)}H", *indices)
    data = positions + positions + index_bytes
    meshes, materials, nodes = [], [], []
    for r, metallic in enumerate(METALLIC):
        for c, roughness in enumerate(ROUGHNESS):
            materials.append({
                "name": f"metallic {metallic} roughness {roughness}",
                "pbrMetallicRoughness": {"baseColorFactor": BASE, "metallicFactor": metallic,
                                         "roughnessFactor": roughness}})
            meshes.append({"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1},
                                           "indices": 2, "material": len(materials) - 1}]})
            nodes.append({"mesh": len(meshes) - 1,
                          "translation": [2.4 * (c - 2), 2.4 * (2 - r), 0]})
    nodes.append({"camera": 0, "translation": [0, 0, 17]})
    nodes.append({"rotation": [-0.3, 0.25, 0, 0.92], "extensions": {"KHR_lights_punctual": {"light": 0}}})
    nodes.append({"translation": [-4, 5, 8], "extensions": {"KHR_lights_punctual": {"light": 1}}})
    asset = {
        "asset": {"version": "2.0", "generator": "phong scripts/make-pbr-grid.py"},
        "scene": 0,
        "scenes": [{"nodes": list(range(len(nodes)))}],
        "nodes": nodes,
        "meshes": meshes,
        "materials": materials,
        "cameras": [{"type": "perspective", "perspective": {"yfov": 0.75, "znear": 0.5, "zfar": 40}}],
        "extensionsUsed": ["KHR_lights_punctual"],
        "extensions": {"KHR_lights_punctual": {"lights": [
            {"name": "sun", "type": "directional", "intensity": 2.5},
            {"name": "lamp", "type": "point", "intensity": 300}]}},
        "buffers": [{"byteLength": len(data),
                     "uri": "data:application/octet-stream;base64," + base64.b64encode(data).decode()}],
        "bufferViews": [
            {"buffer": 0, "byteOffset": 0, "byteLength": len(positions)},
            {"buffer": 0, "byteOffset": len(positions), "byteLength": len(positions)},
            {"buffer": 0, "byteOffset": 2 * len(positions), "byteLength": len(index_bytes)}],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": len(points), "type": "VEC3",
             "min": [-1, -1, -1], "max": [1, 1, 1]},
            {"bufferView": 1, "componentType": 5126, "count": len(points), "type": "VEC3"},
            {"bufferView": 2, "componentType": 5123, "count": len(indices), "type": "SCALAR"}],
    }
    out = pathlib.Path(__file__).resolve().parent.parent / "examples" / "pbr-grid.gltf"
    out.write_text(json.dumps(asset, indent=1) + "\n")
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
