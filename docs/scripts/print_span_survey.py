#!/usr/bin/python3
"""How much of the grey range around them the queen's detections span (print_span.h), against
the print-like look-alikes in the same frames: `whycomb detect` on every Nth frame of rendered
sequences, each detection matched to truth.csv (within 3 px of the queen).

    print_span_survey.py WHYCOMB [--every N] SEQUENCE_DIR...

Prints one line per sequence and a total: the queen's smallest and median span, and how many
look-alikes (print correlation >= 0.8) span less than the tracker's default bound (0.45).
"""
import argparse
import csv
import math
import statistics
import subprocess
import sys

BOUND = 0.45


def survey(whycomb, seq, every):
    truth = {int(r['frame']): r for r in csv.DictReader(open(seq + '/truth.csv'))}
    frames = [f for f in sorted(truth) if f % every == 0]
    paths = ['%s/%05d.png' % (seq, f) for f in frames]
    out = subprocess.run([whycomb, 'detect', '--max-markers', '12', '--threshold-attempts', '6'] + paths,
                         capture_output=True, text=True, check=True).stdout
    queen, others = [], []
    for r in csv.DictReader(out.splitlines()):
        span = float(r['print_span'])
        if math.isnan(span):
            continue
        t = truth[int(r['file'].rsplit('/', 1)[-1].split('.')[0])]
        if t['x'] and math.hypot(float(r['x']) - float(t['x']), float(r['y']) - float(t['y'])) < 3:
            queen.append(span)
        elif float(r['appearance']) >= 0.8:
            others.append(span)
    return queen, others


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('whycomb')
    ap.add_argument('--every', type=int, default=10)
    ap.add_argument('sequences', nargs='+')
    a = ap.parse_args()
    all_q, all_o = [], []
    print('sequence,queen_detections,queen_min,queen_median,lookalikes,lookalikes_below_%.2f' % BOUND)
    for seq in a.sequences:
        q, o = survey(a.whycomb, seq.rstrip('/'), a.every)
        all_q += q
        all_o += o
        print('%s,%d,%s,%s,%d,%d' % (seq, len(q), '%.2f' % min(q) if q else '', '%.2f' % statistics.median(q) if q else '',
                                     len(o), sum(s < BOUND for s in o)))
    if all_q:
        print('all,%d,%.2f,%.2f,%d,%d' % (len(all_q), min(all_q), statistics.median(all_q), len(all_o),
                                         sum(s < BOUND for s in all_o)))


if __name__ == '__main__':
    sys.exit(main())
