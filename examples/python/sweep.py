#!/usr/bin/python3
"""A shininess by Fresnel sweep of one sphere, drawn as a matplotlib contact sheet.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/sweep.py -o sweep.png

Each cell is phong.render of the same scene with one material shininess (columns) and one
Fresnel rule (rows): none, Schlick with beta from l.n, Schlick with beta from v.n.
"""
import argparse
import os
import tempfile

import matplotlib
matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt
import numpy as np

import phong

FRESNEL = ["none", "schlick", "schlick-view"]


def sphere_scene(shininess, fresnel, size):
    return {
        "image": {"width": size, "height": size, "background": [0.02, 0.02, 0.03]},
        "camera": {"eye": [0, 0, 3.2], "target": [0, 0, 0], "fov_y_deg": 40},
        "lighting": {"profile": "notes", "fresnel": fresnel, "global_ambient": [0.05, 0.05, 0.05]},
        "materials": {"glaze": {"ambient": [0.1, 0.03, 0.02], "diffuse": [0.55, 0.15, 0.08],
                                "specular": [0.25, 0.25, 0.25], "shininess": shininess}},
        "lights": [{"type": "point", "position": [-3, 2.5, 3], "diffuse": [0.9, 0.9, 0.9]},
                   {"type": "directional", "direction": [-0.8, -0.3, -1],
                    "diffuse": [0.15, 0.15, 0.2], "specular": [1, 1, 1]}],
        "objects": [{"primitive": "sphere", "radius": 1, "segments": 64, "material": "glaze"}],
    }


def to_display(image):
    """The renderer's linear, unclamped frame as the 8-bit PNG the command line would write."""
    return np.floor(np.clip(image, 0, 1) * 255 + 0.5).astype(np.uint8)


def readable_by_others():
    """The mode a plain open() would give a new file: 0666 less the umask (0644 by default)."""
    umask = os.umask(0)
    os.umask(umask)
    return 0o666 & ~umask


def save_atomically(figure, path):
    folder = os.path.dirname(os.path.abspath(path))
    fd, temporary = tempfile.mkstemp(dir=folder, prefix=".sweep-", suffix=".png")
    os.close(fd)
    try:
        os.chmod(temporary, readable_by_others())  # mkstemp makes it 0600
        figure.savefig(temporary, format="png", dpi=100)
        os.replace(temporary, path)
    except BaseException:
        os.unlink(temporary)
        raise


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("-o", "--output", default="sweep.png", help="the contact sheet (PNG)")
    parser.add_argument("--size", type=int, default=200, help="pixels per cell side")
    parser.add_argument("--shininess", type=float, nargs="+", default=[2, 8, 32, 128, 512])
    args = parser.parse_args()

    rows, cols = len(FRESNEL), len(args.shininess)
    figure, axes = plt.subplots(rows, cols, figsize=(1.6 * cols + 0.6, 1.6 * rows + 0.6),
                                squeeze=False)
    for r, fresnel in enumerate(FRESNEL):
        for c, shininess in enumerate(args.shininess):
            image = phong.render(sphere_scene(shininess, fresnel, args.size))
            ax = axes[r][c]
            ax.imshow(to_display(image), interpolation="nearest")
            ax.set_xticks([])
            ax.set_yticks([])
            if r == rows - 1:
                ax.set_xlabel(f"f = {shininess:g}")
            if c == 0:
                ax.set_ylabel(f"fresnel\n{fresnel}")
    figure.suptitle("phong: shininess by Fresnel")
    figure.tight_layout()
    save_atomically(figure, args.output)
    print(f"wrote {args.output}: {rows} x {cols} cells of {args.size}x{args.size}")


if __name__ == "__main__":
    main()
