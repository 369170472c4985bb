#!/usr/bin/env bash
# Builds the library and the unit tests with ThreadSanitizer and runs the tests whose code runs
# on several threads (the full-frame sweep's passes, DetectorParams::threads): any data race
# fails the run. Exits non-zero on any failure.
# Usage: tests/tsan.sh [build-dir]   (default: build-tsan)
set -euo pipefail
cd "$(dirname "$0")/.."
source tests/deps.sh
ensure_packages
dir="${1:-build-tsan}"
if [ ! -f "$dir/build.ninja" ]; then
    meson setup "$dir" --buildtype=debugoptimized -Dgst=disabled -Dbenchmarks=false \
        -Db_sanitize=thread
fi
ninja -C "$dir" -j "$(nproc)" tests/unit/unit_tests
export TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1
"$dir/tests/unit/unit_tests" --gtest_filter='Detector.ASweepOnSeveralThreads*:Detector.FastAndPlain*'
