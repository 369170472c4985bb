// A connected segment of the thresholded image, as horizontal runs with its moment sums.
#pragma once

#include <cstdint>
#include <vector>

namespace whycomb {

struct Run {
    std::int32_t y, x0, x1;  // pixels x0..x1 inclusive on row y
};

struct Moments {
    double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0, syy = 0;

    void add_run(const Run& r) {
        const double len = r.x1 - r.x0 + 1.0;
        const double a = r.x0, b = r.x1;
        const double sum_x = len * (a + b) * 0.5;
        // sum of x^2 for x = a..b, closed form
        const double sum_xx = (b * (b + 1) * (2 * b + 1) - (a - 1) * a * (2 * a - 1)) / 6.0;
        n += len;
        sx += sum_x;
        sy += len * r.y;
        sxx += sum_xx;
        sxy += sum_x * r.y;
        syy += len * double(r.y) * r.y;
    }
    Moments& operator+=(const Moments& o) {
        n += o.n; sx += o.sx; sy += o.sy; sxx += o.sxx; sxy += o.sxy; syy += o.syy;
        return *this;
    }
    double cx() const { return sx / n; }
    double cy() const { return sy / n; }
    // Central second moments (covariance of the pixel centres).
    double cxx() const { return sxx / n - cx() * cx(); }
    double cxy() const { return sxy / n - cx() * cy(); }
    double cyy() const { return syy / n - cy() * cy(); }
};

struct Segment {
    Moments m;
    int min_x = 0, max_x = 0, min_y = 0, max_y = 0;  // inclusive bounding box
    std::size_t run_begin = 0, run_end = 0;          // range in the detector's run store
    bool complete = true;  // false when the fill stopped early (too large) or runs were dropped
    int width() const { return max_x - min_x + 1; }
    int height() const { return max_y - min_y + 1; }
};

}  // namespace whycomb
