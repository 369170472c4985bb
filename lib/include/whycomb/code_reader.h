// Reads a WhyCode marker's ID and orientation from its code teeth.
//
// The code annulus (0.343 R .. 0.6 R) is sampled on several concentric ellipses scaled from the
// outer one, so an affine (tilted) view reads the same as a frontal one. The half-cell lattice
// phase comes from the edge energy at the half-cell frequency; each bit is then the sign of the
// brightness difference between its two halves, and the word is matched against every ID and
// rotation of the necklace table (maximum correlation), so one noisy half-cell degrades the
// confidence instead of the ID.
#pragma once

#include "whycomb/detection.h"
#include "whycomb/image_view.h"
#include "whycomb/necklace.h"

#include <cmath>
#include <cstdint>

namespace whycomb {

struct CodeReading {
    int id = 0;             // 0 when the read was not confident
    double angle = 0;       // radians, image coordinates; direction of the marker's +x axis
    double confidence = 0;  // 0..1
    // Offset of the bright centre segment's centroid from the marker centre that this code at
    // this angle implies, px. Comparing it with the measured one checks the reading.
    double centre_dx = 0, centre_dy = 0;
    // 0..1: the worst half-cell's closeness to the printed level (needs the marker's levels).
    double purity = 0;
};

class CodeReader {
public:
    explicit CodeReader(int bits, int min_hamming = 1, double min_confidence = 0.15);
    const Necklace& necklace() const { return necklace_; }
    // `dark` and `bright` are the marker's ring and core grey levels (from the segmentation);
    // the bits are judged against them, so an annulus without teeth reads as no code. Without
    // them (NaN) the annulus' own range is used. A code annulus that leaves the image gives id 0.
    // `visible_rays` (bits of visible_ray() in appearance.h, as Detection::visible_rays): where
    // part of the marker is covered, only the annulus in visible directions is read (`dark` and
    // `bright` are then needed). It is correlated with every ID's pattern at every shift; the
    // confidence is the best's lead over any other ID or a shift three quarters of a half-cell
    // or more away, times the contrast found against bright - dark. Where only hidden
    // half-cells would tell two IDs apart, it is near 0. Purity covers the seen half-cells.
    CodeReading read(const ImageView& image, const Ellipse& outer, double dark = NAN, double bright = NAN,
                     std::uint32_t visible_rays = ~0u) const;

private:
    Necklace necklace_;
    double min_confidence_;
};

}  // namespace whycomb
