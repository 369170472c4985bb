#include "result_format.h"

#include <algorithm>
#include <cmath>

namespace whycomb::gstreamer {

namespace {

void set_marker_fields(GstStructure* s, const MarkerResult& m) {
    gst_structure_set(s, "slot", G_TYPE_INT, m.slot, "id", G_TYPE_INT, m.id, "state", G_TYPE_STRING,
                      to_string(m.state), nullptr);
    if (m.state != TrackState::Lost)
        gst_structure_set(s, "x", G_TYPE_DOUBLE, m.x, "y", G_TYPE_DOUBLE, m.y, "angle", G_TYPE_DOUBLE,
                          m.angle, "a", G_TYPE_DOUBLE, m.a, "b", G_TYPE_DOUBLE, m.b, "axis-angle",
                          G_TYPE_DOUBLE, m.axis_angle, nullptr);
    gst_structure_set(s, "confidence", G_TYPE_DOUBLE, m.confidence, nullptr);
}

}  // namespace

void append_result_fields(GstStructure* s, const FrameResult& r, const FrameInfo& info) {
    gst_structure_set(s, "frame", G_TYPE_UINT64, static_cast<guint64>(info.frame), "method", G_TYPE_STRING,
                      to_string(r.method), "width", G_TYPE_INT, info.width, "height", G_TYPE_INT, info.height,
                      nullptr);

    // Convenience copy of the first marker, for the common one-queen case.
    if (r.markers.empty()) {
        gst_structure_set(s, "state", G_TYPE_STRING, to_string(TrackState::Lost), "id", G_TYPE_INT, 0,
                          "confidence", G_TYPE_DOUBLE, 0.0, nullptr);
    } else {
        const MarkerResult& m = r.markers.front();
        gst_structure_set(s, "state", G_TYPE_STRING, to_string(m.state), "id", G_TYPE_INT, m.id, nullptr);
        if (m.state != TrackState::Lost)
            gst_structure_set(s, "x", G_TYPE_DOUBLE, m.x, "y", G_TYPE_DOUBLE, m.y, "angle", G_TYPE_DOUBLE,
                              m.angle, nullptr);
        gst_structure_set(s, "confidence", G_TYPE_DOUBLE, m.confidence, nullptr);
    }

    GValue markers = G_VALUE_INIT;
    gst_value_array_init(&markers, static_cast<guint>(r.markers.size()));
    for (const MarkerResult& m : r.markers) {
        GstStructure* ms = gst_structure_new_empty("marker");
        set_marker_fields(ms, m);
        GValue v = G_VALUE_INIT;
        g_value_init(&v, GST_TYPE_STRUCTURE);
        g_value_take_boxed(&v, ms);
        gst_value_array_append_and_take_value(&markers, &v);
    }
    gst_structure_take_value(s, "markers", &markers);
}

GstStructure* new_roi_params(const MarkerResult& m) {
    return gst_structure_new("whycomb", "x", G_TYPE_DOUBLE, m.x, "y", G_TYPE_DOUBLE, m.y, "angle",
                             G_TYPE_DOUBLE, m.angle, "id", G_TYPE_INT, m.id, "slot", G_TYPE_INT, m.slot,
                             "confidence", G_TYPE_DOUBLE, m.confidence, "state", G_TYPE_STRING,
                             to_string(m.state), nullptr);
}

bool roi_box(const MarkerResult& m, int width, int height, RoiBox& out) {
    // Half extents of the ellipse along x and y.
    const double c = std::cos(m.axis_angle), s = std::sin(m.axis_angle);
    const double hx = std::sqrt(m.a * m.a * c * c + m.b * m.b * s * s);
    const double hy = std::sqrt(m.a * m.a * s * s + m.b * m.b * c * c);
    if (!std::isfinite(m.x) || !std::isfinite(m.y) || !std::isfinite(hx) || !std::isfinite(hy)) return false;
    // Pixel i covers [i - 0.5, i + 0.5).
    const long x0 = std::max(0L, std::lround(std::floor(m.x - hx + 0.5)));
    const long y0 = std::max(0L, std::lround(std::floor(m.y - hy + 0.5)));
    const long x1 = std::min(static_cast<long>(width) - 1, std::lround(std::floor(m.x + hx + 0.5)));
    const long y1 = std::min(static_cast<long>(height) - 1, std::lround(std::floor(m.y + hy + 0.5)));
    if (x1 < x0 || y1 < y0) return false;
    out.x = static_cast<guint>(x0);
    out.y = static_cast<guint>(y0);
    out.w = static_cast<guint>(x1 - x0 + 1);
    out.h = static_cast<guint>(y1 - y0 + 1);
    return true;
}

}  // namespace whycomb::gstreamer
