#include "whycomb/edge_tracker.h"

#include "whycomb/marker_geometry.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <utility>

namespace whycomb {

void EdgeRingTracker::init(const Ellipse& marker, const ImageView& image) {
    shape_ = marker;
    dx_.clear();
    dy_.clear();
    nx_.clear();
    ny_.clear();
    reference_ = 0;
    const double a = std::max(marker.a, 2.0), b = std::max(marker.b, 2.0);
    const double c = std::cos(marker.axis_angle), s = std::sin(marker.axis_angle);
    // One sample per pixel of each edge, on the pixel it falls in; its normal is the ellipse's.
    // The outer edge (dark ring to white paper) points outwards, the sticker's rim (white paper
    // to the comb or a bee) inwards: a dark bee head matches the first ring only. (The code
    // annulus' edges were tried too: too faint on blurred 20-px markers to help.)
    std::set<std::pair<int, int>> seen;
    auto add_ring = [&](double scale, double sign) {
        const int n = std::max(16, static_cast<int>(std::ceil(2 * M_PI * a * scale)));
        for (int k = 0; k < n; ++k) {
            const double t = 2 * M_PI * k / n;
            const double ex = scale * a * std::cos(t), ey = scale * b * std::sin(t);
            const double x = c * ex - s * ey, y = s * ex + c * ey;
            const double mx = b * std::cos(t), my = a * std::sin(t);  // normal in the ellipse frame
            const double norm = std::hypot(mx, my);
            const int ix = static_cast<int>(std::lround(x)), iy = static_cast<int>(std::lround(y));
            if (!seen.insert({ix, iy}).second) continue;
            dx_.push_back(ix);
            dy_.push_back(iy);
            nx_.push_back(static_cast<float>(sign * (c * mx - s * my) / norm));
            ny_.push_back(static_cast<float>(sign * (s * mx + c * my) / norm));
        }
    };
    add_ring(1.0, 1.0);
    add_ring(geometry::kPaperRadius, -1.0);
    reach_ = static_cast<int>(std::ceil(a * geometry::kPaperRadius)) + 2;
    // The full edge strength, at the detection (best of the integer positions around it).
    ConvMatch m;
    reference_ = 1.0;
    m = match(image, marker.x, marker.y, 1.0);
    reference_ = m.valid && m.score > 0 ? m.score : 0;
}

template <class Pixel>
double EdgeRingTracker::score_at(const ImageViewT<Pixel>& img, int x, int y) const {
    double sum = 0;
    for (std::size_t k = 0; k < dx_.size(); ++k) {
        const int px = x + dx_[k], py = y + dy_[k];
        const Pixel* row = img.row(py);
        const double gx = 0.5 * (double(row[px + 1]) - double(row[px - 1]));
        const double gy = 0.5 * (double(img.row(py + 1)[px]) - double(img.row(py - 1)[px]));
        const double g = gx * nx_[k] + gy * ny_[k];
        if (g > 0) sum += g;
    }
    return sum / static_cast<double>(dx_.size());
}

template <class Pixel>
ConvMatch EdgeRingTracker::match_impl(const ImageViewT<Pixel>& img, double px, double py, double half) const {
    ConvMatch best;
    const int x0 = std::max(reach_, static_cast<int>(std::floor(px - half)));
    const int x1 = std::min(img.width - 1 - reach_, static_cast<int>(std::ceil(px + half)));
    const int y0 = std::max(reach_, static_cast<int>(std::floor(py - half)));
    const int y1 = std::min(img.height - 1 - reach_, static_cast<int>(std::ceil(py + half)));
    if (x0 > x1 || y0 > y1) return best;
    double top = -1;
    int bx = x0, by = y0;
    for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) {
            const double s = score_at(img, x, y);
            if (s > top) { top = s; bx = x; by = y; }
        }
    best.valid = true;
    best.x = bx;
    best.y = by;
    best.score = top / reference_;
    // Sub-pixel peak from a parabola through the neighbours on each axis.
    auto vertex = [](double l, double c, double r) {
        const double den = l - 2 * c + r;
        return den < 0 ? std::clamp(0.5 * (l - r) / den, -0.5, 0.5) : 0.0;
    };
    if (bx > reach_ && bx < img.width - 1 - reach_)
        best.x += vertex(score_at(img, bx - 1, by), top, score_at(img, bx + 1, by));
    if (by > reach_ && by < img.height - 1 - reach_)
        best.y += vertex(score_at(img, bx, by - 1), top, score_at(img, bx, by + 1));
    return best;
}

ConvMatch EdgeRingTracker::match(const ImageView& image, double px, double py, double half_window) const {
    if (dx_.empty() || !(reference_ > 0) || image.empty()) return {};
    if (image.format == PixelFormat::Gray8) return match_impl(image.as8(), px, py, half_window);
    return match_impl(image.as16(), px, py, half_window);
}

}  // namespace whycomb
