#!/usr/bin/env bash
# `whycomb marker` output is detected by `whycomb detect` with the right ID (PNG, and SVG through
# rsvg-convert), and an unreadable file is named in an error with a non-zero exit status.
# Usage: marker_detect.sh WHYCOMB_BINARY
set -euo pipefail
whycomb=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

for spec in "2 1" "4 3" "6 9" "8 30"; do
    set -- $spec
    "$whycomb" marker --bits "$1" --id "$2" --size-px 120 -o "$work/m$1.png" > /dev/null
    got=$("$whycomb" detect --bits "$1" --no-header "$work/m$1.png" | cut -d, -f2)
    test "$got" = "$2" || { echo "bits $1: expected ID $2, detect printed '$got'" >&2; exit 1; }
done

"$whycomb" marker --bits 3 --id 2 --size-mm 20 -o "$work/m.svg" > /dev/null
rsvg-convert -w 300 -b white "$work/m.svg" -o "$work/svg.png"
test "$("$whycomb" detect --bits 3 --no-header "$work/svg.png" | cut -d, -f2)" = 2

# A missing file and a file that is not an image: both named, exit status non-zero, and the
# readable image in between still reported.
echo "not an image" > "$work/bogus.png"
set +e
"$whycomb" detect --bits 2 "$work/missing.png" "$work/m2.png" "$work/bogus.png" > "$work/out.csv" 2> "$work/err.txt"
status=$?
set -e
test "$status" -ne 0
grep -q "missing.png" "$work/err.txt"
grep -q "bogus.png" "$work/err.txt"
test "$(grep -c "m2.png" "$work/out.csv")" -eq 1
echo "marker -> detect: ok"
