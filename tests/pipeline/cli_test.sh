#!/usr/bin/env bash
# areal-pack pack as a pipeline runs it: several inputs, a bad file in the middle, a manifest,
# --update, --depfile, --progress and --quiet. Usage: cli_test.sh AREAL_PACK WORK_DIR SAMPLES
set -u
tool=$1 work=$2 samples=$3
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
failures=0
check() {  # check DESCRIPTION COMMAND...: runs the command, counts a failure
    if "${@:2}"; then echo "ok: $1"; else echo "FAILED: $1"; failures=$((failures + 1)); fi
}
cp "$samples/checker.png" a.png
cp "$samples/sprite_rgba.png" "my tex.png"
cp "$samples/gradient16.tif" c.tif
echo "not an image" > bad.png

# A bad file in the middle: its one error line, the others pack, exit 1, a summary.
"$tool" pack a.png bad.png c.tif -o out/ >stdout.txt 2>stderr.txt
check "exit status 1 when one file fails" test $? -eq 1
check "one error line naming bad.png, then the summary" \
    bash -c '[ "$(wc -l <stderr.txt)" -eq 2 ] &&
             grep -q "^areal-pack: error: .*bad\.png" stderr.txt &&
             [ "$(tail -n 1 stderr.txt)" = "areal-pack: 3 files: 2 packed, 0 up to date, 1 failed" ]'
check "the good files packed" test -s out/a.areal -a -s out/c.areal
check "no output for the bad file" test ! -e out/bad.areal
check "a line per packed file on stdout" bash -c '[ "$(grep -c "^packed " stdout.txt)" -eq 2 ]'

# --progress=always into a pipe: plain progress lines, first and last in the documented format.
"$tool" pack a.png c.tif "my tex.png" -o prog/ --progress=always --quiet 2>progress.txt >quiet.txt
check "progress=always exit 0" test $? -eq 0
check "quiet: nothing on stdout" test ! -s quiet.txt
num='[0-9]+(\.[0-9])? (B|KiB|MiB|GiB)'
check "progress lines' format" bash -c "
    head -n 1 progress.txt | grep -Eq '^progress: 0/3 files, 0 B of $num, 0 B/s, ETA \\?\$' &&
    tail -n 1 progress.txt | grep -Eq '^progress: 3/3 files, ($num) of \\1, $num/s, ETA 0:00\$' &&
    ! grep -vq '^progress: ' progress.txt"
"$tool" pack a.png -o auto.areal 2>auto.txt >/dev/null
check "progress=auto on a pipe prints nothing" test ! -s auto.txt

# --update: the second run skips both; new options or a newer input repack.
"$tool" pack a.png c.tif -o upd/ -u >u1.txt 2>&1
"$tool" pack a.png c.tif -o upd/ -u >u2.txt 2>&1
check "update: second run is up to date" \
    bash -c 'grep -qx "up to date: upd/a.areal" u2.txt && grep -qx "areal-pack: 2 files: 0 packed, 2 up to date, 0 failed" u2.txt'
"$tool" pack a.png c.tif -o upd/ -u --colorspace linear >u3.txt 2>&1
check "update: other options repack" grep -qx "areal-pack: 2 files: 2 packed, 0 up to date, 0 failed" u3.txt
sleep 0.02; touch c.tif
"$tool" pack a.png c.tif -o upd/ -u --colorspace linear >u4.txt 2>&1
check "update: a touched input repacks alone" grep -qx "areal-pack: 2 files: 1 packed, 1 up to date, 0 failed" u4.txt
"$tool" info upd/a.areal >info.txt
check "info shows the build key" grep -Eq "^  areal\.build-key = [0-9a-f]{64}$" info.txt
check "info shows the options" grep -qx "  areal.options = colorspace=linear;payload=blocked;max-level=-1;finest-footprint=0" info.txt

# --depfile: one rule per output, Make escapes.
"$tool" pack a.png "my tex.png" -o dep/ --depfile dep/textures.d --quiet
printf '%s\n' 'dep/a.areal: a.png' 'dep/my\ tex.areal: my\ tex.png' >expected.d
check "depfile contents" cmp dep/textures.d expected.d
"$tool" pack a.png -o single.areal --depfile single.d --quiet
check "single-output depfile" bash -c '[ "$(cat single.d)" = "single.areal: a.png" ]'

# A manifest with per-entry options; a bad manifest is one error line.
cat >manifest.json <<'JSON'
{"defaults": {"colorspace": "srgb"},
 "textures": [{"input": "a.png", "output": "man/first.areal"},
              {"input": "c.tif", "colorspace": "linear"}]}
JSON
"$tool" pack --manifest manifest.json -o man >man.txt 2>&1
check "manifest packs" test -s man/first.areal -a -s man/c.areal
check "manifest options per entry" bash -c '"$0" info man/c.areal | grep -q "^  areal.options = colorspace=linear;"' "$tool"
echo '[{"input": "a.png", "colourspace": "srgb"}]' >typo.json
"$tool" pack --manifest typo.json -o man 2>typo.txt
check "bad manifest: exit 1" test $? -eq 1
check "bad manifest: one line naming the key" \
    bash -c '[ "$(wc -l <typo.txt)" -eq 1 ] && grep -q "unknown key .colourspace." typo.txt'
"$tool" pack -o x/ 2>usage.txt
check "no inputs: usage error 2" test $? -eq 2

# Determinism across thread counts and order.
"$tool" pack c.tif a.png -o t1/ --threads 1 --jobs 1 --quiet
"$tool" pack a.png c.tif -o t2/ --threads 2 --jobs 2 --quiet
check "same bytes whatever the order and threads" bash -c 'cmp t1/a.areal t2/a.areal && cmp t1/c.areal t2/c.areal'

echo "$failures failure(s)"
[ "$failures" -eq 0 ]
