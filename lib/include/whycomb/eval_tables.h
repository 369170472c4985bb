// The evaluation's CSV files and its console table. Ratios are written in 0..1; an undefined
// value (NaN: nothing to measure) is an empty cell; a miss before the first report is `inf`.
#pragma once

#include <ostream>

#include "whycomb/eval_results.h"

namespace whycomb::eval {

// errors.csv: frame,truth_x,truth_y,visible, then per method M: M_state,M_x,M_y,M_error
// (M_x, M_y: this frame's report, empty when lost; M_error: the carry-over error of Sec. IV-B).
void write_errors_csv(std::ostream& out, const EvalResults& r);
// summary.csv: one row per method with the Table I and II numbers, filter rates and timing.
void write_summary_csv(std::ostream& out, const EvalResults& r);
// visibility.csv: the summary per method and visibility class (visible, partly_hidden, hidden).
void write_visibility_csv(std::ostream& out, const EvalResults& r);
// cdf.csv: threshold_px, then one column per method (Fig. 9).
void write_cdf_csv(std::ostream& out, const EvalResults& r);
// wilcoxon.csv: method_a,method_b,pairs,zeros,n,W,W_minus,z,p,exact.
void write_wilcoxon_csv(std::ostream& out, const EvalResults& r);
// A short fixed-width table for the terminal.
void write_console_summary(std::ostream& out, const EvalResults& r);

}  // namespace whycomb::eval
