// The radial structure check: samples a candidate's ellipse where the printed marker is
// uniformly bright (the core) and uniformly dark (the ring outside the code annulus).
//
// Comb cells with curled larvae pass the segment tests (a dark cell interior around a bright
// blob) but their bright part has a dark hole or an off-centre gap where a marker's core is solid
// white; debris rings have bright gaps where the marker's ring is solid black.
#pragma once

#include "whycomb/detection.h"
#include "whycomb/image_view.h"
#include "whycomb/marker_geometry.h"

namespace whycomb {

struct MarkerProfile {
    double core_bright = 0;  // fraction of the core samples at or above the threshold
    double ring_dark = 0;    // fraction of the ring samples below it
};

// `threshold` in grey levels of the image. Samples outside the image are not counted.
MarkerProfile measure_profile(const ImageView& image, const Ellipse& outer, MarkerFamily family, double threshold);

}  // namespace whycomb
