// The recorded form of a frame's result (whycomb/frame_record.h): the KLV bytes against a packet
// written out by hand from the layout in docs/recording.md, the JSON text likewise, exact round
// trips, and refusal of every cut-short or damaged input.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>

#include "whycomb/frame_record.h"

namespace whycomb {
namespace {

FrameRecord small_record() {
    FrameRecord r;
    r.frame = 1;
    r.pts_ns = 40000000;  // 0.04 s
    r.width = 64;
    r.height = 48;
    r.result.method = Method::WhyCode;
    MarkerResult lost;
    lost.slot = 0;
    lost.id = 3;
    lost.state = TrackState::Lost;
    lost.x = 99;  // meaningless when lost: not recorded
    r.result.markers.push_back(lost);
    return r;
}

void expect_same(const FrameRecord& a, const FrameRecord& b) {
    EXPECT_EQ(a.frame, b.frame);
    EXPECT_EQ(a.pts_ns, b.pts_ns);
    EXPECT_EQ(a.width, b.width);
    EXPECT_EQ(a.height, b.height);
    EXPECT_EQ(a.result.method, b.result.method);
    ASSERT_EQ(a.result.markers.size(), b.result.markers.size());
    for (std::size_t i = 0; i < a.result.markers.size(); ++i) {
        const MarkerResult &m = a.result.markers[i], &n = b.result.markers[i];
        EXPECT_EQ(m.slot, n.slot);
        EXPECT_EQ(m.id, n.id);
        EXPECT_EQ(m.state, n.state);
        // Bit for bit: the CSV printed from either must be the same.
        const auto bits = [](double v) {
            std::uint64_t u;
            std::memcpy(&u, &v, sizeof u);
            return u;
        };
        EXPECT_EQ(bits(m.confidence), bits(n.confidence));
        if (m.state == TrackState::Lost) continue;
        EXPECT_EQ(bits(m.x), bits(n.x));
        EXPECT_EQ(bits(m.y), bits(n.y));
        EXPECT_EQ(bits(m.angle), bits(n.angle));
        EXPECT_EQ(bits(m.a), bits(n.a));
        EXPECT_EQ(bits(m.b), bits(n.b));
        EXPECT_EQ(bits(m.axis_angle), bits(n.axis_angle));
    }
}

// Records with awkward numbers: thirds, subnormals, -0, huge and tiny values, no pts, up to the
// most markers a record may hold.
FrameRecord random_record(std::mt19937_64& rng) {
    std::uniform_real_distribution<double> unit(0, 1);
    const double odd[] = {1.0 / 3, -0.0, 4.9e-324, 1e300, -2.5e-7, 3999.5, 0.1 + 0.2};
    FrameRecord r;
    r.frame = rng() >> (rng() % 64);
    r.pts_ns = rng() % 5 == 0 ? FrameRecord::kNoPts : rng() % 100000000000000ull;
    r.width = static_cast<int>(rng() % 5000);
    r.height = static_cast<int>(rng() % 5000);
    r.result.method = static_cast<Method>(rng() % 3);
    const std::size_t n = rng() % 4 == 0 ? kRecordMaxMarkers : rng() % 4;
    for (std::size_t i = 0; i < n; ++i) {
        MarkerResult m;
        m.slot = static_cast<int>(i);
        m.id = static_cast<int>(rng() % 1024);
        m.state = static_cast<TrackState>(rng() % 3);
        const auto value = [&] { return rng() % 4 == 0 ? odd[rng() % 7] : unit(rng) * 4000 - 50; };
        m.x = value();
        m.y = value();
        m.angle = value();
        m.a = value();
        m.b = value();
        m.axis_angle = value();
        m.confidence = unit(rng);
        r.result.markers.push_back(m);
    }
    return r;
}

TEST(FrameRecordKlv, BytesAreTheDocumentedLayout) {
    std::vector<std::uint8_t> packet;
    encode_klv(small_record(), packet);
    const std::vector<std::uint8_t> expected = {
        0x06, 0x0E, 0x2B, 0x34, 0x02, 0x0B, 0x01, 0x01, 0x0F, 'W', 'H', 'Y', 'C', 'O', 'M', 'B',  // key
        0x47,                                                                                  // 71 bytes
        0x01, 0x01, 0x01,                                                  // version 1
        0x02, 0x08, 0, 0, 0, 0, 0, 0, 0, 0x01,                             // frame 1
        0x03, 0x08, 0, 0, 0, 0, 0x02, 0x62, 0x5A, 0x00,                    // pts 40,000,000 ns
        0x04, 0x04, 0, 0, 0, 0x40,                                         // width 64
        0x05, 0x04, 0, 0, 0, 0x30,                                         // height 48
        0x06, 0x07, 'w', 'h', 'y', 'c', 'o', 'd', 'e',                     // method
        0x07, 0x19,                                                        // a marker, 25 bytes:
        0x01, 0x04, 0, 0, 0, 0,                                            //   slot 0
        0x02, 0x04, 0, 0, 0, 0x03,                                         //   id 3
        0x03, 0x01, 0x00,                                                  //   state lost
        0x0A, 0x08, 0, 0, 0, 0, 0, 0, 0, 0,                                //   confidence 0.0
    };
    EXPECT_EQ(packet, expected);
}

TEST(FrameRecordKlv, DoublesAreBigEndianIeee754AndLongSetsUseLongBerLengths) {
    FrameRecord r = small_record();
    r.pts_ns = FrameRecord::kNoPts;
    r.result.markers.assign(kRecordMaxMarkers, MarkerResult{});
    MarkerResult& m = r.result.markers.front();
    m.state = TrackState::Tracked;
    m.x = 1.5;  // 0x3FF8000000000000
    m.confidence = 1.0;
    std::vector<std::uint8_t> packet;
    encode_klv(r, packet);
    // 64 markers: the set's length needs the long form, 0x82 then two bytes.
    ASSERT_GT(packet.size(), 19u);
    EXPECT_EQ(packet[16], 0x82);
    EXPECT_EQ(static_cast<std::size_t>(packet[17] << 8 | packet[18]), packet.size() - 19);
    // No pts item: version, frame, then width.
    EXPECT_EQ(packet[19 + 3 + 10], 0x04);
    const std::uint8_t x_item[] = {0x04, 0x08, 0x3F, 0xF8, 0, 0, 0, 0, 0, 0};
    EXPECT_NE(std::search(packet.begin(), packet.end(), std::begin(x_item), std::end(x_item)), packet.end());
    const std::uint8_t confidence_item[] = {0x0A, 0x08, 0x3F, 0xF0, 0, 0, 0, 0, 0, 0};
    EXPECT_NE(std::search(packet.begin(), packet.end(), std::begin(confidence_item), std::end(confidence_item)),
              packet.end());
}

TEST(FrameRecordKlv, RoundTripsExactly) {
    std::mt19937_64 rng(7);
    std::vector<std::uint8_t> packet;
    for (int i = 0; i < 500; ++i) {
        const FrameRecord r = random_record(rng);
        encode_klv(r, packet);
        FrameRecord back;
        std::string error;
        ASSERT_TRUE(decode_klv(packet.data(), packet.size(), back, error)) << error;
        expect_same(r, back);
    }
}

TEST(FrameRecordKlv, RefusesEveryCutAndADifferentKey) {
    FrameRecord r = small_record();
    r.result.markers.front().state = TrackState::Detected;
    std::vector<std::uint8_t> packet;
    encode_klv(r, packet);
    FrameRecord back;
    std::string error;
    for (std::size_t n = 0; n < packet.size(); ++n) {
        error.clear();
        EXPECT_FALSE(decode_klv(packet.data(), n, back, error)) << n << " bytes";
        EXPECT_FALSE(error.empty());
    }
    std::vector<std::uint8_t> other = packet;
    other[15] = 'X';
    EXPECT_FALSE(decode_klv(other.data(), other.size(), back, error));
    EXPECT_NE(error.find("key"), std::string::npos) << error;
    // A detected marker without its position is refused, not read as (0, 0).
    other = packet;
    const std::size_t x_at = packet.size() - 10 - 6 * 10;  // the x item: before y..axis_angle, confidence
    ASSERT_EQ(other[x_at], 0x04);
    other[x_at] = 0x7F;  // an unknown tag: skipped, so x is missing
    EXPECT_FALSE(decode_klv(other.data(), other.size(), back, error));
    EXPECT_NE(error.find("lacks its position"), std::string::npos) << error;
}

TEST(FrameRecordKlv, PacketSizeFramesPacketsRunTogether) {
    FrameRecord r = small_record();
    r.result.markers.assign(kRecordMaxMarkers, MarkerResult{});  // a long-form BER length too
    for (const FrameRecord& rec : {small_record(), r}) {
        std::vector<std::uint8_t> packet;
        encode_klv(rec, packet);
        const std::size_t n = packet.size();
        packet.insert(packet.end(), {0x06, 0x0E, 0x2B});  // the start of the next packet
        EXPECT_EQ(klv_packet_size(packet.data(), packet.size()), n);
        for (std::size_t cut = 0; cut < n; ++cut) EXPECT_EQ(klv_packet_size(packet.data(), cut), 0u) << cut;
    }
}

TEST(FrameRecordKlv, SkipsTagsOfALaterVersion) {
    std::vector<std::uint8_t> packet;
    encode_klv(small_record(), packet);
    const std::uint8_t extra[] = {0x30, 0x02, 0xAB, 0xCD};
    packet.insert(packet.end(), std::begin(extra), std::end(extra));
    packet[16] = static_cast<std::uint8_t>(packet[16] + sizeof extra);
    FrameRecord back;
    std::string error;
    ASSERT_TRUE(decode_klv(packet.data(), packet.size(), back, error)) << error;
    expect_same(small_record(), back);
}

TEST(FrameRecordJson, TextIsTheDocumentedLine) {
    std::string line;
    encode_json(small_record(), line);
    EXPECT_EQ(line,
              "{\"frame\":1,\"pts\":0.040000000,\"width\":64,\"height\":48,\"method\":\"whycode\",\"markers\":"
              "[{\"slot\":0,\"id\":3,\"state\":\"lost\",\"confidence\":0}]}\n");
    FrameRecord r = small_record();
    r.pts_ns = FrameRecord::kNoPts;
    MarkerResult& m = r.result.markers.front();
    m.state = TrackState::Tracked;
    m.x = 230.375;
    m.y = 0.1;
    m.angle = -1.5;
    m.a = 18;
    m.b = NAN;  // never from the tracker, but JSON has no NaN
    m.axis_angle = 0.25;
    m.confidence = 0.875;
    encode_json(r, line);
    EXPECT_EQ(line,
              "{\"frame\":1,\"pts\":null,\"width\":64,\"height\":48,\"method\":\"whycode\",\"markers\":"
              "[{\"slot\":0,\"id\":3,\"state\":\"tracked\",\"x\":230.375,\"y\":0.1,\"angle\":-1.5,\"a\":18,"
              "\"b\":null,\"axis_angle\":0.25,\"confidence\":0.875}]}\n");
}

TEST(FrameRecordJson, RoundTripsExactly) {
    std::mt19937_64 rng(11);
    std::string line;
    for (int i = 0; i < 500; ++i) {
        const FrameRecord r = random_record(rng);
        encode_json(r, line);
        FrameRecord back;
        std::string error;
        ASSERT_TRUE(decode_json(line, back, error)) << error << "\n" << line;
        expect_same(r, back);
    }
}

TEST(FrameRecordJson, ReadsWhatOtherWritersWrite) {
    // As Python's json.dumps(indent=1) writes it: spaces, new lines, keys in another order,
    // an extra key, escapes, a pts with fewer decimals.
    const char* text = R"({
 "method": "wh\u0079comb",
 "markers": [
  {"confidence": 0.5, "state": "detected", "id": 2, "slot": 1, "x": 1e2, "y": -3.25,
   "angle": 0, "a": 12.5, "b": 12, "axis_angle": 0.5, "note": "hand \"made\""}
 ],
 "height": 1200, "width": 1600, "pts": 12.5, "frame": 300, "camera": {"serial": [1, 2]}
}
)";
    FrameRecord r;
    std::string error;
    ASSERT_TRUE(decode_json(text, r, error)) << error;
    EXPECT_EQ(r.frame, 300u);
    EXPECT_EQ(r.pts_ns, 12500000000u);
    EXPECT_EQ(r.width, 1600);
    EXPECT_EQ(r.height, 1200);
    EXPECT_EQ(r.result.method, Method::WhyComb);
    ASSERT_EQ(r.result.markers.size(), 1u);
    const MarkerResult& m = r.result.markers.front();
    EXPECT_EQ(m.slot, 1);
    EXPECT_EQ(m.id, 2);
    EXPECT_EQ(m.state, TrackState::Detected);
    EXPECT_EQ(m.x, 100.0);
    EXPECT_EQ(m.y, -3.25);
    EXPECT_EQ(m.a, 12.5);
    EXPECT_EQ(m.confidence, 0.5);
}

