// The whycomb element under GstHarness: negotiation, results, zero copy, overlay, messages,
// properties, events, the sidecar. The plugin comes from GST_PLUGIN_PATH (set by meson test).
#include <gst/check/gstharness.h>
#include <gst/gst.h>
#include <gst/video/video.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "frames.h"
#include "whycomb-meta.h"
#include "whycomb/tracker.h"

using whycomb_test::blank_frame;
using whycomb_test::caps_for;
using whycomb_test::marker_frame;
using whycomb_test::MarkerSpec;
using whycomb_test::to_buffer;

namespace {

class GstEnvironment : public ::testing::Environment {
public:
    void SetUp() override { gst_init(nullptr, nullptr); }
};
[[maybe_unused]] ::testing::Environment* const kGstEnvironment =
    ::testing::AddGlobalTestEnvironment(new GstEnvironment);

constexpr int kW = 202, kH = 160;  // an odd-ish width: GStreamer pads GRAY8 rows to 204 bytes

// A harness around one whycomb element with its own bus, pushing numbered, timestamped frames.
class Harness {
public:
    explicit Harness(GstVideoFormat format = GST_VIDEO_FORMAT_GRAY8, int width = kW, int height = kH,
                     GstElement* element = nullptr)
        : format_(format) {
        if (element == nullptr) element = gst_element_factory_make("whycomb", nullptr);
        bus_ = gst_bus_new();
        gst_element_set_bus(element, bus_);
        h_ = gst_harness_new_with_element(element, "sink", "src");
        gst_object_unref(element);
        gst_harness_set_src_caps_str(h_, caps_for(format, width, height).c_str());
    }
    ~Harness() {
        gst_harness_teardown(h_);
        gst_object_unref(bus_);
    }
    Harness(const Harness&) = delete;
    Harness& operator=(const Harness&) = delete;

    GstElement* element() const { return h_->element; }
    GstHarness* raw() const { return h_; }
    GstBus* bus() const { return bus_; }
    void set_format(GstVideoFormat f, int width, int height) {
        format_ = f;
        gst_harness_set_src_caps_str(h_, caps_for(f, width, height).c_str());
    }

    GstBuffer* make(const whycomb::Image8& image) {
        GstBuffer* b = to_buffer(image, format_);
        GST_BUFFER_PTS(b) = n_ * GST_SECOND / 10;
        GST_BUFFER_DURATION(b) = GST_SECOND / 10;
        ++n_;
        return b;
    }
    // Pushes the frame and returns the output buffer (owned by the caller).
    GstBuffer* push_pull(GstBuffer* b) {
        EXPECT_EQ(gst_harness_push(h_, b), GST_FLOW_OK);
        return gst_harness_pull(h_);
    }
    WhycombResult process(const whycomb::Image8& image) {
        GstBuffer* out = push_pull(make(image));
        WhycombResult r;
        EXPECT_TRUE(whycomb_buffer_get_result(out, &r));
        gst_buffer_unref(out);
        return r;
    }

private:
    GstHarness* h_ = nullptr;
    GstBus* bus_ = nullptr;
    GstVideoFormat format_;
    guint64 n_ = 0;
};

// Pops messages of `type` from the bus; returns the first whose text or structure contains `needle`.
GstMessage* find_message(GstBus* bus, GstMessageType type, const std::string& needle) {
    while (GstMessage* m = gst_bus_pop_filtered(bus, type)) {
        std::string text;
        if (type == GST_MESSAGE_WARNING || type == GST_MESSAGE_ERROR) {
            GError* err = nullptr;
            gchar* debug = nullptr;
            if (type == GST_MESSAGE_WARNING)
                gst_message_parse_warning(m, &err, &debug);
            else
                gst_message_parse_error(m, &err, &debug);
            text = std::string(err->message) + " | " + (debug != nullptr ? debug : "");
            g_error_free(err);
            g_free(debug);
        } else if (const GstStructure* s = gst_message_get_structure(m)) {
            gchar* str = gst_structure_to_string(s);
            text = str;
            g_free(str);
        }
        if (text.find(needle) != std::string::npos) return m;
        gst_message_unref(m);
    }
    return nullptr;
}

std::vector<guint8> bytes_of(GstBuffer* b) {
    GstMapInfo map;
    gst_buffer_map(b, &map, GST_MAP_READ);
    std::vector<guint8> v(map.data, map.data + map.size);
    gst_buffer_unmap(b, &map);
    return v;
}

const GstVideoFormat kFormats[] = {GST_VIDEO_FORMAT_GRAY8, GST_VIDEO_FORMAT_GRAY16_LE, GST_VIDEO_FORMAT_NV12,
                                   GST_VIDEO_FORMAT_I420,  GST_VIDEO_FORMAT_BGR,       GST_VIDEO_FORMAT_BGRx,
                                   GST_VIDEO_FORMAT_RGB,   GST_VIDEO_FORMAT_RGBx};

std::string format_name(const ::testing::TestParamInfo<GstVideoFormat>& info) {
    std::string s = gst_video_format_to_string(info.param);
    for (char& c : s)
        if (c == '_') c = 'x';
    return s;
}

std::string temp_path(const char* name) {
    return std::string(g_get_tmp_dir()) + "/whycomb-test-" + std::to_string(getpid()) + "-" + name;
}

std::vector<std::string> read_lines(const std::string& path) {
    std::ifstream f(path);
    std::vector<std::string> lines;
    for (std::string line; std::getline(f, line);) lines.push_back(line);
    return lines;
}

// gst_harness_set_src_caps() asserts that the caps are accepted; these are meant to be refused.
void push_caps_unchecked(GstHarness* h, const char* caps) {
    gst_harness_push_event(h, gst_event_new_stream_start("whycomb-test"));
    GstCaps* c = gst_caps_from_string(caps);
    gst_harness_push_event(h, gst_event_new_caps(c));
    gst_caps_unref(c);
    GstSegment segment;
    gst_segment_init(&segment, GST_FORMAT_TIME);
    gst_harness_push_event(h, gst_event_new_segment(&segment));
}

}  // namespace

