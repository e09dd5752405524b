#!/usr/bin/env bash
# The whole test suite, from a clean clone: installs the dependencies (a no-op when present),
# configures a Release build with warnings as errors, builds it on every core and runs CTest.
# Exits non-zero if any step or any test fails. .ci/run calls exactly this.
#
# Usage: scripts/test.sh [CTEST_ARGS...]     e.g. scripts/test.sh -R runtime
# Environment:
#   AREAL_BUILD_DIR   build directory (default: <repo>/build/ci)
#   AREAL_JOBS        build and test parallelism (default: all cores)
#   AREAL_SKIP_DEPS=1 skip scripts/install-deps.sh
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${AREAL_BUILD_DIR:-$root/build/ci}"
jobs="${AREAL_JOBS:-$(nproc 2>/dev/null || echo 2)}"

step() { printf '\n== %s\n' "$*"; }
start=$(date +%s)

if [ "${AREAL_SKIP_DEPS:-0}" != 1 ]; then
    step "dependencies"
    "$root/scripts/install-deps.sh"
fi

step "configure ($build)"
cmake -S "$root" -B "$build" -G Ninja \
    -DCMAKE_BUILD_TYPE=Release -DAREAL_WERROR=ON \
    -DAREAL_BUILD_TOOLS=ON -DAREAL_BUILD_TESTS=ON -DAREAL_BUILD_BENCH=ON

step "build (-j $jobs)"
cmake --build "$build" --parallel "$jobs"

step "test (-j $jobs)"
status=0
# --timeout: a hung test fails instead of stalling CI; no single test should come close.
ctest --test-dir "$build" --output-on-failure --parallel "$jobs" --timeout 600 \
    --no-tests=error "$@" || status=$?

printf '\n== done in %ds: %s\n' "$(($(date +%s) - start))" \
    "$([ "$status" -eq 0 ] && echo "all tests passed" || echo "FAILURES (ctest exit $status)")"
exit "$status"
