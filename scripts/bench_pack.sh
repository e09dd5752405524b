#!/usr/bin/env bash
# Packing speed and size against maketx (issue 2, "Raster packing").
#
# 1. Makes a deterministic 4096x4096 RGB8 PNG (fractal value noise plus grain: a noise-like
#    stand-in for a photo) and times `areal-pack pack` and `maketx` on it side by side,
#    interleaved, RUNS times each, both with 2 threads; wall time and peak RSS come from
#    /usr/bin/time -v; the medians are reported.
# 2. Packs every image in samples/ with both and compares the sizes with the source's
#    uncompressed size (W x H x channels x bytes per channel).
# Writes docs/bench/pack_table.md (the raw tables; docs/BENCHMARKS.md quotes them) and prints
# the same.
#
# Usage: scripts/bench_pack.sh [BUILD_DIR]     (default build-bench; areal-pack must be built)
# Env:   RUNS (3), WORK (BUILD_DIR/bench_pack), AREAL_PACK (path to the binary), MAKETX
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD="${1:-$ROOT/build-bench}"
RUNS="${RUNS:-3}"
WORK="${WORK:-$BUILD/bench_pack}"
MAKETX="${MAKETX:-maketx}"
PY=/usr/bin/python3  # Debian's OpenImageIO and numpy modules live here
OUT_MD="$ROOT/docs/bench/pack_table.md"

die() { echo "bench_pack.sh: $*" >&2; exit 1; }

if [[ -z "${AREAL_PACK:-}" ]]; then
    AREAL_PACK="$(find "$BUILD" -type f -name areal-pack -perm -u+x 2>/dev/null | head -n1)"
fi
[[ -n "$AREAL_PACK" && -x "$AREAL_PACK" ]] ||
    die "no areal-pack under $BUILD (build it, or set AREAL_PACK)"
command -v "$MAKETX" >/dev/null || die "maketx not found (apt-get install -y openimageio-tools)"
if [[ ! -x /usr/bin/time ]]; then
    echo "bench_pack.sh: installing GNU time for peak-RSS measurement" >&2
    apt-get install -y time >/dev/null ||
        die "/usr/bin/time missing and apt-get install time failed"
fi
mkdir -p "$WORK" "$(dirname "$OUT_MD")"

# areal-pack's thread option, if it has one (the default may already use every core).
PACK_THREADS=()
if "$AREAL_PACK" pack --help 2>&1 | grep -q -- '--threads'; then PACK_THREADS=(--threads 2); fi

# --- the 4096^2 test image -------------------------------------------------------------
BIG="$WORK/photo4096.png"
if [[ ! -s "$BIG" ]]; then
    echo "making $BIG" >&2
    "$PY" - "$BIG" "$ROOT/bench" <<'EOF'
import sys
import numpy as np
import OpenImageIO as oiio

sys.path.insert(0, sys.argv[2])
from raster_noise import value_noise  # the blocked-raster images' generator

n = 4096
rng = np.random.default_rng(20240601)
img = value_noise(rng, n, 3, (1024, 512, 256, 128, 64, 32, 16, 8, 4, 2))
img += rng.normal(0.0, 0.02, img.shape).astype(np.float32)  # sensor-like grain
u8 = np.clip(np.round(img * 255), 0, 255).astype(np.uint8)
out = oiio.ImageOutput.create(sys.argv[1])
spec = oiio.ImageSpec(n, n, 3, "uint8")
if not out or not out.open(sys.argv[1], spec) or not out.write_image(u8):
    sys.exit("cannot write " + sys.argv[1] + ": " + oiio.geterror())
out.close()
EOF
fi

# --- timing ----------------------------------------------------------------------------
# measure NAME OUTPUT CMD...: one run under /usr/bin/time -v; appends "wall_s rss_kb cpu_s"
# (cpu = user + system, less sensitive than wall time to other load) to $WORK/NAME.times.
measure() {
    local name="$1" output="$2"; shift 2
    rm -f "$output"
    /usr/bin/time -v -o "$WORK/$name.time" "$@" >"$WORK/$name.log" 2>&1 ||
        { cat "$WORK/$name.log" >&2; die "$name failed: $*"; }
    local wall rss
    wall="$(awk -F': ' '/Elapsed \(wall clock\)/ {print $2}' "$WORK/$name.time" |
            awk -F: '{ if (NF == 3) print $1*3600 + $2*60 + $3; else print $1*60 + $2 }')"
    rss="$(awk -F': ' '/Maximum resident set size/ {print $2}' "$WORK/$name.time")"
    cpu="$(awk -F': ' '/User time|System time/ {s += $2} END {print s}' "$WORK/$name.time")"
    echo "$wall $rss $cpu" >>"$WORK/$name.times"
}

