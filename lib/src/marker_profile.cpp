#include "whycomb/marker_profile.h"

#include <array>
#include <cmath>

namespace whycomb {
namespace {

template <class Pixel>
MarkerProfile measure(const ImageViewT<Pixel>& img, const Ellipse& e, MarkerFamily family, double thr) {
    // Radii in units of R, inside the printed regions by a margin that blur and threshold
    // shifts cannot cross: the core ends at 0.343 R (WhyCon: 0.41 R), the ring spans 0.6-1 R.
    const std::array<double, 2> core =
        family == MarkerFamily::WhyCon ? std::array<double, 2>{0.12, 0.25} : std::array<double, 2>{0.1, 0.2};
    const std::array<double, 2> ring =
        family == MarkerFamily::WhyCon ? std::array<double, 2>{0.62, 0.8} : std::array<double, 2>{0.74, 0.86};
    constexpr int kAngles = 16;
    const double ux = std::cos(e.axis_angle), uy = std::sin(e.axis_angle);
    int core_n = 0, core_hit = 0, ring_n = 0, ring_hit = 0;
    auto sample = [&](double f, double t, bool want_bright) {
        const double x = e.x + f * (e.a * std::cos(t) * ux - e.b * std::sin(t) * uy);
        const double y = e.y + f * (e.a * std::cos(t) * uy + e.b * std::sin(t) * ux);
        const int xi = static_cast<int>(std::lround(x)), yi = static_cast<int>(std::lround(y));
        if (xi < 0 || yi < 0 || xi >= img.width || yi >= img.height) return;
        const bool bright = img.at(xi, yi) >= thr;
        if (want_bright) { ++core_n; core_hit += bright; }
        else { ++ring_n; ring_hit += !bright; }
    };
    sample(0, 0, true);
    for (int k = 0; k < kAngles; ++k) {
        const double t = 2 * M_PI * (k + 0.5 * (k % 2)) / kAngles;
        for (double f : core) sample(f, t, true);
        for (double f : ring) sample(f, t, false);
    }
    MarkerProfile p;
    p.core_bright = core_n ? double(core_hit) / core_n : 0;
    p.ring_dark = ring_n ? double(ring_hit) / ring_n : 0;
    return p;
}

}  // namespace

MarkerProfile measure_profile(const ImageView& image, const Ellipse& outer, MarkerFamily family, double threshold) {
    if (image.empty()) return {};
    if (image.format == PixelFormat::Gray8) return measure(image.as8(), outer, family, threshold);
    return measure(image.as16(), outer, family, threshold);
}

}  // namespace whycomb
