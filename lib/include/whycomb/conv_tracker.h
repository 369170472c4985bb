// The convolution tracker of the WhyComb paper (Sec. III-A), as a zero-mean normalised
// correlation with a rotation-invariant marker kernel.
//
// The kernel is the marker's radial profile with the code teeth averaged out (white core, grey
// code annulus, black ring, white paper margin), drawn through the last detection's ellipse so
// that scale and tilt match. It is correlated over a window around the predicted position:
// first on a 2-px grid, then at every pixel around the best grid point, then a parabola through
// the peak's neighbours gives a sub-pixel position. The score is the correlation coefficient, so
// it reads as a confidence (1 = the ideal marker, 0 = unrelated texture) whatever the lighting.
#pragma once

#include "whycomb/detection.h"
#include "whycomb/image_view.h"
#include "whycomb/marker_geometry.h"

#include <cstdint>
#include <vector>

namespace whycomb {

struct ConvMatch {
    bool valid = false;
    double x = 0, y = 0;  // sub-pixel peak, px
    double score = 0;     // correlation coefficient at the peak, -1..1
};

class ConvTracker {
public:
    // Builds the kernel for a marker with this outer ellipse (only its shape is used).
    void init(const Ellipse& marker, MarkerFamily family);
    bool initialised() const { return !offsets_.empty(); }
    const Ellipse& shape() const { return shape_; }

    // Best match with its centre inside the square window of half-size `half_window` px around
    // (px, py). Positions whose kernel would leave the image are skipped.
    ConvMatch match(const ImageView& image, double px, double py, double half_window) const;

    // Correlation coefficient at one integer position (for tests and diagnostics).
    double score_at(const ImageView& image, int x, int y) const;

    std::int64_t kernel_pixels() const { return static_cast<std::int64_t>(offsets_.size()); }

private:
    template <class Pixel>
    ConvMatch match_impl(const ImageViewT<Pixel>& img, double px, double py, double half) const;
    template <class Pixel>
    double score_impl(const ImageViewT<Pixel>& img, int x, int y) const;
    void prepare_offsets(std::ptrdiff_t stride, std::size_t pixel_size) const;

    Ellipse shape_;
    int reach_ = 0;                    // kernel half-extent, px
    std::vector<int> dx_, dy_;         // kernel support offsets
    mutable std::vector<std::ptrdiff_t> offsets_;  // byte offsets for the current stride
    mutable std::ptrdiff_t offsets_stride_ = -1;
    std::vector<float> weights_;       // zero-mean kernel values
    double weight_norm_ = 0;           // sqrt(sum of squared weights)
    std::vector<double> raw_;          // kernel values before centring (scratch of init)
};

}  // namespace whycomb
