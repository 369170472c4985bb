#include "whycomb/edge_chains.h"

#include <algorithm>
#include <cmath>

namespace whycomb {

namespace {

constexpr double kMinScore = 0.15;      // an edge followed at all (a hidden queen's: 0.15-0.3)
constexpr double kStepRadii = 0.45;     // a queen's plausible step per frame
constexpr double kSteadyScore = 0.2;    // a steady chain's mean and last score
constexpr double kSteadyRadii = 0.5;    // how far it walked over its last kSteadyHits frames
constexpr double kStraightness = 0.85;  // that walk over the length of its steps
constexpr int kRivalHits = 3;           // hits a chain needs to outscore a steady one
constexpr double kMinPrint = 0.0;       // print correlation of each of a steady chain's last hits
constexpr double kSameEdgePx = 1.0;     // two chains' matches this close are the same edge

}  // namespace

double EdgeChains::Chain::mean_score() const {
    const int n = std::min(found, kSteadyHits);
    double sum = 0;
    for (int k = 0; k < n; ++k) sum += hits[static_cast<std::size_t>(k)].score;
    return n > 0 ? sum / n : 0.0;
}

void EdgeChains::follow(const EdgeRingTracker& edge, const ImageView& image, std::uint64_t frame, double radius) {
    const double step = kStepRadii * radius;
    int kept = 0;
    for (int i = 0; i < count_; ++i) {
        Chain c = chains_[static_cast<std::size_t>(i)];
        const ConvMatch m = edge.match(image, c.x + c.vx, c.y + c.vy, step + 1.0);
        const double moved = m.valid ? std::hypot(m.x - c.x, m.y - c.y) : 0.0;
        // Two chains that reach the same edge are one: the younger goes, so that it neither
        // takes a place a new edge needs nor, scoring over its shorter past, outscores the other.
        // (A chain kept before this one was followed in this frame: found there when it has no
        // miss, and then at its last hit.)
        bool joined = false;
        for (int j = 0; j < kept && m.valid && !joined; ++j) {
            const Chain& o = chains_[static_cast<std::size_t>(j)];
            joined = o.misses == 0 && std::hypot(o.x - m.x, o.y - m.y) < kSameEdgePx;
        }
        if (joined) continue;
        if (m.valid && m.score >= kMinScore && moved <= step * (1 + c.misses) + 1.0) {
            // Velocity from the step since the chain was last found, smoothed.
            c.vx = 0.5 * c.vx + 0.5 * (m.x - c.x) / (1 + c.misses);
            c.vy = 0.5 * c.vy + 0.5 * (m.y - c.y) / (1 + c.misses);
            c.x = m.x;
            c.y = m.y;
            c.misses = 0;
            c.add({frame, m.x, m.y, m.score});
        } else if (++c.misses > kMaxMisses) {
            continue;
        } else {
            c.x += c.vx;
            c.y += c.vy;
        }
        chains_[static_cast<std::size_t>(kept++)] = c;
    }
    count_ = kept;
}

void EdgeChains::seed(const EdgeRingTracker::Peaks& peaks, std::uint64_t frame, double radius) {
    for (int k = 0; k < peaks.found && count_ < kMaxChains; ++k) {
        const ConvMatch& m = peaks.at[static_cast<std::size_t>(k)];
        if (m.score < kMinScore) break;  // best first
        bool followed = false;
        for (int i = 0; i < count_ && !followed; ++i) {
            const Chain& c = chains_[static_cast<std::size_t>(i)];
            followed = std::hypot(c.x - m.x, c.y - m.y) < radius;
        }
        if (followed) continue;
        Chain c;
        c.x = m.x;
        c.y = m.y;
        c.add({frame, m.x, m.y, m.score});
        chains_[static_cast<std::size_t>(count_++)] = c;
    }
}

int EdgeChains::steady(std::uint64_t frame, double radius) const {
    int best = -1;
    for (int i = 0; i < count_; ++i) {
        const Chain& c = chains_[static_cast<std::size_t>(i)];
        // Its last kSteadyHits hits, oldest first, found in as many frames in a row, where it was
        // followed (a seed lies on the 2-px grid).
        if (c.found <= kSteadyHits || c.last().frame != frame) continue;
        const Hit& first = c.hits[static_cast<std::size_t>(c.found % kSteadyHits)];
        if (c.last().frame - first.frame != static_cast<std::uint64_t>(kSteadyHits - 1)) continue;
        double path = 0;
        bool unlike = first.print < kMinPrint;
        for (int k = 1; k < kSteadyHits; ++k) {
            const Hit& a = c.hits[static_cast<std::size_t>((c.found + k - 1) % kSteadyHits)];
            const Hit& b = c.hits[static_cast<std::size_t>((c.found + k) % kSteadyHits)];
            path += std::hypot(b.x - a.x, b.y - a.y);
            unlike = unlike || b.print < kMinPrint;
        }
        const double walked = std::hypot(c.last().x - first.x, c.last().y - first.y);
        const double score = c.mean_score();
        if (unlike || walked < kSteadyRadii * radius || walked < kStraightness * path || score < kSteadyScore ||
            c.last().score < kSteadyScore)
            continue;
        bool outscored = false;
        for (int j = 0; j < count_ && !outscored; ++j) {
            const Chain& o = chains_[static_cast<std::size_t>(j)];
            outscored = j != i && o.found >= kRivalHits && o.last().frame == frame && o.mean_score() > score;
        }
        if (!outscored && (best < 0 || score > chains_[static_cast<std::size_t>(best)].mean_score())) best = i;
    }
    return best;
}

void EdgeChains::keep_only(int i) {
    if (i < 0 || i >= count_) return;
    chains_[0] = chains_[static_cast<std::size_t>(i)];
    count_ = 1;
}

}  // namespace whycomb
