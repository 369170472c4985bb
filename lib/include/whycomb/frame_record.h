// A frame's tracking result as it is recorded with the video, in the two wire formats of the
// timed metadata stream (the whycombmetaenc element writes them, whycombmetadec reads them):
//
// - KLV (SMPTE ST 336): a 16-byte key, a BER length and a local set, for `meta/x-klv` in
//   MPEG-TS;
// - one line of JSON, for a text track in MP4 or Matroska.
//
// Both carry every field of FrameResult's markers but frames_since_detection. Doubles are
// carried exactly, so a record read back prints the same CSV rows as the element's sidecar file.
// Byte layout and field names are documented in docs/recording.md.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "whycomb/tracker.h"

namespace whycomb {

struct FrameRecord {
    static constexpr std::uint64_t kNoPts = std::numeric_limits<std::uint64_t>::max();

    std::uint64_t frame = 0;       // the element's count of buffers, from 0
    std::uint64_t pts_ns = kNoPts; // presentation time of the video frame, ns
    int width = 0, height = 0;     // frame size the coordinates refer to
    FrameResult result;            // result.frame (the tracker's count) is not carried
};

// Most markers a record may hold (the element's max-markers limit).
constexpr std::size_t kRecordMaxMarkers = 64;

// The KLV key: WhyComb's own, not registered with SMPTE; readers match it byte for byte.
extern const std::array<std::uint8_t, 16> kRecordKlvKey;

// Appends the record's KLV packet to `out` (cleared first; reuse it to avoid allocations).
void encode_klv(const FrameRecord& record, std::vector<std::uint8_t>& out);

// The size of the KLV packet (of any key) at the start of `data`: key, BER length and value;
// 0 when the data ends before the packet does. For streams that run packets together.
std::size_t klv_packet_size(const std::uint8_t* data, std::size_t size);

// Parses one KLV packet. False, with the reason in `error`, when it is not a whole WhyComb
// record. Unknown tags are skipped, so later versions can add fields.
bool decode_klv(const std::uint8_t* data, std::size_t size, FrameRecord& out, std::string& error);

// The record as one line of JSON ending in '\n'.
void encode_json(const FrameRecord& record, std::string& out);

// Parses one JSON record (surrounding white space allowed). Unknown keys are skipped.
bool decode_json(std::string_view text, FrameRecord& out, std::string& error);

}  // namespace whycomb