// ---- negotiation and results ------------------------------------------------------------------

class EachFormat : public ::testing::TestWithParam<GstVideoFormat> {};

TEST_P(EachFormat, NegotiatesTheSameCapsAndFindsTheMarkerWithinAThirdOfAPixel) {
    Harness h(GetParam());
    MarkerSpec m;
    GstBuffer* out = h.push_pull(h.make(marker_frame(kW, kH, m)));

    GstCaps* caps = gst_pad_get_current_caps(h.raw()->sinkpad);
    ASSERT_NE(caps, nullptr);
    GstVideoInfo info;
    ASSERT_TRUE(gst_video_info_from_caps(&info, caps));
    EXPECT_EQ(GST_VIDEO_INFO_FORMAT(&info), GetParam());
    EXPECT_EQ(GST_VIDEO_INFO_WIDTH(&info), kW);
    gst_caps_unref(caps);

    WhycombResult r;
    ASSERT_TRUE(whycomb_buffer_get_result(out, &r));
    ASSERT_EQ(r.n_markers, 1u);
    EXPECT_EQ(r.markers[0].state, WHYCOMB_STATE_DETECTED);
    EXPECT_NEAR(r.markers[0].x, m.x, 0.3);
    EXPECT_NEAR(r.markers[0].y, m.y, 0.3);
    EXPECT_EQ(r.markers[0].id, m.id);
    gst_buffer_unref(out);
}

INSTANTIATE_TEST_SUITE_P(Formats, EachFormat, ::testing::ValuesIn(kFormats), format_name);

TEST(Result, MetaHoldsTheFrameResultWithAllFields) {
    Harness h;
    MarkerSpec m;
    GstBuffer* out = h.push_pull(h.make(marker_frame(kW, kH, m)));

    const GstStructure* s = whycomb_buffer_get_structure(out);
    ASSERT_NE(s, nullptr);
    EXPECT_TRUE(gst_structure_has_name(s, WHYCOMB_META_NAME));
    guint64 frame = 99;
    EXPECT_TRUE(gst_structure_get_uint64(s, "frame", &frame));
    EXPECT_EQ(frame, 0u);
    EXPECT_STREQ(gst_structure_get_string(s, "method"), "whycomb");
    EXPECT_STREQ(gst_structure_get_string(s, "state"), "detected");
    double x = 0, y = 0, angle = 0, confidence = 0;
    int id = 0, width = 0;
    EXPECT_TRUE(gst_structure_get_double(s, "x", &x));
    EXPECT_TRUE(gst_structure_get_double(s, "y", &y));
    EXPECT_TRUE(gst_structure_get_double(s, "angle", &angle));
    EXPECT_TRUE(gst_structure_get_double(s, "confidence", &confidence));
    EXPECT_TRUE(gst_structure_get_int(s, "id", &id));
    EXPECT_TRUE(gst_structure_get_int(s, "width", &width));
    EXPECT_NEAR(x, m.x, 0.3);
    EXPECT_NEAR(y, m.y, 0.3);
    EXPECT_NEAR(std::remainder(angle - m.angle, 2 * M_PI), 0, 0.05);
    EXPECT_GT(confidence, 0.5);
    EXPECT_EQ(id, 1);
    EXPECT_EQ(width, kW);

    const GValue* markers = gst_structure_get_value(s, "markers");
    ASSERT_TRUE(markers != nullptr && GST_VALUE_HOLDS_ARRAY(markers));
    ASSERT_EQ(gst_value_array_get_size(markers), 1u);
    const GstStructure* ms = gst_value_get_structure(gst_value_array_get_value(markers, 0));
    EXPECT_TRUE(gst_structure_has_name(ms, "marker"));
    for (const char* f : {"slot", "id", "state", "x", "y", "angle", "a", "b", "axis-angle", "confidence"})
        EXPECT_TRUE(gst_structure_has_field(ms, f)) << f;

    WhycombResult r;
    ASSERT_TRUE(whycomb_buffer_get_result(out, &r));
    EXPECT_EQ(r.frame, 0u);
    EXPECT_STREQ(r.method, "whycomb");
    EXPECT_EQ(r.width, kW);
    EXPECT_EQ(r.height, kH);
    EXPECT_NEAR(r.markers[0].a, m.radius, 0.5);
    EXPECT_NEAR(r.markers[0].b, m.radius, 0.5);
    EXPECT_EQ(r.markers[0].slot, 0);

    // One ROI meta, the ellipse's bounding box, with the sub-pixel values in its params.
    GstVideoRegionOfInterestMeta* roi = gst_buffer_get_video_region_of_interest_meta_id(out, 0);
    ASSERT_NE(roi, nullptr);
    EXPECT_STREQ(g_quark_to_string(roi->roi_type), WHYCOMB_ROI_TYPE);
    EXPECT_NEAR(roi->x, m.x - m.radius, 1.5);
    EXPECT_NEAR(roi->y, m.y - m.radius, 1.5);
    EXPECT_NEAR(roi->w, 2 * m.radius + 1, 2);
    GstStructure* params = gst_video_region_of_interest_meta_get_param(roi, WHYCOMB_ROI_PARAMS_NAME);
    ASSERT_NE(params, nullptr);
    double px = 0;
    EXPECT_TRUE(gst_structure_get_double(params, "x", &px));
    EXPECT_DOUBLE_EQ(px, r.markers[0].x);
    EXPECT_STREQ(gst_structure_get_string(params, "state"), "detected");
    gst_buffer_unref(out);
}

