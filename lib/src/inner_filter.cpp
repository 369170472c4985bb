#include "whycomb/inner_filter.h"

#include <algorithm>
#include <cmath>

namespace whycomb {

double inner_segment_d(const std::vector<Run>& runs, const Segment& inner, const Ellipse& outer) {
    // Eq. 1: rotate onto the major axis (c, s) and scale by the semi-axes.
    const double c = std::cos(outer.axis_angle), s = std::sin(outer.axis_angle);
    const double ia = 1.0 / outer.a, ib = 1.0 / outer.b;
    double d = 0;
    auto rho2 = [&](double x, double y) {
        const double dx = x - outer.x, dy = y - outer.y;
        const double u = (c * dx + s * dy) * ia;
        const double v = (-s * dx + c * dy) * ib;
        return u * u + v * v;
    };
    // The canonical radius is convex along a row, so a run's outermost pixel is one of its ends.
    for (std::size_t i = inner.run_begin; i < inner.run_end; ++i) {
        const Run& r = runs[i];
        d = std::max({d, rho2(r.x0, r.y), rho2(r.x1, r.y)});
    }
    return d;  // Eq. 2
}

InnerRange default_inner_range(MarkerFamily family) {
    // Chosen from the spread measured by `whycomb filter-study` (docs/method.md).
    if (family == MarkerFamily::WhyCon) return {0.10, 0.30};
    return {0.12, 0.80};
}

InnerRange effective_inner_range(const DetectorParams& p) {
    InnerRange r = default_inner_range(p.family);
    if (p.inner_d_min > 0) r.min = p.inner_d_min;
    if (p.inner_d_max > 0) r.max = p.inner_d_max;
    return r;
}

const char* to_string(FilterVerdict v) {
    switch (v) {
    case FilterVerdict::Accepted: return "accepted";
    case FilterVerdict::InnerTooSmall: return "inner-too-small";
    case FilterVerdict::InnerTooLarge: return "inner-too-large";
    case FilterVerdict::RadiusTooSmall: return "radius-too-small";
    }
    return "?";
}

FilterVerdict apply_inner_filter(const DetectorParams& p, double d, const Ellipse& outer) {
    const InnerRange r = effective_inner_range(p);
    if (d < r.min) return FilterVerdict::InnerTooSmall;
    if (d > r.max) return FilterVerdict::InnerTooLarge;
    if (outer.a < p.min_radius) return FilterVerdict::RadiusTooSmall;
    return FilterVerdict::Accepted;
}

}  // namespace whycomb
