// Whether a round detection is one of the comb's cells. A cell with a round larva reads like a
// 2-bit print of about twice the marker's size, sticker rim included; what gives it away is
// the comb around it: its neighbours repeat it one cell pitch away (a little more than its
// diameter), while around a queen's marker, at that lag of the marker's size, lies her body or
// the comb half a pitch on, out of step.
#pragma once

#include "whycomb/image_view.h"

namespace whycomb {

// The strongest zero-mean normalised correlation of the band-passed neighbourhood of (x, y),
// five radii around it, with itself shifted by 1.9-2.35 radii in any direction: near 1 where the
// detection sits in a lattice of its own size, low elsewhere. NaN when too little of the
// neighbourhood lies in the image.
double own_size_lattice(const ImageView& img, double x, double y, double radius);

// From that score on a detection is taken for a comb cell: over our hive sequences queens'
// markers gave at most 0.13, whole cells with a larva 0.22-0.53.
constexpr double kCombCellLattice = 0.17;

}  // namespace whycomb
