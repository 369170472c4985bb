// The radial structure check: samples a candidate's ellipse where the printed marker is
// uniformly bright (the core) and uniformly dark (the ring outside the code annulus).
//
// Comb cells with curled larvae pass the segment tests (a dark cell interior around a bright
// blob) but their bright part has a dark hole or an off-centre gap where a marker's core is solid
// white; debris rings have bright gaps where the marker's ring is solid black. And cells are
// hexagons: their outer edge strays from the best ellipse where a printed disc does not.
#pragma once

#include "whycomb/detection.h"
#include "whycomb/image_view.h"
#include "whycomb/marker_geometry.h"

namespace whycomb {

struct MarkerProfile {
    double core_bright = 0;  // fraction of the core samples at or above the threshold
    double ring_dark = 0;    // fraction of the ring samples below it
    // RMS deviation of the outer edge from the fitted ellipse, in units of the radius, from the
    // threshold crossings along 24 rays: about 0.01 for a printed disc, 0.04 for a hexagonal
    // comb cell. NaN when too few rays cross inside the image.
    double edge_rms = 0;
};

// `threshold` in grey levels of the image. Samples outside the image are not counted.
MarkerProfile measure_profile(const ImageView& image, const Ellipse& outer, MarkerFamily family, double threshold);

}  // namespace whycomb