TEST(FrameRecordJson, RefusesEveryCutAndBadFields) {
    FrameRecord r = small_record();
    r.result.markers.front().state = TrackState::Detected;
    std::string line;
    encode_json(r, line);
    FrameRecord back;
    std::string error;
    // Every cut but the one that drops only the final new line.
    for (std::size_t n = 0; n + 1 < line.size(); ++n) {
        error.clear();
        EXPECT_FALSE(decode_json(std::string_view(line).substr(0, n), back, error)) << line.substr(0, n);
        EXPECT_FALSE(error.empty());
    }
    const char* bad[] = {
        R"({"frame":-1,"pts":0,"width":1,"height":1,"method":"whycomb","markers":[]})",
        R"({"frame":1.5,"pts":0,"width":1,"height":1,"method":"whycomb","markers":[]})",
        R"({"frame":1,"pts":-2,"width":1,"height":1,"method":"whycomb","markers":[]})",
        R"({"frame":1,"pts":0.1234567891,"width":1,"height":1,"method":"whycomb","markers":[]})",
        R"({"frame":1,"pts":1e3,"width":1,"height":1,"method":"whycomb","markers":[]})",
        R"({"frame":1,"pts":0,"width":1,"height":1,"method":"aruco","markers":[]})",
        R"({"frame":1,"pts":0,"width":1,"height":1,"method":"whycomb","markers":{}})",
        R"({"frame":1,"pts":0,"width":1,"height":1,"method":"whycomb","markers":[{"slot":0,"id":1,"state":"seen","confidence":1}]})",
        R"({"frame":1,"pts":0,"width":1,"height":1,"method":"whycomb","markers":[{"slot":0,"id":1,"state":"tracked","confidence":1}]})",
        R"({"frame":1,"pts":0,"width":1,"height":1,"method":"whycomb","markers":[]} trailing)",
        R"([[[[[[[[[[[[[[[[[[[[[[[[[[[[[[]]]]]]]]]]]]]]]]]]]]]]]]]]]]]])",
        "",
    };
    for (const char* text : bad) {
        error.clear();
        EXPECT_FALSE(decode_json(text, back, error)) << text;
        EXPECT_FALSE(error.empty()) << text;
    }
}

}  // namespace
}  // namespace whycomb
