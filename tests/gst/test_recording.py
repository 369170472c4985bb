#!/usr/bin/python3
"""Recording the result with the video and reading it back, in the three containers:

    whycomb location=side.csv ! tee  -> x264enc ! h264parse ! MUX
                                     -> whycombmetaenc ! MUX          (KLV in .ts, JSON in .mkv/.mp4)
    filesrc ! DEMUX -> whycombmetadec -> CSV

The CSV read back must be the sidecar's, byte for byte, and so must the rows printed from the
records that pipelines/read_record.py (plain Python, no plugin) parses; there must be one record per video frame,
each timed like its frame in the file; and a TS or Matroska recording killed with SIGKILL must
still read back into whole rows that match the sidecar.

    test_recording.py MAKE_FRAMES      (run by meson test with GST_PLUGIN_PATH set)
"""
import os
import signal
import subprocess
import sys
import tempfile
import time

import gi

gi.require_version("Gst", "1.0")
from gi.repository import Gst  # noqa: E402

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "pipelines"))
import read_record  # noqa: E402

FRAMES = 40
CONTAINERS = [
    # name, muxer, demuxer, caps of the record stream out of the demuxer, encoder settings
    ("ts", "mpegtsmux", "tsdemux", "meta/x-klv", ""),
    ("mkv", "matroskamux", "matroskademux", "text/x-raw", ""),
    ("mp4", "mp4mux", "qtdemux", "text/x-raw", "bframes=0"),
    # With B-frames, MP4's video track starts later by the encoder's reorder delay (qtdemux
    # gives frame 0 at 0.2 s): the records keep their frames' times, so they sit a constant
    # offset before the video, of at most three frames.
    ("mp4-bframes", "mp4mux", "qtdemux", "text/x-raw", "bframes=2"),
]

failures = []


def check(cond, what):
    if not cond:
        failures.append(what)
        print("FAIL:", what)


def run_to_eos(desc, timeout_s=30):
    """Runs a pipeline to EOS; returns (pipeline, error text or None)."""
    pipeline = Gst.parse_launch(desc)
    bus = pipeline.get_bus()
    pipeline.set_state(Gst.State.PLAYING)
    msg = bus.timed_pop_filtered(timeout_s * Gst.SECOND, Gst.MessageType.EOS | Gst.MessageType.ERROR)
    error = None
    if msg is None:
        error = "no EOS within %d s" % timeout_s
    elif msg.type == Gst.MessageType.ERROR:
        err, dbg = msg.parse_error()
        error = "%s (%s)" % (err.message, dbg)
    return pipeline, error


def pull_all(sink):
    out = []
    while True:
        sample = sink.emit("try-pull-sample", 5 * Gst.SECOND)
        if sample is None:
            return out
        out.append(sample.get_buffer())


def buffer_text(buf):
    ok, info = buf.map(Gst.MapFlags.READ)
    try:
        return bytes(info.data).decode()
    finally:
        buf.unmap(info)


def record(frames, path, mux, encoder, side_csv):
    # x264enc at its defaults holds dozens of frames (lookahead) before it gives one out, and the
    # muxer waits for video: the record queue must not be bounded by time (a queue's default
    # second is 10 records here), or the tee stalls and the pipeline hangs.
    desc = (
        "multifilesrc location=%s/%%05d.png caps=image/png,framerate=10/1 ! pngdec ! videoconvert ! "
        "video/x-raw,format=GRAY8 ! whycomb location=%s ! tee name=t "
        "t. ! queue ! videoconvert ! x264enc %s ! h264parse ! %s name=m ! "
        "filesink location=%s "
        "t. ! whycombmetaenc ! queue max-size-buffers=0 max-size-bytes=0 max-size-time=0 ! m." % (frames, side_csv, encoder, mux, path)
    )
    pipeline, error = run_to_eos(desc)
    pipeline.set_state(Gst.State.NULL)
    return error


def read_back(path, demux, caps):
    """The decoder's CSV text, its buffers' timestamps, and the video buffers' timestamps.
    (A demuxer feeds all its branches from one thread: each needs a queue to preroll.)"""
    desc = (
        "filesrc location=%s ! %s name=d "
        "d. ! %s ! queue ! whycombmetadec ! appsink name=rows sync=false "
        "d. ! video/x-h264 ! queue ! appsink name=video sync=false" % (path, demux, caps)
    )
    pipeline = Gst.parse_launch(desc)
    pipeline.set_state(Gst.State.PLAYING)
    rows = pull_all(pipeline.get_by_name("rows"))
    video = pull_all(pipeline.get_by_name("video"))
    pipeline.set_state(Gst.State.NULL)
    text = "".join(buffer_text(b) for b in rows)
    # The first buffer carries the header with the first row: one timestamp per row.
    row_pts = [b.pts for b in rows]
    return text, row_pts, sorted(b.pts for b in video)


