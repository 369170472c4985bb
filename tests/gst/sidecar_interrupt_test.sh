#!/bin/bash
# The sidecar CSV survives an interrupted gst-launch-1.0: Ctrl-C with -e (EOS, clean exit) and a
# SIGKILL (no EOS at all) both leave a header and whole rows only.
#   sidecar_interrupt_test.sh MAKE_FRAMES
set -euo pipefail

make_frames=$1
work=$(mktemp -d)
pid=
cleanup() {
    if [ -n "$pid" ] && kill -0 "$pid" 2>/dev/null; then kill -9 "$pid" 2>/dev/null || true; fi
    rm -rf "$work"
}
trap cleanup EXIT

"$make_frames" "$work" 30 >/dev/null

# A looping source paced at 10 fps, so the pipeline runs until it is interrupted.
launch() {
    gst-launch-1.0 -e multifilesrc location="$work/%05d.png" loop=true caps=image/png,framerate=10/1 ! \
        pngdec ! videoconvert ! video/x-raw,format=GRAY8 ! identity sync=true ! \
        whycomb location="$1" ! fakesink >"$work/launch.log" 2>&1 &
    pid=$!
}

# Waits (up to 30 s) until the running pipeline has written at least $2 rows to $1.
wait_rows() {
    for _ in $(seq 300); do
        [ -f "$1" ] && [ "$(wc -l <"$1")" -gt "$2" ] && return 0
        kill -0 "$pid" 2>/dev/null || { echo "gst-launch exited early:"; cat "$work/launch.log"; return 1; }
        sleep 0.1
    done
    echo "no $2 rows in $1 after 30 s"
    return 1
}

# Every line after the header has the 9 columns, and the file ends with a newline.
check_csv() {
    local csv=$1 min_rows=$2
    [ "$(head -n1 "$csv")" = "frame,pts,id,state,x,y,angle,radius,confidence" ] || { echo "bad header in $csv"; return 1; }
    [ -z "$(tail -c1 "$csv")" ] || { echo "$csv ends in a partial line"; return 1; }
    awk -F, 'NR > 1 && NF != 9 { bad++ } END { exit bad > 0 }' "$csv" || { echo "$csv has malformed rows"; return 1; }
    local rows
    rows=$(($(wc -l <"$csv") - 1))
    [ "$rows" -ge "$min_rows" ] || { echo "$csv: only $rows rows"; return 1; }
    grep -q ",detected," "$csv" || { echo "$csv: the marker was never detected"; return 1; }
    echo "$csv: $rows rows"
}

failed=0

# 1. Ctrl-C with -e: EOS travels down, gst-launch exits 0.
launch "$work/int.csv"
wait_rows "$work/int.csv" 15 || failed=1
kill -INT "$pid"
if ! timeout 20 tail --pid="$pid" -f /dev/null; then echo "gst-launch did not stop after SIGINT"; failed=1; fi
wait "$pid" && rc=0 || rc=$?
pid=
if [ "$rc" -ne 0 ]; then echo "gst-launch exited $rc after SIGINT"; cat "$work/launch.log"; failed=1; fi
check_csv "$work/int.csv" 10 || failed=1

# 2. SIGKILL: no EOS, no exit handler; rows are flushed per frame, so the file is still whole.
launch "$work/kill.csv"
wait_rows "$work/kill.csv" 15 || failed=1
kill -9 "$pid"
wait "$pid" 2>/dev/null || true
pid=
check_csv "$work/kill.csv" 10 || failed=1

if [ "$failed" -ne 0 ]; then
    echo "0 passed, 1 failed"
    exit 1
fi
echo "1 passed, 0 failed"
