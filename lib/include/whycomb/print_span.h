// How much of its surroundings' grey range a detection's print spans. A printed marker's paper
// is about the brightest and its ink about the darkest thing around it, so its white-black
// difference is most of the grey range of the comb and bees nearby, fog or not. A capped or
// filled comb cell that reads like a print of twice the marker's size spans a fraction of it:
// its "white" is wax and its "black" the shade of its walls.
#pragma once

#include "whycomb/detection.h"
#include "whycomb/image_view.h"

namespace whycomb {

// The detection's contrast (white less black, in units of the image's full scale) over the
// spread of the pixels between 1.5 and 4 radii of its centre (the 5th to the 95th percentile,
// in the same units). NaN when fewer than a hundred such pixels lie in the image or they are
// all one grey.
double print_span(const ImageView& image, const Detection& detection);

// The default of TrackerParams::min_print_span: below it a detection does not start or move a track: over our hive sequences the queen's
// detections spanned at least 0.69 of their surroundings, a capped cell 0.29 (docs/method.md).
constexpr double kMinPrintSpan = 0.45;

}  // namespace whycomb
