#include "whycomb/conv_tracker.h"

#include <algorithm>
#include <cmath>

namespace whycomb {
namespace {

// Radial profile of the marker with the code teeth averaged (paper Fig. 6), R = 1.
double profile(MarkerFamily family, double r) {
    using namespace geometry;
    if (r > 1.0) return 1.0;  // paper margin
    if (family == MarkerFamily::WhyCon) return r <= kWhyConInnerRadius ? 1.0 : 0.0;
    if (r > kTeethOuterRadius) return 0.0;
    if (r > kCoreRadius) return 0.5;  // half of every code cell is white
    return 1.0;
}

// The code annulus is left out of the support with a margin: a symmetric kernel over the
// asymmetric teeth would pull the peak towards the black half-cells by up to half a pixel.
constexpr double kTeethGapInner = 0.28, kTeethGapOuter = 0.68;

}  // namespace

void ConvTracker::init(const Ellipse& marker, MarkerFamily family) {
    shape_ = marker;
    dx_.clear();
    dy_.clear();
    weights_.clear();
    offsets_.clear();
    offsets_stride_ = -1;
    const double a = std::max(marker.a, 2.0), b = std::max(marker.b, 2.0);
    const double c = std::cos(marker.axis_angle), s = std::sin(marker.axis_angle);
    // The support ends inside the paper margin so the comb around the sticker does not count.
    const double support = 0.5 * (1.0 + geometry::kPaperRadius);
    reach_ = static_cast<int>(std::ceil(a * support));
    constexpr int S = 3;  // supersampling of the kernel edges
    std::vector<double>& w = raw_;  // kept between inits: the fusion re-initialises every detection
    w.clear();
    for (int y = -reach_; y <= reach_; ++y)
        for (int x = -reach_; x <= reach_; ++x) {
            double acc = 0;
            int inside = 0;
            for (int j = 0; j < S; ++j)
                for (int i = 0; i < S; ++i) {
                    const double px = x - 0.5 + (i + 0.5) / S, py = y - 0.5 + (j + 0.5) / S;
                    const double u = (c * px + s * py) / a, v = (-s * px + c * py) / b;
                    const double r = std::sqrt(u * u + v * v);
                    if (r > support || (family == MarkerFamily::WhyCode && r > kTeethGapInner && r < kTeethGapOuter))
                        continue;
                    ++inside;
                    acc += profile(family, r);
                }
            if (inside < S * S) continue;  // whole pixels only, away from the code annulus
            dx_.push_back(x);
            dy_.push_back(y);
            w.push_back(acc / (S * S));
        }
    double mean = 0;
    for (double v : w) mean += v;
    mean /= static_cast<double>(w.size());
    double ss = 0;
    weights_.resize(w.size());
    for (std::size_t i = 0; i < w.size(); ++i) {
        weights_[i] = static_cast<float>(w[i] - mean);
        ss += (w[i] - mean) * (w[i] - mean);
    }
    weight_norm_ = std::sqrt(ss);
    offsets_.resize(w.size());  // filled per stride in match()
}

template <class Pixel>
double ConvTracker::score_impl(const ImageViewT<Pixel>& img, int x, int y) const {
    const std::uint8_t* base = reinterpret_cast<const std::uint8_t*>(img.row(y)) + x * sizeof(Pixel);
    double sw = 0, si = 0, sii = 0;
    const std::size_t n = weights_.size();
    for (std::size_t k = 0; k < n; ++k) {
        const double v = *reinterpret_cast<const Pixel*>(base + offsets_[k]);
        sw += weights_[k] * v;
        si += v;
        sii += v * v;
    }
    const double var = sii - si * si / static_cast<double>(n);
    if (!(var > 1e-9) || !(weight_norm_ > 0)) return 0;
    return sw / (weight_norm_ * std::sqrt(var));
}

// Byte offsets of the kernel's support for this row stride and pixel size, recomputed only when
// they change (a stream keeps its stride).
void ConvTracker::prepare_offsets(std::ptrdiff_t stride, std::size_t pixel_size) const {
    const std::ptrdiff_t px = static_cast<std::ptrdiff_t>(pixel_size);
    const std::ptrdiff_t key = stride * 4 + px;
    if (offsets_stride_ == key) return;
    for (std::size_t k = 0; k < dx_.size(); ++k) offsets_[k] = dy_[k] * stride + dx_[k] * px;
    offsets_stride_ = key;
}

template <class Pixel>
ConvMatch ConvTracker::match_impl(const ImageViewT<Pixel>& img, double px, double py, double half) const {
    ConvMatch best;
    prepare_offsets(img.stride_bytes, sizeof(Pixel));
    const int x0 = std::max(reach_, static_cast<int>(std::floor(px - half)));
    const int x1 = std::min(img.width - 1 - reach_, static_cast<int>(std::ceil(px + half)));
    const int y0 = std::max(reach_, static_cast<int>(std::floor(py - half)));
    const int y1 = std::min(img.height - 1 - reach_, static_cast<int>(std::ceil(py + half)));
    if (x0 > x1 || y0 > y1) return best;

    // Coarse pass on a 2-px grid: the correlation peak of a marker is wider than 2 px.
    double top = -2;
    int bx = x0, by = y0;
    for (int y = y0; y <= y1; y += 2)
        for (int x = x0; x <= x1; x += 2) {
            const double s = score_impl(img, x, y);
            if (s > top) { top = s; bx = x; by = y; }
        }
    // Fine pass around the coarse peak, then around the fine peak until it stops moving.
    for (int iter = 0; iter < 4; ++iter) {
        const int cx = bx, cy = by;
        for (int y = std::max(y0, cy - 1); y <= std::min(y1, cy + 1); ++y)
            for (int x = std::max(x0, cx - 1); x <= std::min(x1, cx + 1); ++x) {
                if (x == cx && y == cy) continue;
                const double s = score_impl(img, x, y);
                if (s > top) { top = s; bx = x; by = y; }
            }
        if (bx == cx && by == cy) break;
    }
    best.valid = true;
    best.score = top;
    best.x = bx;
    best.y = by;
    // Sub-pixel peak: a parabola through the neighbours on each axis.
    auto vertex = [](double l, double c, double r) {
        const double den = l - 2 * c + r;
        if (!(den < 0)) return 0.0;
        return std::clamp(0.5 * (l - r) / den, -0.5, 0.5);
    };
    if (bx - 1 >= reach_ && bx + 1 <= img.width - 1 - reach_)
        best.x += vertex(score_impl(img, bx - 1, by), top, score_impl(img, bx + 1, by));
    if (by - 1 >= reach_ && by + 1 <= img.height - 1 - reach_)
        best.y += vertex(score_impl(img, bx, by - 1), top, score_impl(img, bx, by + 1));
    return best;
}

ConvMatch ConvTracker::match(const ImageView& image, double px, double py, double half_window) const {
    if (!initialised() || image.empty()) return {};
    if (image.format == PixelFormat::Gray8) return match_impl(image.as8(), px, py, half_window);
    return match_impl(image.as16(), px, py, half_window);
}

double ConvTracker::score_at(const ImageView& image, int x, int y) const {
    if (!initialised() || image.empty()) return 0;
    if (x < reach_ || y < reach_ || x >= image.width - reach_ || y >= image.height - reach_) return 0;
    if (image.format == PixelFormat::Gray8) {
        prepare_offsets(image.stride_bytes, 1);
        return score_impl(image.as8(), x, y);
    }
    prepare_offsets(image.stride_bytes, 2);
    return score_impl(image.as16(), x, y);
}

}  // namespace whycomb
