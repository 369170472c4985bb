#!/usr/bin/env bash
# Bad command lines get a clear error and write nothing: each case must exit non-zero, name the
# option (or file) in its message, and leave no output file behind. Numbers that parse but are
# no setting (NaN, infinities, integers beyond an int) are the cases a plain range check misses.
# Usage: bad_options.sh WHYCOMB_BINARY
set -euo pipefail
whycomb=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$whycomb" synth --preset clean --frames 2 --width 160 --height 120 --quiet -o "$work/seq" >/dev/null

fails=0
expect_refused() {  # NEEDLE OUTPUT ARGS...: exit != 0, NEEDLE in stderr, OUTPUT not written
    local needle=$1 output=$2
    shift 2
    if "$whycomb" "$@" >"$work/stdout" 2>"$work/stderr"; then
        echo "accepted: whycomb $*" >&2
        fails=$((fails + 1))
    elif ! grep -qF -- "$needle" "$work/stderr"; then
        echo "whycomb $*: message lacks '$needle': $(cat "$work/stderr")" >&2
        fails=$((fails + 1))
    elif [ -e "$output" ]; then
        echo "whycomb $*: wrote $output although refused" >&2
        fails=$((fails + 1))
    fi
    rm -f "$output"
}
csv="$work/out.csv"
expect_refused "min_radius must be a finite number" "$csv" track --min-radius nan "$work/seq" --csv "$csv"
expect_refused "max_speed must be a finite number" "$csv" track --max-speed inf "$work/seq" --csv "$csv"
expect_refused "max_radius must be a finite number" "$csv" track --max-radius -inf "$work/seq" --csv "$csv"
expect_refused "option --lost-after" "$csv" track --lost-after 99999999999999 "$work/seq" --csv "$csv"
expect_refused "option --threads" "$csv" track --threads 4294967297 "$work/seq" --csv "$csv"
expect_refused "option --target-id" "$csv" track --target-id nan "$work/seq" --csv "$csv"
expect_refused "expected an integer" "$csv" track --bits 2.5 "$work/seq" --csv "$csv"
expect_refused "min_radius must be 0..10000" "$csv" track --min-radius 1e6 "$work/seq" --csv "$csv"
expect_refused "search_bands must be 1..64" "$csv" track --search-bands 0 "$work/seq" --csv "$csv"
expect_refused "search_bands must be 1..64" "$work/eval" eval --search-bands 65 --truth "$work/seq/truth.csv" "$work/seq" --out "$work/eval"
expect_refused "$work/missing" "$csv" track "$work/missing" --csv "$csv"
expect_refused "option --seed" "$work/synth" synth --preset clean --seed 1e30 -o "$work/synth"
expect_refused "option --frames" "$work/synth" synth --preset clean --frames 0 -o "$work/synth"
expect_refused "/nonexistent/truth.csv" "$work/eval" eval --truth /nonexistent/truth.csv "$work/seq" --out "$work/eval"
expect_refused "size must be a positive number of mm" "$work/m.svg" marker --bits 2 --id 1 --size-mm nan -o "$work/m.svg"
[ "$fails" -eq 0 ] || { echo "$fails bad command lines were not refused cleanly" >&2; exit 1; }
echo "bad options: all refused with their name"
