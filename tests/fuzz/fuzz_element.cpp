// Fuzz target: the whycomb element under GstHarness, fed what a pipeline can hand it.
//
// Caps of every format the element accepts at any size from 1x1, changed mid-stream; buffers
// that hold a frame, and buffers with too few bytes for one (passed on without a result, as
// GstVideoFilter does); flushes, new segments and
// discontinuities; and any property set to any value its range allows between frames, as an
// application may do while playing. Every push must return OK, every whole frame must carry
// its meta, and nothing may crash, leak, read out of bounds or log a GLib critical. The plugin comes from
// GST_PLUGIN_PATH, as in the element's tests.
#include "fuzz_gst.h"
#include "fuzz_input.h"
#include "fuzz_target.h"

#include <gst/check/gstharness.h>
#include <gst/gst.h>
#include <gst/video/video.h>

#include <cstring>
#include <string>

#include "whycomb-meta.h"

namespace {

using whycomb::fuzz::FuzzInput;

const GstVideoFormat kFormats[] = {GST_VIDEO_FORMAT_GRAY8, GST_VIDEO_FORMAT_GRAY16_LE, GST_VIDEO_FORMAT_NV12,
                                   GST_VIDEO_FORMAT_I420,  GST_VIDEO_FORMAT_BGR,       GST_VIDEO_FORMAT_BGRx,
                                   GST_VIDEO_FORMAT_RGB,   GST_VIDEO_FORMAT_RGBx};
constexpr int kMaxSide = 96;
constexpr int kMaxSteps = 12;

enum Step : std::uint8_t { kPush, kPushShort, kCaps, kFlush, kSegment, kDiscont, kProperty, kSteps };

struct Stream {
    GstHarness* h;
    GstVideoInfo info;
    guint64 n = 0;
};

void set_caps(Stream& s, FuzzInput& in) {
    const GstVideoFormat f = kFormats[in.take<std::uint8_t>() % G_N_ELEMENTS(kFormats)];
    const int w = 1 + in.take<std::uint8_t>() % kMaxSide, h = 1 + in.take<std::uint8_t>() % kMaxSide;
    gst_video_info_set_format(&s.info, f, w, h);
    GST_VIDEO_INFO_FPS_N(&s.info) = 10;
    GST_VIDEO_INFO_FPS_D(&s.info) = 1;
    GstCaps* caps = gst_video_info_to_caps(&s.info);
    gst_harness_set_src_caps(s.h, caps);  // takes the caps
}

// A frame of a pattern from the input (a length byte, then that many bytes), repeated;
// `missing` bytes short of a whole frame.
void push(Stream& s, FuzzInput& in, gsize missing, bool discont) {
    const gsize size = GST_VIDEO_INFO_SIZE(&s.info) - std::min<gsize>(missing, GST_VIDEO_INFO_SIZE(&s.info));
    GstBuffer* b = gst_buffer_new_allocate(nullptr, size, nullptr);
    GstMapInfo map;
    gst_buffer_map(b, &map, GST_MAP_WRITE);
    const std::size_t length = in.take<std::uint8_t>();  // before rest_size(): it moves the input on
    const std::size_t n = std::min(length, in.rest_size());
    const std::uint8_t* bytes = in.rest();
    for (gsize i = 0; i < size; ++i) map.data[i] = n > 0 ? bytes[i % n] : 128;
    gst_buffer_unmap(b, &map);
    for (std::size_t i = 0; i < n; ++i) in.take<std::uint8_t>();
    GST_BUFFER_PTS(b) = s.n * GST_SECOND / 10;
    GST_BUFFER_DURATION(b) = GST_SECOND / 10;
    if (discont) GST_BUFFER_FLAG_SET(b, GST_BUFFER_FLAG_DISCONT);
    ++s.n;
    // A whole frame passes with its result. One too short to map is passed on as it came, with
    // GstVideoFilter's warning "invalid video buffer received" and no result.
    const GstFlowReturn r = gst_harness_push(s.h, b);
    if (r != GST_FLOW_OK) __builtin_trap();
    GstBuffer* out = gst_harness_try_pull(s.h);
    if (out == nullptr) __builtin_trap();
    WhycombResult result;
    if (whycomb_buffer_get_result(out, &result) != (size == GST_VIDEO_INFO_SIZE(&s.info))) __builtin_trap();
    gst_buffer_unref(out);
}

void push_segment(Stream& s, GstFormat format) {
    GstSegment segment;
    gst_segment_init(&segment, format);
    gst_harness_push_event(s.h, gst_event_new_segment(&segment));
}

// Any writable property of the element (but the sidecar's file) to any value in its range.
void set_property(Stream& s, FuzzInput& in) {
    guint n = 0;
    GParamSpec** specs = g_object_class_list_properties(G_OBJECT_GET_CLASS(s.h->element), &n);
    GParamSpec* p = specs[in.take<std::uint8_t>() % n];
    const std::uint32_t v = in.take<std::uint32_t>();
    GValue value = G_VALUE_INIT;
    g_value_init(&value, p->value_type);
    bool ok = (p->flags & G_PARAM_WRITABLE) && !(p->flags & G_PARAM_CONSTRUCT_ONLY) &&
              std::strcmp(p->name, "location") != 0 && std::strcmp(p->name, "name") != 0;
    if (G_IS_PARAM_SPEC_INT(p)) {
        const GParamSpecInt* q = G_PARAM_SPEC_INT(p);
        g_value_set_int(&value, q->minimum + static_cast<int>(v % (std::uint64_t(q->maximum) - q->minimum + 1)));
    } else if (G_IS_PARAM_SPEC_UINT(p)) {
        const GParamSpecUInt* q = G_PARAM_SPEC_UINT(p);
        g_value_set_uint(&value, q->minimum + static_cast<guint>(v % (std::uint64_t(q->maximum) - q->minimum + 1)));
    } else if (G_IS_PARAM_SPEC_DOUBLE(p)) {
        const GParamSpecDouble* q = G_PARAM_SPEC_DOUBLE(p);
        g_value_set_double(&value, q->minimum + (q->maximum - q->minimum) * (v / 4294967295.0));
    } else if (G_IS_PARAM_SPEC_BOOLEAN(p)) {
        g_value_set_boolean(&value, v & 1);
    } else if (G_IS_PARAM_SPEC_ENUM(p)) {
        const GEnumClass* e = G_PARAM_SPEC_ENUM(p)->enum_class;
        g_value_set_enum(&value, e->values[v % e->n_values].value);
    } else {
        ok = false;
    }
    if (ok) g_object_set_property(G_OBJECT(s.h->element), p->name, &value);
    g_value_unset(&value);
    g_free(specs);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    whycomb::fuzz::init_gstreamer_once();
    FuzzInput in(data, size);
    Stream s{gst_harness_new("whycomb"), {}};
    set_caps(s, in);
    for (int k = 0; k < kMaxSteps && in.rest_size() > 0; ++k) {
        switch (in.take<std::uint8_t>() % kSteps) {
            case kPush: push(s, in, 0, false); break;
            case kPushShort: push(s, in, 1 + in.take<std::uint8_t>(), false); break;
            case kCaps: set_caps(s, in); break;
            case kFlush:  // a flushing seek: a new segment follows, as the protocol asks
                gst_harness_push_event(s.h, gst_event_new_flush_start());
                gst_harness_push_event(s.h, gst_event_new_flush_stop(TRUE));
                push_segment(s, GST_FORMAT_TIME);
                break;
            case kSegment:  // TIME, or BYTES as from an appsrc left at its default format
                push_segment(s, in.take<std::uint8_t>() & 1 ? GST_FORMAT_BYTES : GST_FORMAT_TIME);
                break;
            case kDiscont: push(s, in, 0, true); break;
            default: set_property(s, in); break;
        }
    }
    push(s, in, 0, false);  // the stream still works after whatever came before
    gst_harness_teardown(s.h);
    return 0;
}

namespace whycomb::fuzz {

std::vector<std::vector<std::uint8_t>> seed_inputs() {
    // Caps (format, width, height), then steps; a push is followed by its pattern's length and
    // bytes, a short push first by how many bytes are missing, a property by its index and a
    // 32-bit value.
    const std::vector<std::vector<std::uint8_t>> seeds = {
        {0, 63, 47, kPush, 3, 10, 200, 30, kProperty, 0, 0, 0, 0, 0, kPush, 3, 1, 2, 3, kPush, 1, 250},
        {3, 32, 17, kPushShort, 5, 1, 7, kCaps, 2, 0, 0, kPush, 2, 255, 0, kFlush, kPush, 1, 7},
        {1, 95, 95, kProperty, 18, 1, 0, 0, 0, kPush, 1, 128, kSegment, kDiscont, 2, 50, 60},
        {5, 2, 2, kCaps, 4, 40, 1, kPush, 2, 9, 9, kProperty, 16, 3, 0, 0, 0, kPush, 1, 200},
        {6, 80, 60, kProperty, 17, 1, 0, 0, 0, kPush, 4, 0, 255, 255, 0, kCaps, 0, 80, 60, kPush, 2, 0, 255},
    };
    return seeds;
}

}  // namespace whycomb::fuzz
