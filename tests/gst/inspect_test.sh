#!/bin/bash
# gst-inspect-1.0 finds the plugin and prints the element's documentation: class, pads, every
# property with its blurb, the enum nicks; and the class and pads of the recording pair.
set -euo pipefail

# A fresh registry: the scan itself is under test (a stale one may remember removed files).
registry_dir=$(mktemp -d)
trap 'rm -rf "$registry_dir"' EXIT
export GST_REGISTRY=$registry_dir/registry.bin

out=$(gst-inspect-1.0 whycomb)
# --exists compares against GStreamer's version unless told otherwise; the plugin is 0.x.
gst-inspect-1.0 --exists --atleast-version=0.1 whycomb

missing=0
for want in "Filter/Analyzer/Video" "WhyComb marker tracker" "WhycombMeta" \
            "GRAY8" "GRAY16_LE" "NV12" "I420" "BGRx" "RGBx" \
            "method" "family" "bits" "target-id" "max-markers" "min-radius" "inner-range-min" \
            "inner-range-max" "search-window" "lost-after" "min-correlation" "threshold-attempts" "threads" "search-bands" \
            "overlay" "overlay-trail" "post-messages" "location" \
            "GstWhycombMethod" "GstWhycombFamily" "whycode" "convolution" "whycon" \
            "in px" "radii" "changeable in NULL, READY, PAUSED or PLAYING state"; do
    if ! grep -qF -- "$want" <<<"$out"; then
        echo "gst-inspect-1.0 whycomb: missing \"$want\"" >&2
        missing=$((missing + 1))
    fi
done
# The recording pair: class and the caps that pick the muxer and demuxer pads.
for element in whycombmetaenc whycombmetadec; do
    info=$(gst-inspect-1.0 "$element") || { echo "gst-inspect-1.0 $element failed" >&2; missing=$((missing + 1)); continue; }
    case $element in
    whycombmetaenc) wants=("Encoder/Metadata" "WhycombMeta" "video/x-raw" "meta/x-klv" "parsed: true" "text/x-raw" "utf8") ;;
    whycombmetadec) wants=("Decoder/Metadata" "meta/x-klv" "pango-markup" "utf8" "text/csv") ;;
    esac
    for want in "${wants[@]}"; do
        if ! grep -qF -- "$want" <<<"$info"; then
            echo "gst-inspect-1.0 $element: missing \"$want\"" >&2
            missing=$((missing + 1))
        fi
    done
done
# The plugin did not fail to load. (GStreamer scans GST_PLUGIN_PATH recursively, so in the build
# tree it also tries the metadata library in gst/metalib/, which is not a plugin and is listed as
# blacklisted; installed, that library lives in libdir, outside the plugin directory.)
if gst-inspect-1.0 -b | grep -q 'libgstwhycomb\.so'; then
    echo "a whycomb file is blacklisted:" >&2
    gst-inspect-1.0 -b >&2
    missing=$((missing + 1))
fi
if [ "$missing" -ne 0 ]; then
    echo "1 passed, 1 failed"
    exit 1
fi
echo "gst-inspect-1.0 whycomb: documentation complete"
echo "1 passed, 0 failed"
