// The metrics of paper Sec. IV on small sequences whose expected values are worked out by hand in
// the comments.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "whycomb/eval_metrics.h"

using namespace whycomb::eval;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

TruthPoint at(double x, double y, double visible = 1) {
    return {true, x, y, visible};
}
TruthPoint absent() {
    return {false, 0, 0, 0};
}
Report pos(double x, double y) {
    return {true, x, y};
}
Report none() {
    return {};
}

// frame | truth    | report   | position used        | carry-over error
//   0   | (10,10)  | none     | nothing yet          | +inf (undefined: a miss)
//   1   | (10,10)  | (13,14)  | (13,14)              | hypot(3,4) = 5
//   2   | (12,10)  | none     | (13,14) carried      | hypot(1,4) = sqrt(17) = 4.1231
//   3   | absent   | (50,50)  | (50,50)              | NaN (marker-free; a false report)
//   4   | (50,58)  | none     | (50,50) carried      | hypot(0,8) = 8
//   5   | (20,20)  | (20,26)  | (20,26)              | hypot(0,6) = 6
struct CarryOverSequence {
    std::vector<TruthPoint> truth{at(10, 10), at(10, 10), at(12, 10), absent(), at(50, 58), at(20, 20)};
    std::vector<Report> reports{none(), pos(13, 14), none(), pos(50, 50), none(), pos(20, 26)};
};

}  // namespace

TEST(MetricCarryOver, CarriesTheLastReportAndMarksTheStartAsUndefined) {
    CarryOverSequence s;
    const auto f = evaluate_frames(s.truth, s.reports);
    ASSERT_EQ(f.size(), 6u);
    EXPECT_EQ(f[0].error, kInf);
    EXPECT_DOUBLE_EQ(f[1].error, 5.0);
    EXPECT_DOUBLE_EQ(f[2].error, std::sqrt(17.0));
    EXPECT_TRUE(std::isnan(f[3].error));
    EXPECT_DOUBLE_EQ(f[4].error, 8.0);  // carried from the report on the marker-free frame 3
    EXPECT_DOUBLE_EQ(f[5].error, 6.0);
}

TEST(MetricCarryOver, ReportErrorIsOnlyForFramesWithTheirOwnReport) {
    CarryOverSequence s;
    const auto f = evaluate_frames(s.truth, s.reports);
    EXPECT_TRUE(std::isnan(f[0].report_error));
    EXPECT_DOUBLE_EQ(f[1].report_error, 5.0);
    EXPECT_TRUE(std::isnan(f[2].report_error));  // carried, not reported
    EXPECT_TRUE(std::isnan(f[3].report_error));  // marker-free
    EXPECT_TRUE(std::isnan(f[4].report_error));
    EXPECT_DOUBLE_EQ(f[5].report_error, 6.0);
    EXPECT_TRUE(f[3].reported);
    EXPECT_FALSE(f[3].marker);
}

TEST(MetricCarryOver, NeverReportingLeavesEveryErrorUndefined) {
    const auto f = evaluate_frames({at(1, 1), at(2, 2)}, {none(), none()});
    EXPECT_EQ(f[0].error, kInf);
    EXPECT_EQ(f[1].error, kInf);
    const ErrorSummary s = summarise(f);
    EXPECT_EQ(s.undefined, 2u);
    EXPECT_TRUE(std::isnan(s.mean_px));
    EXPECT_TRUE(std::isnan(s.precision));  // no report: 0 / 0
    EXPECT_DOUBLE_EQ(s.recall, 0.0);
}

TEST(MetricCarryOver, RejectsSequencesOfDifferentLength) {
    EXPECT_THROW(evaluate_frames({at(0, 0)}, {}), std::invalid_argument);
}

