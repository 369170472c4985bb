// The element in real pipelines: the metadata after queue, tee, videoconvert and videoscale, and
// the element's results against the library run directly on the same frames.
#include <gst/app/gstappsink.h>
#include <gst/app/gstappsrc.h>
#include <gst/gst.h>
#include <gst/video/video.h>
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <string>
#include <thread>
#include <vector>

#include "frames.h"
#include "whycomb-meta.h"
#include "whycomb/tracker.h"

using whycomb_test::blank_frame;
using whycomb_test::marker_frame;
using whycomb_test::MarkerSpec;
using whycomb_test::to_buffer;

namespace {

constexpr int kW = 202, kH = 160;

class Pipeline {
public:
    explicit Pipeline(const std::string& description) {
        GError* error = nullptr;
        pipeline_ = gst_parse_launch(description.c_str(), &error);
        EXPECT_EQ(error, nullptr) << (error != nullptr ? error->message : "");
        if (error != nullptr) g_error_free(error);
    }
    ~Pipeline() {
        if (pipeline_ == nullptr) return;
        gst_element_set_state(pipeline_, GST_STATE_NULL);
        gst_object_unref(pipeline_);
    }
    Pipeline(const Pipeline&) = delete;
    Pipeline& operator=(const Pipeline&) = delete;

    GstElement* get(const char* name) const {
        GstElement* e = gst_bin_get_by_name(GST_BIN(pipeline_), name);
        gst_object_unref(e);  // the pipeline keeps it alive
        return e;
    }
    void play() { ASSERT_NE(gst_element_set_state(pipeline_, GST_STATE_PLAYING), GST_STATE_CHANGE_FAILURE); }
    void push(GstBuffer* b, guint64 n) {
        GST_BUFFER_PTS(b) = n * GST_SECOND / 10;
        GST_BUFFER_DURATION(b) = GST_SECOND / 10;
        EXPECT_EQ(gst_app_src_push_buffer(GST_APP_SRC(get("src")), b), GST_FLOW_OK);
    }
    void end() { gst_app_src_end_of_stream(GST_APP_SRC(get("src"))); }
    // The next buffer of an appsink (owned by the caller), or null at EOS / after 10 s.
    GstBuffer* pull(const char* sink) {
        GstSample* s = gst_app_sink_try_pull_sample(GST_APP_SINK(get(sink)), 10 * GST_SECOND);
        if (s == nullptr) return nullptr;
        GstBuffer* b = gst_buffer_ref(gst_sample_get_buffer(s));
        gst_sample_unref(s);
        return b;
    }
    // Fails the test on an error message.
    void expect_no_error() {
        GstBus* bus = gst_element_get_bus(pipeline_);
        while (GstMessage* m = gst_bus_pop_filtered(bus, GST_MESSAGE_ERROR)) {
            GError* err = nullptr;
            gst_message_parse_error(m, &err, nullptr);
            ADD_FAILURE() << "pipeline error: " << err->message;
            g_error_free(err);
            gst_message_unref(m);
        }
        gst_object_unref(bus);
    }

private:
    GstElement* pipeline_ = nullptr;
};

const char* const kSrc =
    "appsrc name=src format=time caps=video/x-raw,format=GRAY8,width=202,height=160,framerate=10/1 ! ";

}  // namespace

