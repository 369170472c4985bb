// Localisation metrics of the paper's evaluation (Sec. IV): per-frame errors with the carry-over
// rule, their mean / median / RMS (Table I), precision and recall at a distance threshold
// (Table II), and the error CDF (Fig. 9).
//
// Conventions used throughout:
//  - A frame is a *marker frame* when the ground truth gives the marker's position (it may be
//    fully hidden: visible == 0), and *marker-free* when the truth has no position. Error metrics
//    use marker frames only; marker-free frames give the false-report rate.
//  - A method *reports* in a frame when it gives a position (tracker state detected or tracked).
//  - The carry-over error (Sec. IV-B) of a marker frame in which the method does not report is the
//    distance from the last position it reported. Before its first report there is nothing to
//    carry over: that error is +inf, a miss. It is excluded from the mean, median and RMS (they
//    would be infinite) and counted separately (`undefined`); it counts in the CDF's denominator
//    and never below a threshold, and ranks above every finite error in the Wilcoxon test.
#pragma once

#include <cstddef>
#include <limits>
#include <vector>

namespace whycomb::eval {

// Table II's threshold (Sec. IV-E): 7 px, the smallest marker radius in the paper's data.
constexpr double kPaperPrecisionThresholdPx = 7.0;

// One frame of ground truth.
struct TruthPoint {
    bool present = false;  // the truth gives the marker's position in this frame
    double x = 0, y = 0;   // centre, px
    double visible = 1;    // visible fraction of the marker, 0..1 (0: fully hidden)
};

// What a method gave in one frame.
struct Report {
    bool has_position = false;  // detected or tracked; false when lost
    double x = 0, y = 0;
};

// One frame as the metrics see it.
struct FrameEvaluation {
    bool marker = false;    // a marker frame (truth has a position)
    bool reported = false;  // the method reported a position in this frame
    // Carry-over error (Sec. IV-B), px: +inf before the method's first report, NaN when marker-free.
    double error = std::numeric_limits<double>::quiet_NaN();
    // Error of this frame's own report, px (no carry-over): NaN when not reported or marker-free.
    double report_error = std::numeric_limits<double>::quiet_NaN();
};

// Pairs truth and reports frame by frame and applies the carry-over rule (Sec. IV-B). A report in
// a marker-free frame is still the method's last position and is carried over into later frames.
// Throws std::invalid_argument when the sequences differ in length.
std::vector<FrameEvaluation> evaluate_frames(const std::vector<TruthPoint>& truth,
                                             const std::vector<Report>& reports);

// The numbers of Tables I and II for one method over a set of frames. Ratios are in 0..1 and NaN
// when their denominator is zero; error statistics are NaN when no error is defined.
struct ErrorSummary {
    std::size_t frames = 0;         // frames considered
    std::size_t marker_frames = 0;  // of which marker frames
    std::size_t reported = 0;       // marker frames in which the method reported
    std::size_t within = 0;         // ... and its report was within the threshold
    std::size_t undefined = 0;      // marker frames before the first report (carry-over error +inf)

    // Over the defined carry-over errors of marker frames (Table I reports the mean).
    double mean_px = 0, median_px = 0, rms_px = 0;

    // Table II. precision = within / reported: of the marker frames in which the method reports,
    // the fraction whose report is within the threshold (no carry-over: a frame without a report
    // is neither a hit nor a false hit). recall = reported / marker_frames: the fraction of marker
    // frames in which it reports at all (so an always-reporting tracker has 100 %, as in the paper).
    double precision = 0, recall = 0;
    // within / marker_frames: the fraction of marker frames with a report within the threshold.
    double recall_within = 0;
    // within / (reported + false_reports): precision when each report on a marker-free frame also
    // counts as a false one.
    double precision_all_frames = 0;
    // The carry-over CDF at the threshold: the fraction of marker frames whose carry-over error is
    // within it (what Fig. 9 shows at x = threshold).
    double cdf_at_threshold = 0;

    std::size_t marker_free_frames = 0;
    std::size_t false_reports = 0;  // marker-free frames in which the method reported a position
    double false_report_rate = 0;   // false_reports / marker_free_frames
};

ErrorSummary summarise(const std::vector<FrameEvaluation>& frames,
                       double threshold_px = kPaperPrecisionThresholdPx);

// How much of the marker the truth says is visible; the breakdown that shows what occlusion does.
enum class Visibility {
    Visible,       // visible >= 0.5
    PartlyHidden,  // 0 < visible < 0.5
    Hidden,        // visible == 0
};
// In enum order: kVisibilityClasses[k] == Visibility(k).
constexpr Visibility kVisibilityClasses[] = {Visibility::Visible, Visibility::PartlyHidden,
                                             Visibility::Hidden};
const char* to_string(Visibility v);
Visibility visibility_class(double visible);

// The marker frames of one visibility class (marker-free frames belong to none), with their
// carry-over errors computed over the whole sequence. `truth` and `frames` are index-aligned.
std::vector<FrameEvaluation> select_visibility(const std::vector<FrameEvaluation>& frames,
                                               const std::vector<TruthPoint>& truth, Visibility v);

// The error vector e^m of Sec. IV-B: the carry-over errors of the marker frames, in frame order
// (+inf where undefined). The Wilcoxon test pairs two methods' vectors; the CDF is built from it.
std::vector<double> marker_frame_errors(const std::vector<FrameEvaluation>& frames);

// Empirical CDF of the errors (Fig. 9): for each threshold t, the fraction of errors <= t. NaN
// entries are ignored; +inf entries count in the denominator and never below a threshold, so the
// curve ends at (defined errors) / (all errors), short of 1 when the method missed the start.
std::vector<double> error_cdf(const std::vector<double>& errors, const std::vector<double>& thresholds);

// Thresholds for the CDF: 0, then `per_decade` log-spaced values per decade from kCdfMinPx up to
// the first decade >= max_px, plus each of `extra` (e.g. the precision threshold); sorted, unique.
constexpr double kCdfMinPx = 0.01;  // sub-pixel detectors reach ~0.01 px on clean frames
std::vector<double> cdf_thresholds(double max_px, int per_decade = 40, const std::vector<double>& extra = {});

}  // namespace whycomb::eval
