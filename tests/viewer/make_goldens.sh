#!/bin/sh
# Regenerates tests/viewer/golden/*.png (96x72, areal mode, delta 0.05) and verifies each
# against an independent reference: the same scene by 32x32 supersampling (1024 point samples
# per pixel, no footprint quads, no runtime cover). Prints the comparison; the golden is only
# accepted if it is within RMSE 0.03 of the supersampled frame (the remaining difference is the
# point-sampled aliasing left in 32x32 at the horizon and the texture-area vs screen-area
# weighting inside a pixel).
# Usage: tests/viewer/make_goldens.sh build/DIR/viewer/areal-view
set -eu
view=$1
here=$(cd "$(dirname "$0")" && pwd)
scenes="$here/../../samples/scenes"
tmp=$(mktemp -d)
for s in plane_checker plane_checker_vector plane_lines plane_vector cylinder_text sphere_photo torus_mesh \
    quad_vector poster_far; do
    "$view" "$scenes/$s.json" --size 96x72 -o "$here/golden/$s.png" --quiet
    "$view" "$scenes/$s.json" --size 96x72 --mode ss --ss 32 -o "$tmp/$s.ss32.png" --quiet
    "$view" --compare "$here/golden/$s.png" "$tmp/$s.ss32.png" --max-rmse 0.03
done
rm -rf "$tmp"
