#!/bin/bash
# The central recorder for camera nodes (pipelines/node.sh): listens for one SRT stream per
# port, stores each as it arrives (MPEG-TS: H.264 with the result as KLV) and writes each
# node's result to a CSV as the frames come in.
set -euo pipefail

usage() {
    cat <<USAGE
usage: $(basename "$0") [-o DIR] PORT [PORT ...]

  per PORT: srtsrc srt://:PORT (listener) -> tee -> DIR/node-PORT.ts       (the stream as sent)
                                               -> tsdemux -> whycombmetadec -> DIR/node-PORT.csv

  -o DIR   where the files go (default: recordings)

Stops when every node has finished its stream, or on Ctrl-C. pipelines/extract.sh reads a
stored stream's result again; pipelines/read_record.py reads it in Python.
USAGE
}

dir=recordings
while getopts "o:h" opt; do
    case $opt in
    o) dir=$OPTARG ;;
    h) usage; exit 0 ;;
    *) usage >&2; exit 2 ;;
    esac
done
shift $((OPTIND - 1))
[ $# -ge 1 ] || { usage >&2; exit 2; }

# shellcheck source=pipelines/common.sh
source "$(dirname "$0")/common.sh"
need_element srtsrc tsdemux whycombmetadec
mkdir -p "$dir"

branches=()
for port in "$@"; do
    [[ "$port" =~ ^[0-9]+$ ]] && [ "$port" -ge 1 ] && [ "$port" -le 65535 ] || die "port '$port': give 1..65535"
    # The CSV is written line by line, so it can be followed live (tail -f).
    branches+=(srtsrc "uri=srt://:$port?mode=listener" ! tee "name=n$port"
        "n$port." ! queue ! filesink "location=$dir/node-$port.ts"
        "n$port." ! queue ! tsdemux ! meta/x-klv ! whycombmetadec ! filesink buffer-mode=line "location=$dir/node-$port.csv")
done

echo "recording nodes on port(s) $* into $dir/ (Ctrl-C to stop)"
gst-launch-1.0 -e "${branches[@]}"
for port in "$@"; do
    [ -s "$dir/node-$port.csv" ] && { echo -n "node $port: "; summarise_csv "$dir/node-$port.csv"; }
done