TEST(Result, EveryFrameCarriesTheMetaAndFramesCountUp) {
    Harness h;
    const auto img = marker_frame(kW, kH, MarkerSpec{});
    EXPECT_EQ(h.process(blank_frame(kW, kH)).n_markers, 0u);  // nothing followed yet
    for (guint64 i = 1; i < 5; ++i) {
        const WhycombResult r = h.process(img);
        EXPECT_EQ(r.frame, i);
        EXPECT_EQ(r.n_markers, 1u);
    }
    const WhycombResult lost = h.process(blank_frame(kW, kH));
    ASSERT_EQ(lost.n_markers, 1u);
    EXPECT_EQ(lost.markers[0].state, WHYCOMB_STATE_LOST);
    EXPECT_TRUE(std::isnan(lost.markers[0].x));
}

// ---- zero copy and overlay --------------------------------------------------------------------

TEST(Passthrough, SharedBufferGetsMetaWithoutAPixelCopy) {
    Harness h;
    GstBuffer* in = h.make(marker_frame(kW, kH, MarkerSpec{}));
    GstMapInfo in_map;
    gst_buffer_map(in, &in_map, GST_MAP_READ);
    const guint8* in_data = in_map.data;
    gst_buffer_unmap(in, &in_map);
    GstMemory* in_mem = gst_buffer_peek_memory(in, 0);

    gst_buffer_ref(in);  // a second holder, as after a tee: the element sees a shared buffer
    GstBuffer* out = h.push_pull(in);
    EXPECT_NE(out, in);                                 // a new buffer for the metas...
    EXPECT_EQ(gst_buffer_peek_memory(out, 0), in_mem);  // ...sharing the same memory
    GstMapInfo out_map;
    gst_buffer_map(out, &out_map, GST_MAP_READ);
    EXPECT_EQ(out_map.data, in_data);
    gst_buffer_unmap(out, &out_map);
    EXPECT_NE(whycomb_buffer_get_structure(out), nullptr);
    EXPECT_EQ(whycomb_buffer_get_structure(in), nullptr);  // the other holder's buffer is untouched
    gst_buffer_unref(out);
    gst_buffer_unref(in);
}

TEST(Passthrough, WritableBufferIsPassedOnItself) {
    Harness h;
    GstBuffer* in = h.make(marker_frame(kW, kH, MarkerSpec{}));
    GstMemory* in_mem = gst_buffer_peek_memory(in, 0);
    GstBuffer* out = h.push_pull(in);
    EXPECT_EQ(out, in);
    EXPECT_EQ(gst_buffer_peek_memory(out, 0), in_mem);
    EXPECT_NE(whycomb_buffer_get_structure(out), nullptr);
    gst_buffer_unref(out);
}

class OverlayEachFormat : public ::testing::TestWithParam<GstVideoFormat> {};

TEST_P(OverlayEachFormat, ChangesPixelsOnlyWhenOnAndCanBeToggledWhilePlaying) {
    Harness h(GetParam());
    const auto img = marker_frame(kW, kH, MarkerSpec{});

    auto run = [&](bool overlay) {
        g_object_set(h.element(), "overlay", overlay, nullptr);
        GstBuffer* in = h.make(img);
        const std::vector<guint8> before = bytes_of(in);
        GstBuffer* out = h.push_pull(in);
        const std::vector<guint8> after = bytes_of(out);
        WhycombResult r;
        EXPECT_TRUE(whycomb_buffer_get_result(out, &r));
        EXPECT_EQ(r.n_markers, 1u);
        gst_buffer_unref(out);
        EXPECT_EQ(before.size(), after.size());
        std::size_t changed = 0;
        for (std::size_t i = 0; i < before.size() && i < after.size(); ++i) changed += before[i] != after[i];
        return changed;
    };
    EXPECT_EQ(run(false), 0u);
    EXPECT_GT(run(true), 200u);  // ellipse, cross, tick and text
    EXPECT_EQ(run(false), 0u);
    EXPECT_GT(run(true), 200u);
}

// Frames at the edges of what caps allow: 1x1, one row, one column, odd sizes whose chroma
// planes round up, with noise in them; and a marker cut by each border, tracked as it leaves,
// with the overlay drawing its ellipse, trail and label across the border. Each frame passes
// with its meta.
class EdgeCasesEachFormat : public ::testing::TestWithParam<GstVideoFormat> {};

