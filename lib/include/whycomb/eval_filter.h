// The filter rejection rate of Sec. IV-F: of the candidates that passed the detector's geometric
// tests, the fraction the false-positive filters removed: the paper's inner-segment filter and
// radius check, then our radial-structure and code checks (docs/method.md).
//
// The paper measured it on frames with known false positives only ("the inner ellipse filter
// removed 81.2 % of the false detections, and a subsequent size check improved the rejection rate
// to 98.7 %"). Over a whole sequence the accepted candidates include the true marker, so the rate
// is computed twice by the evaluation: over all frames, and over the marker-free frames, where
// every accepted candidate is a false detection that got through. A third rate takes the true
// marker out of a whole sequence's count: a frame whose detection lies within the threshold of
// the truth accepted the marker itself (a marker accepted but not used counts as false, so this
// rate, too, errs low).
#pragma once

#include <cstdint>

#include "whycomb/circle_detector.h"

namespace whycomb::eval {

struct FilterTally {
    std::int64_t frames = 0;                 // detector runs added
    std::int64_t accepted = 0;               // candidates accepted as markers
    std::int64_t rejected_inner_filter = 0;  // removed by the inner-segment filter
    std::int64_t rejected_radius = 0;        // removed by the radius (size) check
    std::int64_t rejected_structure = 0;     // removed by the radial structure / edge roundness check
    std::int64_t rejected_code = 0;          // removed by the code checks
    std::int64_t frames_with_accepted = 0;   // runs that accepted at least one candidate
    std::int64_t accepted_marker = 0;        // accepted candidates that were the true marker

    // Adds the counters of one detector run (one frame); `marker_accepted`: one of its accepted
    // candidates was the true marker.
    void add(const DetectorStats& stats, bool marker_accepted = false);
};

// All filters: rejected / (rejected + accepted); NaN when nothing reached the filters.
double filter_rejection_rate(const FilterTally& t);
// Of the false candidates only (the true marker's acceptances taken out): rejected /
// (rejected + accepted - accepted_marker).
double false_detection_rejection_rate(const FilterTally& t);
// The paper's two stages: (inner filter + radius) / (same denominator).
double paper_filter_rejection_rate(const FilterTally& t);
// The first stage alone: rejected_inner_filter / (same denominator).
double inner_filter_rejection_rate(const FilterTally& t);

}  // namespace whycomb::eval
