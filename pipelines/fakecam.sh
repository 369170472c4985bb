#!/bin/bash
# A GigE Vision camera without the hardware: starts the fake hive camera (tests/integration) on
# 127.0.0.1 and films it through whycomb, then checks the track against the served trajectory.
set -euo pipefail

usage() {
    cat <<USAGE
usage: $(basename "$0") [-n FRAMES] [-o VIDEO] [-t CSV] [-d] [-- WHYCOMB_PROPERTY=VALUE ...]

  fake_hive_camera on 127.0.0.1 -> aravissrc camera-name=127.0.0.1 -> whycomb -> VIDEO or window

  -n FRAMES   frames to record (default 250, 10 s at the camera's 25 fps)
  -o VIDEO    annotated video, .mp4, .mkv or .ts (default out/fakecam/annotated.mp4)
  -t CSV      sidecar CSV (default out/fakecam/track.csv)
  -d          show the annotated video in a window instead of writing VIDEO
  after --     whycomb properties

The camera is built with the tests (meson option aravis, needs libaravis-dev and
libusb-1.0-0-dev): \$WHYCOMB_BUILD/tests/integration/fake_hive_camera (default build/).
Only one fake camera can run at a time (it holds the GVCP port 3956 on loopback).
USAGE
}

frames=250 out=out/fakecam/annotated.mp4 csv=out/fakecam/track.csv display=0
while getopts "n:o:t:dh" opt; do
    case $opt in
    n) frames=$OPTARG ;;
    o) out=$OPTARG ;;
    t) csv=$OPTARG ;;
    d) display=1 ;;
    h) usage; exit 0 ;;
    *) usage >&2; exit 2 ;;
    esac
done
shift $((OPTIND - 1))
[ "${1:-}" = "--" ] && shift

# shellcheck source=pipelines/common.sh
source "$(dirname "$0")/common.sh"
camera_bin=$build/tests/integration/fake_hive_camera
[ -x "$camera_bin" ] || die "$camera_bin not built (meson setup $build -Daravis=enabled && ninja -C $build)"
need_element aravissrc whycomb
mkdir -p "$(dirname "$csv")" "$(dirname "$out")"
trajectory=$(dirname "$csv")/trajectory.csv

cam_pid=
stop_camera() {
    if [ -n "$cam_pid" ] && kill -0 "$cam_pid" 2>/dev/null; then
        kill -TERM "$cam_pid" 2>/dev/null || true
        timeout 5 tail --pid="$cam_pid" -f /dev/null || kill -KILL "$cam_pid" 2>/dev/null || true
    fi
    cam_pid=
}
trap stop_camera EXIT

log=$(dirname "$csv")/camera.log
"$camera_bin" -i 127.0.0.1 -t "$trajectory" -d 3600 >"$log" 2>&1 &
cam_pid=$!
for _ in $(seq 100); do
    grep -q '^ready' "$log" && break
    kill -0 "$cam_pid" 2>/dev/null || { cat "$log" >&2; die "the fake camera did not start"; }
    sleep 0.1
done
grep -q '^ready' "$log" || die "the fake camera is not ready after 10 s"
echo "fake camera on 127.0.0.1 (trajectory: $trajectory)"

if [ "$display" -eq 1 ]; then
    sink=(queue ! videoconvert ! autovideosink)
else
    need_element x264enc
    sink=(queue ! videoconvert ! x264enc speed-preset=veryfast ! h264parse ! "$(muxer_for "$out")" ! filesink "location=$out")
fi
gst-launch-1.0 -e aravissrc camera-name=127.0.0.1 num-buffers="$frames" ! video/x-raw,format=GRAY8 ! \
    whycomb overlay=true location="$csv" "$@" ! "${sink[@]}"
stop_camera

summarise_csv "$csv"
if [ -x /usr/bin/python3 ]; then
    /usr/bin/python3 "$repo/tests/integration/check_trajectory.py" "$csv" "$trajectory" 1 0.5 ||
        echo "(the track does not match the served trajectory within 0.5 px)"
fi
[ "$display" -eq 1 ] || echo "annotated video: $out"
