#include "track_csv.h"

#include <cstdio>

namespace whycomb {

const char* track_csv_header() { return "frame,pts,id,state,x,y,angle,radius,confidence"; }

void write_track_rows(std::ostream& out, const FrameResult& r, std::uint64_t frame, double pts) {
    char line[256];
    if (r.markers.empty()) {
        std::snprintf(line, sizeof line, "%llu,%.6f,0,lost,,,,,0\n", static_cast<unsigned long long>(frame), pts);
        out << line;
        return;
    }
    for (const MarkerResult& m : r.markers) {
        if (m.state == TrackState::Lost)
            std::snprintf(line, sizeof line, "%llu,%.6f,%d,lost,,,,,%.3f\n", static_cast<unsigned long long>(frame),
                          pts, m.id, m.confidence);
        else
            std::snprintf(line, sizeof line, "%llu,%.6f,%d,%s,%.3f,%.3f,%.4f,%.3f,%.3f\n",
                          static_cast<unsigned long long>(frame), pts, m.id, to_string(m.state), m.x, m.y, m.angle,
                          m.a, m.confidence);
        out << line;
    }
}

}  // namespace whycomb
