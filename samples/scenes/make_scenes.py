#!/usr/bin/python3
"""Generates the viewer's sample scenes (samples/scenes/*.json), their textures
(samples/scenes/textures/*.png) and the torus mesh (torus.obj -> torus.drc with Debian's
draco_encoder). Deterministic: rerunning reproduces every file byte for byte (the Draco file
for a given draco_encoder version). Everything here is our own work, released under CC0 1.0.

Usage: /usr/bin/python3 samples/scenes/make_scenes.py   (needs numpy, python3-openimageio,
draco). Optional: AREAL_PACK=path/to/areal-pack also writes textures/checker.areal.
"""
import json
import math
import os
import re
import subprocess
import sys

import numpy as np
import OpenImageIO as oiio

HERE = os.path.dirname(os.path.abspath(__file__))
TEX = os.path.join(HERE, "textures")
ROOT = os.path.dirname(os.path.dirname(HERE))


def write_png(name, rgb):
    """rgb: float array HxWx3 in [0, 1], already sRGB-encoded values."""
    h, w, _ = rgb.shape
    spec = oiio.ImageSpec(w, h, 3, "uint8")
    spec.attribute("oiio:ColorSpace", "sRGB")
    spec.attribute("Software", "make_scenes.py")
    out = oiio.ImageOutput.create(name)
    out.open(os.path.join(TEX, name), spec)
    out.write_image(np.clip(np.round(rgb * 255), 0, 255).astype(np.uint8))
    out.close()


