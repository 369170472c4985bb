// Fuzz target: truth.csv as a user may hand it to `whycomb eval`, then the metrics over it.
//
// Any text either parses into points the metrics can use (finite positions, visible 0..1,
// consecutive frames) or is refused with std::runtime_error; the metrics, CDF and Wilcoxon test
// over what parses must not crash whatever the errors are.
#include "fuzz_target.h"

#include "truth_csv.h"
#include "whycomb/eval_metrics.h"
#include "whycomb/eval_wilcoxon.h"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace {

void check_points(const whycomb::io::GroundTruth& t) {
    if (t.frames.size() != t.points.size() || t.frames.empty()) __builtin_trap();
    for (std::size_t i = 0; i < t.points.size(); ++i) {
        const auto& p = t.points[i];
        if (i > 0 && t.frames[i] != t.frames[i - 1] + 1) __builtin_trap();
        if (p.present && !(std::isfinite(p.x) && std::isfinite(p.y))) __builtin_trap();
        if (!(p.visible >= 0 && p.visible <= 1)) __builtin_trap();
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::istringstream text(std::string(reinterpret_cast<const char*>(data), size));
    whycomb::io::GroundTruth truth;
    try {
        truth = whycomb::io::parse_truth_csv(text, "fuzz.csv");
    } catch (const std::runtime_error&) {
        return 0;  // refused, with a message: what bad input should get
    }
    check_points(truth);

    // Two methods: one reports the truth itself, nudged; one reports every third frame only.
    namespace ev = whycomb::eval;
    std::vector<ev::Report> a(truth.points.size()), b(truth.points.size());
    for (std::size_t i = 0; i < truth.points.size(); ++i) {
        const auto& p = truth.points[i];
        a[i] = {true, p.x + 0.5 * (i % 3), p.y - 0.25};
        b[i] = {i % 3 == 0, p.x + 9, p.y};
    }
    const auto fa = ev::evaluate_frames(truth.points, a), fb = ev::evaluate_frames(truth.points, b);
    const ev::ErrorSummary sa = ev::summarise(fa), sb = ev::summarise(fb);
    if (sa.within > sa.reported || sb.within > sb.reported) __builtin_trap();
    for (ev::Visibility v : ev::kVisibilityClasses) ev::summarise(ev::select_visibility(fb, truth.points, v));
    const auto ea = ev::marker_frame_errors(fa), eb = ev::marker_frame_errors(fb);
    const auto cdf = ev::error_cdf(eb, ev::cdf_thresholds(100, 10, {7.0}));
    for (double c : cdf)
        if (!(c >= 0 && c <= 1)) __builtin_trap();
    ev::wilcoxon_signed_rank(ea, eb);
    return 0;
}

namespace whycomb::fuzz {

std::vector<std::vector<std::uint8_t>> seed_inputs() {
    const char* files[] = {
        "frame,x,y,visible\n0,10.5,20.25,1\n1,11,20,0.5\n2,,,\n3,12,21,0\n",
        "# written by hand\nvisible,frame,y,x,angle\n1,5,3.5,4.5,0.1\n0.25,6,3.6,4.4,0.2\n\n0,7,3.7,4.3,0.3\n",
        "frame,x,y,visible\r\n0,1e3,2e3,1\r\n1,1000.5,2000.5,0.999\r\n",
    };
    std::vector<std::vector<std::uint8_t>> seeds;
    for (const char* f : files) seeds.emplace_back(f, f + std::char_traits<char>::length(f));
    return seeds;
}

}  // namespace whycomb::fuzz
