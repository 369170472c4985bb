// Faint edges around a lost marker, each followed from frame to frame, to tell the marker
// walking on under a worker from the comb.
//
// A queen who walks off under the bee that hides her still shows a sliver of her marker's
// edge: the edge kernel (edge_tracker.h) finds it frame after frame at scores of 0.2-0.3, no
// higher than the comb's ring-shaped cells and the heads of the bees around her, so no single
// frame's best match can take her back (`occluded` seed 144: she walked 57 px hidden, given up
// until two fifths of her marker showed). Followed over frames, the edges part: the comb's
// stand still, a bee's wander or hurry past, and hers alone walk on steadily at a queen's pace.
// A chain is followed to the best edge where its own motion puts it; a steady one has walked
// at least half a marker radius, nearly straight, over its last kSteadyHits frames, each one
// found and none unlike the marker's print (the comb's cells correlate negatively with it,
// appearance.h), and scores best of all chains found in this frame (a resting queen's own edge, 0.32,
// outscores an edge 2.2 radii off her that moves with her court, 0.21).
#pragma once

#include "whycomb/conv_tracker.h"
#include "whycomb/edge_tracker.h"
#include "whycomb/image_view.h"

#include <array>
#include <cstdint>

namespace whycomb {

class EdgeChains {
public:
    static constexpr int kSteadyHits = 5;  // frames in a row a steady chain was found in

    struct Hit {
        std::uint64_t frame = 0;
        double x = 0, y = 0, score = 0;
        double print = 1;  // its correlation with the marker's print (1: not measured)
    };

    void clear() { count_ = 0; }
    bool empty() const { return count_ == 0; }

    // Follows each chain to the best edge within its plausible step of where its motion puts
    // it in `frame`; one not found there for more than kMaxMisses frames in a row is dropped.
    // `radius` is the marker's, px.
    void follow(const EdgeRingTracker& edge, const ImageView& image, std::uint64_t frame, double radius);
    // Starts chains on the best edges of a window (EdgeRingTracker::match(), its peaks a
    // radius apart) that no chain follows yet.
    void seed(const EdgeRingTracker::Peaks& peaks, std::uint64_t frame, double radius);
    // The chain found in `frame` that walks steadily and scores best of those found in it, or -1.
    int steady(std::uint64_t frame, double radius) const;
    // Keeps chain i alone (it becomes chain 0).
    void keep_only(int i);

    int size() const { return count_; }
    // Sets how much chain i's last hit looks like the marker's print (appearance.h): a steady
    // chain must not look unlike it in any of its last hits.
    void set_print(int i, double print) { chains_[static_cast<std::size_t>(i)].last_hit().print = print; }

    // Chain i's last hit, and its velocity, px per frame.
    const Hit& last(int i) const { return chains_[static_cast<std::size_t>(i)].last(); }
    void velocity(int i, double& vx, double& vy) const {
        vx = chains_[static_cast<std::size_t>(i)].vx;
        vy = chains_[static_cast<std::size_t>(i)].vy;
    }

private:
    static constexpr int kMaxChains = 8;
    static constexpr int kMaxMisses = 2;

    struct Chain {
        std::array<Hit, kSteadyHits> hits;  // the last ones, a ring
        int found = 0;                      // hits so far
        int misses = 0;                     // frames in a row it was not found
        double x = 0, y = 0;                // where it is (its last hit, carried on over misses)
        double vx = 0, vy = 0;
        const Hit& last() const { return hits[static_cast<std::size_t>((found - 1) % kSteadyHits)]; }
        Hit& last_hit() { return hits[static_cast<std::size_t>((found - 1) % kSteadyHits)]; }
        void add(const Hit& h) { hits[static_cast<std::size_t>(found++ % kSteadyHits)] = h; }
        double mean_score() const;  // over its last hits (up to kSteadyHits)
    };
    std::array<Chain, kMaxChains> chains_;
    int count_ = 0;
};

}  // namespace whycomb
