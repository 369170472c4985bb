#!/bin/bash
# Reads the result a recording carries (whycombmetaenc's stream: KLV in .ts, a JSON text track
# in .mkv/.mp4) back into the CSV the whycomb element writes beside it.
set -euo pipefail

usage() {
    cat <<USAGE
usage: $(basename "$0") RECORDING [-o CSV]

  filesrc RECORDING -> demuxer -> whycombmetadec -> CSV (frame,pts,id,state,x,y,angle,radius,confidence)

  -o CSV   output file (default: RECORDING with .embedded.csv); - for stdout
USAGE
}

[ $# -ge 1 ] || { usage >&2; exit 2; }
[ "$1" = "-h" ] && { usage; exit 0; }
input=$1
shift
csv=''
while getopts "o:h" opt; do
    case $opt in
    o) csv=$OPTARG ;;
    h) usage; exit 0 ;;
    *) usage >&2; exit 2 ;;
    esac
done

# shellcheck source=pipelines/common.sh
source "$(dirname "$0")/common.sh"
[ -r "$input" ] || die "cannot read $input"
read -r demux caps <<<"$(demuxer_for "$input")"
need_element whycombmetadec "$demux"
csv=${csv:-${input%.*}.embedded.csv}
[ "$csv" = "-" ] && csv=/dev/stdout

# Only the record stream is linked; the demuxer skips the video.
log=$(mktemp)
trap 'rm -f "$log"' EXIT
if ! gst-launch-1.0 -q filesrc location="$input" ! "$demux" ! "$caps" ! whycombmetadec ! \
    filesink location="$csv" 2>"$log"; then
    cat "$log" >&2
    die "$input has no readable WhyComb result stream (recorded without whycombmetaenc?)"
fi
[ "$csv" = /dev/stdout ] || { summarise_csv "$csv"; echo "rows: $csv"; }
