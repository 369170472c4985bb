// How the queen's court moved between two frames while bees hide her whole marker.
//
// A queen resting under a pile of workers may walk off under it: the pile stays, her marker
// stays hidden, and the patch around the marker (BodyTracker) shows the pile, not her. What
// moves with her is the rest of her: her long body and the court around it, up to about nine
// marker radii away, all as one rigid body turning about her thorax. So the ring around the
// marker is cut into small blocks, each block is found again in the next frame (zero-mean
// normalised correlation, sub-pixel peak), and the rigid motion that the most moving blocks
// share is her step: translation at the marker plus a small turn about it. The static comb
// votes for no motion and is left out of the vote. One frame's step is noisy (a worker
// crawling through the ring can outvote her for a frame); the tracker sums steps over a few
// frames before it believes a walk (tracker.cpp, follow_court).
//
// All scratch is sized on first use and kept: no allocation per frame once warm.
#pragma once

#include "whycomb/image_view.h"

#include <vector>

namespace whycomb {

struct CourtStep {
    bool valid = false;
    double dx = 0, dy = 0;  // the step at the marker, px
    double turn = 0;        // her turn about it, radians
    int support = 0;        // blocks that moved this way
};

class CourtFlow {
public:
    // Room for the blocks of a marker of up to `radius` px, so that following it allocates
    // nothing (the tracker reserves when a track starts, not in the first held frame).
    void reserve(double radius);

    // Takes the blocks around (x, y) for a marker of radius `radius` px.
    void capture(const ImageView& image, double x, double y, double radius);
    bool captured() const { return !blocks_.empty(); }
    void clear() { blocks_.clear(); }

    // Where the captured blocks went in `image` and the rigid step most of the moving ones share;
    // invalid when fewer than kMinSupport agree (nothing of her moved, or too little shows).
    CourtStep measure(const ImageView& image);

    static constexpr int kMinSupport = 6;

private:
    struct Block {
        int x = 0, y = 0;          // top-left corner in the captured frame
        double ox = 0, oy = 0;     // block centre relative to the marker, px
        std::size_t values = 0;    // offset of its zero-mean samples in values_
        double norm = 0;           // sqrt(sum of squared zero-mean samples)
    };
    struct Motion {
        double ox, oy, dx, dy;  // a block's place relative to the marker and its step
    };
    template <class Pixel>
    void capture_impl(const ImageViewT<Pixel>& img, double x, double y, double radius, double min_spread);
    template <class Pixel>
    bool match_block(const ImageViewT<Pixel>& img, const Block& b, double& dx, double& dy);

    int half_ = 0;    // block half-size, px
    int search_ = 0;  // how far a block is looked for, px
    std::vector<Block> blocks_;
    std::vector<float> values_;
    std::vector<Motion> moved_;  // scratch of measure()
    // Scratch of match_block(), sized by capture(): one correlation per shift, the search area
    // as floats, and a row of shifts' sums over the block.
    std::vector<float> scores_, area_;
    std::vector<double> shift_sums_;
};

}  // namespace whycomb
