#include "whycomb/marker_geometry.h"

#include <cmath>

namespace whycomb {

bool parse_family(const std::string& s, MarkerFamily& out) {
    if (s == "whycode") { out = MarkerFamily::WhyCode; return true; }
    if (s == "whycon") { out = MarkerFamily::WhyCon; return true; }
    return false;
}

double inner_area_fraction(MarkerFamily family) {
    using namespace geometry;
    if (family == MarkerFamily::WhyCon) return kWhyConInnerRadius * kWhyConInnerRadius;
    // Core plus half of the code annulus: every bit is half white.
    const double core = kCoreRadius * kCoreRadius;
    return core + 0.5 * (kTeethOuterRadius * kTeethOuterRadius - core);
}

double inner_outer_radius(MarkerFamily family) {
    return family == MarkerFamily::WhyCon ? geometry::kWhyConInnerRadius : geometry::kTeethOuterRadius;
}

double marker_reflectance(MarkerFamily family, int bits, std::uint32_t word, double u, double v) {
    using namespace geometry;
    const double r = std::hypot(u, v);
    if (r > 1.0) return 1.0;
    if (family == MarkerFamily::WhyCon) return r <= kWhyConInnerRadius ? 1.0 : 0.0;
    if (r > kTeethOuterRadius) return 0.0;
    if (r <= kCoreRadius) return 1.0;
    // Angle turning from +x towards -y (counter-clockwise as printed with y down), in half-cells.
    double psi = std::atan2(-v, u);
    if (psi < 0) psi += 2.0 * M_PI;
    const int half = static_cast<int>(psi / (M_PI / bits)) % (2 * bits);
    const int bit_index = half / 2;
    const bool bit = (word >> (bits - 1 - bit_index)) & 1u;
    const bool first_half = (half % 2) == 0;
    const bool black = bit ? !first_half : first_half;
    return black ? 0.0 : 1.0;
}

}  // namespace whycomb