def checker():
    n = 256
    y, x = np.mgrid[0:n, 0:n]
    v = ((x // 32 + y // 32) % 2).astype(float)
    img = np.stack([0.1 + 0.8 * v] * 3, axis=-1)
    img[..., 0] += 0.05 * (1 - v)  # a little colour so the channels differ
    write_png("checker.png", img)


def lines():
    """Fine black lines on white: 1-texel lines every 8 texels both ways and a diagonal
    family, the classic moire case on a receding plane."""
    n = 512
    y, x = np.mgrid[0:n, 0:n]
    on = (x % 8 == 0) | (y % 8 == 0) | ((x + y) % 16 == 0)
    img = np.where(on[..., None], 0.05, 0.95) * np.ones((1, 1, 3))
    write_png("lines.png", img)


def font():
    src = open(os.path.join(ROOT, "viewer", "src", "bitmap_font.cpp")).read()
    glyphs = {}
    for ch, rows in re.findall(r"\{'(.)', \{([^}]*)\}\}", src):
        glyphs[ch] = [int(v, 16) for v in rows.split(",")]
    return glyphs


def text():
    """Text-like: lines of capitals in the viewer's own 5x7 font, 4 texels per font pixel,
    dark ink on paper; the u direction wraps around a cylinder (1024 x 256)."""
    glyphs = font()
    w, h, s = 1024, 256, 4
    img = np.ones((h, w, 3)) * np.array([0.93, 0.90, 0.80])
    lines_ = ["AREAL TEXTURE FILTERING: EXACT AREA INTEGRALS",
              "OVER EVERY PIXEL FOOTPRINT, NO MIP-MAP BLUR.",
              "0123456789 (RASTER + VECTOR) = SHARP, NOT ALIASED",
              "THE QUICK BROWN FOX JUMPS OVER THE LAZY DOG."]
    for li, line in enumerate(lines_):
        y0 = 16 + li * 60
        x0 = 8
        for n, ch in enumerate(line):
            rows = glyphs.get(ch.upper(), [0] * 7)
            for r, bits in enumerate(rows):
                for c in range(5):
                    if bits & (1 << (4 - c)):
                        xx = x0 + (n * 6 + c) * s
                        if xx + s <= w:
                            img[y0 + r * s:y0 + (r + 1) * s, xx:xx + s] = [0.08, 0.08, 0.2]
    write_png("text.png", img)


def value_noise(w, h, seed, octaves=6, base=4):
    """Fractal value noise, periodic in x (so it wraps around a sphere without a seam)."""
    rng = np.random.RandomState(seed)
    total = np.zeros((h, w))
    amp = 1.0
    for o in range(octaves):
        cx, cy = base << o, (base << o) // 2 + 1
        lat = rng.rand(cy + 1, cx)
        fx = np.arange(w) / w * cx
        fy = np.arange(h) / (h - 1) * cy
        x0 = np.floor(fx).astype(int)
        y0 = np.minimum(np.floor(fy).astype(int), cy - 1)
        tx = fx - x0
        ty = fy - y0
        tx = tx * tx * (3 - 2 * tx)
        ty = ty * ty * (3 - 2 * ty)
        a = lat[y0][:, x0 % cx]
        b = lat[y0][:, (x0 + 1) % cx]
        c = lat[y0 + 1][:, x0 % cx]
        d = lat[y0 + 1][:, (x0 + 1) % cx]
        top = a + (b - a) * tx[None, :]
        bot = c + (d - c) * tx[None, :]
        total += amp * (top + (bot - top) * ty[:, None])
        amp *= 0.5
    return (total - total.min()) / (total.max() - total.min())


def photo():
    """Photo-like: an invented planet in equirectangular projection (2:1), seas, land with
    relief shading, ice caps at the poles; periodic in u so only the mapping's seam shows."""
    w, h = 512, 256
    e = value_noise(w, h, 7)
    lat = np.abs(np.linspace(-1, 1, h))[:, None] * np.ones((1, w))
    sea = np.array([0.05, 0.18, 0.45])
    shore = np.array([0.75, 0.7, 0.45])
    land = np.array([0.2, 0.45, 0.15])
    rock = np.array([0.45, 0.35, 0.25])
    ice = np.array([0.95, 0.97, 1.0])
    t = e[..., None]
    img = np.where(t < 0.5, sea * (0.6 + 0.8 * t),
                   np.where(t < 0.53, shore, np.where(t < 0.72, land, rock)))
    img = np.where((lat[..., None] + 0.15 * t) > 0.92, ice, img)
    write_png("photo.png", img)


def tiles():
    """Coloured tiles with thin grout, for the torus."""
    n = 256
    y, x = np.mgrid[0:n, 0:n]
    cell = (x // 32) + 8 * (y // 32)
    hue = (cell * 0.37) % 1.0
    img = np.stack([0.5 + 0.4 * np.cos(2 * math.pi * (hue + k / 3)) for k in range(3)], axis=-1)
    grout = (x % 32 < 2) | (y % 32 < 2)
    img[grout] = 0.9
    write_png("tiles.png", img)


def torus_obj(path, R=1.0, r=0.4, nu=48, nv=24):
    """A torus around the y axis with UVs; the seams u = 0/1 and v = 0/1 duplicate their
    vertices (OBJ keeps separate vt indices), so the mesh has one UV chart."""
    out = ["# torus R=%g r=%g, %dx%d quads, CC0" % (R, r, nu, nv)]
    for j in range(nv + 1):
        for i in range(nu + 1):
            a = 2 * math.pi * i / nu
            b = 2 * math.pi * j / nv
            out.append("v %.6f %.6f %.6f" % ((R + r * math.cos(b)) * math.cos(a), r * math.sin(b),
                                             (R + r * math.cos(b)) * math.sin(a)))
    for j in range(nv + 1):
        for i in range(nu + 1):
            out.append("vt %.6f %.6f" % (i / nu * 4, j / nv))
    for j in range(nv):
        for i in range(nu):
            k = j * (nu + 1) + i + 1
            a, b, c, d = k, k + 1, k + nu + 2, k + nu + 1
            out.append("f %d/%d %d/%d %d/%d" % (a, a, b, b, c, c))
            out.append("f %d/%d %d/%d %d/%d" % (a, a, c, c, d, d))
    open(path, "w").write("\n".join(out) + "\n")


def scene(name, camera, objects, background=(0.55, 0.7, 0.9), comment=""):
    doc = {"comment": comment, "camera": camera, "background": list(background),
           "objects": objects}
    with open(os.path.join(HERE, name), "w") as f:
        json.dump(doc, f, indent=2)
        f.write("\n")


def scenes():
    horizon_cam = {"position": [0, 1, 0], "look_at": [0.5, 0.75, 3], "up": [0, 1, 0],
                   "fov_y": 60, "resolution": [1024, 768]}
    scene("plane_checker.json", horizon_cam,
          [{"name": "ground", "primitive": "plane", "texture": "textures/checker.png",
            "uv_transform": {"scale": 0.25, "rotate": 30}}],
          comment="A checkerboard on an infinite plane running to the horizon: the classic "
                  "aliasing case. One texture tile covers 4 x 4 world units.")
    scene("plane_checker_vector.json", horizon_cam,
          [{"name": "ground", "primitive": "plane", "texture": "../vector_checker.svg",
            "uv_transform": {"scale": 0.25, "rotate": 30}}],
          comment="plane_checker's checkerboard as vector art (samples/vector_checker.svg, "
                  "packed on the fly): the same view, exact edges instead of texels.")
    scene("plane_lines.json", horizon_cam,
          [{"name": "ground", "primitive": "plane", "texture": "textures/lines.png",
            "uv_transform": {"scale": 0.125, "rotate": 30}}],
          comment="Fine lines (1 texel wide, every 8 texels) on a plane to the horizon: moire.")
    scene("cylinder_text.json",
          {"position": [0, 1.6, 3.2], "look_at": [0, 0.5, 0], "fov_y": 45,
           "resolution": [800, 600]},
          [{"name": "column", "primitive": "cylinder", "texture": "textures/text.png",
            "transform": {"scale": [1, 1, 1], "rotate": [0, 200, 0]},
            "wrap": ["periodic", "clamp"]}],
          background=(0.2, 0.2, 0.25),
          comment="Text wrapped round an open cylinder (seen inside through its top): the seam "
                  "at u = 0 faces the camera's left.")
    scene("sphere_photo.json",
          {"position": [1.0, 1.7, 2.2], "look_at": [0, 0, 0], "fov_y": 45,
           "resolution": [800, 600]},
          [{"name": "planet", "primitive": "sphere", "texture": "textures/photo.png",
            "transform": {"rotate": [0, 160, 0]}, "wrap": ["periodic", "clamp"]}],
          background=(0.0, 0.0, 0.02),
          comment="A photo-like equirectangular map on a sphere, elevated so the north pole and "
                  "the seam (u = 0) are in view.")
    scene("torus_mesh.json",
          {"position": [0, 2.2, 3.4], "look_at": [0, 0.2, 0], "fov_y": 45,
           "resolution": [800, 600]},
          [{"name": "torus", "primitive": "mesh", "mesh": "torus.drc", "texture": "textures/tiles.png",
            "transform": {"translate": [0, 0.4, 0], "rotate": [20, 0, 0]}},
           {"name": "ball", "primitive": "sphere", "texture": "textures/checker.png",
            "transform": {"translate": [1.3, 0.35, 0.9], "scale": 0.35},
            "uv_transform": {"scale": [4, 2]}},
           {"name": "floor", "primitive": "quad", "texture": "textures/lines.png",
            "transform": {"translate": [-2.5, -0.2, -2.5], "scale": [5, 1, 5]},
            "uv_transform": {"scale": 2}}],
          comment="A Draco mesh (torus, UVs), a sphere and a finite quad: silhouettes between "
                  "objects and against the background.")
    scene("poster_far.json",
          {"position": [0.5, 0.5, 20], "look_at": [0.5, 0.4, 0], "fov_y": 45,
           "resolution": [1024, 768]},
          [{"name": "poster", "primitive": "quad", "texture": "textures/photo.png",
            "transform": {"rotate": [90, 0, 0], "scale": [1, 1, 0.5]}, "wrap": "clamp"}],
          comment="The photo on a poster 20 units away, about 64 pixels wide at 1024x768: the "
                  "view resolves an eighth of the texels across, so the viewer packs the texture "
                  "for it two levels coarser (docs/VIEWER.md, Model only what a scene needs).")
    scene("quad_vector.json",
          {"position": [0.4, 1.5, 2.0], "look_at": [0, 0, 0], "fov_y": 45,
           "resolution": [800, 600]},
          [{"name": "tiles", "primitive": "quad", "texture": "../adwaita-face-smile-big-symbolic.svg",
            "transform": {"translate": [-1, 0, -1], "scale": [2, 1, 2]},
            "uv_transform": {"scale": 3, "rotate": 15}}],
          comment="An SVG (curves, holes, transparency) tiled on a finite quad seen obliquely, "
                  "packed on the fly: the vector golden frame, cheap enough for every test run.")


def main():
    os.makedirs(TEX, exist_ok=True)
    checker()
    lines()
    text()
    photo()
    tiles()
    obj = os.path.join(HERE, "torus.obj")
    torus_obj(obj)
    subprocess.run(["draco_encoder", "-i", obj, "-o", os.path.join(HERE, "torus.drc"),
                    "-qp", "16", "-qt", "14", "-cl", "7"], check=True, stdout=subprocess.DEVNULL)
    os.remove(obj)  # the .drc is the sample; the OBJ is 16x larger
    pack = os.environ.get("AREAL_PACK")
    if pack:
        subprocess.run([pack, "pack", os.path.join(TEX, "checker.png"), "-o",
                        os.path.join(TEX, "checker.areal")], check=True)
    scenes()


if __name__ == "__main__":
    sys.exit(main())
