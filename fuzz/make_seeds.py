#!/usr/bin/env python3
"""Writes the binary seeds in fuzz/seeds/ (PLY bodies in both byte orders, binary STL, small
PNGs of every colour type, small JPEGs for the texture target). The text seeds beside them are
written by hand. Run from anywhere: /usr/bin/python3 fuzz/make_seeds.py (the JPEGs need Pillow,
Debian's python3-pil; without it they are left as they are)"""
import pathlib
import struct
import zlib

SEEDS = pathlib.Path(__file__).resolve().parent / "seeds"

# A tetrahedron: 4 corners, 4 faces, with normals and colours.
POSITIONS = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)]
NORMALS = [(-0.57735, -0.57735, -0.57735), (1, 0, 0), (0, 1, 0), (0, 0, 1)]
COLOURS = [(255, 0, 0), (0, 255, 0), (0, 0, 255), (128, 128, 128)]
FACES = [(0, 2, 1), (0, 1, 3), (0, 3, 2), (1, 2, 3)]


def ply_body(order):
    """Header after the format line, then the body: float xyz, float normals, uchar colours,
    a uchar-counted int list; and a second element with a double and a short quad list."""
    header = (b"comment phong fuzz seed\n"
              b"element vertex 4\n"
              b"property float x\nproperty float y\nproperty float z\n"
              b"property float nx\nproperty float ny\nproperty float nz\n"
              b"property uchar red\nproperty uchar green\nproperty uchar blue\n"
              b"element face 4\nproperty list uchar int vertex_indices\n"
              b"element extra 1\nproperty double weight\nproperty list ushort short values\n"
              b"end_header\n")
    body = b""
    for p, n, c in zip(POSITIONS, NORMALS, COLOURS):
        body += struct.pack(order + "6f3B", *p, *n, *c)
    for f in FACES:
        body += struct.pack(order + "B3i", 3, *f)
    body += struct.pack(order + "dH2h", 0.5, 2, -7, 7)
    return header + body


def ply_quad_body(order):
    """A quad (one 4-corner face) with double positions and uint indices."""
    header = (b"element vertex 4\n"
              b"property double x\nproperty double y\nproperty double z\n"
              b"element face 1\nproperty list uint uint vertex_index\nend_header\n")
    body = b"".join(struct.pack(order + "3d", *p) for p in [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0)])
    body += struct.pack(order + "I4I", 4, 0, 1, 2, 3)
    return header + body


def binary_stl():
    records = b""
    for f in FACES:
        records += struct.pack("<3f", 0, 0, 0)
        for i in f:
            records += struct.pack("<3f", *POSITIONS[i])
        records += struct.pack("<H", 0)
    # The header starts with "solid": binary exporters write that too.
    return b"solid binary seed".ljust(80, b" ") + struct.pack("<I", len(FACES)) + records


def png(width, height, colour_type, bit_depth, rows, interlace=0, extra_chunks=b""):
    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))
    ihdr = struct.pack(">IIBBBBB", width, height, bit_depth, colour_type, 0, 0, interlace)
    raw = b"".join(b"\x00" + row for row in rows)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ihdr) + extra_chunks +
            chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b""))


def plte_chunk(entries):
    data = b"".join(bytes(e) for e in entries)
    return struct.pack(">I", len(data)) + b"PLTE" + data + struct.pack(">I", zlib.crc32(b"PLTE" + data))


def main():
    for order, name in (("<", "ply_binary_little_endian"), (">", "ply_binary_big_endian")):
        (SEEDS / name / "tetrahedron").write_bytes(ply_body(order))
        (SEEDS / name / "quad_double_uint").write_bytes(ply_quad_body(order))
    (SEEDS / "stl" / "tetrahedron_binary.stl").write_bytes(binary_stl())
    (SEEDS / "png" / "grey_1x1.png").write_bytes(png(1, 1, 0, 8, [b"\x80"]))
    (SEEDS / "png" / "rgb_2x2.png").write_bytes(png(2, 2, 2, 8, [b"\xff\x00\x00\x00\xff\x00", b"\x00\x00\xff\xff\xff\xff"]))
    (SEEDS / "png" / "rgba16_2x1.png").write_bytes(png(2, 1, 6, 16, [bytes(range(16))]))
    (SEEDS / "png" / "grey_alpha_1x2.png").write_bytes(png(1, 2, 4, 8, [b"\x10\x20", b"\x30\x40"]))
    (SEEDS / "png" / "palette_4x1.png").write_bytes(
        png(4, 1, 3, 2, [b"\x1b"], extra_chunks=plte_chunk([(0, 0, 0), (255, 0, 0), (0, 255, 0), (0, 0, 255)])))
    (SEEDS / "png" / "interlaced_3x3.png").write_bytes(
        png(3, 3, 0, 8, [b"\x00\x80\xff"] * 3, interlace=1))
    texture_seeds()


def trns_chunk(alphas):
    data = bytes(alphas)
    return struct.pack(">I", len(data)) + b"tRNS" + data + struct.pack(">I", zlib.crc32(b"tRNS" + data))


def texture_seeds():
    """The texture decoders take PNG and JPEG: the PNG seeds, a palette with tRNS, and JPEGs of
    each kind libjpeg-turbo reads differently (grey, colour, progressive, CMYK)."""
    out = SEEDS / "texture"
    out.mkdir(exist_ok=True)
    for p in (SEEDS / "png").iterdir():
        (out / p.name).write_bytes(p.read_bytes())
    (out / "palette_trns_3x1.png").write_bytes(
        png(3, 1, 3, 8, [b"\x00\x01\x02"],
            extra_chunks=plte_chunk([(255, 0, 0), (0, 128, 0), (1, 2, 3)]) + trns_chunk([0, 77])))
    try:
        from PIL import Image
    except ImportError:
        return
    grey = Image.linear_gradient("L").resize((16, 16))
    grey.save(out / "grey_16x16.jpg", quality=75)
    colour = Image.merge("RGB", (grey, grey.rotate(90), grey.rotate(180)))
    colour.save(out / "rgb_16x16.jpg", quality=90)
    colour.save(out / "rgb_progressive_16x16.jpg", quality=90, progressive=True)
    colour.save(out / "rgb_420_16x16.jpg", quality=50, subsampling=2)
    colour.convert("CMYK").save(out / "cmyk_16x16.jpg", quality=75)


if __name__ == "__main__":
    main()
