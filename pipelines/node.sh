#!/bin/bash
# A camera node: tracks the queen where the camera is and streams the video with the result
# embedded (H.264 and KLV in MPEG-TS) over SRT to a central recorder (pipelines/recorder.sh).
set -euo pipefail

usage() {
    cat <<USAGE
usage: $(basename "$0") -r HOST:PORT [-c CAMERA | -i FRAMES] [-n N] [-f FPS] [-t CSV] [-- WHYCOMB_PROPERTY=VALUE ...]

  aravissrc -> whycomb -> tee -> x264enc --------> mpegtsmux -> srtsink srt://HOST:PORT
                              -> whycombmetaenc -/   (the result as KLV, docs/recording.md)

  -r HOST:PORT  the recorder (pipelines/recorder.sh listens there)
  -c CAMERA     aravissrc camera-name (default: the first camera Aravis finds)
  -i FRAMES     instead of a camera, PNG frames (a printf pattern such as frames/%05d.png,
                e.g. from whycomb synth), paced at the frame rate like a camera
  -n N          stop after N frames (default: run until Ctrl-C)
  -f FPS        frame rate: the camera's AcquisitionFrameRate, or the pace of -i (default 10)
  -t CSV        also write the sidecar CSV here
  after --      whycomb properties, e.g. -- target-id=3 min-radius=8;
                at 12 Mpx, search-bands=4 makes a frame without the queen 3 times cheaper

SRT resends lost packets within its latency (120 ms by default), so the recorder gets every
record but those still in flight when the node stops.
USAGE
}

recorder='' camera='' frames_in='' count='' fps='' csv=''
while getopts "r:c:i:n:f:t:h" opt; do
    case $opt in
    r) recorder=$OPTARG ;;
    c) camera=$OPTARG ;;
    i) frames_in=$OPTARG ;;
    n) count=$OPTARG ;;
    f) fps=$OPTARG ;;
    t) csv=$OPTARG ;;
    h) usage; exit 0 ;;
    *) usage >&2; exit 2 ;;
    esac
done
shift $((OPTIND - 1))
[ "${1:-}" = "--" ] && shift
[ -n "$recorder" ] || { usage >&2; exit 2; }

# shellcheck source=pipelines/common.sh
source "$(dirname "$0")/common.sh"
need_element whycomb whycombmetaenc x264enc mpegtsmux srtsink

if [ -n "$frames_in" ]; then
    need_element multifilesrc pngdec
    src=(multifilesrc "location=$frames_in" "caps=image/png,framerate=${fps:-10}/1")
    [ -n "$count" ] && src+=("stop-index=$((count - 1))")
    src+=(! pngdec ! videoconvert ! video/x-raw,format=GRAY8 ! identity sync=true)
else
    need_element aravissrc
    camera_source "$camera" "$count" "$fps"
    src=("${camera_src[@]}")
fi
whycomb=(whycomb)
[ -n "$csv" ] && whycomb+=("location=$csv")

echo "streaming to srt://$recorder (Ctrl-C to stop)"
gst-launch-1.0 -e "${src[@]}" ! "${whycomb[@]}" "$@" ! tee name=t \
    t. ! queue ! videoconvert ! x264enc tune=zerolatency speed-preset=veryfast ! h264parse ! \
    mpegtsmux name=m ! srtsink "uri=srt://$recorder" \
    "${record_branch[@]}"
