#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "whycomb/eval_results.h"

namespace whycomb::eval {

double MethodRun::ms_per_frame() const {
    return reports.empty() ? std::numeric_limits<double>::quiet_NaN()
                           : 1000.0 * process_seconds / static_cast<double>(reports.size());
}

void compute_metrics(EvalResults& r) {
    double largest = 0;
    for (MethodRun& m : r.methods) {
        if (m.reports.size() != r.truth.size())
            throw std::invalid_argument("method " + m.name + ": " + std::to_string(m.reports.size()) +
                                        " frames tracked, truth has " + std::to_string(r.truth.size()));
        m.frames = evaluate_frames(r.truth, m.reports);
        m.summary = summarise(m.frames, r.threshold_px);
        for (std::size_t k = 0; k < m.by_visibility.size(); ++k)
            m.by_visibility[k] =
                summarise(select_visibility(m.frames, r.truth, kVisibilityClasses[k]), r.threshold_px);
        for (double e : marker_frame_errors(m.frames))
            if (std::isfinite(e)) largest = std::max(largest, e);
    }
    // The x axis of Fig. 9 reaches the largest error any method made (at least 100 px).
    r.cdf_thresholds = cdf_thresholds(std::max(largest, 100.0), 40, {r.threshold_px});
    for (MethodRun& m : r.methods) m.cdf = error_cdf(marker_frame_errors(m.frames), r.cdf_thresholds);

    r.tests.clear();
    for (std::size_t a = 0; a < r.methods.size(); ++a)
        for (std::size_t b = a + 1; b < r.methods.size(); ++b)
            r.tests.push_back({a, b,
                               wilcoxon_signed_rank(marker_frame_errors(r.methods[a].frames),
                                                    marker_frame_errors(r.methods[b].frames))});
}

}  // namespace whycomb::eval
