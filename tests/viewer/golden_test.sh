#!/bin/sh
# A sample scene's frame against its golden image (tests/viewer/golden/, made and verified
# by make_goldens.sh). Bounds, linear light: every pixel within 0.1 and RMSE within 0.01. The
# areal mode at delta 0.05 puts each pixel within delta x range (0.05 here) of the exact
# integral, so two correct renderers (say, a runtime that picks another cover) differ by at
# most 0.1; a broken seam, pole, silhouette or mapping moves whole regions and the RMSE.
# On failure the heat-map of the difference is written beside the frame.
# Usage: golden_test.sh AREAL_VIEW SCENE GOLDEN OUT_DIR
set -eu
view=$1 scene=$2 golden=$3 out=$4
name=$(basename "$golden" .png)
mkdir -p "$out"
"$view" "$scene" --size 96x72 -o "$out/$name.png" --quiet
"$view" --compare "$out/$name.png" "$golden" --max-diff 0.1 --max-rmse 0.01 --diff-out "$out/${name}_diff.png"
