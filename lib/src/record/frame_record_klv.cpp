// The KLV form of a FrameRecord: key, BER length, then a local set of tag-length-value items
// (tags are BER-OID, all below 128, so one byte). Integers and IEEE-754 doubles are big-endian,
// as KLV wants. Each marker is a nested local set under one tag.
#include "whycomb/frame_record.h"

#include <cstring>

namespace whycomb {

// 06 0E 2B 34: SMPTE UL; 02 0B 01 01: a local set with BER-OID tags and BER lengths (as MISB
// ST 0601); 0F: experimental node; then "WHYCOMB".
const std::array<std::uint8_t, 16> kRecordKlvKey = {0x06, 0x0E, 0x2B, 0x34, 0x02, 0x0B, 0x01, 0x01,
                                                    0x0F, 'W',  'H',  'Y',  'C',  'O',  'M',  'B'};

namespace {

constexpr std::uint8_t kVersion = 1;

enum FrameTag : std::uint8_t { kTagVersion = 1, kTagFrame, kTagPts, kTagWidth, kTagHeight, kTagMethod, kTagMarker };
enum MarkerTag : std::uint8_t {
    kTagSlot = 1, kTagId, kTagState, kTagX, kTagY, kTagAngle, kTagA, kTagB, kTagAxisAngle, kTagConfidence
};

// State codes on the wire, as WhycombState in gst/whycomb-meta.h (not TrackState's order).
std::uint8_t state_code(TrackState s) {
    return s == TrackState::Lost ? 0 : s == TrackState::Detected ? 1 : 2;
}

void put_ber_length(std::vector<std::uint8_t>& out, std::size_t n) {
    if (n < 128) {
        out.push_back(static_cast<std::uint8_t>(n));
        return;
    }
    int bytes = 0;
    for (std::size_t m = n; m != 0; m >>= 8) ++bytes;
    out.push_back(static_cast<std::uint8_t>(0x80 | bytes));
    for (int i = bytes - 1; i >= 0; --i) out.push_back(static_cast<std::uint8_t>(n >> (8 * i)));
}

void put_uint(std::vector<std::uint8_t>& out, std::uint8_t tag, std::uint64_t v, int bytes) {
    out.push_back(tag);
    out.push_back(static_cast<std::uint8_t>(bytes));
    for (int i = bytes - 1; i >= 0; --i) out.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}

void put_double(std::vector<std::uint8_t>& out, std::uint8_t tag, double v) {
    std::uint64_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    put_uint(out, tag, bits, 8);
}

void put_marker(std::vector<std::uint8_t>& out, const MarkerResult& m) {
    std::vector<std::uint8_t> set;
    set.reserve(96);
    put_uint(set, kTagSlot, static_cast<std::uint32_t>(m.slot), 4);
    put_uint(set, kTagId, static_cast<std::uint32_t>(m.id), 4);
    put_uint(set, kTagState, state_code(m.state), 1);
    if (m.state != TrackState::Lost) {
        put_double(set, kTagX, m.x);
        put_double(set, kTagY, m.y);
        put_double(set, kTagAngle, m.angle);
        put_double(set, kTagA, m.a);
        put_double(set, kTagB, m.b);
        put_double(set, kTagAxisAngle, m.axis_angle);
    }
    put_double(set, kTagConfidence, m.confidence);
    out.push_back(kTagMarker);
    put_ber_length(out, set.size());
    out.insert(out.end(), set.begin(), set.end());
}

// A bounds-checked reader over one KLV value.
class Reader {
public:
    Reader(const std::uint8_t* p, std::size_t n) : p_(p), end_(p + n) {}
    bool done() const { return p_ == end_; }

    bool ber_length(std::size_t& n) {
        if (p_ == end_) return false;
        const std::uint8_t first = *p_++;
        if (first < 128) {
            n = first;
            return true;
        }
        const int bytes = first & 0x7F;
        if (bytes == 0 || bytes > 8 || end_ - p_ < bytes) return false;
        std::uint64_t v = 0;
        for (int i = 0; i < bytes; ++i) v = (v << 8) | *p_++;
        if (v > static_cast<std::uint64_t>(end_ - p_)) return false;
        n = static_cast<std::size_t>(v);
        return true;
    }

    // One item: its tag, and a reader over its value.
    bool item(std::uint8_t& tag, Reader& value) {
        if (p_ == end_) return false;
        tag = *p_++;
        if (tag >= 128) return false;  // multi-byte BER-OID tags: none defined
        std::size_t n;
        if (!ber_length(n) || static_cast<std::size_t>(end_ - p_) < n) return false;
        value = Reader(p_, n);
        p_ += n;
        return true;
    }

    std::size_t size() const { return static_cast<std::size_t>(end_ - p_); }

    std::uint64_t uint() const {
        std::uint64_t v = 0;
        for (const std::uint8_t* q = p_; q != end_; ++q) v = (v << 8) | *q;
        return v;
    }

    double real() const {
        const std::uint64_t bits = uint();
        double v;
        std::memcpy(&v, &bits, sizeof v);
        return v;
    }

