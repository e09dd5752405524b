#!/usr/bin/env bash
# Issue 12 benchmark: packing a directory of 200 generated textures (PNG u8, TIFF u16, EXR
# half; 64 to 512 texels a side; noise, gradients, checkers) with one `areal-pack pack`
# process against a shell loop of single packs. Wall time and peak memory from
# /usr/bin/time -v. Usage: bench/batch_pack.sh AREAL_PACK [WORK_DIR] [COUNT]
set -euo pipefail
tool=$(realpath "$1")
work=${2:-/tmp/areal_batch_bench}
count=${3:-200}
rm -rf "$work" && mkdir -p "$work/in" && cd "$work"
sizes=(64 96 128 192 256 384 512)
for ((i = 0; i < count; i++)); do
    s=${sizes[$((i % ${#sizes[@]}))]}
    case $((i % 3)) in
        0) ext=png type=uint8 ;;
        1) ext=tif type=uint16 ;;
        2) ext=exr type=half ;;
    esac
    case $((i % 4)) in
        0) pattern="noise:type=uniform:min=0:max=1:seed=$i" ;;
        1) pattern="fill:topleft=0,0,0:topright=1,0,0:bottomleft=0,1,0:bottomright=$((i % 2)),1,1" ;;
        2) pattern="checker:width=$((4 + i % 13)):height=$((4 + i % 7))" ;;
        3) pattern="constant:color=0.25,0.5,$((i % 2))" ;;
    esac
    oiiotool --pattern "$pattern" "${s}x$((s - (i % 5) * 8))" 3 -d "$type" -o "in/t$(printf %03d "$i").$ext"
done
bytes=$(du -sb in | cut -f1)
echo "inputs: $count files, $bytes bytes on disk"

measure() {  # measure NAME COMMAND...: prints wall seconds and peak RSS (KiB)
    local name=$1
    shift
    /usr/bin/time -v "$@" >/dev/null 2>"time_$name.txt" || { cat "time_$name.txt"; exit 1; }
    local wall rss
    wall=$(grep "Elapsed (wall clock)" "time_$name.txt" | sed 's/.*: //')
    rss=$(grep "Maximum resident set size" "time_$name.txt" | sed 's/.*: //')
    echo "$name: wall $wall, peak RSS $rss KiB"
}
measure one_process "$tool" pack in/* -o out_batch/ --quiet
measure shell_loop bash -c 'mkdir -p out_loop; for f in in/*; do b=${f##*/}; "$0" pack "$f" -o "out_loop/${b%.*}.areal" >/dev/null || exit 1; done' "$tool"
measure one_process_update "$tool" pack in/* -o out_batch/ --quiet -u
# Same bytes either way.
for f in out_batch/*.areal; do cmp -s "$f" "out_loop/${f##*/}" || { echo "DIFFER: $f"; exit 1; }; done
echo "outputs identical ($(ls out_batch | wc -l) files)"