TEST_P(EdgeCasesEachFormat, TinyAndOddSizedFramesPassWithTheirMeta) {
    const int sizes[][2] = {{1, 1}, {2, 3}, {3, 2}, {1, 40}, {40, 1}, {7, 5}, {33, 17}, {61, 45}};
    std::mt19937 rng(3);
    for (const auto& size : sizes)
        for (bool overlay : {false, true}) {
            Harness h(GetParam(), size[0], size[1]);
            g_object_set(h.element(), "overlay", overlay, nullptr);
            for (int k = 0; k < 3; ++k) {
                whycomb::Image8 img(size[0], size[1]);
                for (auto& v : img.pixels) v = static_cast<std::uint8_t>(rng());
                GstBuffer* out = h.push_pull(h.make(img));
                ASSERT_NE(out, nullptr) << size[0] << "x" << size[1];
                WhycombResult r;
                EXPECT_TRUE(whycomb_buffer_get_result(out, &r)) << size[0] << "x" << size[1];
                gst_buffer_unref(out);
            }
        }
}

TEST_P(EdgeCasesEachFormat, AMarkerLeavingThroughEachBorderIsDrawnAcrossIt) {
    const double start[][2] = {{30, 80}, {kW - 31.0, 80}, {100, 30}, {100, kH - 31.0}};  // paper inside
    const double step[][2] = {{-4, 0}, {4, 0}, {0, -4}, {0, 4}};
    for (int side = 0; side < 4; ++side) {
        Harness h(GetParam());
        g_object_set(h.element(), "overlay", TRUE, "overlay-trail", 30u, nullptr);
        int detected = 0;
        for (int k = 0; k < 14; ++k) {
            MarkerSpec m;
            m.x = start[side][0] + k * step[side][0];
            m.y = start[side][1] + k * step[side][1];
            GstBuffer* out = h.push_pull(h.make(marker_frame(kW, kH, m)));
            ASSERT_NE(out, nullptr);
            WhycombResult r;
            ASSERT_TRUE(whycomb_buffer_get_result(out, &r));
            detected += r.n_markers > 0 && r.markers[0].state == WHYCOMB_STATE_DETECTED;
            gst_buffer_unref(out);
        }
        EXPECT_GE(detected, 1) << "side " << side;  // whole in the first frame
    }
}

INSTANTIATE_TEST_SUITE_P(Formats, EdgeCasesEachFormat, ::testing::ValuesIn(kFormats), format_name);

TEST(Overlay, DrawsColourIntoTheChromaOfYuvFrames) {
    Harness h(GST_VIDEO_FORMAT_I420);
    g_object_set(h.element(), "overlay", TRUE, nullptr);
    GstBuffer* out = h.push_pull(h.make(marker_frame(kW, kH, MarkerSpec{})));
    GstVideoInfo info;
    gst_video_info_set_format(&info, GST_VIDEO_FORMAT_I420, kW, kH);
    GstVideoFrame f;
    ASSERT_TRUE(gst_video_frame_map(&f, &info, out, GST_MAP_READ));
    const auto* u = static_cast<const guint8*>(GST_VIDEO_FRAME_PLANE_DATA(&f, 1));
    int coloured = 0;
    for (int y = 0; y < GST_VIDEO_FRAME_COMP_HEIGHT(&f, 1); ++y)
        for (int x = 0; x < GST_VIDEO_FRAME_COMP_WIDTH(&f, 1); ++x)
            coloured += u[y * GST_VIDEO_FRAME_PLANE_STRIDE(&f, 1) + x] != 128;
    gst_video_frame_unmap(&f);
    EXPECT_GT(coloured, 50);
    gst_buffer_unref(out);
}

INSTANTIATE_TEST_SUITE_P(Formats, OverlayEachFormat, ::testing::ValuesIn(kFormats), format_name);

TEST(Overlay, DrawsOnA12MegapixelFrame) {
    constexpr int w = 4000, h = 3000;
    Harness harness(GST_VIDEO_FORMAT_GRAY8, w, h);
    g_object_set(harness.element(), "overlay", TRUE, nullptr);
    MarkerSpec m;
    m.x = 2000.4;
    m.y = 1500.7;
    m.radius = 60;
    const auto img = marker_frame(w, h, m);
    GstBuffer* out = harness.push_pull(harness.make(img));
    WhycombResult r;
    ASSERT_TRUE(whycomb_buffer_get_result(out, &r));
    ASSERT_EQ(r.n_markers, 1u);
    EXPECT_NEAR(r.markers[0].x, m.x, 0.3);
    // Strokes scale with the resolution: the status text alone changes thousands of pixels.
    const std::vector<guint8> after = bytes_of(out);
    std::size_t changed = 0;
    for (std::size_t i = 0; i < after.size(); ++i) changed += after[i] != img.pixels[i];
    EXPECT_GT(changed, 10000u);
    gst_buffer_unref(out);
}

// ---- messages ---------------------------------------------------------------------------------

