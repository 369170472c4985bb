#include <cmath>
#include <cstdio>
#include <string>

#include "whycomb/eval_report.h"

namespace whycomb::eval {

std::optional<PublishedResult> published_result(Method m) {
    switch (m) {  // Tables I and II of the paper
        case Method::WhyComb:
            return PublishedResult{4.3, 0.987, 1.0};
        case Method::WhyCode:
            return PublishedResult{10.5, 0.976, 0.405};
        case Method::Convolution:
            return PublishedResult{134.2, 0.928, 1.0};
    }
    return std::nullopt;
}

namespace {

std::string fixed(double v, int decimals) {
    if (std::isnan(v)) return "–";
    if (std::isinf(v)) return "∞";
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
    return buf;
}

std::string percent(double v) {
    return std::isnan(v) ? "–" : fixed(100 * v, 1) + " %";
}

std::string p_value(double p) {
    if (p < 1e-4) return "< 0.0001";
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.4f", p);
    return buf;
}

std::string published_px(Method m) {
    const auto p = published_result(m);
    return p ? fixed(p->mean_error_px, 1) : "–";
}

void write_header(std::ostream& out, const EvalResults& r) {
    const ErrorSummary& s = r.methods.empty() ? ErrorSummary{} : r.methods.front().summary;
    out << "# WhyComb evaluation\n\n"
        << "- input: `" << r.input << "`\n"
        << "- ground truth: `" << r.truth_path << "`\n"
        << "- frames: " << r.truth.size() << " (" << s.marker_frames << " with the marker, of which "
        << (r.methods.empty()
                ? 0
                : r.methods.front().by_visibility[static_cast<std::size_t>(Visibility::Hidden)].marker_frames)
        << " fully hidden; " << s.marker_free_frames << " marker-free)\n"
        << "- settings: " << r.settings << "\n"
        << "- precision threshold: " << fixed(r.threshold_px, 1) << " px (paper Sec. IV-E: 7 px)\n\n"
        << "Definitions (paper Sec. IV). A method *reports* in a frame when it gives a position (state "
           "`detected` or `tracked`). The error of a frame without a report is the distance from the last "
           "reported position (carry-over, Sec. IV-B); before the first report it is undefined, counted as a "
           "miss: left out of mean, median and RMS (column *undefined*), counted in the CDF's denominator. "
           "Marker-free frames (no position in the truth) are left out of the error metrics and give the "
           "false-report rate. *Precision*: of the frames with the marker in which the method reports, the "
           "share whose report is within the threshold. *Recall*: the share of frames with the marker in "
           "which the method reports at all. *Recall within threshold*: the share of frames with the marker "
           "in which it reports within the threshold.\n\n";
}

void write_table_1(std::ostream& out, const EvalResults& r) {
    out << "## Localisation error (Table I)\n\n"
        << "| Method | mean error [px] | paper [px] | median [px] | RMS [px] | undefined frames |\n"
        << "|---|---:|---:|---:|---:|---:|\n";
    for (const MethodRun& m : r.methods) {
        const ErrorSummary& s = m.summary;
        out << "| " << m.name << " | " << fixed(s.mean_px, 2) << " | " << published_px(m.method) << " | "
            << fixed(s.median_px, 2) << " | " << fixed(s.rms_px, 2) << " | " << s.undefined << " |\n";
    }
    out << '\n';
}

void write_table_2(std::ostream& out, const EvalResults& r) {
    out << "## Precision and recall (Table II)\n\n"
        << "| Method | precision | paper | recall | paper | recall within " << fixed(r.threshold_px, 1)
        << " px | precision incl. marker-free frames | false reports on marker-free frames |\n"
        << "|---|---:|---:|---:|---:|---:|---:|---:|\n";
    for (const MethodRun& m : r.methods) {
        const ErrorSummary& s = m.summary;
        const auto pub = published_result(m.method);
        out << "| " << m.name << " | " << percent(s.precision) << " | "
            << (pub ? percent(pub->precision) : "–") << " | " << percent(s.recall) << " | "
            << (pub ? percent(pub->recall) : "–") << " | " << percent(s.recall_within) << " | "
            << percent(s.precision_all_frames) << " | " << s.false_reports << " / " << s.marker_free_frames
            << " (" << percent(s.false_report_rate) << ") |\n";
    }
    out << '\n';
}

void write_cdf(std::ostream& out, const EvalResults& r, const std::string& plot_file) {
    out << "## Error CDF (Fig. 9)\n\n";
    if (!plot_file.empty()) out << "![CDF of the localisation error](" << plot_file << ")\n\n";
    out << "Share of frames with the marker whose carry-over error is at most the threshold (all samples "
           "in `cdf.csv`):\n\n| threshold [px] |";
    for (const MethodRun& m : r.methods) out << ' ' << m.name << " |";
    out << "\n|---:|";
    for (std::size_t k = 0; k < r.methods.size(); ++k) out << "---:|";
    out << '\n';
    const double shown[] = {1, 2, 5, r.threshold_px, 10, 20, 50, 100};
    double previous = -1;
    for (double t : shown) {
        if (t <= previous) continue;  // the precision threshold may coincide with or precede a row
        previous = t;
        const std::vector<double> one{t};
        out << "| " << fixed(t, 1) << " |";
        for (const MethodRun& m : r.methods)
            out << ' ' << percent(error_cdf(marker_frame_errors(m.frames), one)[0]) << " |";
        out << '\n';
    }
    out << '\n';
}

void write_wilcoxon(std::ostream& out, const EvalResults& r) {
    out << "## Wilcoxon signed-rank tests (Sec. IV-C)\n\n"
        << "Paired carry-over errors of the frames with the marker; zero differences dropped; misses rank "
           "above every error. The paper reports p < 0.001 for whycode–whycomb and whycode–convolution.\n\n"
        << "| Methods (a – b) | pairs | n | W (a > b) | z | p | p from | lower errors |\n"
        << "|---|---:|---:|---:|---:|---:|---|---|\n";
    for (const PairedTest& t : r.tests) {
        const WilcoxonResult& w = t.result;
        const std::string& a = r.methods[t.a].name;
        const std::string& b = r.methods[t.b].name;
        const std::string lower = w.p >= 0.05 ? "no significant difference" : (w.w_plus > w.w_minus ? b : a);
        out << "| " << a << " – " << b << " | " << w.pairs << " | " << w.n << " | " << fixed(w.w_plus, 1)
            << " | " << fixed(w.z, 2) << " | " << p_value(w.p) << " | "
            << (w.exact ? "exact" : "normal approx.") << " | " << lower << " |\n";
    }
    out << '\n';
}

void write_filter(std::ostream& out, const EvalResults& r) {
    out << "## Filter rejection (Sec. IV-F)\n\n"
        << "Of the candidates that passed the geometric tests, the share removed by the inner-segment filter "
           "and the radius check (the paper's filters), and by all our filters (with the radial-structure "
           "and code checks of docs/method.md). The paper measured it on frames with false positives only (inner filter "
        << percent(kPublishedInnerFilterRejection) << ", with the size check "
        << percent(kPublishedFilterRejection)
        << "); the marker-free frames are our closest equivalent, where every accepted candidate is "
           "false. *False candidates* takes the true marker's acceptances (a detection within the "
           "threshold of the truth) out of the whole sequence's count.\n\n"
        << "| Method | reached filters | inner filter | inner + radius | all filters | all filters, false "
           "candidates | paper | all filters, marker-free frames | false detections passed (marker-free frames) |\n"
        << "|---|---:|---:|---:|---:|---:|---:|---:|---:|\n";
    bool any = false;
    for (const MethodRun& m : r.methods) {
        if (!m.filter_counted) continue;
        any = true;
        const FilterTally& f = m.filter_all;
        out << "| " << m.name << " | "
            << (f.accepted + f.rejected_inner_filter + f.rejected_radius + f.rejected_structure + f.rejected_code)
            << " | " << percent(inner_filter_rejection_rate(f)) << " | " << percent(paper_filter_rejection_rate(f))
            << " | " << percent(filter_rejection_rate(f)) << " | " << percent(false_detection_rejection_rate(f))
            << " | " << percent(kPublishedFilterRejection) << " | "
            << percent(filter_rejection_rate(m.filter_marker_free)) << " | " << m.filter_marker_free.accepted
            << " in " << m.filter_marker_free.frames_with_accepted << " of " << m.filter_marker_free.frames
            << " frames |\n";
    }
    if (!any) out << "| (no method runs the detector on every frame) | | | | | | | | |\n";
    out << "\nThe convolution baseline stops running the detector after its first detection, so it has no "
           "per-frame detector counts.\n\n";
}

void write_visibility(std::ostream& out, const EvalResults& r) {
    out << "## By visibility of the marker\n\n"
        << "visible: ≥ 50 % of the marker visible; partly hidden: 0–50 %; hidden: fully covered (truth "
           "still knows where it is).\n\n"
        << "| Method | visibility | frames | mean error [px] | undefined | precision | recall | recall "
           "within "
        << fixed(r.threshold_px, 1) << " px |\n"
        << "|---|---|---:|---:|---:|---:|---:|---:|\n";
    for (const MethodRun& m : r.methods)
        for (std::size_t k = 0; k < m.by_visibility.size(); ++k) {
            const ErrorSummary& s = m.by_visibility[k];
            out << "| " << m.name << " | " << to_string(kVisibilityClasses[k]) << " | " << s.marker_frames
                << " | " << fixed(s.mean_px, 2) << " | " << s.undefined << " | " << percent(s.precision)
                << " | " << percent(s.recall) << " | " << percent(s.recall_within) << " |\n";
        }
    out << '\n';
}

void write_timing(std::ostream& out, const EvalResults& r) {
    out << "## Processing time\n\n"
        << "Time in `Tracker::process()` per frame (this machine, single thread; decoding excluded).\n\n"
        << "| Method | ms per frame | frames per second |\n|---|---:|---:|\n";
    for (const MethodRun& m : r.methods) {
        const double ms = m.ms_per_frame();
        out << "| " << m.name << " | " << fixed(ms, 2) << " | " << (ms > 0 ? fixed(1000.0 / ms, 1) : "–")
            << " |\n";
    }
    if (!r.truth.empty())
        out << "\nReading and decoding: "
            << fixed(1000.0 * r.decode_seconds / static_cast<double>(r.truth.size()), 2)
            << " ms per frame (shared by all methods).\n";
    out << '\n';
}

}  // namespace

void write_report_md(std::ostream& out, const EvalResults& r, const std::string& plot_file) {
    write_header(out, r);
    write_table_1(out, r);
    write_table_2(out, r);
    write_cdf(out, r, plot_file);
    write_wilcoxon(out, r);
    write_filter(out, r);
    write_visibility(out, r);
    write_timing(out, r);
}

}  // namespace whycomb::eval
