// The per-frame tracking CSV shared by `whycomb track` and the element's sidecar file:
// frame,pts,id,state,x,y,angle,radius,confidence — one row per followed marker, a single `lost`
// row with empty x,y when no marker is followed yet.
#pragma once

#include "whycomb/tracker.h"

#include <ostream>

namespace whycomb {

const char* track_csv_header();
void write_track_rows(std::ostream& out, const FrameResult& r, double pts_seconds);

}  // namespace whycomb
