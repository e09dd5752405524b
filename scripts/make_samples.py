#!/usr/bin/python3
"""Generates the raster samples in samples/ (our own images, CC0).

Usage: /usr/bin/python3 scripts/make_samples.py [OUTPUT_DIR]   (default: samples/)

Needs numpy and Debian's OpenImageIO Python module (python3-openimageio), which is why it
runs with /usr/bin/python3. The output is deterministic: no random numbers, no timestamps.

  checker.png        256x256 RGB, 8-bit sRGB: a two-tone checkerboard of 32-texel squares,
                     the classic aliasing test (its exact box filter is known in closed form)
  sprite_rgba.png    300x200 RGBA, 8-bit sRGB with straight alpha: a soft-edged disc over
                     a colour ramp, transparent outside (non-power-of-two, tests alpha)
  gradient16.tif     320x240 RGB, 16-bit sRGB: smooth ramps that 8 bits would band
  zoneplate_half.exr 256x256 RGBA, half float, linear premultiplied: a zone plate with a
                     hot spot brighter than 1 (HDR) and an alpha falloff
"""
import math
import os
import sys

import numpy as np
import OpenImageIO as oiio


def write(path, pixels, fmt, attrs=None):
    h, w, c = pixels.shape
    spec = oiio.ImageSpec(w, h, c, fmt)
    # OIIO stamps TIFF and EXR with the current time unless told a DateTime; a fixed one
    # keeps the files byte-identical from run to run.
    spec.attribute("DateTime", "2000:01:01 00:00:00")
    for k, v in (attrs or {}).items():
        spec.attribute(k, v)
    out = oiio.ImageOutput.create(path)
    if out is None or not out.open(path, spec):
        sys.exit("cannot write %s: %s" % (path, oiio.geterror()))
    if not out.write_image(pixels):
        sys.exit("cannot write %s: %s" % (path, out.geterror()))
    out.close()


def checker():
    y, x = np.mgrid[0:256, 0:256]
    on = ((x // 32 + y // 32) % 2).astype(bool)
    img = np.empty((256, 256, 3), np.uint8)
    img[on] = (230, 200, 60)
    img[~on] = (30, 60, 120)
    return img


def sprite():
    h, w = 200, 300
    y, x = np.mgrid[0:h, 0:w].astype(np.float64)
    r = np.hypot(x - 150.5, y - 100.5) / 80.0
    alpha = np.clip((1.0 - r) * 4.0, 0.0, 1.0)  # opaque disc, 20-texel soft edge
    img = np.zeros((h, w, 4), np.float64)
    img[..., 0] = x / (w - 1)
    img[..., 1] = y / (h - 1)
    img[..., 2] = 1.0 - x / (w - 1)
    img[..., 3] = alpha
    # Straight (unassociated) alpha: colour is kept where alpha is 0 too, as PNG stores it.
    return np.round(img * 255.0).astype(np.uint8)


def gradient16():
    h, w = 240, 320
    y, x = np.mgrid[0:h, 0:w].astype(np.float64)
    img = np.empty((h, w, 3), np.float64)
    img[..., 0] = x / (w - 1)
    img[..., 1] = y / (h - 1)
    img[..., 2] = 0.5 + 0.5 * np.sin(2 * math.pi * (x + y) / (w + h))
    return np.round(img * 65535.0).astype(np.uint16)


def zoneplate():
    n = 256
    y, x = np.mgrid[0:n, 0:n].astype(np.float64)
    u, v = (x + 0.5) / n - 0.5, (y + 0.5) / n - 0.5
    z = 0.5 + 0.5 * np.cos(math.pi * n * (u * u + v * v))
    spot = 20.0 * np.exp(-((u - 0.25) ** 2 + (v + 0.25) ** 2) / 0.001)
    alpha = np.clip(1.2 - 2.0 * np.hypot(u, v), 0.0, 1.0)
    img = np.empty((n, n, 4), np.float64)
    img[..., 0] = (z + spot) * alpha  # premultiplied, as OpenEXR stores colour
    img[..., 1] = z * alpha
    img[..., 2] = (1.0 - z) * alpha
    img[..., 3] = alpha
    return img.astype(np.float32)


def main():
    root = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "samples")
    out = sys.argv[1] if len(sys.argv) > 1 else root
    os.makedirs(out, exist_ok=True)
    write(os.path.join(out, "checker.png"), checker(), "uint8")
    write(os.path.join(out, "sprite_rgba.png"), sprite(), "uint8",
          {"oiio:UnassociatedAlpha": 1})
    write(os.path.join(out, "gradient16.tif"), gradient16(), "uint16",
          {"compression": "zip"})
    write(os.path.join(out, "zoneplate_half.exr"), zoneplate(), "half",
          {"compression": "zip"})
    for name in sorted(os.listdir(out)):
        if name.endswith((".png", ".tif", ".exr")):
            print("%-20s %8d bytes" % (name, os.path.getsize(os.path.join(out, name))))


if __name__ == "__main__":
    main()
