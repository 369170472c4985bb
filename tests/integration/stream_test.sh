#!/bin/bash
# Camera nodes streaming to a central recorder over SRT on 127.0.0.1: two pipelines/node.sh
# (PNG frames paced like a camera) send H.264 with the result as KLV in MPEG-TS to one
# pipelines/recorder.sh. Each node's rows at the recorder must be the node's own sidecar rows
# (all but the last ones in flight when it stops), and the stored stream must read back into
# the recorder's live CSV byte for byte.
#   stream_test.sh MAKE_FRAMES
set -euo pipefail

make_frames=$1
repo=$(cd "$(dirname "$0")/../.." && pwd)
work=$(mktemp -d)
rec_pid=
cleanup() {
    if [ -n "$rec_pid" ] && kill -0 "$rec_pid" 2>/dev/null; then kill -9 "$rec_pid" 2>/dev/null || true; fi
    rm -rf "$work"
}
trap cleanup EXIT

frames=40
"$make_frames" "$work" "$frames" >/dev/null
# Two ports unlikely to be taken; the plugin comes from GST_PLUGIN_PATH (meson test sets it).
base=$((20000 + RANDOM % 20000))
ports=("$base" "$((base + 1))")

timeout 90 "$repo/pipelines/recorder.sh" -o "$work/rec" "${ports[@]}" >"$work/recorder.log" 2>&1 &
rec_pid=$!
# The listeners are bound once gst-launch reports PLAYING (a loaded machine may take seconds).
for _ in $(seq 200); do
    grep -q 'Setting pipeline to PLAYING' "$work/recorder.log" 2>/dev/null && break
    kill -0 "$rec_pid" 2>/dev/null || { echo "the recorder did not start:"; cat "$work/recorder.log"; exit 1; }
    sleep 0.1
done
grep -q 'Setting pipeline to PLAYING' "$work/recorder.log" || { echo "the recorder is not up after 20 s"; exit 1; }

failed=0
node_pids=()
for port in "${ports[@]}"; do
    timeout 60 "$repo/pipelines/node.sh" -r "127.0.0.1:$port" -i "$work/%05d.png" -n "$frames" -f 20 \
        -t "$work/node-$port.csv" >"$work/node-$port.log" 2>&1 &
    node_pids+=($!)
done
for i in "${!node_pids[@]}"; do
    if ! wait "${node_pids[$i]}"; then
        echo "node ${ports[$i]} failed:"; cat "$work/node-${ports[$i]}.log"; failed=1
    fi
done
# Every node has ended its stream: the recorder stops by itself.
if ! wait "$rec_pid"; then echo "the recorder failed:"; cat "$work/recorder.log"; failed=1; fi
rec_pid=

for port in "${ports[@]}"; do
    live=$work/rec/node-$port.csv sent=$work/node-$port.csv
    [ -s "$live" ] || { echo "node $port: no CSV at the recorder"; cat "$work/recorder.log"; failed=1; continue; }
    n=$(wc -l <"$live")
    # Rows at the recorder: the node's first ones, whole, at least 3 in 4 (at 20 fps a stop
    # loses the last ~0.2 s that SRT still had in flight).
    if ! head -n "$n" "$sent" | cmp -s - "$live"; then
        echo "node $port: the recorder's rows are not the node's sidecar rows"; diff <(head -n "$n" "$sent") "$live" | head; failed=1
    fi
    if [ $((n - 1)) -lt $((frames * 3 / 4)) ]; then echo "node $port: only $((n - 1)) of $frames rows arrived"; failed=1; fi
    # The stored stream reads back into the same rows.
    if ! "$repo/pipelines/extract.sh" "$work/rec/node-$port.ts" -o "$work/back-$port.csv" >/dev/null ||
        ! cmp -s "$work/back-$port.csv" "$live"; then
        echo "node $port: the stored stream does not read back into the recorder's CSV"; failed=1
    fi
    echo "node $port: $((n - 1)) of $frames rows at the recorder, equal to the node's; the stored stream reads back the same"
done
[ "$failed" -eq 0 ] && echo "1 passed, 0 failed" || { echo "1 passed, 1 failed"; exit 1; }