def check_container(frames, work, name, mux, demux, caps, encoder):
    ext = name.split("-")[0]
    path = os.path.join(work, "%s.%s" % (name, ext))
    side = os.path.join(work, "side-%s.csv" % name)
    error = record(frames, path, mux, encoder, side)
    check(error is None, "%s: the recording pipeline failed: %s" % (name, error))
    if error is not None:
        return
    text, row_pts, video_pts = read_back(path, demux, caps)
    with open(side) as f:
        sidecar = f.read()
    check(text == sidecar, "%s: the CSV read back differs from the sidecar:\n%s\n---\n%s" % (name, text[:400], sidecar[:400]))
    rows = text.splitlines()[1:]
    parsed = [row for rec in read_record.records(path) for row in read_record.csv_rows(rec)]
    check(parsed == sidecar.splitlines()[1:], "%s: read_record.py parses other rows than the sidecar's" % name)
    check(len(rows) == FRAMES, "%s: %d records read back, %d frames recorded" % (name, len(rows), FRAMES))
    check(len(video_pts) == FRAMES, "%s: %d video frames in the file" % (name, len(video_pts)))
    check(len(row_pts) == len(rows), "%s: %d record buffers for %d rows" % (name, len(row_pts), len(rows)))
    # Each record sits at its frame's time in the file (the muxer may shift both alike: TS
    # starts at 0.325 s here), within the 90 kHz clock of MPEG-TS.
    n = min(len(row_pts), len(video_pts))
    if n == 0:
        return
    offset = video_pts[0] - row_pts[0] if name == "mp4-bframes" else 0
    check(0 <= offset <= 3 * Gst.SECOND // 10, "%s: the video starts %d ns after the records" % (name, offset))
    worst = max(abs(row_pts[i] + offset - video_pts[i]) for i in range(n))
    check(worst <= Gst.MSECOND // 2, "%s: records are timed up to %s ns away from their frames" % (name, worst))
    print("%s: %d records back (whycombmetadec and read_record.py), identical to the sidecar; each at its frame's time%s within %d ns"
          % (name, len(rows), " + %.3f s" % (offset / Gst.SECOND) if offset else "", worst))


def check_killed(frames, work, name, mux, demux, caps):
    """A recording killed with SIGKILL (no EOS, the last packets cut, no index written) still
    reads back into whole rows, the sidecar's first ones."""
    path = os.path.join(work, "killed.%s" % name)
    side = os.path.join(work, "killed-side-%s.csv" % name)
    cmd = [
        "gst-launch-1.0", "-e", "multifilesrc", "location=%s/%%05d.png" % frames, "loop=true",
        "caps=image/png,framerate=10/1", "!", "pngdec", "!", "videoconvert", "!", "video/x-raw,format=GRAY8", "!",
        "identity", "sync=true", "!", "whycomb", "location=" + side, "!", "tee", "name=t",
        "t.", "!", "queue", "!", "videoconvert", "!", "x264enc", "tune=zerolatency", "speed-preset=ultrafast", "!",
        "h264parse", "!", mux, "name=m", "!", "filesink", "location=" + path,
        "t.", "!", "whycombmetaenc", "!", "queue", "max-size-buffers=0", "max-size-bytes=0", "max-size-time=0", "!", "m.",
    ]
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    deadline = time.time() + 30
    while time.time() < deadline and proc.poll() is None:
        if os.path.exists(side) and sum(1 for _ in open(side)) > 60:
            break
        time.sleep(0.1)
    if proc.poll() is not None:
        check(False, "killed %s: gst-launch exited early: %s" % (name, proc.stderr.read().decode()[-800:]))
        return
    proc.send_signal(signal.SIGKILL)
    proc.wait()
    text, _, _ = read_back(path, demux, caps)
    back = text.splitlines()
    with open(side) as f:
        sidecar = f.read().splitlines()
    check(len(back) > 10, "killed %s: only %d lines read back (sidecar: %d)" % (name, len(back), len(sidecar)))
    check(back == sidecar[: len(back)], "killed %s: the rows read back are not the sidecar's first rows" % name)
    parsed = [row for rec in read_record.records(path) for row in read_record.csv_rows(rec)]
    check(len(parsed) > 10 and parsed == sidecar[1 : len(parsed) + 1],
          "killed %s: read_record.py parses %d rows, not the sidecar's first ones" % (name, len(parsed)))
    print("killed %s: %d of %d rows back (read_record.py: %d), all whole and equal to the sidecar's"
          % (name, len(back) - 1, len(sidecar) - 1, len(parsed)))


def main():
    Gst.init(None)
    make_frames = sys.argv[1]
    with tempfile.TemporaryDirectory() as work:
        frames = os.path.join(work, "frames")
        os.mkdir(frames)
        subprocess.run([make_frames, frames, str(FRAMES)], check=True, stdout=subprocess.DEVNULL)
        for container in CONTAINERS:
            check_container(frames, work, *container)
        check_killed(frames, work, "ts", "mpegtsmux", "tsdemux", "meta/x-klv")
        check_killed(frames, work, "mkv", "matroskamux", "matroskademux", "text/x-raw")
    if failures:
        print("%d failure(s)" % len(failures))
        return 1
    print("recording: all checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
