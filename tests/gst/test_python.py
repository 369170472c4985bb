#!/usr/bin/python3
"""Reads the whycomb element's results from Python (PyGObject): WhycombMeta on every buffer, the
ROI meta, the "whycomb" bus messages and the sidecar CSV, on the issue's PNG pipeline in GRAY8
and NV12, plus a videoscale branch whose metadata must be rescaled.

    test_python.py MAKE_FRAMES      (run by meson test with GST_PLUGIN_PATH set)
"""
import csv
import math
import os
import subprocess
import sys
import tempfile

try:
    import gi

    gi.require_version("Gst", "1.0")
    gi.require_version("GstVideo", "1.0")
    from gi.repository import GLib, Gst, GstVideo  # noqa: E402
except (ImportError, ValueError) as e:  # pragma: no cover
    print("SKIP: PyGObject or the GStreamer typelibs are missing:", e)
    sys.exit(77)

FRAMES = 30
TOLERANCE_PX = 0.3

failures = []


def check(cond, what):
    if not cond:
        failures.append(what)
        print("FAIL:", what)


def read_truth(path):
    with open(path) as f:
        return [
            {"visible": r["visible"] == "1", "x": float(r["x"]), "y": float(r["y"])}
            for r in csv.DictReader(f)
        ]


def markers_of(s):
    """The `markers` GstValueArray as a list of Gst.Structure."""
    v = s.get_value("markers")
    # gst-python hands a Gst.ValueArray (with .array) or a plain list, depending on the version.
    items = getattr(v, "array", v)
    return list(items)


def pull_all(sink):
    out = []
    while True:
        sample = sink.emit("try-pull-sample", 10 * Gst.SECOND)
        if sample is None:
            return out
        out.append(sample.get_buffer())


