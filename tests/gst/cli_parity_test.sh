#!/bin/bash
# The element tracks as `whycomb track` does: the issue's PNG pipeline, in GRAY8 and NV12, against
# the CLI on the same frames. GRAY8 must give the same rows (pts aside: the CLI has no frame
# rate); NV12 (videoconvert's limited-range luma) the same states, positions within 0.05 px.
#   cli_parity_test.sh MAKE_FRAMES WHYCOMB_CLI
set -euo pipefail

make_frames=$1
cli=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

"$make_frames" "$work" 30 >/dev/null
"$cli" track "$work/%05d.png" --csv "$work/cli.csv" --quiet

failed=0
for fmt in GRAY8 NV12; do
    gst-launch-1.0 -q multifilesrc location="$work/%05d.png" caps=image/png,framerate=10/1 ! pngdec ! \
        videoconvert ! video/x-raw,format=$fmt ! whycomb location="$work/gst-$fmt.csv" ! fakesink
    if ! awk -F, -v fmt=$fmt '
        FNR == 1 { next }
        FILENAME == ARGV[1] { state[$1] = $4; x[$1] = $5; y[$1] = $6; line[$1] = $0; rows++; next }
        {
            n++
            if (!($1 in state)) { printf "%s: frame %s not in the CLI output\n", fmt, $1; bad++; next }
            if ($4 != state[$1]) { printf "%s frame %s: state %s, CLI %s\n", fmt, $1, $4, state[$1]; bad++; next }
            d = sqrt(($5 - x[$1])^2 + ($6 - y[$1])^2)
            if (fmt == "GRAY8") {
                a = $0; b = line[$1]; sub(/^[^,]*,[^,]*,/, "", a); sub(/^[^,]*,[^,]*,/, "", b)
                if (a != b) { printf "GRAY8 frame %s: \"%s\" vs CLI \"%s\"\n", $1, $0, line[$1]; bad++ }
            } else if (d > 0.05) { printf "NV12 frame %s: %.3f px from the CLI\n", $1, d; bad++ }
        }
        END {
            if (n != rows) { printf "%s: %d rows, CLI %d\n", fmt, n, rows; bad++ }
            printf "%s: %d rows compared with whycomb track, %d differ\n", fmt, n, bad
            exit bad > 0
        }' "$work/cli.csv" "$work/gst-$fmt.csv"; then
        failed=1
    fi
done
if [ "$failed" -ne 0 ]; then echo "0 passed, 1 failed"; exit 1; fi
echo "1 passed, 0 failed"
