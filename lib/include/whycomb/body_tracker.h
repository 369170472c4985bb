// Follows the queen while a worker hides her whole marker: the patch around the marker (her
// thorax, abdomen, the court that moves with her, the bee on top) matched from frame to frame.
//
// When no part of the marker's edge is left to see, the marker kernels have nothing to hold on
// to, but the queen's large body and her court still move with her. The tracker re-takes the
// patch at every position it reports, so it follows her turning (a patch kept from the last
// clear view scored only about 0.6 under a crawling worker); the match is a Gaussian-weighted
// zero-mean normalised correlation, so fog and light changes drop out and the score is a
// confidence. The patch drifts with a worker crawling over a still queen and lags a walking one,
// so the tracker follows it only within half a marker radius of where the marker vanished, holds
// a queen that was resting at that place, gives up on a walking one whose patch falls behind
// her pace, and carries a brisk walker on along her heading while the patch keeps moving her way
// (tracker.cpp). A cut to another part of the comb, or a camera
// move, replaces the patch's content at once: the same score tells the tracker that a held
// position has gone stale.
#pragma once

#include "whycomb/conv_tracker.h"
#include "whycomb/image_view.h"

#include <cmath>
#include <vector>

namespace whycomb {

class BodyTracker {
public:
    // Takes the patch of half-size `half` px around (x, y), every `step` px. Leaves the
    // tracker empty when the patch leaves the image.
    void capture(const ImageView& image, double x, double y, int half, int step);
    bool captured() const { return !values_.empty(); }
    void clear() { values_.clear(); }

    // Best position of the patch's centre within `shift` px of (px, py); score = ZNCC.
    ConvMatch match(const ImageView& image, double px, double py, int shift) const;

    // The patch's weighted mean grey level and its weighted standard deviation when captured,
    // and the weighted mean of the image under it centred at (x, y) (NaN off the image). The
    // score ignores brightness, so that fog drops out; these tell a scene that changed
    // wholesale in a frame (the queen and her court gone, the comb brighter) from bees
    // shuffling over her, which leaves the mean where it was.
    double brightness() const { return mean_; }
    double spread() const { return weight_sum_ > 0 ? norm_ / std::sqrt(weight_sum_) : 0.0; }
    double brightness_at(const ImageView& image, double x, double y) const;

private:
    template <class Pixel>
    void capture_impl(const ImageViewT<Pixel>& img, int cx, int cy);
    template <class Pixel>
    ConvMatch match_impl(const ImageViewT<Pixel>& img, int x0, int y0, int shift) const;
    template <class Pixel>
    double brightness_impl(const ImageViewT<Pixel>& img, int cx, int cy) const;

    // The tracked position's offset from the whole pixel the patch is centred on.
    double frac_x_ = 0, frac_y_ = 0;
    int half_ = 0, step_ = 1;
    std::vector<float> values_;   // weight times (patch less its weighted mean), row by row
    std::vector<float> weights_;  // Gaussian weights of the samples
    double weight_sum_ = 0;
    double mean_ = 0;             // weighted mean grey level of the patch
    double norm_ = 0;             // sqrt(sum of w (t - mean)^2)
};

}  // namespace whycomb