TEST(Messages, PostsAWhycombElementMessagePerFrameWhenAsked) {
    Harness h;
    h.process(marker_frame(kW, kH, MarkerSpec{}));
    EXPECT_EQ(find_message(h.bus(), GST_MESSAGE_ELEMENT, "whycomb"), nullptr);  // off by default

    g_object_set(h.element(), "post-messages", TRUE, nullptr);
    h.process(marker_frame(kW, kH, MarkerSpec{}));
    GstMessage* msg = find_message(h.bus(), GST_MESSAGE_ELEMENT, "whycomb");
    ASSERT_NE(msg, nullptr);
    EXPECT_EQ(GST_MESSAGE_SRC(msg), GST_OBJECT(h.element()));
    const GstStructure* s = gst_message_get_structure(msg);
    EXPECT_TRUE(gst_structure_has_name(s, WHYCOMB_MESSAGE_NAME));
    guint64 timestamp = 0, stream_time = 0, running_time = 0, duration = 0;
    EXPECT_TRUE(gst_structure_get_uint64(s, "timestamp", &timestamp));
    EXPECT_TRUE(gst_structure_get_uint64(s, "stream-time", &stream_time));
    EXPECT_TRUE(gst_structure_get_uint64(s, "running-time", &running_time));
    EXPECT_TRUE(gst_structure_get_uint64(s, "duration", &duration));
    EXPECT_EQ(timestamp, GST_SECOND / 10);  // the second frame
    EXPECT_EQ(stream_time, GST_SECOND / 10);
    EXPECT_EQ(running_time, GST_SECOND / 10);
    EXPECT_EQ(duration, GST_SECOND / 10);
    WhycombResult r;
    ASSERT_TRUE(whycomb_structure_get_result(s, &r));
    EXPECT_EQ(r.frame, 1u);
    ASSERT_EQ(r.n_markers, 1u);
    EXPECT_EQ(r.markers[0].state, WHYCOMB_STATE_DETECTED);
    EXPECT_NEAR(r.markers[0].x, MarkerSpec{}.x, 0.3);
    EXPECT_STREQ(gst_structure_get_string(s, "state"), "detected");
    gst_message_unref(msg);
}

// An appsrc left at its default format sends a BYTES segment before raw frames. The frames are
// tracked as in a TIME segment, with no GStreamer critical; a message has no stream or running
// time then (GST_CLOCK_TIME_NONE), only the timestamp.
TEST(Messages, ABytesSegmentGivesNoCriticalsAndNoSegmentTimes) {
    static int criticals = 0;
    criticals = 0;
    const guint handler = g_log_set_handler(
        "GStreamer", static_cast<GLogLevelFlags>(G_LOG_LEVEL_CRITICAL | G_LOG_LEVEL_WARNING),
        [](const gchar*, GLogLevelFlags, const gchar* message, gpointer) {
            ++criticals;
            std::fprintf(stderr, "%s\n", message);
        },
        nullptr);
    Harness h;
    GstSegment bytes;
    gst_segment_init(&bytes, GST_FORMAT_BYTES);
    ASSERT_TRUE(gst_harness_push_event(h.raw(), gst_event_new_segment(&bytes)));
    g_object_set(h.element(), "post-messages", TRUE, nullptr);
    const WhycombResult r = h.process(marker_frame(kW, kH, MarkerSpec{}));
    ASSERT_EQ(r.n_markers, 1u);
    EXPECT_EQ(r.markers[0].state, WHYCOMB_STATE_DETECTED);
    GstMessage* msg = find_message(h.bus(), GST_MESSAGE_ELEMENT, "whycomb");
    ASSERT_NE(msg, nullptr);
    guint64 stream_time = 0, running_time = 0;
    EXPECT_TRUE(gst_structure_get_uint64(gst_message_get_structure(msg), "stream-time", &stream_time));
    EXPECT_TRUE(gst_structure_get_uint64(gst_message_get_structure(msg), "running-time", &running_time));
    EXPECT_EQ(stream_time, GST_CLOCK_TIME_NONE);
    EXPECT_EQ(running_time, GST_CLOCK_TIME_NONE);
    gst_message_unref(msg);
    g_log_remove_handler("GStreamer", handler);
    EXPECT_EQ(criticals, 0);
}

// ---- properties -------------------------------------------------------------------------------

TEST(Properties, DefaultsAreTheLibraryDefaults) {
    GstElement* e = gst_element_factory_make("whycomb", nullptr);
    ASSERT_NE(e, nullptr);
    const whycomb::TrackerParams d;
    gint method, family, bits, target, max_markers, lost_after, attempts, threads, bands;
    gdouble min_radius, inner_min, inner_max, window, min_corr;
    gboolean overlay, post;
    gchar* location;
    g_object_get(e, "method", &method, "family", &family, "bits", &bits, "target-id", &target, "max-markers",
                 &max_markers, "lost-after", &lost_after, "threshold-attempts", &attempts, "threads", &threads,
                 "search-bands", &bands, "min-radius",
                 &min_radius, "inner-range-min", &inner_min, "inner-range-max", &inner_max, "search-window",
                 &window, "min-correlation", &min_corr, "overlay", &overlay, "post-messages", &post,
                 "location", &location, nullptr);
    EXPECT_EQ(method, static_cast<int>(d.method));
    EXPECT_EQ(family, static_cast<int>(d.detector.family));
    EXPECT_EQ(bits, d.detector.bits);
    EXPECT_EQ(target, d.target_id);
    EXPECT_EQ(max_markers, d.max_markers);
    EXPECT_EQ(lost_after, d.lost_after);
    EXPECT_EQ(attempts, d.detector.threshold_attempts);
    EXPECT_EQ(threads, d.detector.threads);
    EXPECT_EQ(bands, d.search_bands);
    EXPECT_DOUBLE_EQ(min_radius, d.detector.min_radius);
    EXPECT_DOUBLE_EQ(inner_min, d.detector.inner_d_min);
    EXPECT_DOUBLE_EQ(inner_max, d.detector.inner_d_max);
    EXPECT_DOUBLE_EQ(window, d.search_window);
    EXPECT_DOUBLE_EQ(min_corr, d.min_correlation);
    EXPECT_FALSE(overlay);
    EXPECT_FALSE(post);
    EXPECT_EQ(location, nullptr);
    gboolean qos = TRUE;
    g_object_get(e, "qos", &qos, nullptr);
    EXPECT_FALSE(qos);  // every frame is analysed
    gst_object_unref(e);
}

