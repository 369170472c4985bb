#!/usr/bin/env bash
# A long run of the element on a live-like stream, watching its memory: renders a synthetic
# hive sequence once, decodes it to raw frames, and loops them through
#   multifilesrc loop=true ! whycomb overlay=true location=... ! fakesink
# for MINUTES, printing the frame count, frames per second and the process's resident memory
# every INTERVAL seconds. Fails when the memory after the first tenth of the run has grown by
# more than 8 MiB by the end (a leak of a few hundred bytes a frame shows within minutes), or
# when the sidecar CSV lacks rows. Not part of CI (it runs for minutes); docs/element.md has a
# run's numbers. With SOAK_RECORD=1 the frames go on through the recording pair,
#   ... ! whycombmetaenc ! whycombmetadec ! filesink location=decoded.csv
# and the CSV decoded from the KLV records must equal the sidecar at the end.
# Usage: tests/soak.sh [MINUTES] [WIDTHxHEIGHT] [INTERVAL]   (defaults: 5, 1600x1200, 10)
# Build directory: $WHYCOMB_BUILD (default build/); outputs in out/soak/.
set -euo pipefail
cd "$(dirname "$0")/.."
minutes="${1:-5}"
size="${2:-1600x1200}"
interval="${3:-10}"
width="${size%x*}"
height="${size#*x}"
source tests/deps.sh
ensure_packages
build="$(realpath -m "${WHYCOMB_BUILD:-build}")"
build_project "$build"
export GST_PLUGIN_PATH="$build/gst"

work="out/soak"
rm -rf "$work"
mkdir -p "$work/raw"
"$build/lib/whycomb" synth --preset occluded --frames 200 --width "$width" --height "$height" --quiet -o "$work/png" >/dev/null
gst-launch-1.0 -q multifilesrc location="$work/png/%05d.png" caps=image/png,framerate=10/1 ! pngdec ! \
    videoconvert ! video/x-raw,format=GRAY8 ! multifilesink location="$work/raw/%05d.raw"

caps="video/x-raw,format=GRAY8,width=$width,height=$height,framerate=30/1"
sink=(fakesink sync=false)
[ "${SOAK_RECORD:-0}" = 1 ] && sink=(whycombmetaenc ! whycombmetadec ! filesink "location=$work/decoded.csv")
gst-launch-1.0 -e multifilesrc location="$work/raw/%05d.raw" loop=true caps="$caps" ! \
    whycomb overlay=true location="$work/track.csv" ! "${sink[@]}" >"$work/gst.log" 2>&1 &
pid=$!
trap 'kill -INT $pid 2>/dev/null || true' EXIT

rss_kib() { awk '/^VmRSS:/ { print $2 }' "/proc/$pid/status" 2>/dev/null || echo 0; }
rows() { [ -f "$work/track.csv" ] && echo $(($(wc -l <"$work/track.csv") - 1)) || echo 0; }

start=$SECONDS
end=$((start + minutes * 60))
warm_at=$((start + minutes * 6))
warm_rss=""
last_rows=0
last_t=$SECONDS
printf '%8s %10s %8s %10s\n' seconds frames fps rss_MiB
while [ $SECONDS -lt $end ] && kill -0 $pid 2>/dev/null; do
    sleep "$interval"
    r=$(rows)
    t=$SECONDS
    rss=$(rss_kib)
    fps=$(awk -v a="$r" -v b="$last_rows" -v dt=$((t - last_t)) 'BEGIN { printf "%.1f", (dt > 0 ? (a - b) / dt : 0) }')
    printf '%8d %10d %8s %10.1f\n' $((t - start)) "$r" "$fps" "$(awk -v k="$rss" 'BEGIN { print k / 1024 }')"
    [ -z "$warm_rss" ] && [ $t -ge $warm_at ] && warm_rss=$rss
    last_rows=$r
    last_t=$t
done
kill -0 $pid 2>/dev/null || { echo "soak: the pipeline stopped early:"; tail -5 "$work/gst.log"; exit 1; }
final_rss=$(rss_kib)
kill -INT $pid
wait $pid || true
trap - EXIT
frames=$(rows)
growth=$(( (final_rss - ${warm_rss:-$final_rss}) / 1024 ))
echo "soak: $frames frames of ${width}x${height} in $minutes min; resident memory $((${warm_rss:-0} / 1024)) MiB after the first tenth, $((final_rss / 1024)) MiB at the end (+$growth MiB)"
[ "$frames" -gt 0 ] || { echo "soak: no rows in the sidecar"; exit 1; }
[ "$growth" -le 8 ] || { echo "soak: memory grew by $growth MiB"; exit 1; }
if [ "${SOAK_RECORD:-0}" = 1 ]; then
    cmp -s "$work/decoded.csv" "$work/track.csv" || { echo "soak: the rows decoded from the records differ from the sidecar"; exit 1; }
    echo "soak: the $frames rows decoded from the KLV records equal the sidecar"
fi
echo "soak: passed"
