// The tracking CSV rows (lib/io/track_csv.h), shared by `whycomb track`, the element's sidecar
// and whycombmetadec: the formats of each kind of row, and rows of any length.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "track_csv.h"

namespace whycomb {
namespace {

TEST(TrackCsv, RowsOfEachKind) {
    FrameResult r;
    std::ostringstream out;
    write_track_rows(out, r, 4, 0.4);
    EXPECT_EQ(out.str(), "4,0.400000,0,lost,,,,,0\n");

    MarkerResult seen;
    seen.id = 3;
    seen.state = TrackState::Tracked;
    seen.x = 230.3704;
    seen.y = 120.2086;
    seen.angle = -0.00341;
    seen.a = 18.0524;
    seen.confidence = 0.8754;
    MarkerResult lost;
    lost.id = 5;
    lost.slot = 1;
    lost.confidence = 0.25;
    r.markers = {seen, lost};
    out.str("");
    write_track_rows(out, r, 12, NAN);
    EXPECT_EQ(out.str(), "12,nan,3,tracked,230.370,120.209,-0.0034,18.052,0.875\n12,nan,5,lost,,,,,0.250\n");
}

TEST(TrackCsv, HugeNumbersGiveWholeRows) {
    // Found by the metadec fuzzer: a record read from a damaged file with a radius of 1e300
    // printed 300 digits, and the row was cut at 256 bytes, without its end of line.
    FrameResult r;
    MarkerResult m;
    m.state = TrackState::Detected;
    m.x = -1.7e308;
    m.y = 1e300;
    m.angle = 1e200;
    m.a = 1e300;
    m.confidence = 1e300;
    r.markers = {m, m};
    std::ostringstream out;
    write_track_rows(out, r, 1, 1.8e10);
    const std::string text = out.str();
    EXPECT_GT(text.size(), 2000u);
    std::istringstream lines(text);
    std::string line;
    int rows = 0;
    while (std::getline(lines, line)) {
        ++rows;
        EXPECT_EQ(std::count(line.begin(), line.end(), ','), 8) << line.substr(0, 80);
        EXPECT_EQ(line.substr(line.size() - 4), ".000");  // the confidence, whole
    }
    EXPECT_EQ(rows, 2);
    EXPECT_EQ(text.back(), '\n');
}

}  // namespace
}  // namespace whycomb
