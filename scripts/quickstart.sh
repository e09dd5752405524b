#!/usr/bin/env bash
# The main job on a shipped sample, from a clean clone: installs the dependencies (a no-op
# when present), configures and builds a Release areal-pack, packs a texture from samples/,
# prints what was packed (areal-pack info), renders the packed texture back to an image at
# the source's size (every pixel the exact mean over its square: a round trip) and at half
# size (an exact box-filtered resize); then packs an SVG sample (vector art composed exactly
# into a tree) and renders it at its own size, renders a sample 3D scene headless with the
# viewer (areal-view), and says where the files are.
#
# Usage: scripts/quickstart.sh [IMAGE]      (default: samples/sprite_rgba.png, else the first
#                                            image in samples/)
# Environment:
#   AREAL_BUILD_DIR   build directory (default: <repo>/build/quickstart)
#   AREAL_OUT_DIR     where the packed texture and the render go (default: <repo>/out/quickstart)
#   AREAL_JOBS        build parallelism (default: all cores)
#   AREAL_SKIP_DEPS=1 skip scripts/install-deps.sh
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${AREAL_BUILD_DIR:-$root/build/quickstart}"
out="${AREAL_OUT_DIR:-$root/out/quickstart}"
jobs="${AREAL_JOBS:-$(nproc 2>/dev/null || echo 2)}"

step() { printf '\n== %s\n' "$*"; }
die() {
    echo "quickstart.sh: $*" >&2
    exit 1
}

