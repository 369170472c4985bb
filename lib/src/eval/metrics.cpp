#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "whycomb/eval_metrics.h"

namespace whycomb::eval {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

double ratio(std::size_t num, std::size_t den) {
    return den == 0 ? kNaN : static_cast<double>(num) / static_cast<double>(den);
}

double median_of(std::vector<double> v) {
    if (v.empty()) return kNaN;
    const std::size_t mid = v.size() / 2;
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(mid), v.end());
    const double upper = v[mid];
    if (v.size() % 2 == 1) return upper;
    const double lower = *std::max_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(mid));
    return 0.5 * (lower + upper);
}

}  // namespace

std::vector<FrameEvaluation> evaluate_frames(const std::vector<TruthPoint>& truth,
                                             const std::vector<Report>& reports) {
    if (truth.size() != reports.size())
        throw std::invalid_argument("evaluate_frames: " + std::to_string(truth.size()) +
                                    " truth frames but " + std::to_string(reports.size()) + " reports");
    std::vector<FrameEvaluation> out(truth.size());
    bool have_last = false;
    double last_x = 0, last_y = 0;
    for (std::size_t i = 0; i < truth.size(); ++i) {
        const TruthPoint& t = truth[i];
        const Report& r = reports[i];
        FrameEvaluation& f = out[i];
        f.marker = t.present;
        f.reported = r.has_position;
        if (r.has_position) {  // Sec. IV-B: x_i = x_{i-1} when there is no report
            have_last = true;
            last_x = r.x;
            last_y = r.y;
        }
        if (!t.present) continue;
        f.error = have_last ? std::hypot(last_x - t.x, last_y - t.y) : kInf;
        if (r.has_position) f.report_error = f.error;
    }
    return out;
}

ErrorSummary summarise(const std::vector<FrameEvaluation>& frames, double threshold_px) {
    ErrorSummary s;
    s.frames = frames.size();
    std::vector<double> defined;
    std::size_t carried_within = 0;
    double sum = 0, sum_sq = 0;
    for (const FrameEvaluation& f : frames) {
        if (!f.marker) {
            ++s.marker_free_frames;
            if (f.reported) ++s.false_reports;
            continue;
        }
        ++s.marker_frames;
        if (f.reported) {
            ++s.reported;
            if (f.report_error <= threshold_px) ++s.within;
        }
        if (std::isinf(f.error)) {
            ++s.undefined;
            continue;
        }
        defined.push_back(f.error);
        sum += f.error;
        sum_sq += f.error * f.error;
        if (f.error <= threshold_px) ++carried_within;
    }
    const double n = static_cast<double>(defined.size());
    s.mean_px = defined.empty() ? kNaN : sum / n;
    s.rms_px = defined.empty() ? kNaN : std::sqrt(sum_sq / n);
    s.median_px = median_of(std::move(defined));
    s.precision = ratio(s.within, s.reported);
    s.recall = ratio(s.reported, s.marker_frames);
    s.recall_within = ratio(s.within, s.marker_frames);
    s.precision_all_frames = ratio(s.within, s.reported + s.false_reports);
    s.cdf_at_threshold = ratio(carried_within, s.marker_frames);
    s.false_report_rate = ratio(s.false_reports, s.marker_free_frames);
    return s;
}

const char* to_string(Visibility v) {
    switch (v) {
        case Visibility::Visible:
            return "visible";
        case Visibility::PartlyHidden:
            return "partly_hidden";
        case Visibility::Hidden:
            return "hidden";
    }
    return "?";
}

Visibility visibility_class(double visible) {
    if (visible >= 0.5) return Visibility::Visible;
    if (visible > 0) return Visibility::PartlyHidden;
    return Visibility::Hidden;
}

std::vector<FrameEvaluation> select_visibility(const std::vector<FrameEvaluation>& frames,
                                               const std::vector<TruthPoint>& truth, Visibility v) {
    if (truth.size() != frames.size())
        throw std::invalid_argument("select_visibility: truth and frames differ in length");
    std::vector<FrameEvaluation> out;
    for (std::size_t i = 0; i < frames.size(); ++i)
        if (truth[i].present && visibility_class(truth[i].visible) == v) out.push_back(frames[i]);
    return out;
}

std::vector<double> marker_frame_errors(const std::vector<FrameEvaluation>& frames) {
    std::vector<double> e;
    for (const FrameEvaluation& f : frames)
        if (f.marker) e.push_back(f.error);
    return e;
}

std::vector<double> error_cdf(const std::vector<double>& errors, const std::vector<double>& thresholds) {
    std::vector<double> sorted;
    std::size_t total = 0;
    for (double e : errors) {
        if (std::isnan(e)) continue;
        ++total;
        if (std::isfinite(e)) sorted.push_back(e);
    }
    std::sort(sorted.begin(), sorted.end());
    std::vector<double> cdf;
    cdf.reserve(thresholds.size());
    for (double t : thresholds) {
        const auto below = std::upper_bound(sorted.begin(), sorted.end(), t) - sorted.begin();
        cdf.push_back(ratio(static_cast<std::size_t>(below), total));
    }
    return cdf;
}

std::vector<double> cdf_thresholds(double max_px, int per_decade, const std::vector<double>& extra) {
    if (per_decade < 1) throw std::invalid_argument("cdf_thresholds: per_decade must be >= 1");
    std::vector<double> t{0.0};
    const int top_decade = static_cast<int>(std::ceil(std::log10(std::max(max_px, 1.0))));
    const int bottom_decade = static_cast<int>(std::lround(std::log10(kCdfMinPx)));
    for (int k = bottom_decade * per_decade; k <= top_decade * per_decade; ++k) {
        const double v = std::pow(10.0, static_cast<double>(k) / per_decade);
        // Four significant digits keep the CSV readable and the decades exact.
        const double scale = std::pow(10.0, 3 - std::floor(std::log10(v)));
        t.push_back(std::round(v * scale) / scale);
    }
    for (double e : extra)
        if (std::isfinite(e) && e >= 0) t.push_back(e);
    std::sort(t.begin(), t.end());
    t.erase(std::unique(t.begin(), t.end()), t.end());
    return t;
}

}  // namespace whycomb::eval
