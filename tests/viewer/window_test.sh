#!/bin/sh
# The real window under Xvfb: renders SCENE headless, then opens the window on a virtual X
# server, waits for its first complete full-resolution frame, saves the window's pixels and
# compares them with the headless frame. The window shows the same 8-bit sRGB pixels 1:1
# (nearest filtering, no overlay in screenshot mode), so they must match; the bound 0.01
# (linear) leaves room for a driver's rounding and catches a flipped, shifted or stale frame.
# Usage: window_test.sh AREAL_VIEW SCENE OUT_DIR
set -eu
view=$1 scene=$2 out=$3
mkdir -p "$out"
"$view" "$scene" --size 64x48 -o "$out/headless.png" --quiet
xvfb-run -a -s "-screen 0 320x240x24" \
    "$view" "$scene" --size 64x48 --window --screenshot-after 1 -o "$out/window.png"
"$view" --compare "$out/window.png" "$out/headless.png" --max-diff 0.01 --diff-out "$out/window_diff.png"
