#!/usr/bin/python3
"""How many frames each method takes to find the marker again when it reappears.

A reappearance is a frame with the marker after a frame without it, or after a jump of the
truth by more than 5 marker radii (a cut to another place). Its delay is the number of frames
until the method first reports within 7 px, counted while the marker stays in view and before
the next reappearance; a marker not found in that time counts as missed.

usage: reacquisition_delay.py EVAL_DIR/errors.csv [TRUTH.csv]
  errors.csv comes from `whycomb eval`; TRUTH.csv (its --truth, for the marker's radius) is
  optional: without it a jump must exceed 60 px.
"""
import csv
import math
import sys

THRESHOLD_PX = 7.0


def main():
    if len(sys.argv) not in (2, 3):
        sys.exit(__doc__)
    try:
        rows = list(csv.DictReader(open(sys.argv[1], newline="")))
        radii = None
        if len(sys.argv) == 3:
            radii = [float(r["radius"]) if r.get("radius") else None
                     for r in csv.DictReader(open(sys.argv[2], newline=""))]
    except OSError as e:
        sys.exit(f"reacquisition_delay.py: {e.filename}: {e.strerror}")
    if not rows or "truth_x" not in rows[0]:
        sys.exit(f"reacquisition_delay.py: {sys.argv[1]}: not an errors.csv of whycomb eval")
    methods = [c[: -len("_state")] for c in rows[0] if c.endswith("_state")]

    starts, last = [], None
    for i, r in enumerate(rows):
        if not r["truth_x"]:
            last = None
            continue
        x, y = float(r["truth_x"]), float(r["truth_y"])
        jump = 5 * radii[i] if radii and radii[i] else 60.0
        if last is None or math.hypot(x - last[0], y - last[1]) > jump:
            starts.append(i)
        last = (x, y)

    for m in methods:
        delays = []
        for k, i in enumerate(starts):
            end = starts[k + 1] if k + 1 < len(starts) else len(rows)
            delay = None
            for j in range(i, end):
                r = rows[j]
                if not r["truth_x"]:
                    break
                e = r[f"{m}_error"]
                if r[f"{m}_state"] != "lost" and e not in ("", "inf") and float(e) <= THRESHOLD_PX:
                    delay = j - i
                    break
            delays.append(delay)
        found = [d for d in delays if d is not None]
        mean = f"{sum(found) / len(found):.2f}" if found else "-"
        print(f"{m}: {len(delays)} reappearances, {len(found)} found; delay in frames: mean {mean}, "
              f"largest {max(found) if found else '-'}; each: {' '.join('-' if d is None else str(d) for d in delays)}")


if __name__ == "__main__":
    main()
