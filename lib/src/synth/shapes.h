// Anti-aliased coverage of simple shapes, shared by the comb and bee renderers. Shapes are
// described by a signed distance in pixels (negative inside); a pixel's coverage ramps over one
// pixel across the edge, which is what a box-filtered edge looks like.
#pragma once

#include <algorithm>
#include <cmath>

namespace whycomb::synth {

inline double smoothstep(double edge0, double edge1, double x) {
    const double t = std::clamp((x - edge0) / (edge1 - edge0), 0.0, 1.0);
    return t * t * (3 - 2 * t);
}

inline double coverage(double signed_distance_px) {
    return std::clamp(0.5 - signed_distance_px, 0.0, 1.0);
}

// Signed distance of (u, v) to the ellipse of semi-axes a, b (same unit), to first order in the
// distance: exact on the axes and at the edge, which is all the anti-aliasing needs.
inline double ellipse_distance(double u, double v, double a, double b) {
    const double ia2 = 1 / (a * a), ib2 = 1 / (b * b);
    const double rho = std::sqrt(u * u * ia2 + v * v * ib2);
    const double grad = std::sqrt(u * u * ia2 * ia2 + v * v * ib2 * ib2);
    if (!(grad > 1e-12)) return -std::min(a, b);
    return (rho - 1) * rho / grad;
}

// Polynomial smooth minimum: rounds the corner where two distance fields meet over `k`.
inline double smooth_min(double a, double b, double k) {
    const double h = std::max(k - std::abs(a - b), 0.0) / k;
    return std::min(a, b) - h * h * k * 0.25;
}

}  // namespace whycomb::synth
