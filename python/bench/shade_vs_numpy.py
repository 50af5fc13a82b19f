#!/usr/bin/python3
"""phong.shade on 1 million points with 8 lights, side by side with a straightforward numpy
implementation of the same equation (the notes' profile: Blinn specular, no Fresnel, local
viewer, one-sided, spot not on ambient, inclusive cone edge, clamped to [0, 1]), in one run
with whole exponents (shininess 40, spot exponent 6) and fractional ones (40.5, 6.5).

    PYTHONPATH=build/python /usr/bin/python3 python/bench/shade_vs_numpy.py [--points N] [--repeat R]

Prints the median of R runs of each, in wall-clock and in CPU seconds (process time: all the
process's threads; on a machine shared with other jobs the CPU time is the steadier figure), and
the largest difference between their values and phong.shade's.
"""
import argparse
import os
import platform
import statistics
import time

import numpy as np

import phong

# (material shininess, spot exponent): whole ones go by repeated squaring in phong's kernel,
# fractional ones by its exp2/log2 polynomials; numpy's ** is the same pow for both.
EXPONENTS = {"whole (40, 6)": (40.0, 6.0), "fractional (40.5, 6.5)": (40.5, 6.5)}
MATERIAL = {"ambient": [0.2, 0.1, 0.05], "diffuse": [0.7, 0.4, 0.2], "specular": [0.5, 0.5, 0.5],
            "emissive": [0.02, 0.01, 0.0]}
GLOBAL_AMBIENT = [0.1, 0.1, 0.1]


def eight_lights(spot_exponent):
    lights = []
    for k in range(8):
        angle = 2 * np.pi * k / 8
        position = [3 * np.cos(angle), 2 + 0.25 * k, 3 * np.sin(angle)]
        colour = [0.3 + 0.05 * k, 0.5, 0.7 - 0.05 * k]
        if k % 3 == 0:
            lights.append({"type": "point", "position": position, "diffuse": colour,
                           "ambient": [0.02, 0.02, 0.02],
                           "attenuation": {"constant": 1, "linear": 0.1, "quadratic": 0.02}})
        elif k % 3 == 1:
            lights.append({"type": "directional", "direction": [-p for p in position],
                           "diffuse": colour, "specular": [0.8, 0.8, 0.8]})
        else:
            lights.append({"type": "spot", "position": position,
                           "direction": [-position[0], -position[1], -position[2]],
                           "cutoff_deg": 40, "exponent": spot_exponent, "diffuse": colour,
                           "attenuation": {"constant": 1, "linear": 0.05, "quadratic": 0}})
    return lights


def scene(shininess, spot_exponent):
    return {"lighting": {"profile": "notes", "global_ambient": GLOBAL_AMBIENT},
            "materials": {"m": dict(MATERIAL, shininess=shininess)},
            "lights": eight_lights(spot_exponent)}


def normalize_or_zero(v):
    length = np.sqrt(np.sum(v * v, axis=-1, keepdims=True))
    return np.where(length > 0, v / np.where(length > 0, length, 1), 0)


def numpy_shade(points, normals, eye, dtype, shininess, spot_exponent):
    """The equation of docs/lighting.md in plain numpy, written for this benchmark."""
    f = lambda x: np.asarray(x, dtype=dtype)
    p, n, e = f(points), normalize_or_zero(f(normals)), f(eye)
    v = normalize_or_zero(e - p)
    m = {k: f(x) for k, x in dict(MATERIAL, shininess=shininess).items()}
    color = np.broadcast_to(m["emissive"] + m["ambient"] * f(GLOBAL_AMBIENT), p.shape).copy()
    for light in eight_lights(spot_exponent):
        ambient_i = f(light.get("ambient", [0, 0, 0]))
        diffuse_i = f(light.get("diffuse", [1, 1, 1]))
        specular_i = f(light.get("specular", [1, 1, 1]))
        if light["type"] == "directional":
            l = np.broadcast_to(-normalize_or_zero(f(light["direction"])), p.shape)
            S = f(1)
        else:
            to_light = f(light["position"]) - p
            d = np.sqrt(np.sum(to_light * to_light, axis=1, keepdims=True))
            l = np.where(d > 1e-6, to_light / np.where(d > 0, d, 1), n)
            k = light["attenuation"]
            S = 1 / np.maximum(k["constant"] + k["linear"] * d + k["quadratic"] * d * d, f(1e-6))
        SP = f(1)
        if light["type"] == "spot":
            s = normalize_or_zero(f(light["direction"]))
            cos_phi = -np.sum(l * s, axis=1, keepdims=True)
            inside = cos_phi >= f(np.cos(np.radians(light["cutoff_deg"])))
            SP = np.where(inside, np.maximum(cos_phi, 0) ** f(light["exponent"]), f(0))
        n_dot_l = np.sum(n * l, axis=1, keepdims=True)
        lit = n_dot_l > 0
        h = normalize_or_zero(l + v)
        h_dot_n = np.maximum(np.sum(h * n, axis=1, keepdims=True), 0)
        color += S * (m["ambient"] * ambient_i)
        color += np.where(lit, S * SP * n_dot_l, 0) * (m["diffuse"] * diffuse_i)
        color += np.where(lit, S * SP * h_dot_n ** m["shininess"], 0) * (m["specular"] * specular_i)
    return np.clip(color, 0, 1)


def median_seconds(run, repeat):
    wall, cpu = [], []
    for _ in range(repeat):
        start, start_cpu = time.perf_counter(), time.process_time()
        result = run()
        wall.append(time.perf_counter() - start)
        cpu.append(time.process_time() - start_cpu)
    return statistics.median(wall), statistics.median(cpu), result


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--points", type=int, default=1_000_000)
    parser.add_argument("--repeat", type=int, default=7)
    args = parser.parse_args()

    rng = np.random.default_rng(7)
    points = rng.uniform(-1, 1, (args.points, 3)).astype(np.float32)
    normals = rng.normal(size=(args.points, 3)).astype(np.float32)
    eye = np.float32([0.3, 1.5, 4])
    print(f"{args.points} points, 8 lights, median of {args.repeat}; "
          f"{platform.processor() or platform.machine()}, {os.cpu_count()} logical CPUs, "
          f"numpy {np.__version__}, load average {os.getloadavg()[0]:.1f} at the start")
    print("| exponents | implementation | wall s | CPU s | wall / phong.shade's | "
          "CPU / phong.shade's | max abs difference |")
    print("|---|---|---|---|---|---|---|")
    for name, (shininess, spot_exponent) in EXPONENTS.items():
        s = scene(shininess, spot_exponent)
        rows = []
        for label, run in [
            ("phong.shade (one thread per core)",
             lambda: phong.shade(s, points, normals, eye, "m")),
            ("phong.shade (threads=1)",
             lambda: phong.shade(s, points, normals, eye, "m", threads=1)),
            ("numpy, float32",
             lambda: numpy_shade(points, normals, eye, np.float32, shininess, spot_exponent)),
            ("numpy, float64",
             lambda: numpy_shade(points, normals, eye, np.float64, shininess, spot_exponent)),
        ]:
            wall, cpu, result = median_seconds(run, args.repeat)
            rows.append((label, wall, cpu, result))
        reference = rows[0][3]
        for label, wall, cpu, result in rows:
            diff = float(np.max(np.abs(result.astype(np.float64) - reference)))
            print(f"| {name} | {label} | {wall:.4f} | {cpu:.4f} | {wall / rows[0][1]:.1f}x | "
                  f"{cpu / rows[0][2]:.1f}x | {diff:.2e} |")


if __name__ == "__main__":
    main()
