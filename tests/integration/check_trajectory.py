#!/usr/bin/python3
"""Compares the whycomb sidecar CSV of a fake-camera run with the trajectory the camera served.

    check_trajectory.py TRACK.csv TRAJECTORY.csv [MIN_ROWS] [TOLERANCE_PX]

aravissrc stamps each buffer with the camera timestamp minus an offset, so the pts difference of
two rows is the timestamp difference of the frames they came from: a row's frame is the served
frame whose timestamp is the first row's frame's plus that difference (within a quarter period),
which also accounts for dropped frames. The first row's frame is not known (the camera runs
before the client connects), so every served frame is tried and the one whose positions fit best
is kept. Standard library only.
"""
import csv
import math
import statistics
import sys


def main(argv):
    if len(argv) < 3:
        print(__doc__)
        return 2
    min_rows = int(argv[3]) if len(argv) > 3 else 50
    tolerance = float(argv[4]) if len(argv) > 4 else 0.5

    with open(argv[1]) as f:
        rows = [r for r in csv.DictReader(f)]
    with open(argv[2]) as f:
        served = [(int(r["frame"]), int(r["timestamp_ns"]), float(r["x"]), float(r["y"])) for r in csv.DictReader(f)]
    if len(rows) < min_rows or not served:
        print("FAIL: %d rows tracked (want >= %d), %d frames served" % (len(rows), min_rows, len(served)))
        return 1

    period = statistics.median(b[1] - a[1] for a, b in zip(served, served[1:])) if len(served) > 1 else 4e7
    by_time = sorted(served, key=lambda s: s[1])
    times = [s[1] for s in by_time]

    def frame_at(ts):
        """The served frame whose timestamp is within a quarter period of ts, or None."""
        import bisect

        i = bisect.bisect_left(times, ts)
        best = None
        for j in (i - 1, i):
            if 0 <= j < len(times) and abs(times[j] - ts) < period / 4:
                best = by_time[j]
        return best

    positioned = [r for r in rows if r["state"] in ("detected", "tracked") and r["pts"]]
    if not positioned:
        print("FAIL: no row has a position")
        return 1

    pts0 = float(rows[0]["pts"])

    def errors(start_ts):
        errs = []
        for r in positioned:
            s = frame_at(start_ts + round((float(r["pts"]) - pts0) * 1e9))
            if s is None:
                return None
            errs.append((math.hypot(float(r["x"]) - s[2], float(r["y"]) - s[3]), r, s))
        return errs

    best = None
    for s in served:
        e = errors(s[1])
        if e is None:
            continue
        m = statistics.median(x[0] for x in e)
        if best is None or m < best[0]:
            best = (m, s, e)
    if best is None:
        print("FAIL: the rows' timestamps match no run of served frames (period %.1f ms)" % (period / 1e6))
        return 1

    median_err, start, errs = best
    states = {}
    for r in rows:
        states[r["state"]] = states.get(r["state"], 0) + 1
    worst = max(errs, key=lambda x: x[0])
    print("%d rows (%s); first received frame = served frame %d; position error median %.3f px, max %.3f px "
          "(row %s, served frame %d)"
          % (len(rows), ", ".join("%s %d" % kv for kv in sorted(states.items())), start[0], median_err,
             worst[0], worst[1]["frame"], worst[2][0]))

    failed = []
    if states.get("detected", 0) < 0.9 * len(rows):
        failed.append("fewer than 90% of the frames detected")
    if worst[0] > tolerance:
        failed.append("a position is %.3f px off (tolerance %.2f)" % (worst[0], tolerance))
    frames = [int(r["frame"]) for r in rows]
    if frames != list(range(frames[0], frames[0] + len(frames))):
        failed.append("frame numbers are not consecutive")
    for f in failed:
        print("FAIL:", f)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
