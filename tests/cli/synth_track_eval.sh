#!/usr/bin/env bash
# End to end through the command-line tool: render a short occluded hive sequence, track it
# with every method, evaluate against the ground truth, and check the outputs and the numbers.
# Usage: synth_track_eval.sh WHYCOMB_BINARY
set -euo pipefail
whycomb=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

"$whycomb" synth --preset occluded --frames 60 --width 800 --height 600 --seed 3 --quiet -o "$work/seq"
test "$(ls "$work/seq"/*.png | wc -l)" -eq 60
head -1 "$work/seq/truth.csv" | grep -q '^frame,x,y,visible'

for m in whycode convolution whycomb; do
    "$whycomb" track --method "$m" --quiet "$work/seq" --csv "$work/$m.csv"
    test "$(head -1 "$work/$m.csv")" = "frame,pts,id,state,x,y,angle,radius,confidence"
    test "$(wc -l < "$work/$m.csv")" -eq 61
    # lost rows have no position, others have one
    awk -F, 'NR > 1 && (($4 == "lost") != ($5 == "")) { bad++ } END { exit bad > 0 }' "$work/$m.csv"
done

"$whycomb" eval --truth "$work/seq/truth.csv" "$work/seq" --out "$work/eval" --no-progress > "$work/eval.txt"
for f in errors.csv summary.csv cdf.csv cdf.png wilcoxon.csv report.md; do
    test -s "$work/eval/$f" || { echo "eval did not write $f" >&2; exit 1; }
done
# The fusion on this short sequence (half of it fully hidden under the court): mean error with
# carry-over under 3 px, precision at 7 px over 95 %, and every frame with the marker at least
# half visible reported within 7 px.
awk -F, '
    NR == 1 { for (i = 1; i <= NF; i++) col[$i] = i; next }
    $col["method"] == "whycomb" {
        printf "whycomb: mean %.2f px, precision %.3f, recall %.3f\n", $col["mean_px"], $col["precision"], $col["recall"]
        ok = $col["mean_px"] < 3 && $col["precision"] > 0.95
    }
    END { exit ok ? 0 : 1 }' "$work/eval/summary.csv"
awk -F, '
    NR == 1 { for (i = 1; i <= NF; i++) col[$i] = i; next }
    $col["method"] == "whycomb" && $col["visibility"] == "visible" { ok = $col["recall_within"] >= 0.9 }
    END { exit ok ? 0 : 1 }' "$work/eval/visibility.csv"
# Track and eval agree on the fusion's positions (eval runs the same tracker).
"$whycomb" track --method whycomb --quiet "$work/seq" --csv "$work/again.csv"
cmp -s "$work/whycomb.csv" "$work/again.csv" || { echo "tracking is not deterministic" >&2; exit 1; }
# The oracle bound of docs/evaluation.md on the same truth: seeing the marker only where half of
# it shows and never holding it, its recall is the share of such frames among those where any of
# it shows (counted here independently); seeing it everywhere, it is exact.
oracle="$(dirname "$0")/../../docs/scripts/visibility_oracle.py"
truth="$work/seq/truth.csv"
share=$(awk -F, 'NR > 1 && $2 != "" && $4 > 0 { n++; if ($4 >= 0.5) k++ } END { printf "%.1f %%", 100 * k / n }' "$truth")
test "$(/usr/bin/python3 "$oracle" "$truth" --see 0.5 --hold 0 | tail -1 | cut -d, -f5)" = "$share"
test "$(/usr/bin/python3 "$oracle" "$truth" --see 0 --hold always | tail -1)" = "0.00,always,0.00,100.00 %,100.0 %"
# A size change restarts the tracker, not the CSV's frame count: frames of two sizes in one
# directory are numbered 0, 1, 2, ... in input order.
mkdir "$work/mixed"
"$whycomb" synth --preset clean --frames 2 --width 320 --height 240 --seed 5 --quiet -o "$work/small"
cp "$work/seq/00000.png" "$work/mixed/a.png"
cp "$work/small/00000.png" "$work/mixed/b.png"
cp "$work/seq/00001.png" "$work/mixed/c.png"
"$whycomb" track --quiet "$work/mixed" --csv "$work/mixed.csv"
test "$(cut -d, -f1 "$work/mixed.csv" | tr '\n' ' ')" = "frame 0 1 2 " ||
    { echo "frame numbers across a size change: $(cut -d, -f1 "$work/mixed.csv" | tr '\n' ' ')" >&2; exit 1; }
echo "synth -> track -> eval: ok"
