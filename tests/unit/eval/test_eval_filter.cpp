// The filter rejection rate of Sec. IV-F accumulated over detector runs.
#include <gtest/gtest.h>

#include <cmath>

#include "whycomb/eval_filter.h"

using namespace whycomb;
using namespace whycomb::eval;

// Run 1: 1 accepted, 3 removed by the inner filter, 1 by the radius check; run 2: 0, 4, 1.
// Reached the filters: (1+3+1) + (0+4+1) = 10; removed 3+1+4+1 = 9 -> 90 %; inner filter alone
// 3+4 = 7 -> 70 %. (Paper: 81.2 % by the inner filter, 98.7 % with the size check.)
TEST(EvalFilter, RejectionRateAccumulatesOverTheSequence) {
    DetectorStats a, b;
    a.accepted = 1;
    a.rejected_inner_filter = 3;
    a.rejected_radius = 1;
    a.rejected_circularity = 50;  // geometric tests come before the filters: not counted
    b.rejected_inner_filter = 4;
    b.rejected_radius = 1;
    FilterTally t;
    t.add(a);
    t.add(b);
    EXPECT_EQ(t.frames, 2);
    EXPECT_EQ(t.frames_with_accepted, 1);
    EXPECT_DOUBLE_EQ(filter_rejection_rate(t), 0.9);
    EXPECT_DOUBLE_EQ(paper_filter_rejection_rate(t), 0.9);
    EXPECT_DOUBLE_EQ(inner_filter_rejection_rate(t), 0.7);
}

// Our further filters count as rejections too: run 1 of the test above plus 2 candidates removed
// by the structure check and 4 by the code checks: reached 5 + 6 = 11, all filters removed
// 3+1+2+4 = 10 of 11, the paper's two stages 4 of 11, the inner filter alone 3 of 11.
TEST(EvalFilter, StructureAndCodeChecksAreFiltersToo) {
    DetectorStats a;
    a.accepted = 1;
    a.rejected_inner_filter = 3;
    a.rejected_radius = 1;
    a.rejected_profile = 2;
    a.rejected_code = 4;
    FilterTally t;
    t.add(a);
    EXPECT_DOUBLE_EQ(filter_rejection_rate(t), 10.0 / 11.0);
    EXPECT_DOUBLE_EQ(paper_filter_rejection_rate(t), 4.0 / 11.0);
    EXPECT_DOUBLE_EQ(inner_filter_rejection_rate(t), 3.0 / 11.0);
}

TEST(EvalFilter, UndefinedWhenNothingReachedTheFilters) {
    FilterTally t;
    t.add(DetectorStats{});
    EXPECT_TRUE(std::isnan(filter_rejection_rate(t)));
}

// The true marker is no false detection: run 1 accepts the marker and a look-alike and removes 8,
// run 2 accepts only the marker and removes 2, run 3 accepts one look-alike (no marker) and
// removes 5. All candidates: removed 15 of 15 + 4 accepted = 78.9 %; false candidates: the two
// marker acceptances taken out, 15 of 17 = 88.2 %.
TEST(EvalFilter, FalseCandidateRateLeavesTheTrueMarkerOut) {
    DetectorStats a, b, c;
    a.accepted = 2;
    a.rejected_inner_filter = 8;
    b.accepted = 1;
    b.rejected_code = 2;
    c.accepted = 1;
    c.rejected_profile = 5;
    FilterTally t;
    t.add(a, true);
    t.add(b, true);
    t.add(c, false);
    EXPECT_EQ(t.accepted_marker, 2);
    EXPECT_DOUBLE_EQ(filter_rejection_rate(t), 15.0 / 19.0);
    EXPECT_DOUBLE_EQ(false_detection_rejection_rate(t), 15.0 / 17.0);
    FilterTally none;
    none.add(b, true);  // only the marker reached the filters besides what they removed
    EXPECT_DOUBLE_EQ(false_detection_rejection_rate(none), 1.0);
}
