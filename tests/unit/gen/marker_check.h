// Shared by the marker generator tests: detect one marker and compare it with what was printed.
#pragma once

#include "whycomb/circle_detector.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace whycomb::test {

// What a printed marker should read as.
struct Expected {
    int id = 0;           // 0 for WhyCon
    double angle = 0;     // radians
    double x = 0, y = 0;  // centre, px (pixel-centre convention)
    double radius = 0;    // outer black radius, px
};

// Tolerances: rendered and rasterised stickers are clean, so these are tight.
constexpr double kAngleTol = 0.03;   // rad (1.7 deg; a 8-bit half-cell is 22.5 deg)
constexpr double kCentreTol = 0.25;  // px
constexpr double kRadiusTol = 0.6;   // px

// Empty when the single detection matches, else a line saying what was seen; `what` names the case.
inline std::string check_marker(CircleDetector& detector, const ImageView& image, const Expected& e,
                                const std::string& what, double* angle_error = nullptr) {
    const std::vector<Detection> found = detector.detect(image);
    if (found.size() != 1) return what + ": " + std::to_string(found.size()) + " detections";
    const Detection& d = found[0];
    const double da = std::remainder(d.angle - e.angle, 2 * M_PI);
    if (angle_error) *angle_error = std::max(*angle_error, std::abs(da));
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  ": id %d (want %d), angle %+.4f (want %+.4f), centre (%.3f, %.3f) (want (%.3f, %.3f)), "
                  "radius %.3f (want %.3f)",
                  d.id, e.id, d.angle, e.angle, d.x, d.y, e.x, e.y, d.radius(), e.radius);
    const bool ok = d.id == e.id && (e.id == 0 || std::abs(da) <= kAngleTol) &&
                    std::abs(d.x - e.x) <= kCentreTol && std::abs(d.y - e.y) <= kCentreTol &&
                    std::abs(d.radius() - e.radius) <= kRadiusTol;
    return ok ? std::string() : what + buf;
}

inline std::string join(const std::vector<std::string>& lines) {
    std::string s;
    for (const std::string& l : lines) s += l + "\n";
    return s;
}

}  // namespace whycomb::test
