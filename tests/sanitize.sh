#!/usr/bin/env bash
# Builds the library, the command-line tool and the unit tests with AddressSanitizer and
# UndefinedBehaviorSanitizer (leak checks on) and runs the unit and command-line tests under
# them: any invalid access, leak or undefined behaviour fails the run. The GStreamer element is
# left out (GStreamer's own allocations would drown the report). Exits non-zero on any failure.
# Usage: tests/sanitize.sh [build-dir]   (default: build-sanitize)
set -euo pipefail
cd "$(dirname "$0")/.."
source tests/deps.sh
ensure_packages
dir="${1:-build-sanitize}"
if [ ! -f "$dir/build.ninja" ]; then
    meson setup "$dir" --buildtype=debugoptimized -Dgst=disabled -Dbenchmarks=false \
        -Db_sanitize=address,undefined
fi
ninja -C "$dir" -j "$(nproc)"
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
meson test -C "$dir" --print-errorlogs --num-processes "$(nproc)" --timeout-multiplier 3