TEST(Properties, EnumsAreRegisteredTypesWithNicks) {
    GstElement* e = gst_parse_launch("whycomb name=w method=whycode family=whycon", nullptr);
    ASSERT_NE(e, nullptr);
    gint method = -1, family = -1;
    g_object_get(e, "method", &method, "family", &family, nullptr);
    EXPECT_EQ(method, static_cast<int>(whycomb::Method::WhyCode));
    EXPECT_EQ(family, static_cast<int>(whycomb::MarkerFamily::WhyCon));
    GParamSpec* ps = g_object_class_find_property(G_OBJECT_GET_CLASS(e), "method");
    EXPECT_STREQ(g_type_name(ps->value_type), "GstWhycombMethod");
    ps = g_object_class_find_property(G_OBJECT_GET_CLASS(e), "family");
    EXPECT_STREQ(g_type_name(ps->value_type), "GstWhycombFamily");
    gst_object_unref(e);
}

namespace {
int g_refused = 0;
void count_warning(const gchar*, GLogLevelFlags, const gchar*, gpointer) {
    ++g_refused;
}
}  // namespace

TEST(Properties, OutOfRangeValuesAreRefused) {
    GstElement* e = gst_element_factory_make("whycomb", nullptr);
    const guint handler = g_log_set_handler("GLib-GObject", G_LOG_LEVEL_WARNING, count_warning, nullptr);
    g_refused = 0;
    g_object_set(e, "bits", 9, nullptr);
    g_object_set(e, "min-correlation", 1.5, nullptr);
    g_object_set(e, "max-markers", 0, nullptr);
    g_object_set(e, "search-window", 0.1, nullptr);
    g_object_set(e, "inner-range-max", 2.0, nullptr);
    g_object_set(e, "threshold-attempts", 0, nullptr);
    g_object_set(e, "threads", 65, nullptr);
    g_object_set(e, "search-bands", 0, nullptr);
    g_object_set(e, "search-bands", whycomb::kMaxSearchBands + 1, nullptr);
    g_log_remove_handler("GLib-GObject", handler);
    EXPECT_EQ(g_refused, 9);
    const whycomb::TrackerParams d;
    gint bits, max_markers, attempts;
    gdouble min_corr, window, inner_max;
    g_object_get(e, "bits", &bits, "min-correlation", &min_corr, "max-markers", &max_markers, "search-window",
                 &window, "inner-range-max", &inner_max, "threshold-attempts", &attempts, nullptr);
    gint threads = -1;
    g_object_get(e, "threads", &threads, nullptr);
    EXPECT_EQ(threads, d.detector.threads);
    gint bands = -1;
    g_object_get(e, "search-bands", &bands, nullptr);
    EXPECT_EQ(bands, d.search_bands);
    EXPECT_EQ(bits, d.detector.bits);
    EXPECT_DOUBLE_EQ(min_corr, d.min_correlation);
    EXPECT_EQ(max_markers, d.max_markers);
    EXPECT_DOUBLE_EQ(window, d.search_window);
    EXPECT_DOUBLE_EQ(inner_max, d.detector.inner_d_max);
    EXPECT_EQ(attempts, d.detector.threshold_attempts);
    gst_object_unref(e);
}

TEST(Properties, TrackingPropertiesAreMutableWhilePlaying) {
    GstElement* e = gst_element_factory_make("whycomb", nullptr);
    for (const char* name :
         {"method", "family", "bits", "target-id", "max-markers", "min-radius", "inner-range-min",
          "inner-range-max", "search-window", "lost-after", "min-correlation", "threshold-attempts", "threads",
          "search-bands", "min-appearance", "min-rim", "min-print-span", "overlay", "overlay-trail", "post-messages"}) {
        GParamSpec* ps = g_object_class_find_property(G_OBJECT_GET_CLASS(e), name);
        ASSERT_NE(ps, nullptr) << name;
        EXPECT_TRUE(ps->flags & GST_PARAM_MUTABLE_PLAYING) << name;
        EXPECT_NE(g_param_spec_get_blurb(ps), nullptr);
    }
    GParamSpec* loc = g_object_class_find_property(G_OBJECT_GET_CLASS(e), "location");
    EXPECT_TRUE(loc->flags & GST_PARAM_MUTABLE_READY);
    gst_object_unref(e);
}

TEST(Properties, AnInvalidCombinationWhilePlayingWarnsAndKeepsTheOldParameters) {
    Harness h;
    const auto img = marker_frame(kW, kH, MarkerSpec{});
    EXPECT_EQ(h.process(img).n_markers, 1u);
    g_object_set(h.element(), "inner-range-min", 0.5, "inner-range-max", 0.3, nullptr);
    const WhycombResult r = h.process(img);
    ASSERT_EQ(r.n_markers, 1u);
    EXPECT_EQ(r.markers[0].state, WHYCOMB_STATE_DETECTED);  // still tracking with the old range
    GstMessage* w = find_message(h.bus(), GST_MESSAGE_WARNING, "inner range");
    ASSERT_NE(w, nullptr);
    gst_message_unref(w);
    // A valid change is applied at the next frame: a minimum radius above the marker's rejects it.
    g_object_set(h.element(), "inner-range-min", 0.0, "inner-range-max", 0.0, "min-radius", 40.0, nullptr);
    const WhycombResult r2 = h.process(img);
    ASSERT_EQ(r2.n_markers, 1u);
    EXPECT_NE(r2.markers[0].state, WHYCOMB_STATE_DETECTED);
}

