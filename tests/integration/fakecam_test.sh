#!/bin/bash
# The fake GigE Vision camera end to end:
#   fake_hive_camera on 127.0.0.1 -> aravissrc -> whycomb location=track.csv -> fakesink
# then the tracked positions against the trajectory the camera served.
#   fakecam_test.sh FAKE_HIVE_CAMERA CHECK_TRAJECTORY_PY
# Loopback only, one fake camera at a time (GVCP port 3956); the camera is killed at the end.
set -euo pipefail

fixture=$1
checker=$2
frames=${WHYCOMB_FAKECAM_FRAMES:-100}
python=${PYTHON:-/usr/bin/python3}

if ! gst-inspect-1.0 aravissrc >/dev/null 2>&1; then
    echo "SKIP: the aravissrc element is missing (Debian package libaravis-0.8-0)"
    exit 77
fi

work=$(mktemp -d)
cam_pid=
stop_camera() {
    if [ -n "$cam_pid" ] && kill -0 "$cam_pid" 2>/dev/null; then
        kill -TERM "$cam_pid" 2>/dev/null || true
        timeout 5 tail --pid="$cam_pid" -f /dev/null || kill -KILL "$cam_pid" 2>/dev/null || true
    fi
    cam_pid=
}
cleanup() {
    stop_camera
    rm -rf "$work"
}
trap cleanup EXIT

start_camera() {
    : >"$work/camera.out"
    "$fixture" -i 127.0.0.1 -t "$work/trajectory.csv" -d 200 >"$work/camera.out" 2>"$work/camera.err" &
    cam_pid=$!
    for _ in $(seq 100); do
        grep -q '^ready' "$work/camera.out" 2>/dev/null && return 0
        if ! kill -0 "$cam_pid" 2>/dev/null; then
            echo "the fake camera did not start:"
            cat "$work/camera.err"
            return 1
        fi
        sleep 0.1
    done
    echo "the fake camera is not ready after 10 s"
    return 1
}

# Two tries: a GigE session can fail to start on a loaded machine (control channel timeout).
status=1
for attempt in 1 2; do
    if ! start_camera; then
        stop_camera
        continue
    fi
    status=0
    timeout --kill-after=5 90 gst-launch-1.0 -e \
        aravissrc camera-name=127.0.0.1 num-buffers="$frames" ! video/x-raw,format=GRAY8 ! \
        whycomb location="$work/track.csv" ! fakesink >"$work/launch.log" 2>&1 || status=$?
    stop_camera
    [ "$status" -eq 0 ] && break
    echo "attempt $attempt: gst-launch-1.0 failed (exit $status):"
    cat "$work/launch.log"
    echo "camera:"
    cat "$work/camera.err"
    sleep 3 # let the loopback port and any heartbeat expire
done
if [ "$status" -ne 0 ]; then
    echo "0 passed, 1 failed"
    exit 1
fi

if "$python" "$checker" "$work/track.csv" "$work/trajectory.csv" $((frames * 9 / 10)) 0.5; then
    echo "1 passed, 0 failed"
else
    echo "first rows tracked:"
    head -5 "$work/track.csv"
    echo "0 passed, 1 failed"
    exit 1
fi
