// report.md of an evaluation: our numbers next to the paper's published ones (Tables I and II,
// Sec. IV-F), the CDF plot (Fig. 9), the Wilcoxon tests (Sec. IV-C), the visibility breakdown
// and the processing time per frame.
#pragma once

#include <optional>
#include <ostream>
#include <string>

#include "whycomb/eval_results.h"

namespace whycomb::eval {

// The paper's published results on its 'Occluded' dataset (Tables I and II) for one method.
struct PublishedResult {
    double mean_error_px;
    double precision;  // 0..1, at 7 px
    double recall;     // 0..1
};
std::optional<PublishedResult> published_result(Method m);
// Sec. IV-F on the 'FalsePos' dataset: the inner filter alone, then with the size check.
constexpr double kPublishedInnerFilterRejection = 0.812;
constexpr double kPublishedFilterRejection = 0.987;

// `plot_file` is the CDF image's path relative to the report (empty: no plot).
void write_report_md(std::ostream& out, const EvalResults& r, const std::string& plot_file);

}  // namespace whycomb::eval
