#include "whycomb/body_tracker.h"

#include "make_room.h"

#include <algorithm>
#include <cmath>

namespace whycomb {

template <class Pixel>
void BodyTracker::capture_impl(const ImageViewT<Pixel>& img, int cx, int cy) {
    const int n = 2 * (half_ / step_) + 1;
    const std::size_t count = static_cast<std::size_t>(n) * n;
    detail::make_room(values_, count);
    detail::make_room(weights_, count);
    values_.resize(count);
    weights_.resize(count);
    // Gaussian weights: the queen and the bees on her count most, the static comb at the
    // patch's border least (it would hold the match back while she walks).
    const double sigma = 0.5 * half_;
    double sum = 0, wsum = 0;
    std::size_t k = 0;
    for (int j = 0; j < n; ++j) {
        const Pixel* row = img.row(cy - half_ + j * step_);
        const double dy = (j * step_ - half_) / sigma;
        for (int i = 0; i < n; ++i, ++k) {
            const double dx = (i * step_ - half_) / sigma;
            weights_[k] = static_cast<float>(std::exp(-0.5 * (dx * dx + dy * dy)));
            values_[k] = static_cast<float>(row[cx - half_ + i * step_]);
            sum += double(weights_[k]) * values_[k];
            wsum += weights_[k];
        }
    }
    const double mean = sum / wsum;
    double sq = 0;
    for (k = 0; k < count; ++k) {
        const double t = values_[k] - mean;
        sq += weights_[k] * t * t;
        values_[k] = static_cast<float>(weights_[k] * t);  // stored as w * (t - mean_w)
    }
    weight_sum_ = wsum;
    mean_ = mean;
    norm_ = std::sqrt(sq);
    if (!(norm_ > 0)) values_.clear();  // a flat patch cannot be followed
}

void BodyTracker::capture(const ImageView& image, double x, double y, int half, int step) {
    values_.clear();
    half_ = std::max(1, half);
    step_ = std::clamp(step, 1, half_);
    half_ -= half_ % step_;
    const int cx = static_cast<int>(std::lround(x)), cy = static_cast<int>(std::lround(y));
    if (image.empty() || cx - half_ < 0 || cy - half_ < 0 || cx + half_ >= image.width || cy + half_ >= image.height)
        return;
    // The reported position is sub-pixel, the patch whole-pixel: keep the difference.
    frac_x_ = x - cx;
    frac_y_ = y - cy;
    if (image.format == PixelFormat::Gray8) capture_impl(image.as8(), cx, cy);
    else capture_impl(image.as16(), cx, cy);
}

template <class Pixel>
ConvMatch BodyTracker::match_impl(const ImageViewT<Pixel>& img, int x0, int y0, int shift) const {
    const int n = 2 * (half_ / step_) + 1;
    // Weighted ZNCC: sum w t' v / sqrt(sum w t'^2 * sum w (v - mean_w v)^2), t' the template
    // less its weighted mean (values_ holds w t'; its weighted sum is zero, so v needs no centring).
    auto score = [&](int cx, int cy) {
        if (cx - half_ < 0 || cy - half_ < 0 || cx + half_ >= img.width || cy + half_ >= img.height) return -2.0;
        double s = 0, si = 0, sii = 0;
        std::size_t k = 0;
        for (int j = 0; j < n; ++j) {
            const Pixel* row = img.row(cy - half_ + j * step_) + (cx - half_);
            float acc = 0, ai = 0, aii = 0;
            for (int i = 0; i < n; ++i, ++k) {
                const float v = static_cast<float>(row[i * step_]);
                const float wv = weights_[k] * v;
                acc += v * values_[k];
                ai += wv;
                aii += wv * v;
            }
            s += acc;
            si += ai;
            sii += aii;
        }
        const double var = sii - si * si / weight_sum_;
        return var > 0 ? s / (std::sqrt(var) * norm_) : 0.0;
    };
    ConvMatch best;
    double top = -2;
    int bx = x0, by = y0;
    for (int dy = -shift; dy <= shift; ++dy)
        for (int dx = -shift; dx <= shift; ++dx) {
            const double sc = score(x0 + dx, y0 + dy);
            if (sc > top) { top = sc; bx = x0 + dx; by = y0 + dy; }
        }
    if (top < -1) return best;
    best.valid = true;
    best.score = top;
    auto vertex = [](double l, double c, double r) {
        const double den = l - 2 * c + r;
        return den < 0 && l > -2 && r > -2 ? std::clamp(0.5 * (l - r) / den, -0.5, 0.5) : 0.0;
    };
    best.x = bx + frac_x_ + vertex(score(bx - 1, by), top, score(bx + 1, by));
    best.y = by + frac_y_ + vertex(score(bx, by - 1), top, score(bx, by + 1));
    return best;
}

ConvMatch BodyTracker::match(const ImageView& image, double px, double py, int shift) const {
    if (values_.empty() || image.empty()) return {};
    shift = std::max(0, shift);
    const int x0 = static_cast<int>(std::lround(px - frac_x_)), y0 = static_cast<int>(std::lround(py - frac_y_));
    if (image.format == PixelFormat::Gray8) return match_impl(image.as8(), x0, y0, shift);
    return match_impl(image.as16(), x0, y0, shift);
}

template <class Pixel>
double BodyTracker::brightness_impl(const ImageViewT<Pixel>& img, int cx, int cy) const {
    if (cx - half_ < 0 || cy - half_ < 0 || cx + half_ >= img.width || cy + half_ >= img.height) return NAN;
    const int n = 2 * (half_ / step_) + 1;
    double sum = 0;
    std::size_t k = 0;
    for (int j = 0; j < n; ++j) {
        const Pixel* row = img.row(cy - half_ + j * step_) + (cx - half_);
        for (int i = 0; i < n; ++i, ++k) sum += double(weights_[k]) * row[i * step_];
    }
    return sum / weight_sum_;
}

double BodyTracker::brightness_at(const ImageView& image, double x, double y) const {
    if (values_.empty() || image.empty()) return NAN;
    const int cx = static_cast<int>(std::lround(x - frac_x_)), cy = static_cast<int>(std::lround(y - frac_y_));
    if (image.format == PixelFormat::Gray8) return brightness_impl(image.as8(), cx, cy);
    return brightness_impl(image.as16(), cx, cy);
}

}  // namespace whycomb
