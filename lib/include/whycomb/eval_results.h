// One evaluation run: what each method reported over a sequence with ground truth, and the
// metrics computed from it (Sec. IV). The `whycomb eval` command fills the reports while it
// tracks; compute_metrics() derives everything else; eval_tables.h and eval_report.h write it.
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "whycomb/eval_filter.h"
#include "whycomb/eval_metrics.h"
#include "whycomb/eval_wilcoxon.h"
#include "whycomb/tracker.h"

namespace whycomb::eval {

struct MethodRun {
    Method method = Method::WhyComb;
    std::string name;  // to_string(method): whycode, convolution, whycomb
    // Filled while tracking, one entry per frame:
    std::vector<TrackState> states;
    std::vector<Report> reports;
    // Detector counters (Sec. IV-F); only where the detector runs on every frame, which the
    // convolution baseline does not do once it has its first detection.
    bool filter_counted = false;
    FilterTally filter_all, filter_marker_free;
    double process_seconds = 0;  // total time in Tracker::process()

    // Filled by compute_metrics():
    std::vector<FrameEvaluation> frames;
    ErrorSummary summary;
    std::array<ErrorSummary, 3> by_visibility{};  // indexed like kVisibilityClasses
    std::vector<double> cdf;                      // at EvalResults::cdf_thresholds

    double ms_per_frame() const;
};

struct PairedTest {
    std::size_t a = 0, b = 0;  // indices into EvalResults::methods; differences are a - b
    WilcoxonResult result;
};

struct EvalResults {
    std::string input, truth_path;  // for the report
    std::string settings;           // detector and tracker settings, one line, for the report
    double threshold_px = kPaperPrecisionThresholdPx;
    std::vector<long> truth_frames;  // frame numbers from the truth file
    std::vector<TruthPoint> truth;
    double decode_seconds = 0;  // reading and decoding the frames, all methods together
    std::vector<MethodRun> methods;

    // Filled by compute_metrics():
    std::vector<PairedTest> tests;  // every pair of methods, in command-line order
    std::vector<double> cdf_thresholds;
};

// Derives the per-frame errors, summaries, visibility breakdown, CDFs and Wilcoxon tests from the
// reports. Throws std::invalid_argument when a method's reports do not cover the truth's frames.
void compute_metrics(EvalResults& results);

}  // namespace whycomb::eval
