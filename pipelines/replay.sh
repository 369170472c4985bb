#!/bin/bash
# Runs whycomb over any video file GStreamer can decode: CSV, and optionally an annotated video
# or a window.
set -euo pipefail

usage() {
    cat <<USAGE
usage: $(basename "$0") INPUT [-t CSV] [-o VIDEO] [-d] [-- WHYCOMB_PROPERTY=VALUE ...]

  filesrc INPUT -> decodebin -> videoconvert -> whycomb -> (annotated VIDEO | window | fakesink)

  -t CSV     sidecar CSV (default: INPUT with .whycomb.csv)
  -o VIDEO   write an annotated video (.mp4, .mkv or .ts)
  -d         show the annotated video in a window
  after --    whycomb properties, e.g. -- method=convolution lost-after=10

The pipeline runs as fast as the machine allows (no display) or in real time (-d).
USAGE
}

[ $# -ge 1 ] || { usage >&2; exit 2; }
[ "$1" = "-h" ] && { usage; exit 0; }
input=$1
shift
csv='' out='' display=0
while getopts "t:o:dh" opt; do
    case $opt in
    t) csv=$OPTARG ;;
    o) out=$OPTARG ;;
    d) display=1 ;;
    h) usage; exit 0 ;;
    *) usage >&2; exit 2 ;;
    esac
done
shift $((OPTIND - 1))
[ "${1:-}" = "--" ] && shift

# shellcheck source=pipelines/common.sh
source "$(dirname "$0")/common.sh"
[ -r "$input" ] || die "cannot read $input"
need_element whycomb decodebin
csv=${csv:-${input%.*}.whycomb.csv}

overlay=false
sink=(fakesink)
if [ -n "$out" ]; then
    need_element x264enc
    overlay=true
    sink=(queue ! videoconvert ! x264enc speed-preset=veryfast ! h264parse ! "$(muxer_for "$out")" ! filesink "location=$out")
elif [ "$display" -eq 1 ]; then
    overlay=true
    sink=(queue ! videoconvert ! autovideosink)
fi

# videoconvert hands whycomb the cheapest format it takes (I420/NV12 from most decoders: the
# luma plane is read in place).
gst-launch-1.0 -e filesrc location="$input" ! decodebin ! videoconvert ! \
    whycomb overlay=$overlay location="$csv" "$@" ! "${sink[@]}"
echo "wrote $csv${out:+ and $out}"
summarise_csv "$csv"
