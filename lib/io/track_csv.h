// The per-frame tracking CSV shared by `whycomb track` and the element's sidecar file:
// frame,pts,id,state,x,y,angle,radius,confidence — one row per followed marker, a single `lost`
// row with empty x,y when no marker is followed yet. `frame` is the caller's count of its input
// (the tracker's own, FrameResult::frame, restarts at each reset: a seek, a flush, a new size).
#pragma once

#include "whycomb/tracker.h"

#include <cstdint>
#include <ostream>

namespace whycomb {

const char* track_csv_header();
void write_track_rows(std::ostream& out, const FrameResult& r, std::uint64_t frame, double pts_seconds);

}  // namespace whycomb
