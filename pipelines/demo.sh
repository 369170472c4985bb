#!/bin/bash
# The README's main command: sets up, builds, renders a synthetic observation-hive sequence with
# `whycomb synth`, tracks the queen through the whycomb GStreamer element with the overlay on,
# and writes an annotated video and the CSV. Prints frames per state, the mean speed and, from
# the ground truth, the position error.
#
#   pipelines/demo.sh [FRAMES]     (default 150; outputs in out/demo/)
set -euo pipefail

usage() {
    cat <<USAGE
usage: $(basename "$0") [FRAMES]

Renders FRAMES frames (default 150) of the "occluded" preset and writes
  out/demo/frames/%05d.png, out/demo/frames/truth.csv   the synthetic sequence and its truth
  out/demo/track.csv                                    the element's sidecar CSV
  out/demo/annotated.mp4                                the video with the overlay and the
                                                        result as a JSON text track
  out/demo/embedded.csv                                 that track read back
Build directory: \$WHYCOMB_BUILD (default build/). Missing Debian packages (tests/deps.sh) are
installed with apt-get, as root or with sudo.
USAGE
}
case "${1:-}" in -h | --help) usage; exit 0 ;; esac
frames=${1:-150}

repo=$(cd "$(dirname "$0")/.." && pwd)
build=${WHYCOMB_BUILD:-$repo/build}
cd "$repo"

# ---- set up and build ---------------------------------------------------------------------------
# tests/deps.sh lists the Debian packages (installed with apt-get when missing) and builds.
# shellcheck source=tests/deps.sh
source "$repo/tests/deps.sh"
ensure_packages
build_project "$build"
export GST_PLUGIN_PATH="$build/gst"
gst-inspect-1.0 whycomb >/dev/null || { echo "the whycomb element did not build" >&2; exit 1; }

# ---- render -------------------------------------------------------------------------------------
out=out/demo
rm -rf "$out/frames"
mkdir -p "$out"
"$build/lib/whycomb" synth --preset occluded --frames "$frames" -o "$out/frames"

# ---- track --------------------------------------------------------------------------------------
# shellcheck source=pipelines/common.sh
source "$repo/pipelines/common.sh"
# The tee's second branch records each frame's result in the MP4 as a JSON text track.
gst-launch-1.0 -e multifilesrc location="$out/frames/%05d.png" caps=image/png,framerate=10/1 ! pngdec ! \
    videoconvert ! video/x-raw,format=GRAY8 ! whycomb overlay=true location="$out/track.csv" ! tee name=t \
    t. ! queue ! videoconvert ! x264enc ! mp4mux name=m ! filesink location="$out/annotated.mp4" \
    "${record_branch[@]}"

# ---- summary ------------------------------------------------------------------------------------
summarise_csv "$out/track.csv"
# Position error against the truth (rows with a position and a truth centre), and how often the
# element claimed a position while the marker was less than half visible.
awk -F, '
    FNR == 1 { next }
    FILENAME == ARGV[1] { tx[$1] = $2; ty[$1] = $3; vis[$1] = $4; next }
    $5 != "" && tx[$1] != "" { e = sqrt(($5 - tx[$1])^2 + ($6 - ty[$1])^2); s += e; n++; if (e > worst) worst = e }
    $5 != "" && vis[$1] != "" && vis[$1] < 0.5 { hidden++ }
    END {
        if (n > 0) printf "position error: mean %.2f px, worst %.2f px over %d frames", s / n, worst, n
        printf "; positions reported with the marker mostly hidden: %d\n", hidden
    }' "$out/frames/truth.csv" "$out/track.csv"
# The result embedded in the video, read back: the same rows as the sidecar.
"$repo/pipelines/extract.sh" "$out/annotated.mp4" -o "$out/embedded.csv" >/dev/null
if cmp -s "$out/embedded.csv" "$out/track.csv"; then
    echo "embedded result track: $(($(wc -l <"$out/embedded.csv") - 1)) records, identical to track.csv"
else
    echo "embedded result track differs from track.csv: see $out/embedded.csv" >&2
    exit 1
fi
echo "annotated video: $out/annotated.mp4, CSV: $out/track.csv"
