// whycombmetaenc and whycombmetadec under GstHarness: the records carry each frame's WhycombMeta
// exactly, in the form downstream asks for, timed like the frame; downstream that takes neither
// form fails with a message; frames without a result leave a gap; the reader turns KLV and
// (escaped) JSON back into the sidecar's rows and survives damaged or foreign records.
// (gst_init is called by the GstEnvironment of test_element.cpp, linked into the same binary.)
#include <gst/check/gstharness.h>
#include <gst/gst.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "frames.h"
#include "whycomb-meta.h"
#include "whycomb/frame_record.h"

using whycomb_test::blank_frame;
using whycomb_test::caps_for;
using whycomb_test::marker_frame;
using whycomb_test::MarkerSpec;
using whycomb_test::to_buffer;

namespace {

constexpr int kW = 160, kH = 120;

std::string bytes_of(GstBuffer* b) {
    GstMapInfo map;
    EXPECT_TRUE(gst_buffer_map(b, &map, GST_MAP_READ));
    std::string s(reinterpret_cast<const char*>(map.data), map.size);
    gst_buffer_unmap(b, &map);
    return s;
}

std::uint64_t bits(double v) {
    std::uint64_t u;
    std::memcpy(&u, &v, sizeof u);
    return u;
}

// The warnings or errors the element posted, as "message | debug" lines.
std::vector<std::string> messages(GstBus* bus, GstMessageType type) {
    std::vector<std::string> out;
    while (GstMessage* m = gst_bus_pop_filtered(bus, type)) {
        GError* err = nullptr;
        gchar* debug = nullptr;
        if (type == GST_MESSAGE_WARNING)
            gst_message_parse_warning(m, &err, &debug);
        else
            gst_message_parse_error(m, &err, &debug);
        out.push_back(std::string(err->message) + " | " + (debug != nullptr ? debug : ""));
        g_error_free(err);
        g_free(debug);
        gst_message_unref(m);
    }
    return out;
}

// A harness around one element with its own bus.
struct Harness {
    explicit Harness(const char* factory) {
        GstElement* e = gst_element_factory_make(factory, nullptr);
        bus = gst_bus_new();
        gst_element_set_bus(e, bus);
        h = gst_harness_new_with_element(e, "sink", "src");
        gst_object_unref(e);
    }
    ~Harness() {
        gst_harness_teardown(h);
        gst_object_unref(bus);
    }
    GstHarness* h;
    GstBus* bus;
};

// Frames through whycomb, then their buffers (with WhycombMeta) through whycombmetaenc; checks
// every record against the meta it came from, field by field and bit for bit.
void expect_records_match_meta(const char* sink_caps, bool klv) {
    Harness tracker("whycomb");
    gst_harness_set_src_caps_str(tracker.h, caps_for(GST_VIDEO_FORMAT_GRAY8, kW, kH).c_str());
    Harness enc("whycombmetaenc");
    gst_harness_set_sink_caps_str(enc.h, sink_caps);
    gst_harness_set_src_caps_str(enc.h, caps_for(GST_VIDEO_FORMAT_GRAY8, kW, kH).c_str());

    for (int i = 0; i < 8; ++i) {
        MarkerSpec spec;
        spec.x = 60 + 3.3 * i;
        spec.y = 50 + 1.7 * i;
        // A blank frame at the end: the marker is tracked briefly or lost, with no position.
        const whycomb::Image8 image = i < 6 ? marker_frame(kW, kH, spec) : blank_frame(kW, kH);
        GstBuffer* in = to_buffer(image, GST_VIDEO_FORMAT_GRAY8);
        GST_BUFFER_PTS(in) = 5 * GST_SECOND + i * GST_SECOND / 10;
        GST_BUFFER_DURATION(in) = GST_SECOND / 10;
        ASSERT_EQ(gst_harness_push(tracker.h, in), GST_FLOW_OK);
        GstBuffer* framed = gst_harness_pull(tracker.h);
        WhycombResult meta;
        ASSERT_TRUE(whycomb_buffer_get_result(framed, &meta));

        ASSERT_EQ(gst_harness_push(enc.h, framed), GST_FLOW_OK);
        GstBuffer* out = gst_harness_pull(enc.h);
        ASSERT_NE(out, nullptr);
        EXPECT_EQ(GST_BUFFER_PTS(out), 5 * GST_SECOND + i * GST_SECOND / 10);
        EXPECT_EQ(GST_BUFFER_DURATION(out), GST_SECOND / 10);
        const std::string payload = bytes_of(out);
        gst_buffer_unref(out);

        whycomb::FrameRecord r;
        std::string error;
        const bool ok = klv ? whycomb::decode_klv(reinterpret_cast<const std::uint8_t*>(payload.data()),
                                                  payload.size(), r, error)
                            : whycomb::decode_json(payload, r, error);
        ASSERT_TRUE(ok) << error << ": " << payload;
        if (!klv) {
            EXPECT_EQ(payload.back(), '\n');
        }
        EXPECT_EQ(r.frame, meta.frame);
        EXPECT_EQ(r.pts_ns, 5 * GST_SECOND + i * GST_SECOND / 10);
        EXPECT_EQ(r.width, kW);
        EXPECT_EQ(r.height, kH);
        EXPECT_STREQ(whycomb::to_string(r.result.method), meta.method);
        ASSERT_EQ(r.result.markers.size(), meta.n_markers);
        for (guint k = 0; k < meta.n_markers; ++k) {
            const whycomb::MarkerResult& m = r.result.markers[k];
            const WhycombMarker& e = meta.markers[k];
            EXPECT_EQ(m.slot, e.slot);
            EXPECT_EQ(m.id, e.id);
            EXPECT_STREQ(whycomb::to_string(m.state), whycomb_state_to_string(e.state));
            EXPECT_EQ(bits(m.confidence), bits(e.confidence));
            if (e.state == WHYCOMB_STATE_LOST) continue;
            EXPECT_EQ(bits(m.x), bits(e.x));
            EXPECT_EQ(bits(m.y), bits(e.y));
            EXPECT_EQ(bits(m.angle), bits(e.angle));
            EXPECT_EQ(bits(m.a), bits(e.a));
            EXPECT_EQ(bits(m.b), bits(e.b));
            EXPECT_EQ(bits(m.axis_angle), bits(e.axis_angle));
        }
        if (i < 6) {
            ASSERT_EQ(meta.n_markers, 1u);
            EXPECT_EQ(meta.markers[0].state, WHYCOMB_STATE_DETECTED);
            EXPECT_NEAR(r.result.markers[0].x, spec.x, 0.3);
            EXPECT_NEAR(r.result.markers[0].y, spec.y, 0.3);
        }
    }
    EXPECT_TRUE(messages(enc.bus, GST_MESSAGE_WARNING).empty());
}

TEST(MetaEnc, KlvForMpegTsCarriesEachFramesMetaExactly) {
    expect_records_match_meta("meta/x-klv, parsed=(boolean)true", true);
}

TEST(MetaEnc, JsonLinesForATextTrackCarryEachFramesMetaExactly) {
    expect_records_match_meta("text/x-raw, format=(string)utf8", false);
}

TEST(MetaEnc, DownstreamThatTakesNeitherFormFailsWithAMessage) {
    // (gst-launch refuses to link a sink of other caps; this is a peer that says so only when
    // asked, at the first caps.)
    Harness enc("whycombmetaenc");
    gst_harness_set_sink_caps_str(enc.h, "video/x-raw");
    EXPECT_TRUE(gst_harness_push_event(enc.h, gst_event_new_stream_start("video")));
    GstCaps* caps = gst_caps_from_string(caps_for(GST_VIDEO_FORMAT_GRAY8, kW, kH).c_str());
    gst_harness_push_event(enc.h, gst_event_new_caps(caps));  // sticky: stored whatever happens
    gst_caps_unref(caps);
    const auto errors = messages(enc.bus, GST_MESSAGE_ERROR);
    ASSERT_EQ(errors.size(), 1u);
    EXPECT_NE(errors[0].find("accepts neither meta/x-klv"), std::string::npos) << errors[0];
}

TEST(MetaEnc, FramesWithoutAResultLeaveGapsAndOneWarning) {
    Harness enc("whycombmetaenc");
    gst_harness_set_sink_caps_str(enc.h, "meta/x-klv, parsed=(boolean)true");
    gst_harness_set_src_caps_str(enc.h, caps_for(GST_VIDEO_FORMAT_GRAY8, kW, kH).c_str());
    for (int i = 0; i < 3; ++i) {
        GstBuffer* b = to_buffer(blank_frame(kW, kH), GST_VIDEO_FORMAT_GRAY8);
        GST_BUFFER_PTS(b) = i * GST_SECOND / 10;
        GST_BUFFER_DURATION(b) = GST_SECOND / 10;
        EXPECT_EQ(gst_harness_push(enc.h, b), GST_FLOW_OK);
    }
    EXPECT_EQ(gst_harness_buffers_received(enc.h), 0u);
    int gaps = 0;
    while (GstEvent* e = gst_harness_try_pull_event(enc.h)) {
        if (GST_EVENT_TYPE(e) == GST_EVENT_GAP) {
            GstClockTime ts, duration;
            gst_event_parse_gap(e, &ts, &duration);
            EXPECT_EQ(ts, static_cast<GstClockTime>(gaps) * GST_SECOND / 10);
            EXPECT_EQ(duration, GST_SECOND / 10);
            ++gaps;
        }
        gst_event_unref(e);
    }
    EXPECT_EQ(gaps, 3);
    const auto warnings = messages(enc.bus, GST_MESSAGE_WARNING);
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_NE(warnings[0].find("without WhycombMeta"), std::string::npos) << warnings[0];
}

whycomb::FrameRecord tracked_record(std::uint64_t frame) {
    whycomb::FrameRecord r;
    r.frame = frame;
    r.pts_ns = frame * GST_SECOND / 10;
    r.width = 1600;
    r.height = 1200;
    whycomb::MarkerResult m;
    m.id = 1;
    m.state = whycomb::TrackState::Tracked;
    m.x = 10.5;
    m.y = 20.25;
    m.angle = 0.5;
    m.a = 12;
    m.b = 11;
    m.confidence = 0.875;
    r.result.markers.push_back(m);
    return r;
}

GstBuffer* buffer_of(const std::string& bytes, GstClockTime pts) {
    GstBuffer* b = gst_buffer_new_memdup(bytes.data(), bytes.size());
    GST_BUFFER_PTS(b) = pts;
    return b;
}

std::string klv_of(const whycomb::FrameRecord& r) {
    std::vector<std::uint8_t> packet;
    whycomb::encode_klv(r, packet);
    return std::string(packet.begin(), packet.end());
}

// Pushes the buffer and returns the text the decoder emitted for it ("" for none).
std::string decode(Harness& dec, GstBuffer* b) {
    EXPECT_EQ(gst_harness_push(dec.h, b), GST_FLOW_OK);
    std::string text;
    while (GstBuffer* out = gst_harness_try_pull(dec.h)) {
        text += bytes_of(out);
        gst_buffer_unref(out);
    }
    return text;
}

const std::string kHeader = "frame,pts,id,state,x,y,angle,radius,confidence\n";

TEST(MetaDec, KlvBackToTheSidecarsRowsPastDamagedAndForeignPackets) {
    Harness dec("whycombmetadec");
    gst_harness_set_src_caps_str(dec.h, "meta/x-klv, parsed=(boolean)true");
    EXPECT_EQ(decode(dec, buffer_of(klv_of(tracked_record(3)), 0)),
              kHeader + "3,0.300000,1,tracked,10.500,20.250,0.5000,12.000,0.875\n");

    // Damaged: a cut packet. Foreign: another KLV key (e.g. MISB ST 0601 from another source).
    std::string cut = klv_of(tracked_record(4));
    cut.resize(cut.size() - 5);
    EXPECT_EQ(decode(dec, buffer_of(cut, 1)), "");
    std::string foreign = klv_of(tracked_record(5));
    foreign[8] = 0x0E;
    EXPECT_EQ(decode(dec, buffer_of(foreign, 2)), "");
    // Two packets back to back in one buffer.
    EXPECT_EQ(decode(dec, buffer_of(klv_of(tracked_record(6)) + klv_of(tracked_record(7)), 3)),
              "6,0.600000,1,tracked,10.500,20.250,0.5000,12.000,0.875\n"
              "7,0.700000,1,tracked,10.500,20.250,0.5000,12.000,0.875\n");
    const auto warnings = messages(dec.bus, GST_MESSAGE_WARNING);
    ASSERT_EQ(warnings.size(), 1u);  // the cut packet; the foreign one is skipped quietly
    EXPECT_NE(warnings[0].find("could not be read"), std::string::npos) << warnings[0];
}

TEST(MetaDec, MatroskasEscapedJsonAndSeveralLinesPerBuffer) {
    Harness dec("whycombmetadec");
    gst_harness_set_src_caps_str(dec.h, "text/x-raw, format=(string)pango-markup");
    std::string a, b;
    whycomb::encode_json(tracked_record(0), a);
    whycomb::FrameRecord lost = tracked_record(1);
    lost.result.markers[0].state = whycomb::TrackState::Lost;
    lost.result.markers[0].confidence = 0;
    lost.pts_ns = whycomb::FrameRecord::kNoPts;
    whycomb::encode_json(lost, b);
    // As matroskademux hands it over: quotes as &quot;.
    std::string escaped;
    for (char c : a + b) escaped += c == '"' ? std::string("&quot;") : std::string(1, c);
    EXPECT_EQ(decode(dec, buffer_of(escaped, 0)),
              kHeader + "0,0.000000,1,tracked,10.500,20.250,0.5000,12.000,0.875\n1,nan,1,lost,,,,,0.000\n");
    EXPECT_EQ(decode(dec, buffer_of("{\"frame\": 2, \"garbage", 1)), "");
    EXPECT_EQ(messages(dec.bus, GST_MESSAGE_WARNING).size(), 1u);
}

TEST(MetaDec, AStreamWithoutRecordsStillGivesTheHeader) {
    Harness dec("whycombmetadec");
    gst_harness_set_src_caps_str(dec.h, "text/x-raw, format=(string)utf8");
    EXPECT_TRUE(gst_harness_push_event(dec.h, gst_event_new_eos()));
    GstBuffer* out = gst_harness_try_pull(dec.h);
    ASSERT_NE(out, nullptr);
    EXPECT_EQ(bytes_of(out), kHeader);
    gst_buffer_unref(out);
}

}  // namespace
