#!/bin/bash
# Builds the libFuzzer harnesses of tests/fuzz (clang, -fsanitize=fuzzer,address,undefined)
# in build/fuzz and runs each for a chosen time (docs/FAULTS.md, "Fuzzing").
#
#   scripts/fuzz.sh [SECONDS] [HARNESS...]   run each harness SECONDS (default 60); harnesses:
#                                            reader reader_fixcrc query query_small import
#                                            (default: all)
#   scripts/fuzz.sh --runs N [HARNESS...]    run each for N inputs instead of a time
#   scripts/fuzz.sh --seeds                  regenerate the committed seeds (tests/fuzz/corpus)
#
# New inputs and crash artifacts go to build/fuzz/tests/fuzz/work_<harness>/ (never into the
# committed corpus); a crash ends that harness with a non-zero status and its reproducer path.
# Environment: AREAL_FUZZ_BUILD (build directory), AREAL_FUZZ_JOBS (parallel build jobs),
# AREAL_FUZZ_ARGS (more libFuzzer flags, e.g. "-runs=1000000" beside a time: whichever comes
# first ends the run).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${AREAL_FUZZ_BUILD:-$root/build/fuzz}
jobs=${AREAL_FUZZ_JOBS:-2}
if ! command -v clang++ >/dev/null; then
    echo "fuzz.sh: clang++ not found (Debian: apt-get install clang)" >&2
    exit 1
fi
limit=(-max_total_time=60)
mode=run
if [[ ${1:-} == --seeds ]]; then
    mode=seeds
    shift
elif [[ ${1:-} == --runs ]]; then
    limit=(-runs="$2")
    shift 2
elif [[ ${1:-} =~ ^[0-9]+$ ]]; then
    limit=(-max_total_time="$1")
    shift
fi
harnesses=("$@")
[[ ${#harnesses[@]} -gt 0 ]] || harnesses=(reader reader_fixcrc query query_small import)
read -r -a extra <<<"${AREAL_FUZZ_ARGS:-}"

CC=clang CXX=clang++ cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DAREAL_FUZZ=ON -DAREAL_WERROR=OFF -DAREAL_BUILD_BENCH=OFF >/dev/null
if [[ $mode == seeds ]]; then
    # The seed writer needs no instrumentation, but building it here keeps one build tree.
    cmake --build "$build" --target fuzz_make_seeds -j "$jobs"
    "$build/tests/fuzz/fuzz_make_seeds" "$root/tests/fuzz/corpus"
    exit 0
fi
targets=()
for h in "${harnesses[@]}"; do targets+=("fuzz_$h"); done
cmake --build "$build" --target "${targets[@]}" -j "$jobs"

# OpenImageIO 2.4's PNG reader leaks a string when libpng longjmps out of a read: a known
# third-party leak, suppressed as in the packer tests.
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$root/tests/packer/lsan.supp:fast_unwind_on_malloc=0}
# A UBSan report is a crash (the build does not pass -fno-sanitize-recover): libFuzzer keeps
# the input and the run stops, instead of a line in the log and the run going on.
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}
status=0
for h in "${harnesses[@]}"; do
    corpus=$root/tests/fuzz/corpus/$h
    [[ $h == reader_fixcrc ]] && corpus=$root/tests/fuzz/corpus/reader
    [[ $h == query_small ]] && corpus=$root/tests/fuzz/corpus/query
    work=$build/tests/fuzz/work_$h
    mkdir -p "$work"
    log=$build/tests/fuzz/$h.log
    echo "== $h: ${limit[*]} ${extra[*]} (log: $log)"
    start=$(date +%s)
    if ! "$build/tests/fuzz/fuzz_$h" "${limit[@]}" ${extra[@]+"${extra[@]}"} -rss_limit_mb=2048 \
        -print_final_stats=1 \
        -artifact_prefix="$work/" "$work" "$corpus" >"$log" 2>&1; then
        status=1
        echo "   FAILED: see $log" >&2
    fi
    end=$(date +%s)
    runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo 0)
    speed=$(grep -o 'stat::average_exec_per_sec: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo 0)
    units=$(grep -o 'stat::new_units_added: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo 0)
    slowest=$(grep -o 'stat::slowest_unit_time_sec: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo 0)
    reports=$(grep -c -e 'runtime error:' -e 'ERROR: AddressSanitizer' -e 'ERROR: LeakSanitizer' \
        -e 'ERROR: libFuzzer' "$log" || true)
    echo "   $runs executions in $((end - start)) s ($speed exec/s), $units new units," \
        "slowest input ${slowest} s, $reports sanitizer/libFuzzer reports"
done
exit $status
