#!/usr/bin/python3
"""The 4096^2 noise images of the blocked-raster measurements (issue 11; notes/H6.md).

Fractal value noise, 8 octaves (lattice spacing 256 down to 2 texels, amplitude x0.6 per
octave, smoothstep), each channel its own lattice, normalised to [0, 1], plus sensor-like
grain (normal, sigma 0.02): a photo-like image with no uniform areas. Deterministic (numpy
default_rng(20261215)). Writes noise_rgb8.png, noise_rgba8.png (alpha is a fourth noise
channel), noise_rgb16.tif, noise_rgb_half.exr, noise_rgb_float.exr into the given folder.

Usage: /usr/bin/python3 bench/raster_noise.py OUT_DIR [SIDE]
"""
import sys

import numpy as np
import OpenImageIO as oiio


def value_noise(rng, n, channels, spacings):
    """Periodic fractal value noise, n x n x channels in [0, 1]: per channel and octave a
    lattice of the given spacing (texels), smoothstep-interpolated, amplitude x0.6 per octave,
    normalised. Draws from rng in channel-then-octave order (so a seed gives one image)."""
    x = np.arange(n, dtype=np.float32) + 0.5
    img = np.zeros((n, n, channels), np.float32)
    for c in range(channels):
        acc = np.zeros((n, n), np.float32)
        amp = 1.0
        for spacing in spacings:
            cells = n // spacing
            lat = rng.random((cells + 1, cells + 1), dtype=np.float32)
            lat[-1, :] = lat[0, :]
            lat[:, -1] = lat[:, 0]
            f = x / spacing
            i = np.floor(f).astype(np.int64)
            t = (f - i).astype(np.float32)
            t = t * t * (3 - 2 * t)
            top = lat[i][:, i] * (1 - t)[None, :] + lat[i][:, i + 1] * t[None, :]
            bot = lat[i + 1][:, i] * (1 - t)[None, :] + lat[i + 1][:, i + 1] * t[None, :]
            acc += amp * (top * (1 - t)[:, None] + bot * t[:, None])
            amp *= 0.6
        acc = (acc - acc.min()) / (acc.max() - acc.min())
        img[:, :, c] = acc
    return img


def write(out_dir, name, data, fmt, channels, extra=None):
    path = out_dir + "/" + name
    n = data.shape[0]
    spec = oiio.ImageSpec(n, n, channels, fmt)
    for k, v in (extra or {}).items():
        spec.attribute(k, v)
    out = oiio.ImageOutput.create(path)
    if not out or not out.open(path, spec) or not out.write_image(data):
        sys.exit("cannot write " + path + ": " + oiio.geterror())
    out.close()


def main():
    out_dir = sys.argv[1]
    n = int(sys.argv[2]) if len(sys.argv) > 2 else 4096
    rng = np.random.default_rng(20261215)
    img = value_noise(rng, n, 4, (256, 128, 64, 32, 16, 8, 4, 2))
    img += rng.normal(0.0, 0.02, img.shape).astype(np.float32)
    img = np.clip(img, 0.0, 1.0)
    rgb = img[:, :, :3]
    write(out_dir, "noise_rgb8.png", np.round(rgb * 255).astype(np.uint8), "uint8", 3)
    write(out_dir, "noise_rgba8.png", np.round(img * 255).astype(np.uint8), "uint8", 4)
    write(out_dir, "noise_rgb16.tif", np.round(rgb * 65535).astype(np.uint16), "uint16", 3,
          {"compression": "zip"})
    write(out_dir, "noise_rgb_half.exr", rgb.astype(np.float16), "half", 3)
    write(out_dir, "noise_rgb_float.exr", rgb, "float", 3)


if __name__ == "__main__":
    main()