// Summary of the carry-over sequence at 7 px:
//  marker frames 0,1,2,4,5 -> 5; marker-free frame 3 -> 1, reported there -> 1 false report.
//  reported marker frames 1,5 -> 2; their own errors 5 and 6 are both <= 7 -> within = 2.
//  precision = 2/2 = 1; recall = 2/5 = 0.4; recall within 7 px = 2/5 = 0.4;
//  precision incl. marker-free frames = 2 / (2 + 1) = 0.6667.
//  defined errors 5, sqrt(17), 8, 6: mean = (5 + 4.1231 + 8 + 6)/4 = 5.7808;
//  median = (5 + 6)/2 = 5.5; RMS = sqrt((25 + 17 + 64 + 36)/4) = sqrt(35.5) = 5.9582.
//  carry-over CDF at 7: errors 5, 4.12, 6 of the 5 marker frames -> 3/5 = 0.6 (the +inf counts).
TEST(MetricSummary, TablesIAndIINumbersOfACarryOverSequence) {
    CarryOverSequence seq;
    const ErrorSummary s = summarise(evaluate_frames(seq.truth, seq.reports), 7.0);
    EXPECT_EQ(s.frames, 6u);
    EXPECT_EQ(s.marker_frames, 5u);
    EXPECT_EQ(s.reported, 2u);
    EXPECT_EQ(s.within, 2u);
    EXPECT_EQ(s.undefined, 1u);
    EXPECT_NEAR(s.mean_px, 5.780776, 1e-6);
    EXPECT_DOUBLE_EQ(s.median_px, 5.5);
    EXPECT_NEAR(s.rms_px, 5.958188, 1e-6);
    EXPECT_DOUBLE_EQ(s.precision, 1.0);
    EXPECT_DOUBLE_EQ(s.recall, 0.4);
    EXPECT_DOUBLE_EQ(s.recall_within, 0.4);
    EXPECT_NEAR(s.precision_all_frames, 2.0 / 3.0, 1e-12);
    EXPECT_DOUBLE_EQ(s.cdf_at_threshold, 0.6);
    EXPECT_EQ(s.marker_free_frames, 1u);
    EXPECT_EQ(s.false_reports, 1u);
    EXPECT_DOUBLE_EQ(s.false_report_rate, 1.0);
}

// An always-reporting method with errors 1, 7 (exactly on the threshold: counts, "<= 7 px"),
// 7.5 and 20 (= hypot(12,16)): precision = 2/4 = 0.5, recall = 4/4 = 1 (as the paper's trackers),
// recall within 7 px = 2/4 = 0.5; mean = (1 + 7 + 7.5 + 20)/4 = 8.875, median = (7 + 7.5)/2 = 7.25.
TEST(MetricSummary, PrecisionCountsReportsWithinTheThresholdInclusive) {
    const std::vector<TruthPoint> truth{at(0, 0), at(0, 0), at(0, 0), at(0, 0)};
    const std::vector<Report> reports{pos(1, 0), pos(7, 0), pos(7.5, 0), pos(12, 16)};
    const ErrorSummary s = summarise(evaluate_frames(truth, reports));
    EXPECT_DOUBLE_EQ(s.precision, 0.5);
    EXPECT_DOUBLE_EQ(s.recall, 1.0);
    EXPECT_DOUBLE_EQ(s.recall_within, 0.5);
    EXPECT_DOUBLE_EQ(s.mean_px, 8.875);
    EXPECT_DOUBLE_EQ(s.median_px, 7.25);
    EXPECT_EQ(s.false_reports, 0u);
    EXPECT_TRUE(std::isnan(s.false_report_rate));  // no marker-free frame: 0 / 0
}

// A detector that is right when it reports but misses 3 of 5 frames: precision 2/2 = 100 %,
// recall 2/5 = 40 % (WhyCode's pattern in Table II), while a carried-over stale position makes
// the carry-over CDF at 7 px lower: frames 2..4 keep (0,0) while the marker is at x = 10, 20, 30.
TEST(MetricSummary, PrecisionIgnoresFramesWithoutAReport) {
    const std::vector<TruthPoint> truth{at(0, 0), at(10, 0), at(20, 0), at(30, 0), at(40, 0)};
    const std::vector<Report> reports{pos(0, 0), none(), none(), none(), pos(41, 0)};
    const ErrorSummary s = summarise(evaluate_frames(truth, reports));
    EXPECT_DOUBLE_EQ(s.precision, 1.0);
    EXPECT_DOUBLE_EQ(s.recall, 0.4);
    EXPECT_DOUBLE_EQ(s.recall_within, 0.4);
    EXPECT_DOUBLE_EQ(s.cdf_at_threshold, 0.4);  // errors 0, 10, 20, 30, 1 -> two <= 7
    EXPECT_DOUBLE_EQ(s.mean_px, (0 + 10 + 20 + 30 + 1) / 5.0);
}

TEST(MetricVisibility, ClassesSplitAtHalfAndZero) {
    EXPECT_EQ(visibility_class(1.0), Visibility::Visible);
    EXPECT_EQ(visibility_class(0.5), Visibility::Visible);
    EXPECT_EQ(visibility_class(0.49), Visibility::PartlyHidden);
    EXPECT_EQ(visibility_class(0.01), Visibility::PartlyHidden);
    EXPECT_EQ(visibility_class(0.0), Visibility::Hidden);
}

