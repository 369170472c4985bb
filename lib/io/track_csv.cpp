#include "track_csv.h"

#include <cstdarg>
#include <cstdio>
#include <string>

namespace whycomb {

namespace {

// printf into the stream, whatever the length: a number of 1e300 prints 300 digits (found by
// the metadec fuzzer: rows read from a damaged recording were cut at 256 bytes).
[[gnu::format(printf, 2, 3)]] void print_row(std::ostream& out, const char* format, ...) {
    char line[256];
    va_list args;
    va_start(args, format);
    va_list again;
    va_copy(again, args);
    const int n = std::vsnprintf(line, sizeof line, format, args);
    va_end(args);
    if (n >= 0 && static_cast<std::size_t>(n) < sizeof line) {
        out.write(line, n);
    } else if (n > 0) {
        std::string longer(static_cast<std::size_t>(n) + 1, '\0');
        std::vsnprintf(longer.data(), longer.size(), format, again);
        out.write(longer.data(), n);
    }
    va_end(again);
}

}  // namespace

const char* track_csv_header() { return "frame,pts,id,state,x,y,angle,radius,confidence"; }

void write_track_rows(std::ostream& out, const FrameResult& r, std::uint64_t frame, double pts) {
    if (r.markers.empty()) {
        print_row(out, "%llu,%.6f,0,lost,,,,,0\n", static_cast<unsigned long long>(frame), pts);
        return;
    }
    for (const MarkerResult& m : r.markers) {
        if (m.state == TrackState::Lost)
            print_row(out, "%llu,%.6f,%d,lost,,,,,%.3f\n", static_cast<unsigned long long>(frame), pts, m.id,
                      m.confidence);
        else
            print_row(out, "%llu,%.6f,%d,%s,%.3f,%.3f,%.4f,%.3f,%.3f\n", static_cast<unsigned long long>(frame), pts,
                      m.id, to_string(m.state), m.x, m.y, m.angle, m.a, m.confidence);
    }
}

}  // namespace whycomb
