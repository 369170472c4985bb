// From the methods' reports to the files of `whycomb eval`: compute_metrics(), the CSV tables
// and report.md.
#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>

#include "whycomb/eval_report.h"
#include "whycomb/eval_results.h"
#include "whycomb/eval_tables.h"

using namespace whycomb;
using namespace whycomb::eval;

namespace {

// 40 frames, the marker at (100 + i, 50), fully hidden in frames 10..19, absent in 30..39.
// whycode reports exactly but only where visible; whycomb reports everywhere 1 px off, also in
// the marker-free frames (a false report each); convolution reports 20 px off everywhere.
EvalResults three_methods() {
    EvalResults r;
    r.input = "frames/";
    r.truth_path = "truth.csv";
    for (int i = 0; i < 40; ++i) {
        r.truth_frames.push_back(i);
        TruthPoint t;
        t.present = i < 30;
        t.x = 100 + i;
        t.y = 50;
        t.visible = (i >= 10 && i < 20) ? 0.0 : 1.0;
        r.truth.push_back(t);
    }
    for (Method m : {Method::WhyCode, Method::Convolution, Method::WhyComb}) {
        MethodRun run;
        run.method = m;
        run.name = to_string(m);
        run.process_seconds = 0.040;  // 1 ms per frame
        for (int i = 0; i < 40; ++i) {
            const TruthPoint& t = r.truth[static_cast<std::size_t>(i)];
            Report rep;
            if (m == Method::WhyCode)
                rep = {t.present && t.visible > 0, t.x, t.y};
            else if (m == Method::WhyComb)
                rep = {true, 101.0 + i, 50};
            else
                rep = {true, 100.0 + i, 70};
            run.reports.push_back(rep);
            run.states.push_back(rep.has_position ? TrackState::Detected : TrackState::Lost);
        }
        run.filter_counted = m != Method::Convolution;
        r.methods.push_back(std::move(run));
    }
    compute_metrics(r);
    return r;
}

std::size_t lines(const std::string& s) {
    return static_cast<std::size_t>(std::count(s.begin(), s.end(), '\n'));
}

}  // namespace

// whycode: frames 0..9 and 20..29 exact; 10..19 carry frame 9's (109,50) while the marker moves
// to 110..119 -> errors 1..10 (mean 5.5); over 30 marker frames mean = 55/30 = 1.8333.
// precision 20/20, recall 20/30. whycomb: error 1 everywhere, recall 1, 10 false reports.
TEST(EvalResults, ComputeMetricsFillsSummariesBreakdownAndTests) {
    const EvalResults r = three_methods();
    const ErrorSummary& code = r.methods[0].summary;
    EXPECT_NEAR(code.mean_px, 55.0 / 30, 1e-12);
    EXPECT_DOUBLE_EQ(code.precision, 1.0);
    EXPECT_NEAR(code.recall, 20.0 / 30, 1e-12);
    const ErrorSummary& hidden = r.methods[0].by_visibility[static_cast<std::size_t>(Visibility::Hidden)];
    EXPECT_EQ(hidden.marker_frames, 10u);
    EXPECT_DOUBLE_EQ(hidden.mean_px, 5.5);
    EXPECT_DOUBLE_EQ(hidden.recall, 0.0);
    const ErrorSummary& comb = r.methods[2].summary;
    EXPECT_DOUBLE_EQ(comb.mean_px, 1.0);
    EXPECT_DOUBLE_EQ(comb.recall, 1.0);
    EXPECT_EQ(comb.false_reports, 10u);
    EXPECT_DOUBLE_EQ(r.methods[1].summary.precision, 0.0);  // 20 px off: never within 7 px
    ASSERT_EQ(r.tests.size(), 3u);                          // every pair
    EXPECT_EQ(r.tests[1].a, 0u);
    EXPECT_EQ(r.tests[1].b, 2u);
    EXPECT_LT(r.tests[2].result.p, 0.001);  // convolution (20 px) vs whycomb (1 px), 30 pairs
    EXPECT_DOUBLE_EQ(r.methods[0].ms_per_frame(), 1.0);
    EXPECT_DOUBLE_EQ(r.methods[2].cdf.back(), 1.0);
}

TEST(EvalResults, TablesHaveOneRowPerFrameMethodOrThreshold) {
    const EvalResults r = three_methods();
    std::ostringstream errors, summary, visibility, cdf, wilcoxon;
    write_errors_csv(errors, r);
    write_summary_csv(summary, r);
    write_visibility_csv(visibility, r);
    write_cdf_csv(cdf, r);
    write_wilcoxon_csv(wilcoxon, r);
    EXPECT_EQ(lines(errors.str()), 41u);
    EXPECT_EQ(
        errors.str().substr(0, errors.str().find('\n')),
        "frame,truth_x,truth_y,visible,whycode_state,whycode_x,whycode_y,whycode_error,convolution_state,"
        "convolution_x,convolution_y,convolution_error,whycomb_state,whycomb_x,whycomb_y,whycomb_error");
    EXPECT_NE(errors.str().find("\n35,,,1.000,lost,,,,detected,135.000,70.000,,detected,136.000,50.000,\n"),
              std::string::npos);  // a marker-free frame: no truth, no error
    EXPECT_EQ(lines(summary.str()), 4u);
    EXPECT_EQ(lines(visibility.str()), 1u + 3 * 3);
    EXPECT_EQ(lines(cdf.str()), 1 + r.cdf_thresholds.size());
    EXPECT_EQ(cdf.str().substr(0, cdf.str().find('\n')), "threshold_px,whycode,convolution,whycomb");
    EXPECT_EQ(lines(wilcoxon.str()), 4u);
}

TEST(EvalResults, ReportPutsOurNumbersBesideThePapers) {
    const EvalResults r = three_methods();
    std::ostringstream md;
    write_report_md(md, r, "cdf.png");
    const std::string s = md.str();
    for (const char* needle :
         {"## Localisation error (Table I)", "## Precision and recall (Table II)",
          "![CDF of the localisation error](cdf.png)", "## Wilcoxon signed-rank tests", "## Filter rejection",
          "## By visibility", "## Processing time", "| whycomb | 1.00 | 4.3 |", "| whycode | 1.83 | 10.5 |",
          "134.2", "98.7 %", "40.5 %"})
        EXPECT_NE(s.find(needle), std::string::npos) << needle;
}
