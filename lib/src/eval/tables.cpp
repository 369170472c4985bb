#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>

#include "whycomb/eval_tables.h"

namespace whycomb::eval {

namespace {

// Shortest round-trip-safe enough text for a CSV cell; empty for NaN.
std::string cell(double v, int decimals = 4) {
    if (std::isnan(v)) return "";
    if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
    return buf;
}

std::string cell(std::size_t v) {
    return std::to_string(v);
}
std::string cell(std::int64_t v) {
    return std::to_string(v);
}

std::string percent(double v) {
    if (std::isnan(v)) return "-";
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.1f%%", 100 * v);
    return buf;
}

void write_summary_columns(std::ostream& out) {
    out << "frames,marker_frames,reported,within,undefined,mean_px,median_px,rms_px,precision,recall,"
           "recall_within,precision_all_frames,cdf_at_threshold,marker_free_frames,false_reports,false_"
           "report_rate";
}

void write_summary_cells(std::ostream& out, const ErrorSummary& s) {
    out << cell(s.frames) << ',' << cell(s.marker_frames) << ',' << cell(s.reported) << ',' << cell(s.within)
        << ',' << cell(s.undefined) << ',' << cell(s.mean_px) << ',' << cell(s.median_px) << ','
        << cell(s.rms_px) << ',' << cell(s.precision) << ',' << cell(s.recall) << ',' << cell(s.recall_within)
        << ',' << cell(s.precision_all_frames) << ',' << cell(s.cdf_at_threshold) << ','
        << cell(s.marker_free_frames) << ',' << cell(s.false_reports) << ',' << cell(s.false_report_rate);
}

}  // namespace

void write_errors_csv(std::ostream& out, const EvalResults& r) {
    out << "frame,truth_x,truth_y,visible";
    for (const MethodRun& m : r.methods)
        out << ',' << m.name << "_state," << m.name << "_x," << m.name << "_y," << m.name << "_error";
    out << '\n';
    for (std::size_t i = 0; i < r.truth.size(); ++i) {
        const TruthPoint& t = r.truth[i];
        out << r.truth_frames[i] << ',';
        if (t.present)
            out << cell(t.x, 3) << ',' << cell(t.y, 3);
        else
            out << ',';
        out << ',' << cell(t.visible, 3);
        for (const MethodRun& m : r.methods) {
            const Report& rep = m.reports[i];
            out << ',' << to_string(m.states[i]) << ',';
            if (rep.has_position)
                out << cell(rep.x, 3) << ',' << cell(rep.y, 3);
            else
                out << ',';
            out << ',' << cell(m.frames[i].error, 3);
        }
        out << '\n';
    }
}

void write_summary_csv(std::ostream& out, const EvalResults& r) {
    out << "method,threshold_px,";
    write_summary_columns(out);
    out << ",filter_rejection,inner_filter_rejection,filter_rejection_marker_free,"
           "false_detections_marker_free,marker_free_frames_with_false_detection,filter_rejection_false,"
           "ms_per_frame\n";
    for (const MethodRun& m : r.methods) {
        out << m.name << ',' << cell(r.threshold_px, 2) << ',';
        write_summary_cells(out, m.summary);
        if (m.filter_counted)
            out << ',' << cell(filter_rejection_rate(m.filter_all)) << ','
                << cell(inner_filter_rejection_rate(m.filter_all)) << ','
                << cell(filter_rejection_rate(m.filter_marker_free)) << ','
                << cell(m.filter_marker_free.accepted) << ','
                << cell(m.filter_marker_free.frames_with_accepted) << ','
                << cell(false_detection_rejection_rate(m.filter_all));
        else
            out << ",,,,,,";
        out << ',' << cell(m.ms_per_frame(), 3) << '\n';
    }
}

void write_visibility_csv(std::ostream& out, const EvalResults& r) {
    out << "method,visibility,";
    write_summary_columns(out);
    out << '\n';
    for (const MethodRun& m : r.methods)
        for (std::size_t k = 0; k < m.by_visibility.size(); ++k) {
            out << m.name << ',' << to_string(kVisibilityClasses[k]) << ',';
            write_summary_cells(out, m.by_visibility[k]);
            out << '\n';
        }
}

void write_cdf_csv(std::ostream& out, const EvalResults& r) {
    out << "threshold_px";
    for (const MethodRun& m : r.methods) out << ',' << m.name;
    out << '\n';
    for (std::size_t i = 0; i < r.cdf_thresholds.size(); ++i) {
        char threshold[32];  // thresholds carry 4 significant digits (cdf_thresholds)
        std::snprintf(threshold, sizeof threshold, "%.6g", r.cdf_thresholds[i]);
        out << threshold;
        for (const MethodRun& m : r.methods) out << ',' << cell(m.cdf[i], 5);
        out << '\n';
    }
}

void write_wilcoxon_csv(std::ostream& out, const EvalResults& r) {
    out << "method_a,method_b,pairs,zeros,n,W,W_minus,z,p,exact\n";
    for (const PairedTest& t : r.tests) {
        const WilcoxonResult& w = t.result;
        char p[32];
        std::snprintf(p, sizeof p, "%.6g", w.p);
        out << r.methods[t.a].name << ',' << r.methods[t.b].name << ',' << cell(w.pairs) << ','
            << cell(w.zeros) << ',' << cell(w.n) << ',' << cell(w.w_plus, 1) << ',' << cell(w.w_minus, 1)
            << ',' << cell(w.z, 4) << ',' << p << ',' << (w.exact ? "exact" : "normal") << '\n';
    }
}

void write_console_summary(std::ostream& out, const EvalResults& r) {
    char line[256];
    std::snprintf(line, sizeof line, "%-12s %9s %9s %9s %10s %8s %10s %9s %9s\n", "method", "mean px",
                  "median px", "rms px", "precision", "recall", "recall@thr", "undefined", "ms/frame");
    out << line;
    for (const MethodRun& m : r.methods) {
        const ErrorSummary& s = m.summary;
        std::snprintf(line, sizeof line, "%-12s %9s %9s %9s %10s %8s %10s %9zu %9s\n", m.name.c_str(),
                      cell(s.mean_px, 2).c_str(), cell(s.median_px, 2).c_str(), cell(s.rms_px, 2).c_str(),
                      percent(s.precision).c_str(), percent(s.recall).c_str(),
                      percent(s.recall_within).c_str(), s.undefined, cell(m.ms_per_frame(), 2).c_str());
        out << line;
    }
    for (const PairedTest& t : r.tests) {
        std::snprintf(line, sizeof line, "wilcoxon %s vs %s: W=%.1f n=%zu p=%.3g\n",
                      r.methods[t.a].name.c_str(), r.methods[t.b].name.c_str(), t.result.w_plus, t.result.n,
                      t.result.p);
        out << line;
    }
}

}  // namespace whycomb::eval
