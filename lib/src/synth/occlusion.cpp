// How much of the marker the bees drawn over it leave visible.
#include "whycomb/synth_hive.h"

#include <cmath>

namespace whycomb::synth {

OcclusionMask::OcclusionMask(const MarkerPose& marker) {
    const double reach = marker.radius + 1;
    x0_ = static_cast<int>(std::floor(marker.x - reach));
    y0_ = static_cast<int>(std::floor(marker.y - reach));
    w_ = static_cast<int>(std::ceil(marker.x + reach)) - x0_ + 1;
    h_ = static_cast<int>(std::ceil(marker.y + reach)) - y0_ + 1;
    alpha_.assign(static_cast<std::size_t>(w_) * h_, 0.f);
}

void OcclusionMask::cover(int x, int y, float a) {
    float& o = alpha_[index(x, y)];
    o = o + a * (1 - o);
}

double visible_fraction(const MarkerPose& m, const OcclusionMask& mask, int image_width, int image_height) {
    // The disc in marker units is u^2 + v^2 <= 1 with (u, v) = A^-1 (p - c), A as in
    // draw_marker: the tilt T (shortening tilt_axis by cos(tilt)) after the rotation, times R.
    const double ca = std::cos(m.angle), sa = std::sin(m.angle);
    const double ct = std::cos(m.tilt_axis), st = std::sin(m.tilt_axis), k = std::cos(m.tilt);
    const double t00 = 1 + (k - 1) * ct * ct, t01 = (k - 1) * ct * st, t11 = 1 + (k - 1) * st * st;
    const double a00 = m.radius * (t00 * ca + t01 * sa), a01 = m.radius * (-t00 * sa + t01 * ca);
    const double a10 = m.radius * (t01 * ca + t11 * sa), a11 = m.radius * (-t01 * sa + t11 * ca);
    const double det = a00 * a11 - a01 * a10;
    if (!(std::abs(det) > 1e-12)) return 0;
    const double i00 = a11 / det, i01 = -a01 / det, i10 = -a10 / det, i11 = a00 / det;

    constexpr int S = 8;  // samples per pixel side for the disc's partial pixels
    double disc = 0, seen = 0;
    for (int y = mask.y0(); y < mask.y0() + mask.height(); ++y)
        for (int x = mask.x0(); x < mask.x0() + mask.width(); ++x) {
            int inside = 0;
            for (int j = 0; j < S; ++j)
                for (int i = 0; i < S; ++i) {
                    const double px = x - 0.5 + (i + 0.5) / S - m.x, py = y - 0.5 + (j + 0.5) / S - m.y;
                    const double u = i00 * px + i01 * py, v = i10 * px + i11 * py;
                    inside += u * u + v * v <= 1;
                }
            if (inside == 0) continue;
            const double w = double(inside) / (S * S);
            const bool in_image = x >= 0 && y >= 0 && x < image_width && y < image_height;
            disc += w;
            if (in_image) seen += w * (1 - mask.at(x, y));
        }
    return disc > 0 ? seen / disc : 0;
}

}  // namespace whycomb::synth
