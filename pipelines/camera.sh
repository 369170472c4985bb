#!/bin/bash
# Records a GigE Vision (or USB3 Vision) camera through whycomb: annotated H.264 video with the
# result embedded as a timed metadata stream, and a CSV beside it.
set -euo pipefail

usage() {
    cat <<USAGE
usage: $(basename "$0") [-c CAMERA] [-o VIDEO] [-t CSV] [-n FRAMES] [-f FPS] [-- WHYCOMB_PROPERTY=VALUE ...]

  aravissrc -> whycomb (overlay, sidecar CSV) -> tee -> x264enc ----------> VIDEO
                                                    -> whycombmetaenc --/
  The result is embedded in VIDEO: KLV in .ts, a JSON text track in .mkv and .mp4
  (pipelines/extract.sh reads it back into a CSV).

  -c CAMERA   aravissrc camera-name: an IP address (best for GigE: 192.168.1.20) or a device id;
              default: the first camera Aravis finds
  -o VIDEO    annotated video, .mp4, .mkv or .ts (default queen.mp4); .mkv/.ts survive a crash
  -t CSV      sidecar CSV (default: VIDEO with .csv)
  -n FRAMES   stop after FRAMES frames (default: run until Ctrl-C, which finishes the file)
  -f FPS      camera frame rate (AcquisitionFrameRate), if the camera has it
  after --     whycomb properties, e.g. -- method=whycomb target-id=3 min-radius=8;
              at 12 Mpx, search-bands=4 makes a frame without the queen 3 times cheaper

Needs the aravissrc element (Debian: libaravis-0.8-0) and x264enc (gstreamer1.0-plugins-ugly).
USAGE
}

camera='' out=queen.mp4 csv='' frames='' fps=''
while getopts "c:o:t:n:f:h" opt; do
    case $opt in
    c) camera=$OPTARG ;;
    o) out=$OPTARG ;;
    t) csv=$OPTARG ;;
    n) frames=$OPTARG ;;
    f) fps=$OPTARG ;;
    h) usage; exit 0 ;;
    *) usage >&2; exit 2 ;;
    esac
done
shift $((OPTIND - 1))
[ "${1:-}" = "--" ] && shift

# shellcheck source=pipelines/common.sh
source "$(dirname "$0")/common.sh"
need_element aravissrc whycomb whycombmetaenc x264enc
csv=${csv:-${out%.*}.csv}
mux=$(muxer_for "$out")

camera_source "$camera" "$frames" "$fps"

echo "recording to $out and $csv (Ctrl-C to stop)"
gst-launch-1.0 -e "${camera_src[@]}" ! whycomb overlay=true location="$csv" "$@" ! tee name=t \
    t. ! queue ! videoconvert ! x264enc tune=zerolatency speed-preset=veryfast ! h264parse ! \
    "$mux" name=m ! filesink location="$out" \
    "${record_branch[@]}"
summarise_csv "$csv"
