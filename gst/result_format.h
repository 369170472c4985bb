// The one place where a frame's tracking result becomes GStreamer structures.
//
// The WhycombMeta structure, the bus message and the ROI meta's params are all written here, so
// a later element that records the result as a timed metadata stream (KLV in MPEG-TS, a JSON
// text track) reuses the same fields. Field names and meanings: docs/element.md; the C reader is
// whycomb-meta.c. The CSV rows (sidecar) come from the library's writer, lib/io/track_csv.h,
// shared with `whycomb track`.
#pragma once

#include <gst/gst.h>

#include <cstdint>

#include "whycomb/tracker.h"

namespace whycomb::gstreamer {

// What the element knows about a frame besides the tracker's result.
struct FrameInfo {
    std::uint64_t frame = 0;  // buffers processed since the element started
    int width = 0, height = 0;
    GstClockTime pts = GST_CLOCK_TIME_NONE;
};

// Appends the result fields (frame, method, width, height, the first marker's state, id, x, y,
// angle, confidence, and `markers`, a GstValueArray of "marker" structures) to `s`.
void append_result_fields(GstStructure* s, const FrameResult& r, const FrameInfo& info);

// The params structure of the GstVideoRegionOfInterestMeta: sub-pixel x, y, angle, id, slot,
// confidence, state (the ROI rectangle itself is integer).
GstStructure* new_roi_params(const MarkerResult& m);

// The ROI rectangle: the bounding box of the marker's outer ellipse, clipped to the frame.
// False when it lies outside the frame.
struct RoiBox {
    guint x = 0, y = 0, w = 0, h = 0;
};
bool roi_box(const MarkerResult& m, int width, int height, RoiBox& out);

}  // namespace whycomb::gstreamer
