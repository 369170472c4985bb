#!/usr/bin/env bash
# Builds the fuzz targets of tests/fuzz (the tracker and detector, truth.csv and the metrics,
# the recorded result stream (KLV and JSON),
# the element and whycombmetadec under GstHarness) with clang, libFuzzer, AddressSanitizer and
# UndefinedBehaviorSanitizer, and fuzzes each from its seeds for a while. A crash, an
# out-of-bounds access, undefined behaviour, a leak, an input that runs over 10 s or needs over
# 2 GiB fails the run; libFuzzer leaves the input as crash-*/timeout-*/oom-* in the target's work
# folder ($dir/fuzz-work/TARGET) and prints how to replay it. Exits non-zero on any failure.
# Usage: tests/fuzz.sh [build-dir] [runs-per-target]   (defaults: build-fuzz, 20000)
# With a fixed count and seed (-seed=1) a run repeats itself; FUZZ_SECONDS=N fuzzes each target
# for N seconds instead, with a new seed each time, to search further.
set -euo pipefail
cd "$(dirname "$0")/.."
root="$PWD"
source tests/deps.sh
WHYCOMB_PACKAGES+=(clang libclang-rt-14-dev)
ensure_packages
dir="$(realpath -m "${1:-build-fuzz}")"
runs="${2:-20000}"
if [ ! -f "$dir/build.ninja" ]; then
    CC=clang CXX=clang++ meson setup "$dir" --buildtype=debugoptimized -Daravis=disabled \
        -Dbenchmarks=false -Dfuzzing=true -Db_sanitize=address,undefined -Db_lundef=false \
        -Dcpp_args=-fsanitize=fuzzer-no-link -Dc_args=-fsanitize=fuzzer-no-link
fi
targets=(tracker truth_csv record element metadec)
build=(gst/libgstwhycomb.so)
for t in "${targets[@]}"; do build+=("tests/fuzz/fuzz_$t" "tests/fuzz/fuzz_${t}_replay"); done
ninja -C "$dir" -j "$(nproc)" "${build[@]}"
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
export UBSAN_OPTIONS=halt_on_error=1:abort_on_error=1:print_stacktrace=1
# The element target loads the plugin built here into its own process (the registry scanner is
# a system program, not built with the sanitizers), and no system plugin: it needs none.
mkdir -p "$dir/fuzz-work/no-system-plugins"
export GST_PLUGIN_PATH="$dir/gst" GST_REGISTRY="$dir/fuzz-work/registry.bin" GST_REGISTRY_FORK=no \
    GST_PLUGIN_SYSTEM_PATH_1_0="$dir/fuzz-work/no-system-plugins"
for t in "${targets[@]}"; do
    work="$dir/fuzz-work/$t"
    mkdir -p "$work/corpus"
    "$dir/tests/fuzz/fuzz_${t}_replay" --write-seeds "$work/corpus"
    if [ -n "${FUZZ_SECONDS:-}" ]; then limit=(-max_total_time="$FUZZ_SECONDS"); else limit=(-runs="$runs" -seed=1); fi
    echo "== fuzz_$t: ${limit[*]}"
    (cd "$work" && "$dir/tests/fuzz/fuzz_$t" "${limit[@]}" -max_len=65536 -timeout=10 \
        -rss_limit_mb=2048 -print_final_stats=1 corpus "$root/tests/fuzz/regressions/$t")
done
echo "fuzzing found nothing: ${targets[*]}"