median() {
    sort -g | awk '{ a[NR] = $1 }
                   END { print (NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2 }'
}

PACK_CMD=("$AREAL_PACK" pack "$BIG" -o "$WORK/photo4096.areal" "${PACK_THREADS[@]}")
MAKETX_CMD=("$MAKETX" --threads 2 "$BIG" -o "$WORK/photo4096.tx")
rm -f "$WORK/pack.times" "$WORK/maketx.times"
LOAD_BEFORE="$(cat /proc/loadavg)"
for ((r = 1; r <= RUNS; ++r)); do
    echo "run $r/$RUNS" >&2
    measure pack "$WORK/photo4096.areal" "${PACK_CMD[@]}"
    measure maketx "$WORK/photo4096.tx" "${MAKETX_CMD[@]}"
done
pack_wall="$(cut -d' ' -f1 "$WORK/pack.times" | median)"
pack_rss="$(cut -d' ' -f2 "$WORK/pack.times" | median)"
mtx_wall="$(cut -d' ' -f1 "$WORK/maketx.times" | median)"
mtx_rss="$(cut -d' ' -f2 "$WORK/maketx.times" | median)"
pack_cpu="$(cut -d' ' -f3 "$WORK/pack.times" | median)"
mtx_cpu="$(cut -d' ' -f3 "$WORK/maketx.times" | median)"
big_png="$(stat -c %s "$BIG")"
big_areal="$(stat -c %s "$WORK/photo4096.areal")"
big_tx="$(stat -c %s "$WORK/photo4096.tx")"

# --- sizes of the samples --------------------------------------------------------------
# source_bytes FILE: W x H x channels x bytes per channel, from OpenImageIO's header read.
source_bytes() {
    "$PY" -c '
import sys, OpenImageIO as oiio
i = oiio.ImageInput.open(sys.argv[1])
if not i: sys.exit("cannot read " + sys.argv[1] + ": " + oiio.geterror())
s = i.spec()
print(s.width * s.height * s.nchannels * s.format.size(), s.width, s.height, s.nchannels, s.format)
' "$1"
}

sample_rows=""
shopt -s nullglob
for src in "$ROOT"/samples/*.{png,jpg,jpeg,tif,tiff,exr}; do
    base="$(basename "$src")"
    read -r raw w h ch fmt < <(source_bytes "$src")
    "$AREAL_PACK" pack "$src" -o "$WORK/$base.areal" "${PACK_THREADS[@]}" \
        >"$WORK/sample.log" 2>&1 ||
        { cat "$WORK/sample.log" >&2; die "areal-pack failed on $src"; }
    "$MAKETX" --threads 2 "$src" -o "$WORK/$base.tx" >"$WORK/sample.log" 2>&1 ||
        { cat "$WORK/sample.log" >&2; die "maketx failed on $src"; }
    a="$(stat -c %s "$WORK/$base.areal")"
    t="$(stat -c %s "$WORK/$base.tx")"
    f="$(stat -c %s "$src")"
    sample_rows+="$(awk -v n="$base" -v w="$w" -v h="$h" -v ch="$ch" -v fm="$fmt" -v f="$f" \
        -v raw="$raw" -v a="$a" -v t="$t" 'BEGIN {
        printf "| %s | %dx%d, %d ch, %s | %d | %d | %d | %.2fx | %d | %.2fx |\n",
               n, w, h, ch, fm, f, raw, a, a / raw, t, a / t }')"$'\n'
done
[[ -n "$sample_rows" ]] || sample_rows="| (no images in samples/) | | | | | | | |"$'\n'

# --- report ----------------------------------------------------------------------------
cpu="$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')"
pack_runs="$(cut -d' ' -f1 "$WORK/pack.times" | paste -sd' ')"
mtx_runs="$(cut -d' ' -f1 "$WORK/maketx.times" | paste -sd' ')"
pack_cmd_text="$(echo areal-pack pack photo4096.png -o photo4096.areal "${PACK_THREADS[@]}")"
row() {  # row TOOL COMMAND WALL RUNS CPU RSS_KB OUTPUT_BYTES
    awk -v t="$1" -v c="$2" -v w="$3" -v runs="$4" -v u="$5" -v r="$6" -v o="$7" 'BEGIN {
        printf "| %s | `%s` | %.2f | %s | %.2f | %.0f | %d |\n", t, c, w, runs, u, r / 1024, o }'
}
{
    echo "# Packing: speed and size (raw tables from scripts/bench_pack.sh)"
    echo
    echo "Run $(date -u '+%Y-%m-%d %H:%M UTC') on $(nproc) cores ($cpu), load average" \
         "before: \`$LOAD_BEFORE\`, after: \`$(cat /proc/loadavg)\`." \
         "maketx $("$MAKETX" --version 2>&1 | head -n1);" \
         "areal-pack: \`$("$AREAL_PACK" --version 2>&1 | head -n1)\`."
    echo
    echo "## 4096 x 4096 RGB8 PNG ($big_png bytes; $RUNS runs each, interleaved; medians)"
    echo
    echo "| tool | command | wall s (median) | wall s (runs) | CPU s, user + sys (median) |" \
         "peak RSS MiB (median) | output bytes |"
    echo "|---|---|---:|---|---:|---:|---:|"
    row areal-pack "$pack_cmd_text" "$pack_wall" "$pack_runs" "$pack_cpu" "$pack_rss" \
        "$big_areal"
    row maketx "maketx --threads 2 photo4096.png -o photo4096.tx" "$mtx_wall" "$mtx_runs" \
        "$mtx_cpu" "$mtx_rss" "$big_tx"
    echo
    awk -v p="$pack_wall" -v m="$mtx_wall" 'BEGIN {
        printf "areal-pack / maketx wall time: %.2f (target: <= 1.00, %s)\n", p / m,
               (p <= m) ? "met" : "not met" }'
    echo
    echo "## Samples: packed size against the source"
    echo
    echo "| sample | source | file bytes | uncompressed bytes | .areal bytes |" \
         ".areal / uncompressed | maketx .tx bytes | .areal / .tx |"
    echo "|---|---|---:|---:|---:|---:|---:|---:|"
    printf '%s' "$sample_rows"
    echo
    echo "Uncompressed = W x H x channels x bytes per channel of the source." \
         "Target (issue 2): .areal <= 1.5x uncompressed."
} | tee "$OUT_MD"
