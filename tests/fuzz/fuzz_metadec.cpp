// Fuzz target: whycombmetadec under GstHarness, fed what a demuxer may hand it from a damaged or
// foreign file: KLV, UTF-8 or Pango-markup text (the form changed mid-stream), buffers of any
// bytes, records cut short or run together, flushes. Every push must return OK; what comes out
// is the CSV header once, then rows of nine fields; a whole record pushed alone gives exactly
// its rows; nothing may crash, leak, read out of bounds or log a GLib critical.
#include "fuzz_gst.h"
#include "fuzz_input.h"
#include "fuzz_target.h"

#include <gst/check/gstharness.h>
#include <gst/gst.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>

#include "track_csv.h"
#include "whycomb/frame_record.h"

// A broken invariant: says which, then traps (the fuzzer's crash).
#define CHECK(cond)                                                             \
    do {                                                                        \
        if (!(cond)) {                                                          \
            std::fprintf(stderr, "fuzz_metadec: %s (line %d)\n", #cond, __LINE__); \
            __builtin_trap();                                                   \
        }                                                                       \
    } while (0)

namespace {

using whycomb::fuzz::FuzzInput;

constexpr int kMaxSteps = 16;
const char* const kForms[] = {"meta/x-klv, parsed=(boolean)true", "text/x-raw, format=(string)utf8",
                              "text/x-raw, format=(string)pango-markup"};

enum Step : std::uint8_t { kRaw, kRecord, kCutRecord, kTwoRecords, kForm, kFlush, kSteps };

struct Stream {
    GstHarness* h;
    int form = 0;
    std::string text;  // everything the element gave out
};

// A record from the input: frame, up to 3 markers with states and awkward numbers.
whycomb::FrameRecord record_from(FuzzInput& in) {
    whycomb::FrameRecord r;
    r.frame = in.take<std::uint16_t>();
    r.pts_ns = in.take<std::uint8_t>() % 4 == 0 ? whycomb::FrameRecord::kNoPts : in.take<std::uint32_t>();
    r.width = in.take<std::uint16_t>();
    r.height = in.take<std::uint16_t>();
    const int n = in.take<std::uint8_t>() % 4;
    for (int i = 0; i < n; ++i) {
        whycomb::MarkerResult m;
        m.slot = i;
        m.id = in.take<std::uint8_t>();
        const int state = in.take<std::uint8_t>() % 3;
        m.state = state == 0 ? whycomb::TrackState::Lost : state == 1 ? whycomb::TrackState::Detected
                                                                     : whycomb::TrackState::Tracked;
        m.x = in.tricky_double(800);
        m.y = in.tricky_double(600);
        m.angle = in.tricky_double(3);
        m.a = m.b = in.tricky_double(11);
        m.confidence = in.take<std::uint8_t>() / 255.0;
        r.result.markers.push_back(m);
    }
    return r;
}

std::string encoded(const Stream& s, const whycomb::FrameRecord& r) {
    if (s.form == 0) {
        std::vector<std::uint8_t> klv;
        whycomb::encode_klv(r, klv);
        return std::string(klv.begin(), klv.end());
    }
    std::string json;
    whycomb::encode_json(r, json);
    if (s.form == 2) {  // as matroskademux escapes it
        std::string escaped;
        for (char c : json) escaped += c == '"' ? std::string("&quot;") : c == '&' ? std::string("&amp;") : std::string(1, c);
        return escaped;
    }
    return json;
}

// Pushes the bytes as one buffer; returns what the element gave out for it.
std::string push(Stream& s, const std::string& bytes) {
    // (An empty buffer is valid input; gst_buffer_new_memdup refuses a size of 0.)
    GstBuffer* b = bytes.empty() ? gst_buffer_new() : gst_buffer_new_memdup(bytes.data(), bytes.size());
    GST_BUFFER_PTS(b) = 0;
    CHECK(gst_harness_push(s.h, b) == GST_FLOW_OK);
    std::string out;
    while (GstBuffer* o = gst_harness_try_pull(s.h)) {
        GstMapInfo map;
        gst_buffer_map(o, &map, GST_MAP_READ);
        out.append(reinterpret_cast<const char*>(map.data), map.size);
        gst_buffer_unmap(o, &map);
        gst_buffer_unref(o);
    }
    s.text += out;
    return out;
}

// The rows a record must give (the header is counted apart). JSON has no infinity: a
// non-finite number is written as null and read as NaN.
std::string rows_of(const Stream& s, whycomb::FrameRecord r) {
    if (s.form != 0)
        for (whycomb::MarkerResult& m : r.result.markers)
            for (double* v : {&m.x, &m.y, &m.angle, &m.a, &m.b, &m.axis_angle, &m.confidence})
                if (!std::isfinite(*v)) *v = NAN;
    std::ostringstream rows;
    const double pts = r.pts_ns == whycomb::FrameRecord::kNoPts ? NAN : static_cast<double>(r.pts_ns) / GST_SECOND;
    whycomb::write_track_rows(rows, r.result, r.frame, pts);
    return rows.str();
}

std::string without_header(const std::string& out) {
    const std::string header = std::string(whycomb::track_csv_header()) + "\n";
    return out.compare(0, header.size(), header) == 0 ? out.substr(header.size()) : out;
}

void check_csv(const std::string& text) {
    const std::string header = std::string(whycomb::track_csv_header()) + "\n";
    if (text.empty()) return;
    CHECK(text.compare(0, header.size(), header) == 0);
    std::istringstream lines(text.substr(header.size()));
    std::string line;
    while (std::getline(lines, line)) {
        if (std::count(line.begin(), line.end(), ',') != 8) std::fprintf(stderr, "row: %s\n", line.c_str());
        CHECK(std::count(line.begin(), line.end(), ',') == 8);
    }
    CHECK(text.back() == '\n');
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    whycomb::fuzz::init_gstreamer_once();
    FuzzInput in(data, size);
    Stream s{gst_harness_new("whycombmetadec"), 0, {}};
    s.form = in.take<std::uint8_t>() % 3;
    gst_harness_set_src_caps_str(s.h, kForms[s.form]);
    for (int k = 0; k < kMaxSteps && in.rest_size() > 0; ++k) {
        switch (in.take<std::uint8_t>() % kSteps) {
            case kRaw: {
                const std::size_t length = in.take<std::uint16_t>() % 2048;  // before rest_size(): it moves the input on
                const std::size_t n = std::min(length, in.rest_size());
                std::string bytes(reinterpret_cast<const char*>(in.rest()), n);
                for (std::size_t i = 0; i < n; ++i) in.take<std::uint8_t>();
                push(s, bytes);
                break;
            }
            case kRecord: {
                const whycomb::FrameRecord r = record_from(in);
                const std::string got = without_header(push(s, encoded(s, r))), want = rows_of(s, r);
                if (got != want) std::fprintf(stderr, "form %d\ngot:  [%s]\nwant: [%s]\n", s.form, got.c_str(), want.c_str());
                CHECK(got == want);
                break;
            }
            case kCutRecord: {
                std::string bytes = encoded(s, record_from(in));
                bytes.resize(bytes.size() - std::min<std::size_t>(bytes.size(), 1 + in.take<std::uint8_t>()));
                push(s, bytes);
                break;
            }
            case kTwoRecords: {  // run together, or with junk between them
                const whycomb::FrameRecord a = record_from(in), b = record_from(in);
                std::string junk(in.take<std::uint8_t>() % 4, static_cast<char>(in.take<std::uint8_t>()));
                push(s, encoded(s, a) + junk + encoded(s, b));
                break;
            }
            case kForm:
                s.form = in.take<std::uint8_t>() % 3;
                gst_harness_set_src_caps_str(s.h, kForms[s.form]);
                break;
            default: {  // a flushing seek: a new segment follows, as the protocol asks
                gst_harness_push_event(s.h, gst_event_new_flush_start());
                gst_harness_push_event(s.h, gst_event_new_flush_stop(TRUE));
                GstSegment segment;
                gst_segment_init(&segment, GST_FORMAT_TIME);
                gst_harness_push_event(s.h, gst_event_new_segment(&segment));
                break;
            }
        }
    }
    // The stream still reads a whole record after whatever came before.
    const whycomb::FrameRecord last = record_from(in);
    CHECK(without_header(push(s, encoded(s, last))) == rows_of(s, last));
    check_csv(s.text);
    gst_harness_teardown(s.h);
    return 0;
}

namespace whycomb::fuzz {

std::vector<std::vector<std::uint8_t>> seed_inputs() {
    // Form, then steps; a record is frame (2 bytes), pts choice (+4 bytes), width, height
    // (2 each), a marker count and per marker id, state, five tricky doubles, confidence.
    const std::vector<std::vector<std::uint8_t>> seeds = {
        {0, kRecord, 5, 0, 1, 0, 0, 0, 64, 6, 48, 0, 1, 1, 1, 6, 100, 6, 100, 6, 64, 6, 70, 200,
         kCutRecord, 1, 0, 1, 40, 0, 0, 0, 64, 0, 48, 0, 0, 9, kRaw, 4, 0, 6, 14, 43, 52},
        {1, kRecord, 7, 0, 0, 0, 1, 0, 1, 0, 2, 2, 5, 2, 7, 80, 7, 90, 5, 6, 50, 6, 60, 128, kTwoRecords, 1, 0, 0, 0,
         0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 2, 120, kForm, 2, kRecord, 3, 0, 1, 0, 0, 0, 1, 0, 1, 0, 0},
        {2, kRaw, 12, 0, '{', '&', 'q', 'u', 'o', 't', ';', 'f', '&', '#', '3', '4', kFlush, kRecord, 1, 0, 0, 0, 0,
         0, 8, 0, 8, 0, 1, 1, 0, 6, 1, 6, 1, 6, 1, 6, 1, 0},
    };
    return seeds;
}

}  // namespace whycomb::fuzz