# Resolve the input before anything slow, so a wrong argument fails at once.
if [ $# -gt 1 ]; then
    die "usage: scripts/quickstart.sh [IMAGE]"
elif [ $# -eq 1 ]; then
    [ -f "$1" ] || die "no such file: $1"
    sample="$(cd "$(dirname "$1")" && pwd)/$(basename "$1")"
else
    sample=""
    # sprite_rgba.png shows the most (a non-power-of-two size, straight alpha, sRGB); any
    # other image in samples/ will do.
    for f in "$root"/samples/sprite_rgba.png "$root"/samples/*.png "$root"/samples/*.exr \
        "$root"/samples/*.tif "$root"/samples/*.tiff "$root"/samples/*.jpg "$root"/samples/*.jpeg; do
        if [ -f "$f" ]; then
            sample="$f"
            break
        fi
    done
    [ -n "$sample" ] || die "no image (png, exr, tif, jpg) found in $root/samples/"
fi

if [ "${AREAL_SKIP_DEPS:-0}" != 1 ]; then
    step "dependencies"
    "$root/scripts/install-deps.sh"
fi

step "configure ($build)"
# Only the tools: the quick start needs neither the test suite nor the benchmarks.
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
    -DAREAL_BUILD_TOOLS=ON -DAREAL_BUILD_TESTS=OFF -DAREAL_BUILD_BENCH=OFF

step "build areal-pack and areal-view (-j $jobs)"
cmake --build "$build" --parallel "$jobs" --target areal-pack areal-view

pack="$build/packer/areal-pack"
[ -x "$pack" ] || pack="$(find "$build" -type f -name areal-pack -perm -u+x | head -n 1)"
[ -n "$pack" ] && [ -x "$pack" ] || die "areal-pack was not built under $build"

mkdir -p "$out"
name="$(basename "${sample%.*}")"
packed="$out/$name.areal"
# An EXR source renders to EXR (linear, no clipping), anything else to 8-bit sRGB PNG.
case "${sample,,}" in
    *.exr) render="$out/$name.render.exr" ;;
    *) render="$out/$name.render.png" ;;
esac

step "pack $sample"
t0=$(date +%s%N)
"$pack" pack "$sample" -o "$packed"
t1=$(date +%s%N)
printf 'packed in %d ms\n' "$(((t1 - t0) / 1000000))"

# The default payload is the compact one (SPEC 3.6: texels on a 2^-16 grid, uniform squares
# collapsed); the exact 64-bit table (SPEC 3.3) is the option for bit-exact integrals.
exact="$out/$name.exact64.areal"
step "pack $sample --payload exact64"
"$pack" pack "$sample" -o "$exact" --payload exact64

step "info $packed"
"$pack" info "$packed"

# Render at the source's own size when iinfo can tell it ("file : W x H, 3 channel, uint8
# png"), so the render is a texel-for-texel round trip; otherwise 512x512.
size="512x512"
dims=""
source_type=""
if command -v iinfo >/dev/null 2>&1; then
    line="$(iinfo "$sample" 2>/dev/null | head -n 1)"
    dims="$(printf '%s\n' "$line" | sed -n 's/.*: *\([0-9]\+\) x *\([0-9]\+\).*/\1x\2/p')"
    source_type="$(printf '%s\n' "$line" | sed -n 's/.*channel, *\([a-z0-9]\+\) .*/\1/p')"
    [ -n "$dims" ] && size="$dims"
fi

step "render $size"
"$pack" render "$packed" -o "$render" --size "$size"

# At the source's own size every pixel is the mean over exactly one texel, so an 8-bit source
# rendered to PNG, or an EXR rendered to EXR, comes back unchanged but for the 2^-16 grid
# (a few pixels one 8-bit code off): show it (informational; the tests check it strictly).
if [ -n "$dims" ] && command -v oiiotool >/dev/null 2>&1 &&
    { [ "$source_type" = uint8 ] || [ "${render##*.}" = exr ]; }; then
    step "compare render with source (oiiotool --diff)"
    { oiiotool "$sample" "$render" --diff 2>&1 || true; } | grep -v '^Computing diff' |
        sed 's/^/  /' || true
fi

# Half the size: every pixel the exact mean over a 2x2-texel square (an exact box resize).
half=""
if [ -n "$dims" ]; then
    w="${dims%x*}"
    h="${dims#*x}"
    hw=$(((w + 1) / 2))
    hh=$(((h + 1) / 2))
    half="$out/$name.half.${render##*.}"
    step "render ${hw}x${hh} (exact box-filtered resize)"
    "$pack" render "$packed" -o "$half" --size "${hw}x${hh}"
fi

# Vector art: an SVG composed exactly (CGAL) into a tree of classification squares whose
# leaves keep their local boundaries; rendered at the SVG's own width x height.
svg="$root/samples/vector_map.svg"
svg_packed="$out/vector_map.areal"
svg_render="$out/vector_map.render.png"
step "pack $svg"
"$pack" pack "$svg" -o "$svg_packed"
"$pack" info "$svg_packed" | sed -n '1,12p'
step "render $svg_packed (the SVG's own size)"
"$pack" render "$svg_packed" -o "$svg_render"

# The viewer, headless: corner rays through Embree, each pixel's footprint quad integrated.
view="$build/viewer/areal-view"
scene="$root/samples/scenes/sphere_photo.json"
frame="$out/sphere_photo.png"
step "areal-view $scene (headless, areal filtering, delta 0.05)"
"$view" "$scene" -o "$frame" --size 640x480

src_bytes=$(stat -c %s "$sample")
packed_bytes=$(stat -c %s "$packed")
step "files"
printf '  source:  %s (%d bytes on disk)\n' "$sample" "$src_bytes"
printf '  packed:  %s (%d bytes, blocked 2^-16 payload)\n' "$packed" "$packed_bytes"
printf '  exact:   %s (%d bytes, exact 64-bit table)\n' "$exact" "$(stat -c %s "$exact")"
printf '  render:  %s (%s, each pixel the exact mean over its square)\n' "$render" "$size"
[ -z "$half" ] || printf '  resize:  %s (%dx%d)\n' "$half" "$hw" "$hh"
printf '  svg:     %s -> %s (%d bytes) -> %s\n' "$svg" "$svg_packed" \
    "$(stat -c %s "$svg_packed")" "$svg_render"
printf '  viewer:  %s (samples/scenes/sphere_photo.json, 640x480)\n' "$frame"
printf '  tools:   %s, %s (try --help)\n' "$pack" "$view"
