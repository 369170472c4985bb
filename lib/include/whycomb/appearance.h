// The appearance check: how well a candidate looks like the printed marker it was read as.
//
// The segment tests, the radial profile and the code reader each look at one part of a
// candidate. A comb cell with a round bright blob in a dark ring (debris, a larva seen end on)
// can pass them all with a 2-bit code, which has only one ID: its "teeth" are just which half of
// the annulus reads brighter. The printed marker is known in full, though: white core, code
// teeth at the decoded angle, black ring, white paper rim. This compares the candidate, sampled
// in the marker's own frame (the outer ellipse undoes tilt and scale, the decoded angle the
// rotation), with the ideal print by zero-mean normalised correlation, so light, fog and
// contrast drop out and the score reads like a confidence: about 0.8-0.95 for markers, lower for
// look-alikes, whose rim or teeth do not match.
#pragma once

#include "whycomb/detection.h"
#include "whycomb/image_view.h"
#include "whycomb/marker_geometry.h"

#include <cmath>
#include <cstdint>

namespace whycomb {

struct Appearance {
    double print = NAN;  // ZNCC over the whole print: core, teeth, ring, paper rim
    double teeth = NAN;  // ZNCC over the code annulus alone (WhyCon: the same as print)
    // The sticker's cut edge: paper (1.17 R) less what lies beyond it (1.45 R), median over the
    // rim, in units of the print's white-black difference. A marker on a queen's dark thorax
    // gives about 0.5-1; a ring-like cell gives about 0, its "paper" is the comb.
    double rim = NAN;
};

// ZNCC (-1..1) of the image against the ideal print of `word` (ignored for WhyCon) at
// orientation `angle`; `outer` gives the centre, size and tilt. NaN when part of the marker lies
// outside the image.
// `visible_rays`: of 32 image directions from the centre (bit visible_ray(angle)), those in
// which the marker shows; the rest are left out.
Appearance appearance_match(const ImageView& image, const Ellipse& outer, double angle, MarkerFamily family,
                        int bits, std::uint32_t word, std::uint32_t visible_rays = ~0u);

// The bit of Detection::visible_rays that an image direction (radians, x right, y down) falls in.
inline int visible_ray(double image_angle) {
    return static_cast<int>(std::lround(image_angle * 32 / (2 * M_PI))) & 31;
}

}  // namespace whycomb