    std::string_view text() const { return {reinterpret_cast<const char*>(p_), size()}; }

private:
    const std::uint8_t* p_;
    const std::uint8_t* end_;
};

bool fail(std::string& error, const char* why) {
    error = why;
    return false;
}

bool read_marker(Reader set, MarkerResult& m, std::string& error) {
    unsigned seen = 0;
    std::uint8_t tag;
    Reader v(nullptr, 0);
    while (!set.done()) {
        if (!set.item(tag, v)) return fail(error, "a marker's local set is cut short");
        if (tag == 0 || tag > kTagConfidence) continue;  // a later version's field
        const std::size_t want = tag == kTagState ? 1 : tag <= kTagId ? 4 : 8;
        if (v.size() != want) return fail(error, "a marker field has the wrong length");
        seen |= 1u << tag;
        switch (tag) {
            case kTagSlot: m.slot = static_cast<std::int32_t>(v.uint()); break;
            case kTagId: m.id = static_cast<std::int32_t>(v.uint()); break;
            case kTagState:
                if (v.uint() > 2) return fail(error, "a marker has an unknown state");
                m.state = v.uint() == 0 ? TrackState::Lost : v.uint() == 1 ? TrackState::Detected : TrackState::Tracked;
                break;
            case kTagX: m.x = v.real(); break;
            case kTagY: m.y = v.real(); break;
            case kTagAngle: m.angle = v.real(); break;
            case kTagA: m.a = v.real(); break;
            case kTagB: m.b = v.real(); break;
            case kTagAxisAngle: m.axis_angle = v.real(); break;
            case kTagConfidence: m.confidence = v.real(); break;
        }
    }
    const unsigned always = 1u << kTagSlot | 1u << kTagId | 1u << kTagState | 1u << kTagConfidence;
    const unsigned placed = 1u << kTagX | 1u << kTagY | 1u << kTagAngle | 1u << kTagA | 1u << kTagB | 1u << kTagAxisAngle;
    if ((seen & always) != always) return fail(error, "a marker lacks its slot, id, state or confidence");
    if (m.state != TrackState::Lost && (seen & placed) != placed)
        return fail(error, "a marker that is not lost lacks its position or ellipse");
    return true;
}

}  // namespace

std::size_t klv_packet_size(const std::uint8_t* data, std::size_t size) {
    if (size <= kRecordKlvKey.size()) return 0;
    Reader after_key(data + kRecordKlvKey.size(), size - kRecordKlvKey.size());
    std::size_t length;
    if (!after_key.ber_length(length) || length > after_key.size()) return 0;
    return size - after_key.size() + length;
}

void encode_klv(const FrameRecord& r, std::vector<std::uint8_t>& out) {
    std::vector<std::uint8_t> set;
    set.reserve(64 + 96 * r.result.markers.size());
    put_uint(set, kTagVersion, kVersion, 1);
    put_uint(set, kTagFrame, r.frame, 8);
    if (r.pts_ns != FrameRecord::kNoPts) put_uint(set, kTagPts, r.pts_ns, 8);
    put_uint(set, kTagWidth, static_cast<std::uint32_t>(r.width), 4);
    put_uint(set, kTagHeight, static_cast<std::uint32_t>(r.height), 4);
    const char* method = to_string(r.result.method);
    set.push_back(kTagMethod);
    put_ber_length(set, std::strlen(method));
    set.insert(set.end(), method, method + std::strlen(method));
    for (const MarkerResult& m : r.result.markers) put_marker(set, m);

    out.assign(kRecordKlvKey.begin(), kRecordKlvKey.end());
    put_ber_length(out, set.size());
    out.insert(out.end(), set.begin(), set.end());
}

bool decode_klv(const std::uint8_t* data, std::size_t size, FrameRecord& out, std::string& error) {
    out = FrameRecord{};
    if (size < kRecordKlvKey.size() || std::memcmp(data, kRecordKlvKey.data(), kRecordKlvKey.size()) != 0)
        return fail(error, "not a WhyComb KLV packet (the 16-byte key differs)");
    Reader packet(data + kRecordKlvKey.size(), size - kRecordKlvKey.size());
    std::size_t length;
    if (!packet.ber_length(length)) return fail(error, "the KLV length runs past the data");
    if (length != packet.size()) return fail(error, "the KLV length does not match the data");

    Reader set = packet;
    unsigned seen = 0;
    std::uint8_t tag;
    Reader v(nullptr, 0);
    while (!set.done()) {
        if (!set.item(tag, v)) return fail(error, "the local set is cut short");
        if (tag == kTagMarker) {
            if (out.result.markers.size() == kRecordMaxMarkers) return fail(error, "more than 64 markers");
            MarkerResult m;
            if (!read_marker(v, m, error)) return false;
            out.result.markers.push_back(m);
            continue;
        }
        if (tag == 0 || tag > kTagMarker) continue;  // a later version's field
        const std::size_t want = tag == kTagVersion ? 1 : tag <= kTagPts ? 8 : 4;
        if (tag != kTagMethod && v.size() != want) return fail(error, "a field has the wrong length");
        seen |= 1u << tag;
        switch (tag) {
            case kTagVersion:
                if (v.uint() != kVersion) return fail(error, "an unknown record version");
                break;
            case kTagFrame: out.frame = v.uint(); break;
            case kTagPts: out.pts_ns = v.uint(); break;
            case kTagWidth: out.width = static_cast<std::int32_t>(v.uint()); break;
            case kTagHeight: out.height = static_cast<std::int32_t>(v.uint()); break;
            case kTagMethod:
                if (!parse_method(std::string(v.text()), out.result.method))
                    return fail(error, "an unknown method");
                break;
        }
    }
    const unsigned required = 1u << kTagVersion | 1u << kTagFrame | 1u << kTagWidth | 1u << kTagHeight | 1u << kTagMethod;
    if ((seen & required) != required) return fail(error, "the record lacks its version, frame, size or method");
    return true;
}

}  // namespace whycomb
