// The false-positive filter of the WhyComb paper (Sec. III-B, Eq. 1-2).
//
// Every pixel of the bright centre segment is mapped into the canonical frame of the marker's
// outer ellipse: centred on the ellipse, rotated onto its eigenvectors and divided by its
// semi-axes 2*sqrt(lambda). An ideal marker's disc edge lands on the unit circle, so the
// outermost centre pixel lands at the family's inner radius: d = max(x_p^2 + y_p^2) is about
// 0.6^2 = 0.36 for WhyCode and 0.41^2 = 0.17 for WhyCon. (The paper's Eq. 1 leaves open which
// segment's eigenvalues scale the pixels; ours is the outer one, so d is a fraction of the
// marker.) Comb cells with curled larvae, debris and bee parts have off-centre or oversized
// bright parts and fall outside the accepted range. Measurements: docs/method.md.
#pragma once

#include "whycomb/detection.h"
#include "whycomb/detector_params.h"
#include "whycomb/segment.h"

#include <vector>

namespace whycomb {

// d of Eq. 2 for the centre segment `inner` (its runs in `runs`) against the outer ellipse.
double inner_segment_d(const std::vector<Run>& runs, const Segment& inner, const Ellipse& outer);

// The accepted range of d for the family, as chosen from the measurements in docs/method.md.
struct InnerRange {
    double min, max;
};
InnerRange default_inner_range(MarkerFamily family);
InnerRange effective_inner_range(const DetectorParams& p);

enum class FilterVerdict { Accepted, InnerTooSmall, InnerTooLarge, RadiusTooSmall };
const char* to_string(FilterVerdict v);

FilterVerdict apply_inner_filter(const DetectorParams& p, double d, const Ellipse& outer);

}  // namespace whycomb