TEST(Properties, MethodChangeWhilePlayingTakesEffect) {
    Harness h;
    const auto img = marker_frame(kW, kH, MarkerSpec{});
    EXPECT_STREQ(h.process(img).method, "whycomb");
    g_object_set(h.element(), "method", static_cast<int>(whycomb::Method::WhyCode), nullptr);
    const WhycombResult r = h.process(img);
    EXPECT_STREQ(r.method, "whycode");
    ASSERT_EQ(r.n_markers, 1u);
    EXPECT_EQ(r.markers[0].state, WHYCOMB_STATE_DETECTED);
}

// ---- events -----------------------------------------------------------------------------------

// After a reset the tracker follows nothing, so a blank frame has no marker entry at all; without
// one, the followed marker is reported lost.
TEST(Events, FlushResetsTheTracker) {
    Harness h;
    EXPECT_EQ(h.process(marker_frame(kW, kH, MarkerSpec{})).n_markers, 1u);
    EXPECT_EQ(h.process(blank_frame(kW, kH)).n_markers, 1u);
    ASSERT_TRUE(gst_harness_push_event(h.raw(), gst_event_new_flush_start()));
    ASSERT_TRUE(gst_harness_push_event(h.raw(), gst_event_new_flush_stop(TRUE)));
    GstSegment segment;
    gst_segment_init(&segment, GST_FORMAT_TIME);
    ASSERT_TRUE(gst_harness_push_event(h.raw(), gst_event_new_segment(&segment)));
    const WhycombResult r = h.process(blank_frame(kW, kH));
    EXPECT_EQ(r.n_markers, 0u);
    EXPECT_EQ(r.frame, 2u);  // the element's frame count runs on
}

TEST(Events, NewSegmentResetsTheTracker) {
    Harness h;
    EXPECT_EQ(h.process(marker_frame(kW, kH, MarkerSpec{})).n_markers, 1u);
    GstSegment segment;
    gst_segment_init(&segment, GST_FORMAT_TIME);
    segment.base = 10 * GST_SECOND;
    ASSERT_TRUE(gst_harness_push_event(h.raw(), gst_event_new_segment(&segment)));
    EXPECT_EQ(h.process(blank_frame(kW, kH)).n_markers, 0u);
}

TEST(Events, DiscontinuityResetsTheTracker) {
    Harness h;
    EXPECT_EQ(h.process(marker_frame(kW, kH, MarkerSpec{})).n_markers, 1u);
    EXPECT_EQ(h.process(blank_frame(kW, kH)).n_markers, 1u);
    GstBuffer* b = h.make(blank_frame(kW, kH));
    GST_BUFFER_FLAG_SET(b, GST_BUFFER_FLAG_DISCONT);
    GstBuffer* out = h.push_pull(b);
    WhycombResult r;
    ASSERT_TRUE(whycomb_buffer_get_result(out, &r));
    EXPECT_EQ(r.n_markers, 0u);
    gst_buffer_unref(out);
}

TEST(Events, ResolutionChangeMidStreamReinitialisesTheTracker) {
    Harness h;
    EXPECT_EQ(h.process(marker_frame(kW, kH, MarkerSpec{})).n_markers, 1u);
    g_object_set(h.element(), "overlay", TRUE, nullptr);
    h.set_format(GST_VIDEO_FORMAT_NV12, 320, 240);
    EXPECT_EQ(h.process(blank_frame(320, 240)).n_markers, 0u);  // forgotten
    MarkerSpec m;
    m.x = 250.2;
    m.y = 170.9;
    const WhycombResult r = h.process(marker_frame(320, 240, m));
    EXPECT_EQ(r.width, 320);
    EXPECT_EQ(r.height, 240);
    ASSERT_EQ(r.n_markers, 1u);
    EXPECT_EQ(r.markers[0].state, WHYCOMB_STATE_DETECTED);
    EXPECT_NEAR(r.markers[0].x, m.x, 0.3);
    EXPECT_NEAR(r.markers[0].y, m.y, 0.3);
}

TEST(Negotiation, UnsupportedCapsAreNotNegotiatedAndTheWarningSaysWhy) {
    GstElement* e = gst_element_factory_make("whycomb", nullptr);
    GstBus* bus = gst_bus_new();
    gst_element_set_bus(e, bus);
    GstHarness* h = gst_harness_new_with_element(e, "sink", "src");
    gst_object_unref(e);
    push_caps_unchecked(h, "video/x-raw,format=YUY2,width=64,height=48,framerate=10/1");
    GstBuffer* b = gst_buffer_new_allocate(nullptr, 64 * 48 * 2, nullptr);
    EXPECT_EQ(gst_harness_push(h, b), GST_FLOW_NOT_NEGOTIATED);
    GstMessage* w = find_message(bus, GST_MESSAGE_WARNING, "format YUY2");
    ASSERT_NE(w, nullptr);
    GError* err = nullptr;
    gst_message_parse_warning(w, &err, nullptr);
    EXPECT_NE(std::string(err->message).find("GRAY8"), std::string::npos);
    EXPECT_NE(std::string(err->message).find("videoconvert"), std::string::npos);
    g_error_free(err);
    gst_message_unref(w);
    gst_harness_teardown(h);
    gst_object_unref(bus);
}

