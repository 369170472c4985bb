#!/usr/bin/python3
"""What an ideal marker tracker could score on a sequence: an upper bound from truth.csv alone.

The oracle knows the marker's exact position in every frame where at least SEE of it shows.
Otherwise it holds its last sighting as `tracked` for up to HOLD frames, then reports `lost`
(the evaluation still carries the last position over). The figures are computed the way
`whycomb eval` computes its own: mean error with carry-over over the frames with a marker,
precision at 7 px over the reported frames, and recall within 7 px over the frames where any
of the marker shows. If no SEE/HOLD pair meets a target, no tracker that needs that much of the
marker, and only holds it while it is hidden, can meet it either.

usage: visibility_oracle.py TRUTH.csv [--see 0.2,0.35,0.5] [--hold 0,5,15,always]
"""
import argparse
import csv
import math
import sys

THRESHOLD_PX = 7.0


def score(rows, see, hold):
    last = None
    since = 0
    reported = bad = marker_frames = within = 0
    err_sum = 0.0
    err_frames = 0
    for r in rows:
        if not r["x"]:
            continue  # a marker-free frame: nothing to find
        v, x, y = float(r["visible"]), float(r["x"]), float(r["y"])
        if v >= see:
            last, since = (x, y), 0
        else:
            since += 1
        err = math.hypot(x - last[0], y - last[1]) if last else None
        is_reported = last is not None and (hold is None or since <= hold)
        if is_reported:
            reported += 1
            bad += err > THRESHOLD_PX
        if v > 0:
            marker_frames += 1
            within += bool(is_reported and err <= THRESHOLD_PX)
        if err is not None:
            err_sum += err
            err_frames += 1
    mean = err_sum / err_frames if err_frames else float("nan")
    precision = (reported - bad) / reported if reported else float("nan")
    recall = within / marker_frames if marker_frames else float("nan")
    return mean, precision, recall


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("truth")
    ap.add_argument("--see", default="0.2,0.35,0.5", help="fractions of the marker that must show")
    ap.add_argument("--hold", default="0,5,15,always", help="frames a hidden marker is held")
    a = ap.parse_args()
    try:
        with open(a.truth, newline="") as f:
            rows = list(csv.DictReader(f))
    except OSError as e:
        sys.exit(f"visibility_oracle: cannot read {a.truth}: {e.strerror}")
    if not rows or not {"frame", "x", "y", "visible"} <= set(rows[0]):
        sys.exit(f"visibility_oracle: {a.truth} is not a truth.csv (frame,x,y,visible)")
    print("see,hold,mean_px,precision,recall_of_visible")
    for see in (float(s) for s in a.see.split(",")):
        for h in a.hold.split(","):
            hold = None if h == "always" else int(h)
            mean, precision, recall = score(rows, see, hold)
            print(f"{see:.2f},{h},{mean:.2f},{100 * precision:.2f} %,{100 * recall:.1f} %")


if __name__ == "__main__":
    main()
