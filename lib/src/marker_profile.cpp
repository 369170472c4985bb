#include "whycomb/marker_profile.h"

#include <algorithm>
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

    // Outer edge: where each ray from 0.8 R to 1.25 R first rises through the threshold,
    // interpolated between samples a quarter pixel apart.
    constexpr int kRays = 24;
    const double step = 0.25 / e.a;
    double sum = 0, sum2 = 0;
    int crossings = 0;
    for (int k = 0; k < kRays; ++k) {
        const double t = 2 * M_PI * k / kRays;
        const double dx = e.a * std::cos(t) * ux - e.b * std::sin(t) * uy;
        const double dy = e.a * std::cos(t) * uy + e.b * std::sin(t) * ux;
        double prev = -1, prev_f = 0;
        for (double f = 0.8; f <= 1.25; f += step) {
            const double x = e.x + f * dx, y = e.y + f * dy;
            if (x < 0 || y < 0 || x > img.width - 1 || y > img.height - 1) break;
            const int x0 = static_cast<int>(x), y0 = static_cast<int>(y);
            const int x1 = std::min(x0 + 1, img.width - 1), y1 = std::min(y0 + 1, img.height - 1);
            const double fx = x - x0, fy = y - y0;
            const double v = (img.at(x0, y0) * (1 - fx) + img.at(x1, y0) * fx) * (1 - fy) +
                             (img.at(x0, y1) * (1 - fx) + img.at(x1, y1) * fx) * fy;
            if (prev >= 0 && prev < thr && v >= thr) {
                const double r = prev_f + (f - prev_f) * (thr - prev) / (v - prev);
                sum += r;
                sum2 += r * r;
                ++crossings;
                break;
            }
            prev = v;
            prev_f = f;
        }
    }
    if (crossings >= kRays / 2) {
        const double mean = sum / crossings;
        p.edge_rms = std::sqrt(std::max(0.0, sum2 / crossings - mean * mean)) / mean;
    } else {
        p.edge_rms = NAN;
    }
    return p;
}

}  // namespace

MarkerProfile measure_profile(const ImageView& image, const Ellipse& outer, MarkerFamily family, double threshold) {
    if (image.empty()) return {};
    if (image.format == PixelFormat::Gray8) return measure(image.as8(), outer, family, threshold);
    return measure(image.as16(), outer, family, threshold);
}

}  // namespace whycomb
