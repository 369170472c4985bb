// Ground truth of a sequence: truth.csv as written by `whycomb synth` or by hand annotation.
//
// Format: a header naming at least `frame,x,y,visible` (in any order; further columns are
// ignored), then one row per frame, frames consecutive and increasing. x and y are the marker's
// centre in px (pixel-centre convention); both empty when the marker is not in the frame.
// visible is the visible fraction of the marker, 0..1 (may be empty when x and y are). Blank
// lines and lines starting with '#' are skipped.
#pragma once

#include <istream>
#include <string>
#include <vector>

#include "whycomb/eval_metrics.h"

namespace whycomb::io {

struct GroundTruth {
    std::vector<long> frames;              // frame numbers, consecutive
    std::vector<eval::TruthPoint> points;  // index-aligned with frames
};

// Throws std::runtime_error naming the file (and line) on a missing file or a malformed row.
GroundTruth read_truth_csv(const std::string& path);
// `name` is used in the messages in place of a path.
GroundTruth parse_truth_csv(std::istream& in, const std::string& name);

}  // namespace whycomb::io