TEST(Pipeline, MetaSurvivesQueueTeeVideoconvertAndIsRescaledByVideoscale) {
    Pipeline p(std::string(kSrc) +
               "whycomb ! queue ! tee name=t "
               "t. ! queue ! appsink name=direct sync=false "
               "t. ! queue ! videoconvert ! video/x-raw,format=I420 ! appsink name=converted sync=false "
               "t. ! queue ! videoconvert ! videoscale ! video/x-raw,format=I420,width=404,height=240 ! "
               "appsink name=scaled sync=false");
    p.play();
    MarkerSpec m;
    const int n = 3;
    for (int i = 0; i < n; ++i) p.push(to_buffer(marker_frame(kW, kH, m), GST_VIDEO_FORMAT_GRAY8), i);
    p.end();

    for (int i = 0; i < n; ++i) {
        GstBuffer* direct = p.pull("direct");
        GstBuffer* converted = p.pull("converted");
        GstBuffer* scaled = p.pull("scaled");
        ASSERT_TRUE(direct && converted && scaled);
        WhycombResult d, c, s;
        ASSERT_TRUE(whycomb_buffer_get_result(direct, &d));
        ASSERT_TRUE(whycomb_buffer_get_result(converted, &c)) << "videoconvert dropped the meta";
        ASSERT_TRUE(whycomb_buffer_get_result(scaled, &s)) << "videoscale dropped the meta";
        EXPECT_EQ(d.frame, static_cast<guint64>(i));
        ASSERT_EQ(d.n_markers, 1u);
        ASSERT_EQ(c.n_markers, 1u);
        ASSERT_EQ(s.n_markers, 1u);
        const WhycombMarker &md = d.markers[0], &mc = c.markers[0], &ms = s.markers[0];
        EXPECT_NEAR(md.x, m.x, 0.3);

        // videoconvert at the same size: unchanged.
        EXPECT_DOUBLE_EQ(mc.x, md.x);
        EXPECT_DOUBLE_EQ(mc.y, md.y);
        EXPECT_EQ(c.width, kW);

        // videoscale 202x160 -> 404x240: x' = (x + 0.5) 2 - 0.5, y' = (y + 0.5) 1.5 - 0.5 (pixel
        // centres), and the circle becomes an ellipse with semi-axes 2r and 1.5r along x and y.
        EXPECT_EQ(s.width, 404);
        EXPECT_EQ(s.height, 240);
        EXPECT_NEAR(ms.x, (md.x + 0.5) * 2 - 0.5, 1e-9);
        EXPECT_NEAR(ms.y, (md.y + 0.5) * 1.5 - 0.5, 1e-9);
        EXPECT_NEAR(ms.a, 2 * md.a, 0.05 * md.a);
        EXPECT_NEAR(ms.b, 1.5 * md.b, 0.05 * md.b);
        EXPECT_NEAR(std::sin(ms.axis_angle), 0, 0.05);  // the major axis is now horizontal
        EXPECT_NEAR(
            std::remainder(ms.angle - std::atan2(1.5 * std::sin(md.angle), 2 * std::cos(md.angle)), 2 * M_PI),
            0, 1e-9);
        const GstStructure* top = whycomb_buffer_get_structure(scaled);
        double tx = 0;
        ASSERT_TRUE(gst_structure_get_double(top, "x", &tx));
        EXPECT_DOUBLE_EQ(tx, ms.x);

        // The ROI meta is rescaled by GStreamer itself (its params are not: a 1.22 limitation).
        GstVideoRegionOfInterestMeta* rd = gst_buffer_get_video_region_of_interest_meta_id(direct, 0);
        GstVideoRegionOfInterestMeta* rs = gst_buffer_get_video_region_of_interest_meta_id(scaled, 0);
        ASSERT_TRUE(rd && rs);
        EXPECT_NEAR(rs->x, 2.0 * rd->x, 2);
        EXPECT_NEAR(rs->w, 2.0 * rd->w, 2);
        EXPECT_NEAR(rs->y, 1.5 * rd->y, 2);

        gst_buffer_unref(direct);
        gst_buffer_unref(converted);
        gst_buffer_unref(scaled);
    }
    p.expect_no_error();
}

