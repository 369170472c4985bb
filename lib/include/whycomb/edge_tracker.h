// An occlusion-robust variant of the convolution tracker: the marker's edges as rings of
// normals, correlated with the image gradient.
//
// A worker bee over the marker hides most of its disc, and any intensity kernel then matches the
// bee as much as the marker. But the part of the black-to-white outer edge that stays visible
// still points away from the true centre: S(c) = sum over the ring points q of
// max(0, grad I(c + q) . n(q)) is high only where the visible arc sits on the ring, and a bee
// (dark on dark) adds nothing. A second ring, the white sticker's rim with inward normals, tells
// the marker's edge from a dark bee head's. The kernel is rotation invariant like the paper's (Sec. III-A),
// drawn through the last detection's ellipse, and the score is S over its value on that
// detection: the fraction of the edge that is still seen.
#pragma once

#include "whycomb/conv_tracker.h"
#include "whycomb/detection.h"
#include "whycomb/image_view.h"

#include <array>
#include <vector>

namespace whycomb {

class EdgeRingTracker {
public:
    // Builds the ring for this ellipse and measures its full score on `image`, where the marker
    // was just detected at the ellipse's centre.
    void init(const Ellipse& marker, const ImageView& image);
    bool initialised() const { return !dx_.empty() && reference_ > 0; }
    const Ellipse& shape() const { return shape_; }

    // Makes room for matches in windows up to half-size `half_window`, so that following the
    // marker allocates nothing per frame (call after init()).
    void reserve(double half_window);

    // Best ring position within the square window of half-size `half_window` around (px, py);
    // score = fraction of the reference edge strength found there (about 0..1). With `peaks`,
    // also the best positions of its 2-px grid, each at least `peaks->apart` px from a better
    // one, best first: a faint edge scores no higher than the comb's ring-shaped cells, so one
    // best match cannot tell which is the marker; the tracker follows several and sees which
    // walks (edge_chains.h).
    struct Peaks {
        static constexpr int kMost = 4;
        double apart = 0;
        std::array<ConvMatch, kMost> at;
        int found = 0;
    };
    ConvMatch match(const ImageView& image, double px, double py, double half_window, Peaks* peaks = nullptr) const;

private:
    // The window's positions and the region of the gradient that its ring positions read.
    struct Window {
        int x0 = 0, x1 = -1, y0 = 0, y1 = -1;  // ring centres
        int rx0 = 0, ry0 = 0, rw = 0;          // gradient region: origin and row length
    };
    template <class Pixel>
    bool take_gradient(const ImageViewT<Pixel>& img, double px, double py, double half, Window& w) const;
    double ring_score(const Window& w, int x, int y) const;  // before the division by reference_
    template <class Pixel>
    ConvMatch match_impl(const ImageViewT<Pixel>& img, double px, double py, double half, Peaks* peaks) const;
    void pick_peaks(const Window& w, int nx, Peaks& peaks) const;  // from grid_

    Ellipse shape_;
    int reach_ = 0;
    std::vector<int> dx_, dy_;
    std::vector<float> nx_, ny_;
    double reference_ = 0;
    // Scratch of match(), kept so that tracking allocates nothing per frame.
    mutable std::vector<float> gx_, gy_;
    mutable std::vector<std::ptrdiff_t> offsets_;
    mutable std::vector<double> grid_;  // the grid's scores, when peaks are asked for
};

}  // namespace whycomb
