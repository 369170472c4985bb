#!/usr/bin/python3
"""Reads the WhyComb result a recording carries, in plain Python: PyGObject and GStreamer's own
demuxers, no whycomb plugin. Prints one JSON object per frame (the fields of docs/recording.md,
plus `time`, the record's time in the file, in seconds).

    read_record.py RECORDING.ts|.mkv|.mp4 [--csv]     (--csv: the sidecar's CSV rows instead)

As a module: `for rec in records(path): ...` gives the same dicts.
"""
import html
import json
import signal
import struct
import sys

import gi

gi.require_version("Gst", "1.0")
from gi.repository import Gst  # noqa: E402

# The KLV key of a WhyComb record: SMPTE UL prefix, local set with BER-OID tags and BER
# lengths, experimental node, "WHYCOMB".
KLV_KEY = bytes.fromhex("060e2b34020b01010f") + b"WHYCOMB"
STATES = {0: "lost", 1: "detected", 2: "tracked"}
MARKER_TAGS = {1: "slot", 2: "id", 3: "state", 4: "x", 5: "y", 6: "angle", 7: "a", 8: "b", 9: "axis_angle",
               10: "confidence"}
NO_PTS = 2**64 - 1


def _ber_length(data, i):
    n = data[i]
    if n < 128:
        return n, i + 1
    k = n & 0x7F
    return int.from_bytes(data[i + 1:i + 1 + k], "big"), i + 1 + k


def _items(data):
    i = 0
    while i < len(data):
        tag = data[i]
        n, i = _ber_length(data, i + 1)
        yield tag, data[i:i + n]
        i += n


def parse_klv(packet):
    """One KLV packet -> a record dict, or None when the key is not WhyComb's."""
    if packet[:16] != KLV_KEY:
        return None
    n, i = _ber_length(packet, 16)
    rec = {"pts": None, "markers": []}
    for tag, v in _items(packet[i:i + n]):
        if tag == 1:
            rec["version"] = v[0]
        elif tag == 2:
            rec["frame"] = int.from_bytes(v, "big")
        elif tag == 3:
            rec["pts"] = int.from_bytes(v, "big") / 1e9
        elif tag == 4:
            rec["width"] = int.from_bytes(v, "big", signed=True)
        elif tag == 5:
            rec["height"] = int.from_bytes(v, "big", signed=True)
        elif tag == 6:
            rec["method"] = v.decode()
        elif tag == 7:
            m = {}
            for t, w in _items(v):
                name = MARKER_TAGS.get(t)
                if name in ("slot", "id"):
                    m[name] = int.from_bytes(w, "big", signed=True)
                elif name == "state":
                    m[name] = STATES[w[0]]
                elif name is not None:
                    m[name] = struct.unpack(">d", w)[0]
            rec["markers"].append(m)
    return rec


def _stream_of(path):
    if path.endswith(".ts"):
        return "tsdemux", "meta/x-klv"
    if path.endswith(".mkv"):
        return "matroskademux", "text/x-raw"
    if path.endswith((".mp4", ".mov")):
        return "qtdemux", "text/x-raw"
    raise ValueError("%s: use .ts, .mkv or .mp4" % path)


def records(path):
    """Yields the file's records in order. Raises RuntimeError when it cannot be read."""
    Gst.init(None)
    demux, caps = _stream_of(path)
    pipeline = Gst.parse_launch("filesrc name=src ! %s ! %s ! appsink name=out sync=false" % (demux, caps))
    pipeline.get_by_name("src").set_property("location", path)
    sink = pipeline.get_by_name("out")
    bus = pipeline.get_bus()
    pipeline.set_state(Gst.State.PLAYING)
    try:
        while True:
            sample = sink.emit("try-pull-sample", 5 * Gst.SECOND)
            if sample is None:
                msg = bus.pop_filtered(Gst.MessageType.ERROR)
                if msg is not None:
                    raise RuntimeError("%s: %s (no WhyComb result stream?)" % (path, msg.parse_error()[0].message))
                return
            buf = sample.get_buffer()
            markup = sample.get_caps().get_structure(0).get_string("format") == "pango-markup"
            ok, info = buf.map(Gst.MapFlags.READ)
            data = bytes(info.data)
            buf.unmap(info)
            time = buf.pts / Gst.SECOND if buf.pts != Gst.CLOCK_TIME_NONE else None
            if caps == "meta/x-klv":
                found = [parse_klv(data)]
            else:
                # One JSON line per frame; matroskademux escapes it as Pango markup.
                text = data.decode()
                found = [json.loads(line) for line in (html.unescape(text) if markup else text).splitlines() if line.strip()]
            for rec in found:
                if rec is not None:
                    rec["time"] = time
                    yield rec
    finally:
        pipeline.set_state(Gst.State.NULL)


def csv_rows(rec):
    """The record as the sidecar's CSV rows (frame,pts,id,state,x,y,angle,radius,confidence)."""
    pts = "nan" if rec["pts"] is None else "%.6f" % rec["pts"]
    if not rec["markers"]:
        return ["%d,%s,0,lost,,,,,0" % (rec["frame"], pts)]
    rows = []
    for m in rec["markers"]:
        if m["state"] == "lost":
            rows.append("%d,%s,%d,lost,,,,,%.3f" % (rec["frame"], pts, m["id"], m["confidence"]))
        else:
            rows.append("%d,%s,%d,%s,%.3f,%.3f,%.4f,%.3f,%.3f" % (rec["frame"], pts, m["id"], m["state"], m["x"],
                                                                  m["y"], m["angle"], m["a"], m["confidence"]))
    return rows


def main(argv):
    if len(argv) < 2 or argv[1] in ("-h", "--help"):
        print(__doc__.strip())
        return 0 if len(argv) >= 2 else 2
    signal.signal(signal.SIGPIPE, signal.SIG_DFL)  # `| head` ends the output quietly
    as_csv = "--csv" in argv[2:]
    try:
        if as_csv:
            print("frame,pts,id,state,x,y,angle,radius,confidence")
        for rec in records(argv[1]):
            if as_csv:
                print("\n".join(csv_rows(rec)))
            else:
                print(json.dumps(rec))
    except (RuntimeError, ValueError) as e:
        print("read_record.py: %s" % e, file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
