#include <limits>

#include "whycomb/eval_filter.h"

namespace whycomb::eval {

void FilterTally::add(const DetectorStats& stats, bool marker_accepted) {
    ++frames;
    if (marker_accepted && stats.accepted > 0) ++accepted_marker;
    accepted += stats.accepted;
    rejected_inner_filter += stats.rejected_inner_filter;
    rejected_radius += stats.rejected_radius;
    rejected_structure += stats.rejected_profile;
    rejected_code += stats.rejected_code;
    if (stats.accepted > 0) ++frames_with_accepted;
}

namespace {

std::int64_t rejected(const FilterTally& t) {
    return t.rejected_inner_filter + t.rejected_radius + t.rejected_structure + t.rejected_code;
}

double ratio(std::int64_t part, std::int64_t whole) {
    return whole == 0 ? std::numeric_limits<double>::quiet_NaN()
                      : static_cast<double>(part) / static_cast<double>(whole);
}

double share(std::int64_t part, const FilterTally& t) { return ratio(part, rejected(t) + t.accepted); }

}  // namespace

double filter_rejection_rate(const FilterTally& t) {
    return share(rejected(t), t);
}
double false_detection_rejection_rate(const FilterTally& t) {
    return ratio(rejected(t), rejected(t) + t.accepted - t.accepted_marker);
}
double paper_filter_rejection_rate(const FilterTally& t) {
    return share(t.rejected_inner_filter + t.rejected_radius, t);
}
double inner_filter_rejection_rate(const FilterTally& t) {
    return share(t.rejected_inner_filter, t);
}

}  // namespace whycomb::eval
