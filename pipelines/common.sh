# shellcheck shell=bash
# Shared by the pipeline scripts (sourced, not run).
#
# Finds the plugin: an explicit GST_PLUGIN_PATH wins; else the build tree's gst/ directory
# ($WHYCOMB_BUILD, default <repo>/build) when it holds libgstwhycomb.so; else the installed one.

repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${WHYCOMB_BUILD:-$repo/build}

if [ -z "${GST_PLUGIN_PATH:-}" ] && [ -e "$build/gst/libgstwhycomb.so" ]; then
    export GST_PLUGIN_PATH="$build/gst"
fi

die() {
    echo "$(basename "$0"): $*" >&2
    exit 1
}

need_element() {
    local e
    for e in "$@"; do
        gst-inspect-1.0 "$e" >/dev/null 2>&1 ||
            die "GStreamer element '$e' not found (build the plugin with meson, or install the package that has it)"
    done
}

# The muxer for an output file name: .mp4/.mov -> mp4mux, .mkv -> matroskamux, .ts -> mpegtsmux.
muxer_for() {
    case "$1" in
    *.mkv) echo matroskamux ;;
    *.ts) echo mpegtsmux ;;
    *.mp4 | *.mov) echo mp4mux ;;
    *) die "output '$1': use .mp4, .mkv or .ts" ;;
    esac
}

# The demuxer and the caps of the embedded result stream of a recording, by file name: KLV in
# MPEG-TS, a JSON text track in Matroska and MP4 (docs/recording.md).
demuxer_for() {
    case "$1" in
    *.mkv) echo "matroskademux text/x-raw" ;;
    *.ts) echo "tsdemux meta/x-klv" ;;
    *.mp4 | *.mov) echo "qtdemux text/x-raw" ;;
    *) die "recording '$1': use .mp4, .mkv or .ts" ;;
    esac
}

# Sets camera_src to the pipeline's start for an Aravis camera: $1 camera-name (an IP address
# or a device id; empty: the first camera found), $2 frames to take (empty: no end), $3 frame
# rate (empty: the camera's). The capsfilter matters: aravissrc offers Bayer to elements that
# take anything.
camera_source() {
    camera_src=(aravissrc)
    [ -n "$1" ] && camera_src+=("camera-name=$1")
    [ -n "$2" ] && camera_src+=("num-buffers=$2")
    [ -n "$3" ] && camera_src+=("features=AcquisitionFrameRate=$3")
    camera_src+=(! video/x-raw,format=GRAY8)
}

# The branch of a tee named t that records the result into the muxer named m. Its queue must not
# be bounded by time: the muxer waits for video, x264enc holds dozens of frames before its first,
# and a queue's default second of records would fill and hang the tee (docs/recording.md).
record_branch=(t. ! whycombmetaenc ! queue max-size-buffers=0 max-size-bytes=0 max-size-time=0 ! m.)

# Frames per state, and the mean speed (px/frame) over consecutive positioned frames.
summarise_csv() {
    awk -F, '
        NR == 1 { next }
        {
            n[$4]++; rows++
            if ($5 != "" && prev_frame == $1 - 1 && have_prev) { d += sqrt(($5 - px)^2 + ($6 - py)^2); steps++ }
            if ($5 != "") { px = $5; py = $6; have_prev = 1 } else { have_prev = 0 }
            prev_frame = $1
        }
        END {
            printf "%d frames: detected %d, tracked %d, lost %d", rows, n["detected"], n["tracked"], n["lost"]
            if (steps > 0) printf "; mean speed %.2f px/frame", d / steps
            printf "\n"
        }' "$1"
}