// The element adds nothing to the tracking: on GRAY8 its results are the library's, bit for bit.
TEST(Pipeline, ResultsEqualTheLibraryOnTheSameFrames) {
    Pipeline p(std::string(kSrc) + "whycomb ! appsink name=out sync=false");
    p.play();

    whycomb::Tracker tracker;
    std::vector<whycomb::Image8> frames;
    for (int i = 0; i < 24; ++i) {
        MarkerSpec m;
        m.x = 60 + 3.7 * i;
        m.y = 70 + 1.3 * i;
        m.angle = 0.1 * i;
        frames.push_back(i >= 10 && i < 13 ? blank_frame(kW, kH) : marker_frame(kW, kH, m));
    }
    for (std::size_t i = 0; i < frames.size(); ++i) p.push(to_buffer(frames[i], GST_VIDEO_FORMAT_GRAY8), i);
    p.end();

    for (std::size_t i = 0; i < frames.size(); ++i) {
        const whycomb::FrameResult& want = tracker.process(frames[i].view());
        GstBuffer* b = p.pull("out");
        ASSERT_NE(b, nullptr);
        WhycombResult got;
        ASSERT_TRUE(whycomb_buffer_get_result(b, &got));
        gst_buffer_unref(b);
        ASSERT_EQ(got.n_markers, want.markers.size()) << "frame " << i;
        for (std::size_t k = 0; k < want.markers.size(); ++k) {
            const whycomb::MarkerResult& w = want.markers[k];
            const WhycombMarker& g = got.markers[k];
            EXPECT_STREQ(whycomb_state_to_string(g.state), whycomb::to_string(w.state)) << "frame " << i;
            EXPECT_EQ(g.id, w.id);
            EXPECT_EQ(g.slot, w.slot);
            EXPECT_DOUBLE_EQ(g.confidence, w.confidence);
            if (w.state != whycomb::TrackState::Lost) {
                EXPECT_DOUBLE_EQ(g.x, w.x) << "frame " << i;
                EXPECT_DOUBLE_EQ(g.y, w.y) << "frame " << i;
                EXPECT_DOUBLE_EQ(g.angle, w.angle);
                EXPECT_DOUBLE_EQ(g.a, w.a);
            }
        }
    }
    p.expect_no_error();
}

// A buffer that already went through a whycomb element keeps one result: the last element's.
TEST(Pipeline, TwoElementsInARowLeaveOneMeta) {
    Pipeline p(std::string(kSrc) + "whycomb ! whycomb method=whycode ! appsink name=out sync=false");
    p.play();
    p.push(to_buffer(marker_frame(kW, kH, MarkerSpec{}), GST_VIDEO_FORMAT_GRAY8), 0);
    p.end();
    GstBuffer* b = p.pull("out");
    ASSERT_NE(b, nullptr);
    guint metas = 0, rois = 0;
    gpointer state = nullptr;
    while (GstMeta* meta = gst_buffer_iterate_meta(b, &state)) {
        if (gst_meta_info_is_custom(meta->info)) ++metas;
        if (meta->info->api == GST_VIDEO_REGION_OF_INTEREST_META_API_TYPE) ++rois;
    }
    EXPECT_EQ(metas, 1u);
    EXPECT_EQ(rois, 1u);
    WhycombResult r;
    ASSERT_TRUE(whycomb_buffer_get_result(b, &r));
    EXPECT_STREQ(r.method, "whycode");
    gst_buffer_unref(b);
}

// Properties set from another thread while buffers flow: no crash, no deadlock, every frame still
// carries a result.
TEST(Pipeline, PropertiesChangeSafelyFromAnotherThreadWhilePlaying) {
    Pipeline p(std::string(kSrc) + "whycomb name=w ! queue ! appsink name=out sync=false");
    p.play();
    GstElement* w = p.get("w");
    std::atomic<bool> done{false};
    std::thread fiddler([&] {
        for (int i = 0; !done; ++i) {
            g_object_set(w, "overlay", i % 2 == 0, "min-correlation", 0.5 + 0.01 * (i % 10), "search-window",
                         1.5 + 0.1 * (i % 5), "overlay-trail", static_cast<guint>(i % 40), "post-messages",
                         i % 3 == 0, nullptr);
            if (i % 7 == 0) g_object_set(w, "method", i % 14 == 0 ? 0 : 2, nullptr);
            gint method = 0;
            g_object_get(w, "method", &method, nullptr);
            std::this_thread::yield();
        }
    });
    const int n = 60;
    for (int i = 0; i < n; ++i) {
        MarkerSpec m;
        m.x = 60 + 1.5 * i;
        p.push(to_buffer(marker_frame(kW, kH, m), GST_VIDEO_FORMAT_GRAY8), i);
    }
    p.end();
    int with_meta = 0;
    for (int i = 0; i < n; ++i) {
        GstBuffer* b = p.pull("out");
        ASSERT_NE(b, nullptr);
        with_meta += whycomb_buffer_get_structure(b) != nullptr;
        gst_buffer_unref(b);
    }
    done = true;
    fiddler.join();
    EXPECT_EQ(with_meta, n);
    p.expect_no_error();
}
