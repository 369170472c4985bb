#!/usr/bin/env bash
# Builds the library, the command-line tool, the element and the tests with AddressSanitizer and
# UndefinedBehaviorSanitizer (leak checks on) and runs every test but those of the suite
# 'external' (they drive system programs, which cannot load a sanitized plugin): any invalid
# access, leak or undefined behaviour fails the run. Exits non-zero on any failure.
# Usage: tests/sanitize.sh [build-dir]   (default: build-sanitize)
set -euo pipefail
cd "$(dirname "$0")/.."
source tests/deps.sh
ensure_packages
dir="${1:-build-sanitize}"
if [ ! -f "$dir/build.ninja" ]; then
    meson setup "$dir" --buildtype=debugoptimized -Daravis=disabled -Dbenchmarks=false \
        -Db_sanitize=address,undefined
fi
ninja -C "$dir" -j "$(nproc)"
# The element's tests load the plugin into their own process, not through the registry scanner
# (a system program), and see only the system plugins they use: every plugin loaded is scanned
# in the process, and others' allocations are not ours to report.
plugins="$(realpath "$dir")/sanitize-plugins"
mkdir -p "$plugins"
system_plugins="$(pkg-config --variable=pluginsdir gstreamer-1.0)"
for p in coreelements app videoconvertscale videotestsrc; do ln -sf "$system_plugins/libgst$p.so" "$plugins/"; done
export GST_REGISTRY_FORK=no GST_PLUGIN_SYSTEM_PATH_1_0="$plugins"
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
meson test -C "$dir" --print-errorlogs --num-processes "$(nproc)" --timeout-multiplier 3 --no-suite external
