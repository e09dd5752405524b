#!/usr/bin/env python3
"""Writes the generated vector samples (samples/vector_*.svg); deterministic, standard
library only. Our own work, CC0 1.0 (see samples/VECTOR-LICENSES.md).

    python3 samples/make_vector_samples.py            # the samples
    python3 samples/make_vector_samples.py --map N OUT  # an N x N block map (N^2 paths)
"""
import math
import os
import random
import sys

HERE = os.path.dirname(os.path.abspath(__file__))


def fine_lines(path):
    """A fine-line drawing: 20 Lissajous curves stroked 0.6 px wide on 512 x 512."""
    out = ['<svg xmlns="http://www.w3.org/2000/svg" width="512" height="512" '
           'viewBox="0 0 512 512">',
           '<rect width="512" height="512" fill="#fbf8f0"/>']
    for k in range(20):
        a, b = 1 + k % 5, 2 + k % 3
        phase = k * 0.17
        r = 60 + 9 * k
        pts = []
        for i in range(121):
            t = 2 * math.pi * i / 120
            pts.append((256 + r * math.sin(a * t + phase), 256 + r * math.sin(b * t)))
        d = "M" + " L".join(f"{x:.2f} {y:.2f}" for x, y in pts) + " Z"
        hue = ["#1b2a49", "#8c1c13", "#2f5d50", "#5b3a79"][k % 4]
        out.append(f'<path d="{d}" fill="none" stroke="{hue}" stroke-width="0.6"/>')
    out.append('</svg>')
    write(path, out)


def block_map(path, n, seed=7):
    """A map-like art: n x n jittered city blocks (one path each) in six land-use colours,
    streets left between them, and two translucent rivers."""
    rng = random.Random(seed)
    size = 1024
    cell = size / n
    colours = ["#e8e0d0", "#d4e6c3", "#c9d7e8", "#efd9c4", "#dcdcdc", "#f2e6a6"]
    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{size}" height="{size}" '
           f'viewBox="0 0 {size} {size}">',
           f'<rect width="{size}" height="{size}" fill="#9a9a9a"/>']
    for j in range(n):
        for i in range(n):
            x0, y0 = i * cell, j * cell
            g = 0.12 * cell
            def jit():
                return rng.uniform(-0.06, 0.06) * cell
            pts = [(x0 + g + jit(), y0 + g + jit()), (x0 + cell - g + jit(), y0 + g + jit()),
                   (x0 + cell - g + jit(), y0 + cell - g + jit()),
                   (x0 + g + jit(), y0 + cell - g + jit())]
            d = "M" + " L".join(f"{x:.2f} {y:.2f}" for x, y in pts) + "Z"
            out.append(f'<path d="{d}" fill="{colours[rng.randrange(len(colours))]}"/>')
    for r in range(2):
        pts = []
        for i in range(65):
            t = i / 64
            pts.append((t * size, size * (0.3 + 0.4 * r) + 60 * math.sin(6 * t + r)))
        d = "M" + " L".join(f"{x:.1f} {y:.1f}" for x, y in pts)
        out.append(f'<path d="{d}" fill="none" stroke="#3a78c2" stroke-opacity="0.7" '
                   f'stroke-width="{10 + 6 * r}"/>')
    out.append('</svg>')
    write(path, out)


def checker(path):
    """The raster horizon sample's checkerboard (scenes/textures/checker.png: 8 x 8 squares
    of sRGB code values 0.1 and 0.9 x 255, the dark ones with 0.05 more red) as vector art:
    32 abutting dark squares on a light ground, the same colours, so the squares' shared
    corners and the horizon's long footprints meet exact edges instead of texels."""
    light = "#e6e6e6"  # round(0.9 x 255) = 230
    dark = "#261a1a"  # 0.15 and 0.1 x 255: 38, 26 (numpy rounds 25.5 to even: 26)
    out = ['<svg xmlns="http://www.w3.org/2000/svg" width="256" height="256" '
           'viewBox="0 0 8 8">',
           f'<rect width="8" height="8" fill="{light}"/>']
    for y in range(8):
        for x in range(8):
            if (x + y) % 2 == 0:
                out.append(f'<rect x="{x}" y="{y}" width="1" height="1" fill="{dark}"/>')
    out.append('</svg>')
    write(path, out)


def write(path, lines):
    with open(path, "w", encoding="utf-8", newline="\n") as f:
        f.write("\n".join(lines) + "\n")


def main():
    if len(sys.argv) == 4 and sys.argv[1] == "--map":
        block_map(sys.argv[3], int(sys.argv[2]))
        return
    fine_lines(os.path.join(HERE, "vector_fine_lines.svg"))
    block_map(os.path.join(HERE, "vector_map.svg"), 40)
    checker(os.path.join(HERE, "vector_checker.svg"))


if __name__ == "__main__":
    main()
