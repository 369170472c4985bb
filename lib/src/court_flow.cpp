#include "whycomb/court_flow.h"

#include "make_room.h"

#include <algorithm>
#include <cmath>

namespace whycomb {

namespace {

// The court reaches about nine radii from the marker (her body is some 16 marker radii long,
// the marker on its thorax); inside 2.5 radii lie the marker and whatever hides it.
constexpr double kReachRadii = 9.0, kInnerRadii = 2.5;
constexpr double kMinScore = 0.85;        // a block found again with less has changed, not moved
constexpr double kMinStepPx = 0.4;        // a block that moved less is part of the still comb
constexpr double kInlierPx = 0.35;        // how closely a block must follow the rigid step
constexpr double kMaxTurn = 0.05;         // rad per frame; a queen turns slower
constexpr double kMinSpread = 5.0 / 255;  // grey-level spread a block needs, of full scale
constexpr int kMaxHypotheses = 400;
constexpr int kLanes = 4;  // shifts correlated at once (match_block)

int block_half(double radius) { return std::max(2, static_cast<int>(radius / 2)); }
// A walking queen steps 1-3 px a frame at 11-px markers; the search scales with the marker.
int block_search(double radius) { return std::max(3, static_cast<int>(std::lround(0.55 * radius))); }
// The blocks are spaced a radius apart (at least 2 px), `grid_reach` spacings each way.
double grid_step(double radius) { return std::max(2.0, radius); }
int grid_reach(double radius) { return static_cast<int>(kReachRadii * radius / grid_step(radius)); }
std::size_t most_blocks(double radius) {
    const std::size_t n = 2 * grid_reach(radius) + 1;
    return n * n;
}

}  // namespace

template <class Pixel>
void CourtFlow::capture_impl(const ImageViewT<Pixel>& img, double x, double y, double radius, double min_spread) {
    const int side = 2 * half_ + 1;
    const double step = grid_step(radius);
    const int n = grid_reach(radius);
    for (int j = -n; j <= n; ++j)
        for (int i = -n; i <= n; ++i) {
            const double ox = i * step, oy = j * step, d = std::hypot(ox, oy);
            if (d < kInnerRadii * radius || d > kReachRadii * radius) continue;
            Block b;
            b.x = static_cast<int>(std::lround(x + ox)) - half_;
            b.y = static_cast<int>(std::lround(y + oy)) - half_;
            if (b.x - search_ < 0 || b.y - search_ < 0 || b.x + side + search_ > img.width ||
                b.y + side + search_ > img.height)
                continue;
            b.ox = b.x + half_ - x;
            b.oy = b.y + half_ - y;
            b.values = values_.size();
            double sum = 0;
            for (int v = 0; v < side; ++v) {
                const Pixel* row = img.row(b.y + v) + b.x;
                for (int u = 0; u < side; ++u) sum += row[u];
            }
            const double mean = sum / (side * side);
            double sq = 0;
            for (int v = 0; v < side; ++v) {
                const Pixel* row = img.row(b.y + v) + b.x;
                for (int u = 0; u < side; ++u) {
                    const double t = row[u] - mean;
                    sq += t * t;
                    values_.push_back(static_cast<float>(t));
                }
            }
            // A flat block (bare wax, a bee's smooth back) has no place of its own to be found at.
            if (std::sqrt(sq / (side * side)) < min_spread) {
                values_.resize(b.values);
                continue;
            }
            b.norm = std::sqrt(sq);
            blocks_.push_back(b);
        }
}

void CourtFlow::reserve(double radius) {
    if (!(radius > 0)) return;
    const std::size_t side = 2 * block_half(radius) + 1, span = 2 * block_search(radius) + 1;
    detail::make_room(blocks_, most_blocks(radius));
    detail::make_room(values_, most_blocks(radius) * side * side);
    detail::make_room(moved_, most_blocks(radius));
    detail::make_room(scores_, span * span);
    detail::make_room(area_, (side + span - 1) * (side + span - 1) + kLanes);
    detail::make_room(shift_sums_, 3 * span);
}

void CourtFlow::capture(const ImageView& image, double x, double y, double radius) {
    blocks_.clear();
    values_.clear();
    if (image.empty() || !(radius > 0)) return;
    half_ = block_half(radius);
    search_ = block_search(radius);
    reserve(radius);
    const std::size_t span = 2 * search_ + 1, side = 2 * half_ + 1;
    scores_.resize(span * span);
    area_.resize((side + span - 1) * (side + span - 1) + kLanes);
    shift_sums_.resize(3 * span);
    const double min_spread = kMinSpread * image.max_value();
    if (image.format == PixelFormat::Gray8) capture_impl(image.as8(), x, y, radius, min_spread);
    else capture_impl(image.as16(), x, y, radius, min_spread);
}

template <class Pixel>
bool CourtFlow::match_block(const ImageViewT<Pixel>& img, const Block& b, double& dx, double& dy) {
    const int side = 2 * half_ + 1, span = 2 * search_ + 1, area = side + span - 1;
    const std::size_t spans = static_cast<std::size_t>(span);
    // The block's search area as floats, read once: each pixel serves side * side shifts.
    float* a = area_.data();
    for (int y = 0; y < area; ++y) {
        const Pixel* row = img.row(b.y - search_ + y) + (b.x - search_);
        for (int x = 0; x < area; ++x) a[y * area + x] = static_cast<float>(row[x]);
    }
    const float* t = values_.data() + b.values;
    const double count = side * side;
    double *s = shift_sums_.data(), *si = s + spans, *sii = si + spans;
    int best = -1;
    float top = -2;
    // A row of shifts at a time, kLanes of them at once with their sums held in registers (the
    // loop across them vectorises); each shift's sums still add the same products in the same
    // order as one shift at a time would: a row of the block in float, the rows in double.
    for (int sy = 0; sy < span; ++sy) {
        std::fill(s, s + 3 * spans, 0.0);
        for (int v = 0; v < side; ++v) {
            const float* row = a + (sy + v) * area;
            const float* tr = t + v * side;
            // (The last group reads up to kLanes - 1 floats past the row: area_ has room.)
            for (int sx0 = 0; sx0 < span; sx0 += kLanes) {
                float acc[kLanes] = {}, ai[kLanes] = {}, aii[kLanes] = {};
                for (int u = 0; u < side; ++u) {
                    const float tu = tr[u];
                    const float* q = row + u + sx0;
                    for (int k = 0; k < kLanes; ++k) {
                        const float p = q[k];
                        acc[k] += tu * p;
                        ai[k] += p;
                        aii[k] += p * p;
                    }
                }
                const int lanes = std::min(kLanes, span - sx0);
                for (int k = 0; k < lanes; ++k) {
                    s[sx0 + k] += acc[k];
                    si[sx0 + k] += ai[k];
                    sii[sx0 + k] += aii[k];
                }
            }
        }
        for (int sx = 0; sx < span; ++sx) {
            const double var = sii[sx] - si[sx] * si[sx] / count;
            const float sc = var > 0 ? static_cast<float>(s[sx] / (std::sqrt(var) * b.norm)) : 0.0f;
            const int k = sy * span + sx;
            scores_[static_cast<std::size_t>(k)] = sc;
            if (sc > top) {
                top = sc;
                best = k;
            }
        }
    }
    const int bx = best % span, by = best / span;
    // A peak on the border may lie beyond the search: the block went further, or is gone.
    if (top < kMinScore || bx == 0 || by == 0 || bx == span - 1 || by == span - 1) return false;
    auto at = [&](int x, int y) { return double(scores_[static_cast<std::size_t>(y * span + x)]); };
    auto vertex = [](double l, double c, double r) {
        const double den = l - 2 * c + r;
        return den < 0 ? std::clamp(0.5 * (l - r) / den, -0.5, 0.5) : 0.0;
    };
    dx = bx - search_ + vertex(at(bx - 1, by), top, at(bx + 1, by));
    dy = by - search_ + vertex(at(bx, by - 1), top, at(bx, by + 1));
    return true;
}

CourtStep CourtFlow::measure(const ImageView& image) {
    CourtStep out;
    if (blocks_.empty() || image.empty()) return out;
    detail::make_room(moved_, blocks_.size());
    moved_.clear();
    for (const Block& b : blocks_) {
        double dx = 0, dy = 0;
        const bool found = image.format == PixelFormat::Gray8 ? match_block(image.as8(), b, dx, dy)
                                                              : match_block(image.as16(), b, dx, dy);
        if (found) moved_.push_back({b.ox, b.oy, dx, dy});
    }
    // Hypotheses from pairs of blocks that moved: a step at the marker and a turn about it,
    // d = t + w (-oy, ox). Every pair when few, an even spread of pairs when many.
    const std::vector<Motion>& m = moved_;
    // Squared lengths against squared bounds: these run some 10^5 times a held frame, and
    // std::hypot took a fifth of the court's time.
    const auto moving = [](const Motion& v) { return v.dx * v.dx + v.dy * v.dy >= kMinStepPx * kMinStepPx; };
    const std::size_t n = m.size();
    std::size_t movers = 0;
    for (const Motion& v : m) movers += moving(v);
    const std::size_t pairs = movers * (movers - (movers > 0)) / 2;
    const std::size_t stride = std::max<std::size_t>(1, pairs / kMaxHypotheses);
    // Inliers of a hypothesis; with `refit`, its least-squares refit over them.
    auto inliers = [&](double& tx, double& ty, double& w, bool refit) {
        int count = 0;
        double sxx = 0, sx = 0, sy = 0, sdx = 0, sdy = 0, sw = 0;
        for (const Motion& v : m) {
            const double px = tx - w * v.oy, py = ty + w * v.ox;
            if (px * px + py * py < kMinStepPx * kMinStepPx) continue;  // where it predicts no step it says nothing
            const double ex = v.dx - px, ey = v.dy - py;
            if (ex * ex + ey * ey >= kInlierPx * kInlierPx) continue;
            ++count;
            sxx += v.ox * v.ox + v.oy * v.oy;
            sx += -v.oy;
            sy += v.ox;
            sdx += v.dx;
            sdy += v.dy;
            sw += -v.oy * v.dx + v.ox * v.dy;
        }
        if (refit && count >= 2) {
            // The normal equations of (tx, ty, w): [c 0 sx; 0 c sy; sx sy sxx] (tx ty w) = (sdx sdy sw).
            const double c = count, den = c * sxx - sx * sx - sy * sy;
            if (std::abs(den) > 1e-9) {
                w = (c * sw - sx * sdx - sy * sdy) / den;
                tx = (sdx - sx * w) / c;
                ty = (sdy - sy * w) / c;
            }
        }
        return count;
    };
    double bx = 0, by = 0, bw = 0;
    int best = 0;
    std::size_t k = 0;
    for (std::size_t i = 0; i < n; ++i) {
        if (!moving(m[i])) continue;
        for (std::size_t j = i + 1; j < n; ++j) {
            if (!moving(m[j])) continue;
            if (k++ % stride) continue;
            const Motion &a = m[i], &b = m[j];
            const double qx = b.ox - a.ox, qy = b.oy - a.oy, ex = b.dx - a.dx, ey = b.dy - a.dy;
            double w = (-qy * ex + qx * ey) / (qx * qx + qy * qy);
            if (std::abs(w) > kMaxTurn) continue;
            double tx = a.dx + w * a.oy, ty = a.dy - w * a.ox;
            const int c = inliers(tx, ty, w, false);
            if (c > best) {
                best = c;
                bx = tx;
                by = ty;
                bw = w;
            }
        }
    }
    if (best < kMinSupport) return out;
    out.support = inliers(bx, by, bw, true);
    out.valid = true;
    out.dx = bx;
    out.dy = by;
    out.turn = bw;
    return out;
}

}  // namespace whycomb