// Visibility 1, 0.5, 0.3, 0 and one marker-free frame; the method reports (0,0) once at the start.
// Carry-over errors over the whole sequence: 0, 3, 4, 5 (truth at x = 0, 3, 4, 5).
// visible: frames 0,1 -> mean 1.5, reported 1 of 2; partly hidden: frame 2 -> 4; hidden: frame 3 -> 5.
TEST(MetricVisibility, BreakdownKeepsTheCarryOverOfTheWholeSequence) {
    const std::vector<TruthPoint> truth{at(0, 0, 1.0), at(3, 0, 0.5), at(4, 0, 0.3), at(5, 0, 0.0), absent()};
    const std::vector<Report> reports{pos(0, 0), none(), none(), none(), none()};
    const auto frames = evaluate_frames(truth, reports);
    const ErrorSummary vis = summarise(select_visibility(frames, truth, Visibility::Visible));
    const ErrorSummary part = summarise(select_visibility(frames, truth, Visibility::PartlyHidden));
    const ErrorSummary hid = summarise(select_visibility(frames, truth, Visibility::Hidden));
    EXPECT_EQ(vis.marker_frames, 2u);
    EXPECT_DOUBLE_EQ(vis.mean_px, 1.5);
    EXPECT_DOUBLE_EQ(vis.recall, 0.5);
    EXPECT_EQ(part.marker_frames, 1u);
    EXPECT_DOUBLE_EQ(part.mean_px, 4.0);
    EXPECT_EQ(hid.marker_frames, 1u);
    EXPECT_DOUBLE_EQ(hid.mean_px, 5.0);
    EXPECT_DOUBLE_EQ(hid.recall, 0.0);
    EXPECT_EQ(vis.marker_free_frames + part.marker_free_frames + hid.marker_free_frames, 0u);
}

TEST(MetricVisibility, MarkerFrameErrorsIsTheErrorVectorOfTheMarkerFrames) {
    CarryOverSequence s;
    const auto e = marker_frame_errors(evaluate_frames(s.truth, s.reports));
    ASSERT_EQ(e.size(), 5u);  // frame 3 (marker-free) left out
    EXPECT_EQ(e[0], kInf);
    EXPECT_DOUBLE_EQ(e[3], 8.0);
}

// Errors 1, 2, 2, +inf, NaN, 5: the NaN is ignored, 5 remain; the +inf is never below a threshold.
// CDF at 0 -> 0/5; 1 -> 1/5; 2 -> 3/5; 4.9 -> 3/5; 5 -> 4/5; 1e9 -> 4/5 (ends short of 1).
TEST(MetricCdf, CountsErrorsAtOrBelowEachThreshold) {
    const std::vector<double> e{1, 2, 2, kInf, std::numeric_limits<double>::quiet_NaN(), 5};
    const auto cdf = error_cdf(e, {0, 1, 2, 4.9, 5, 1e9});
    const std::vector<double> expected{0.0, 0.2, 0.6, 0.6, 0.8, 0.8};
    ASSERT_EQ(cdf.size(), expected.size());
    for (std::size_t i = 0; i < cdf.size(); ++i) EXPECT_DOUBLE_EQ(cdf[i], expected[i]) << "threshold " << i;
}

TEST(MetricCdf, IsMonotoneAndEndsAtOneWhenEveryErrorIsDefined) {
    std::vector<double> e;
    for (int i = 0; i < 200; ++i) e.push_back(0.37 * i + std::fmod(i * 7.3, 3.0));
    const auto t = cdf_thresholds(100, 40, {7.0});
    const auto cdf = error_cdf(e, t);
    for (std::size_t i = 1; i < cdf.size(); ++i) EXPECT_LE(cdf[i - 1], cdf[i]);
    EXPECT_DOUBLE_EQ(cdf.front(), 1.0 / 200);  // only e[0] = 0 is <= 0
    EXPECT_DOUBLE_EQ(cdf.back(), 1.0);
}

TEST(MetricCdf, ThresholdsSpanDecadesAndIncludeTheExtras) {
    const auto t = cdf_thresholds(150, 10, {7.0});
    EXPECT_DOUBLE_EQ(t.front(), 0.0);
    EXPECT_DOUBLE_EQ(t.back(), 1000.0);  // the first decade >= 150
    EXPECT_DOUBLE_EQ(t[1], kCdfMinPx);
    for (double v : {0.01, 0.1, 1.0, 7.0, 10.0, 100.0})
        EXPECT_NE(std::find(t.begin(), t.end(), v), t.end()) << v;
    for (std::size_t i = 1; i < t.size(); ++i) EXPECT_LT(t[i - 1], t[i]);
}
