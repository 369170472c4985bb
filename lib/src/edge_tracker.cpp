#include "whycomb/edge_tracker.h"

#include "make_room.h"

#include "whycomb/marker_geometry.h"

#include <algorithm>
#include <cmath>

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
    auto add_ring = [&](double scale, double sign) {
        const std::size_t first = dx_.size();
        const int n = std::max(16, static_cast<int>(std::ceil(2 * M_PI * a * scale)));
        for (int k = 0; k < n; ++k) {
            const double t = 2 * M_PI * k / n;
            const double ex = scale * a * std::cos(t), ey = scale * b * std::sin(t);
            const double x = c * ex - s * ey, y = s * ex + c * ey;
            const double mx = b * std::cos(t), my = a * std::sin(t);  // normal in the ellipse frame
            const double norm = std::hypot(mx, my);
            const int ix = static_cast<int>(std::lround(x)), iy = static_cast<int>(std::lround(y));
            // Samples run around the ring, so a pixel taken twice is taken by neighbours.
            if (dx_.size() > first && dx_.back() == ix && dy_.back() == iy) continue;
            if (k + 1 == n && dx_.size() > first && dx_[first] == ix && dy_[first] == iy) continue;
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

void EdgeRingTracker::reserve(double half_window) {
    const int side = 2 * static_cast<int>(std::ceil(std::max(half_window, 0.0))) + 2 * reach_ + 1;
    const std::size_t need = static_cast<std::size_t>(side) * side;
    detail::make_room(gx_, need);
    detail::make_room(gy_, need);
    offsets_.reserve(dx_.size());
    const std::size_t grid_side = static_cast<std::size_t>(std::ceil(std::max(half_window, 0.0))) + 2;
    detail::make_room(grid_, grid_side * grid_side);
}

template <class Pixel>
bool EdgeRingTracker::take_gradient(const ImageViewT<Pixel>& img, double px, double py, double half,
                                    Window& w) const {
    w.x0 = std::max(reach_, static_cast<int>(std::floor(px - half)));
    w.x1 = std::min(img.width - 1 - reach_, static_cast<int>(std::ceil(px + half)));
    w.y0 = std::max(reach_, static_cast<int>(std::floor(py - half)));
    w.y1 = std::min(img.height - 1 - reach_, static_cast<int>(std::ceil(py + half)));
    if (w.x0 > w.x1 || w.y0 > w.y1) return false;

    // The gradient of the region the ring can reach (the window, the ring, one more pixel for
    // the peak's neighbours), once: every window position then reads it reach^2 times.
    w.rx0 = w.x0 - reach_ + 1;
    w.ry0 = w.y0 - reach_ + 1;
    w.rw = (w.x1 - w.x0) + 2 * reach_ - 1;
    const int rh = (w.y1 - w.y0) + 2 * reach_ - 1;
    // The window grows frame by frame while a marker is lost.
    const std::size_t need = static_cast<std::size_t>(w.rw) * rh;
    detail::make_room(gx_, need);
    detail::make_room(gy_, need);
    gx_.resize(need);
    gy_.resize(need);
    for (int y = 0; y < rh; ++y) {
        const int iy = w.ry0 + y;
        const Pixel* row = img.row(iy);
        const Pixel* up = img.row(iy - 1);
        const Pixel* down = img.row(iy + 1);
        float* gxr = gx_.data() + static_cast<std::size_t>(y) * w.rw;
        float* gyr = gy_.data() + static_cast<std::size_t>(y) * w.rw;
        for (int x = 0; x < w.rw; ++x) {
            const int ix = w.rx0 + x;
            gxr[x] = 0.5f * (float(row[ix + 1]) - float(row[ix - 1]));
            gyr[x] = 0.5f * (float(down[ix]) - float(up[ix]));
        }
    }
    offsets_.resize(dx_.size());
    for (std::size_t k = 0; k < dx_.size(); ++k) offsets_[k] = dy_[k] * w.rw + dx_[k];
    return true;
}

double EdgeRingTracker::ring_score(const Window& w, int x, int y) const {
    const std::ptrdiff_t base = static_cast<std::ptrdiff_t>(y - w.ry0) * w.rw + (x - w.rx0);
    float sum = 0;
    for (std::size_t k = 0; k < offsets_.size(); ++k) {
        const std::ptrdiff_t i = base + offsets_[k];
        const float g = gx_[static_cast<std::size_t>(i)] * nx_[k] + gy_[static_cast<std::size_t>(i)] * ny_[k];
        sum += g > 0 ? g : 0;
    }
    return double(sum * (1.0f / static_cast<float>(dx_.size())));
}

template <class Pixel>
ConvMatch EdgeRingTracker::match_impl(const ImageViewT<Pixel>& img, double px, double py, double half,
                                      Peaks* peaks) const {
    ConvMatch best;
    Window w;
    if (!take_gradient(img, px, py, half, w)) return best;
    auto score = [&](int x, int y) { return ring_score(w, x, y); };

    // A 2-px grid first (a blurred edge ring responds over about 3 px), then a climb to the
    // best pixel around it. The grid's scores are kept when its peaks are asked for.
    const int nx = (w.x1 - w.x0) / 2 + 1, ny = (w.y1 - w.y0) / 2 + 1;
    if (peaks) {
        detail::make_room(grid_, static_cast<std::size_t>(nx) * ny);
        grid_.resize(static_cast<std::size_t>(nx) * ny);
    }
    double top = -1;
    int bx = w.x0, by = w.y0;
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
            const int x = w.x0 + 2 * i, y = w.y0 + 2 * j;
            const double sc = score(x, y);
            if (peaks) grid_[static_cast<std::size_t>(j) * nx + i] = sc;
            if (sc > top) { top = sc; bx = x; by = y; }
        }
    if (peaks) pick_peaks(w, nx, *peaks);
    for (int iter = 0; iter < 8; ++iter) {
        const int cx = bx, cy = by;
        for (int y = std::max(w.y0, cy - 1); y <= std::min(w.y1, cy + 1); ++y)
            for (int x = std::max(w.x0, cx - 1); x <= std::min(w.x1, cx + 1); ++x) {
                if (x == cx && y == cy) continue;
                const double sc = score(x, y);
                if (sc > top) { top = sc; bx = x; by = y; }
            }
        if (bx == cx && by == cy) break;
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
    best.x += vertex(score(bx - 1, by), top, score(bx + 1, by));
    best.y += vertex(score(bx, by - 1), top, score(bx, by + 1));
    return best;
}

void EdgeRingTracker::pick_peaks(const Window& w, int nx, Peaks& peaks) const {
    // The best grid scores that keep `apart` from each other, best first.
    const std::size_t n = grid_.size();
    peaks.found = 0;
    while (peaks.found < Peaks::kMost) {
        double top = -1;
        std::size_t at = n;
        for (std::size_t k = 0; k < n; ++k) {
            if (!(grid_[k] > top)) continue;
            const double x = w.x0 + 2.0 * (k % nx), y = w.y0 + 2.0 * (k / nx);
            bool near = false;
            for (int f = 0; f < peaks.found && !near; ++f)
                near = std::hypot(x - peaks.at[f].x, y - peaks.at[f].y) < peaks.apart;
            if (near) continue;
            top = grid_[k];
            at = k;
        }
        if (at == n) break;
        ConvMatch& m = peaks.at[static_cast<std::size_t>(peaks.found++)];
        m.valid = true;
        m.x = w.x0 + 2.0 * (at % nx);
        m.y = w.y0 + 2.0 * (at / nx);
        m.score = top / reference_;
    }
}

ConvMatch EdgeRingTracker::match(const ImageView& image, double px, double py, double half_window,
                                 Peaks* peaks) const {
    if (peaks) peaks->found = 0;
    if (dx_.empty() || !(reference_ > 0) || image.empty()) return {};
    if (image.format == PixelFormat::Gray8) return match_impl(image.as8(), px, py, half_window, peaks);
    return match_impl(image.as16(), px, py, half_window, peaks);
}

}  // namespace whycomb
