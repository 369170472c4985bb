// Fuzz target: a recorded result stream as a file may hand it back (whycombmetadec's input):
// the same bytes as a KLV packet and as a JSON line.
//
// Either form parses into a record or is refused with a reason; the KLV framing
// (klv_packet_size) stays within the bytes; what parses encodes again into
// a record that reads back the same (encode(decode(x)) is a fixed point).
#include "fuzz_target.h"

#include "whycomb/frame_record.h"

#include <string>
#include <string_view>

namespace {

void klv_round_trip(const std::uint8_t* data, std::size_t size) {
    whycomb::FrameRecord r, again;
    std::string error;
    // The framing never claims bytes past the data, and a whole record is one packet.
    const std::size_t packet = whycomb::klv_packet_size(data, size);
    if (packet > size) __builtin_trap();
    if (!whycomb::decode_klv(data, size, r, error)) {
        if (error.empty()) __builtin_trap();
        return;
    }
    if (packet != size) __builtin_trap();
    std::vector<std::uint8_t> a, b;
    whycomb::encode_klv(r, a);
    if (!whycomb::decode_klv(a.data(), a.size(), again, error)) __builtin_trap();
    whycomb::encode_klv(again, b);
    if (a != b) __builtin_trap();
}

void json_round_trip(std::string_view text) {
    whycomb::FrameRecord r, again;
    std::string error;
    if (!whycomb::decode_json(text, r, error)) {
        if (error.empty()) __builtin_trap();
        return;
    }
    std::string a, b;
    whycomb::encode_json(r, a);
    if (!whycomb::decode_json(a, again, error)) __builtin_trap();
    whycomb::encode_json(again, b);
    if (a != b) __builtin_trap();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    klv_round_trip(data, size);
    json_round_trip(std::string_view(reinterpret_cast<const char*>(data), size));
    return 0;
}

namespace whycomb::fuzz {

std::vector<std::vector<std::uint8_t>> seed_inputs() {
    FrameRecord r;
    r.frame = 41;
    r.pts_ns = 4100000000u;
    r.width = 1600;
    r.height = 1200;
    MarkerResult seen;
    seen.id = 1;
    seen.state = TrackState::Detected;
    seen.x = 812.25;
    seen.y = 600.125;
    seen.angle = -2.5;
    seen.a = 11.5;
    seen.b = 11;
    seen.axis_angle = 0.25;
    seen.confidence = 0.97;
    MarkerResult lost;
    lost.slot = 1;
    lost.id = 2;
    r.result.markers = {seen, lost};

    std::vector<std::vector<std::uint8_t>> seeds;
    std::vector<std::uint8_t> klv;
    encode_klv(r, klv);
    seeds.push_back(klv);
    std::string json;
    encode_json(r, json);
    seeds.emplace_back(json.begin(), json.end());
    r.pts_ns = FrameRecord::kNoPts;
    r.result.markers.assign(kRecordMaxMarkers, seen);  // a long-form BER length
    encode_klv(r, klv);
    seeds.push_back(klv);
    const char* other = R"({ "markers": [ {"state": "tracked", "slot": 0, "id": 3, "x": 1e2, "y": -0.0,
        "angle": 3, "a": 2, "b": 1, "axis_angle": null, "confidence": 0.5, "extra": [true, false]} ],
        "method": "convolution", "frame": 0, "pts": 0.5, "width": 8, "height": 8 })";
    seeds.emplace_back(other, other + std::char_traits<char>::length(other));
    return seeds;
}

}  // namespace whycomb::fuzz
