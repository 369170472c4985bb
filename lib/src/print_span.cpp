#include "whycomb/print_span.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace whycomb {
namespace {

constexpr double kInnerRadii = 1.5;  // beyond the sticker's paper rim
constexpr double kOuterRadii = 4.0;
constexpr int kSamplesPerRadius = 6;  // a grid of a sixth of a radius: ~1800 samples whatever the size
constexpr std::size_t kMinSamples = 100;

template <class Pixel>
double span(const ImageViewT<Pixel>& img, int max_value, const Detection& d) {
    const double r = d.radius();
    if (!(r > 0) || !(d.contrast > 0)) return NAN;
    const double step = std::max(1.0, r / kSamplesPerRadius);
    const int n = static_cast<int>(std::ceil(kOuterRadii * r / step));
    thread_local std::vector<int> v;  // reused: no allocation per call once grown
    v.clear();
    for (int j = -n; j <= n; ++j) {
        const int y = static_cast<int>(std::lround(d.y + j * step));
        if (y < 0 || y >= img.height) continue;
        const Pixel* row = img.row(y);
        for (int i = -n; i <= n; ++i) {
            const double q = std::hypot(i, j) * step / r;
            if (q < kInnerRadii || q > kOuterRadii) continue;
            const int x = static_cast<int>(std::lround(d.x + i * step));
            if (x >= 0 && x < img.width) v.push_back(row[x]);
        }
    }
    if (v.size() < kMinSamples) return NAN;
    const std::size_t lo = v.size() / 20, hi = v.size() - 1 - v.size() / 20;
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(lo), v.end());
    const int p5 = v[lo];
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(hi), v.end());
    const int p95 = v[hi];
    if (p95 <= p5) return NAN;
    return d.contrast / (double(p95 - p5) / max_value);
}

}  // namespace

double print_span(const ImageView& image, const Detection& detection) {
    if (image.empty()) return NAN;
    if (image.format == PixelFormat::Gray8) return span(image.as8(), image.max_value(), detection);
    return span(image.as16(), image.max_value(), detection);
}

}  // namespace whycomb