def run(frames_dir, fmt, truth):
    csv_path = os.path.join(frames_dir, "track-%s.csv" % fmt)
    desc = (
        "multifilesrc location=%s/%%05d.png caps=image/png,framerate=10/1 ! pngdec ! videoconvert ! "
        "video/x-raw,format=%s ! whycomb name=w post-messages=true location=%s ! tee name=t "
        "t. ! queue ! appsink name=direct sync=false "
        "t. ! queue ! videoconvert ! videoscale ! video/x-raw,width=640,height=480 ! "
        "appsink name=scaled sync=false" % (frames_dir, fmt, csv_path)
    )
    pipeline = Gst.parse_launch(desc)
    bus = pipeline.get_bus()
    pipeline.set_state(Gst.State.PLAYING)
    direct = pull_all(pipeline.get_by_name("direct"))
    scaled = pull_all(pipeline.get_by_name("scaled"))
    # Drain the bus up to EOS, keeping the element messages (timed_pop_filtered would drop them).
    messages = []
    end = None
    while end is None:
        m = bus.timed_pop(10 * Gst.SECOND)
        if m is None:
            break
        if m.type in (Gst.MessageType.EOS, Gst.MessageType.ERROR):
            end = m
        elif m.type == Gst.MessageType.ELEMENT and m.get_structure().get_name() == "whycomb":
            messages.append(m.get_structure())
    check(end is not None and end.type == Gst.MessageType.EOS, "%s: pipeline reached EOS" % fmt)
    pipeline.set_state(Gst.State.NULL)

    check(len(direct) == FRAMES, "%s: %d buffers, want %d" % (fmt, len(direct), FRAMES))
    check(len(scaled) == FRAMES, "%s: %d scaled buffers" % (fmt, len(scaled)))

    detected = 0
    for i, (buf, sbuf) in enumerate(zip(direct, scaled)):
        meta = buf.get_custom_meta("WhycombMeta")
        check(meta is not None, "%s frame %d: WhycombMeta present" % (fmt, i))
        if meta is None:
            continue
        s = meta.get_structure()
        check(s.get_value("frame") == i, "%s frame %d: frame field %s" % (fmt, i, s.get_value("frame")))
        check(s.get_value("method") == "whycomb", "%s: method field" % fmt)
        state = s.get_value("state")
        t = truth[i]
        if t["visible"]:
            check(state == "detected", "%s frame %d: state %s, want detected" % (fmt, i, state))
            if state == "detected":
                detected += 1
                dx, dy = s.get_value("x") - t["x"], s.get_value("y") - t["y"]
                check(math.hypot(dx, dy) < TOLERANCE_PX,
                      "%s frame %d: error %.3f px" % (fmt, i, math.hypot(dx, dy)))
                ms = markers_of(s)
                check(len(ms) == 1 and ms[0].get_value("state") == "detected",
                      "%s frame %d: markers list" % (fmt, i))
                check(ms[0].get_value("id") == 1, "%s frame %d: marker id" % (fmt, i))
                roi = GstVideo.buffer_get_video_region_of_interest_meta_id(buf, 0)
                check(roi is not None, "%s frame %d: ROI meta" % (fmt, i))
                if roi is not None:
                    check(GLib.quark_to_string(roi.roi_type) == "whycomb", "%s: ROI type" % fmt)
                    p = roi.get_param("whycomb")
                    check(p is not None and abs(p.get_value("x") - s.get_value("x")) < 1e-9,
                          "%s frame %d: ROI params" % (fmt, i))
                # The scaled branch: 320x240 -> 640x480, pixel-centre convention.
                smeta = sbuf.get_custom_meta("WhycombMeta")
                check(smeta is not None, "%s frame %d: meta after videoscale" % (fmt, i))
                if smeta is not None:
                    ss = smeta.get_structure()
                    check(abs(ss.get_value("x") - ((s.get_value("x") + 0.5) * 2 - 0.5)) < 1e-9,
                          "%s frame %d: rescaled x" % (fmt, i))
                    check(ss.get_value("width") == 640, "%s: rescaled width" % fmt)
        else:
            check(state != "detected", "%s frame %d: hidden marker reported detected" % (fmt, i))
            if state == "lost":
                check(not s.has_field("x"), "%s frame %d: no x when lost" % (fmt, i))

    # Bus messages: one per frame, timestamps of the buffers, the same result fields.
    check(len(messages) == FRAMES, "%s: %d whycomb messages, want %d" % (fmt, len(messages), FRAMES))
    for i, ms in enumerate(messages[:FRAMES]):
        check(ms.get_value("timestamp") == direct[i].pts, "%s message %d: timestamp" % (fmt, i))
        for field in ("stream-time", "running-time", "duration", "frame", "state", "markers"):
            check(ms.has_field(field), "%s message %d: field %s" % (fmt, i, field))
        if truth[i]["visible"] and ms.get_value("state") == "detected":
            check(abs(ms.get_value("x") - truth[i]["x"]) < TOLERANCE_PX, "%s message %d: x" % (fmt, i))

    # The sidecar: a header and one row per frame, matching the meta.
    with open(csv_path) as f:
        rows = list(csv.DictReader(f))
    check(len(rows) == FRAMES, "%s: %d CSV rows" % (fmt, len(rows)))
    for i, r in enumerate(rows):
        if r["state"] == "detected":
            check(abs(float(r["x"]) - truth[i]["x"]) < TOLERANCE_PX, "%s CSV row %d: x" % (fmt, i))
        else:
            check(r["state"] == "tracked" or (r["x"] == "" and r["y"] == ""),
                  "%s CSV row %d: lost has empty x,y" % (fmt, i))
    print("%s: %d/%d visible frames detected, %d messages, %d CSV rows"
          % (fmt, detected, sum(t["visible"] for t in truth), len(messages), len(rows)))


def main():
    if len(sys.argv) != 2:
        print(__doc__)
        return 2
    Gst.init(None)
    if Gst.ElementFactory.find("whycomb") is None:
        print("FAIL: element whycomb not found (GST_PLUGIN_PATH=%s)" % os.environ.get("GST_PLUGIN_PATH"))
        return 1
    with tempfile.TemporaryDirectory() as d:
        subprocess.run([sys.argv[1], d, str(FRAMES)], check=True)
        truth = read_truth(os.path.join(d, "truth.csv"))
        for fmt in ("GRAY8", "NV12"):
            run(d, fmt, truth)
    if failures:
        print("%d checks failed" % len(failures))
        print("0 passed, 1 failed")
        return 1
    print("1 passed, 0 failed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