TEST(Negotiation, BayerFromACameraIsRefusedWithAHint) {
    GstElement* e = gst_element_factory_make("whycomb", nullptr);
    GstBus* bus = gst_bus_new();
    gst_element_set_bus(e, bus);
    GstHarness* h = gst_harness_new_with_element(e, "sink", "src");
    gst_object_unref(e);
    push_caps_unchecked(h, "video/x-bayer,format=bggr,width=64,height=48,framerate=10/1");
    EXPECT_EQ(gst_harness_push(h, gst_buffer_new_allocate(nullptr, 64 * 48, nullptr)),
              GST_FLOW_NOT_NEGOTIATED);
    GstMessage* w = find_message(bus, GST_MESSAGE_WARNING, "video/x-bayer");
    EXPECT_NE(w, nullptr);
    if (w != nullptr) gst_message_unref(w);
    gst_harness_teardown(h);
    gst_object_unref(bus);
}

// ---- sidecar ----------------------------------------------------------------------------------

TEST(Sidecar, WritesAHeaderAndOneRowPerFrameFlushedAsFramesPass) {
    const std::string path = temp_path("sidecar.csv");
    GstElement* e = gst_element_factory_make("whycomb", nullptr);
    g_object_set(e, "location", path.c_str(), nullptr);
    {
        Harness h(GST_VIDEO_FORMAT_GRAY8, kW, kH, e);
        h.process(blank_frame(kW, kH));
        h.process(marker_frame(kW, kH, MarkerSpec{}));
        // Rows are on disk before EOS (an interrupted pipeline keeps them).
        EXPECT_EQ(read_lines(path).size(), 3u);
        h.process(blank_frame(kW, kH));
        gst_harness_push_event(h.raw(), gst_event_new_eos());
    }
    const std::vector<std::string> lines = read_lines(path);
    ASSERT_EQ(lines.size(), 4u);
    EXPECT_EQ(lines[0], "frame,pts,id,state,x,y,angle,radius,confidence");
    EXPECT_EQ(lines[1], "0,0.000000,0,lost,,,,,0");
    // frame 1 at 0.1 s: detected, with x, y near the truth.
    int frame = -1, id = -1;
    double pts = 0, x = 0, y = 0, angle = 0, radius = 0, conf = 0;
    char state[16] = "";
    ASSERT_EQ(std::sscanf(lines[2].c_str(), "%d,%lf,%d,%15[a-z],%lf,%lf,%lf,%lf,%lf", &frame, &pts, &id,
                          state, &x, &y, &angle, &radius, &conf),
              9);
    EXPECT_EQ(frame, 1);
    EXPECT_NEAR(pts, 0.1, 1e-9);
    EXPECT_EQ(id, 1);
    EXPECT_STREQ(state, "detected");
    EXPECT_NEAR(x, MarkerSpec{}.x, 0.3);
    EXPECT_NEAR(y, MarkerSpec{}.y, 0.3);
    EXPECT_NEAR(radius, MarkerSpec{}.radius, 0.5);
    EXPECT_EQ(lines[3].rfind("2,0.200000,1,lost,,,,,", 0), 0u) << lines[3];
    std::remove(path.c_str());
}

TEST(Sidecar, AnUnwritablePathIsAnOpenWriteErrorAtTheStateChange) {
    const std::string path = "/nonexistent-whycomb-dir/track.csv";
    GstElement* e = gst_element_factory_make("whycomb", nullptr);
    GstBus* bus = gst_bus_new();
    gst_element_set_bus(e, bus);
    g_object_set(e, "location", path.c_str(), nullptr);
    EXPECT_EQ(gst_element_set_state(e, GST_STATE_READY), GST_STATE_CHANGE_SUCCESS);
    EXPECT_EQ(gst_element_set_state(e, GST_STATE_PAUSED), GST_STATE_CHANGE_FAILURE);
    GstMessage* m = gst_bus_pop_filtered(bus, GST_MESSAGE_ERROR);
    ASSERT_NE(m, nullptr);
    GError* err = nullptr;
    gst_message_parse_error(m, &err, nullptr);
    EXPECT_TRUE(g_error_matches(err, GST_RESOURCE_ERROR, GST_RESOURCE_ERROR_OPEN_WRITE));
    EXPECT_NE(std::string(err->message).find(path), std::string::npos) << err->message;
    g_error_free(err);
    gst_message_unref(m);
    gst_element_set_state(e, GST_STATE_NULL);
    gst_object_unref(e);
    gst_object_unref(bus);
}

TEST(Sidecar, LocationCannotChangeWhileRunning) {
    const std::string path = temp_path("first.csv");
    GstElement* e = gst_element_factory_make("whycomb", nullptr);
    g_object_set(e, "location", path.c_str(), nullptr);
    Harness h(GST_VIDEO_FORMAT_GRAY8, kW, kH, e);
    g_object_set(h.element(), "location", "/tmp/elsewhere.csv", nullptr);
    gchar* now = nullptr;
    g_object_get(h.element(), "location", &now, nullptr);
    EXPECT_EQ(std::string(now), path);
    g_free(now);
    std::remove(path.c_str());
}
