// whycomb eval: runs the methods over a sequence with ground truth and writes the paper's
// evaluation (Sec. IV): per-frame errors, Tables I and II, the error CDF (Fig. 9) as CSV and PNG,
// the Wilcoxon tests, the filter rejection rate and a markdown report.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include "args.h"
#include "commands.h"
#include "detector_options.h"
#include "frame_source.h"
#include "plot.h"
#include "progress.h"
#include "truth_csv.h"
#include "whycomb/eval_report.h"
#include "whycomb/eval_results.h"
#include "whycomb/eval_tables.h"
#include "whycomb/tracker.h"

namespace fs = std::filesystem;

namespace whycomb::cli {

namespace {

const char* const kUsage =
    "usage: whycomb eval --truth truth.csv INPUT --out DIR [options]\n\n"
    "Runs each method over INPUT (a directory of images, a printf pattern such as frames/%%05d.png, or a\n"
    "video) and compares its positions with the ground truth, as in the WhyComb paper, Sec. IV.\n"
    "truth.csv: header frame,x,y,visible[,...], one row per input frame in order; x,y empty when the\n"
    "marker is not in the frame; visible = visible fraction of the marker, 0..1.\n\n"
    "Writes into DIR: errors.csv (per frame and method), summary.csv (Tables I and II), visibility.csv,\n"
    "cdf.csv and cdf.png (Fig. 9), wilcoxon.csv (Sec. IV-C) and report.md (all of it beside the\n"
    "paper's numbers).\n\n"
    "options:\n"
    "  --truth FILE          ground truth CSV (required)\n"
    "  --out DIR             output directory, created if needed (required)\n"
    "  --methods LIST        comma-separated: whycode,convolution,whycomb (default: all three)\n"
    "  --target-id K         follow only the marker with ID K (default 0: any marker)\n"
    "  --threshold PX        precision threshold, px (default 7, as the paper)\n"
    "  --no-progress         no progress bar on stderr\n"
    "  and the tracking options of `whycomb track --help` (--search-bands N, --max-speed V, ...)\n"
    "%s";

std::vector<Method> parse_methods(const std::string& list) {
    std::vector<Method> methods;
    std::stringstream in(list);
    std::string name;
    while (std::getline(in, name, ',')) {
        Method m;
        if (!parse_method(name, m))
            throw std::invalid_argument("option --methods: unknown method '" + name +
                                        "' (expected whycode, convolution or whycomb)");
        for (Method seen : methods)
            if (seen == m) throw std::invalid_argument("option --methods: " + name + " is listed twice");
        methods.push_back(m);
    }
    if (methods.empty()) throw std::invalid_argument("option --methods: no method given");
    return methods;
}

// The position a method reports in a frame: its first followed marker that is not lost.
eval::Report report_of(const FrameResult& result, TrackState& state) {
    for (const MarkerResult& m : result.markers)
        if (m.state != TrackState::Lost) {
            state = m.state;
            return {true, m.x, m.y};
        }
    state = TrackState::Lost;
    return {};
}

std::string settings_line(const TrackerParams& p) {
    const DetectorParams& d = p.detector;
    std::ostringstream s;
    s << "family " << to_string(d.family) << ", " << d.bits << " bits, target ID "
      << (p.target_id ? std::to_string(p.target_id) : "any") << ", min radius " << d.min_radius << " px"
      << ", inner filter " << (d.inner_filter ? "on" : "off") << ", search window " << p.search_window
      << " radii, min correlation " << p.min_correlation << ", lost after " << p.lost_after << " frames";
    return s.str();
}

void write_file(const fs::path& path, const std::function<void(std::ostream&)>& write) {
    std::ofstream out(path);
    if (!out) throw std::runtime_error(path.string() + ": cannot create");
    write(out);
    out.flush();
    if (!out) throw std::runtime_error(path.string() + ": write failed");
}

// `at_least`: the input is still going (a video of unknown length), `frames` is a lower bound.
std::string count_mismatch(const std::string& truth, long truth_frames, const std::string& input, long frames,
                           bool at_least = false) {
    return truth + " lists " + std::to_string(truth_frames) + " frames but " + input + " has " +
           (at_least ? "at least " : "") + std::to_string(frames) +
           (frames < truth_frames ? " (the input ends early)" : " (the truth ends early)") +
           "; the truth needs one row per input frame, in input order";
}

}  // namespace

int cmd_eval(int argc, char** argv) {
    auto with_value = tracker_option_names();
    with_value.erase("method");
    with_value.insert({"truth", "out", "methods", "threshold"});
    Args args(argc, argv, with_value, {"no-filter", "no-progress"});
    if (args.help() || args.positional().size() != 1 || !args.has("truth") || !args.has("out")) {
        std::FILE* f = args.help() ? stdout : stderr;
        if (!args.help()) {
            if (args.positional().size() != 1)
                std::fprintf(stderr, "whycomb eval: expected one INPUT, got %zu\n\n",
                             args.positional().size());
            else
                std::fprintf(stderr, "whycomb eval: --%s is required\n\n",
                             args.has("truth") ? "out" : "truth");
        }
        std::fprintf(f, kUsage, detector_option_help().c_str());
        return args.help() ? 0 : 2;
    }

    eval::EvalResults results;
    results.input = args.positional().front();
    results.truth_path = args.str("truth");
    results.threshold_px = args.num("threshold", eval::kPaperPrecisionThresholdPx);
    if (!(results.threshold_px > 0)) throw std::invalid_argument("option --threshold: must be > 0 px");

    const TrackerParams base = tracker_params_from(args);  // validated; the method is set per run
    results.settings = settings_line(base);
    const std::vector<Method> methods = parse_methods(args.str("methods", "whycode,convolution,whycomb"));

    io::GroundTruth truth = io::read_truth_csv(results.truth_path);
    results.truth_frames = std::move(truth.frames);
    results.truth = std::move(truth.points);
    const long n_truth = static_cast<long>(results.truth.size());

    auto source = io::FrameSource::open(results.input);
    if (source->count() >= 0 && source->count() != n_truth)
        throw std::runtime_error(count_mismatch(results.truth_path, n_truth, results.input, source->count()));

    const fs::path out_dir = args.str("out");
    std::error_code ec;
    fs::create_directories(out_dir, ec);
    if (!fs::is_directory(out_dir))
        throw std::runtime_error(out_dir.string() + ": cannot create the output directory");

    std::vector<Tracker> trackers;
    for (Method m : methods) {
        TrackerParams p = base;
        p.method = m;
        trackers.emplace_back(p);
        eval::MethodRun run;
        run.method = m;
        run.name = to_string(m);
        // The convolution baseline runs the detector only until its first detection, so its
        // detector counters do not describe each frame; the other methods detect in every frame.
        run.filter_counted = m != Method::Convolution;
        run.states.reserve(results.truth.size());
        run.reports.reserve(results.truth.size());
        results.methods.push_back(std::move(run));
    }

    // Each frame is decoded once and fed to every method's tracker.
    using Clock = std::chrono::steady_clock;
    io::Progress progress("eval", n_truth, !args.flag("no-progress"));
    cv::Mat gray;
    double pts = 0;
    long frame = 0;
    for (;;) {
        const auto t_read = Clock::now();
        if (!source->next(gray, pts)) break;
        results.decode_seconds += std::chrono::duration<double>(Clock::now() - t_read).count();
        if (frame >= n_truth)
            throw std::runtime_error(
                count_mismatch(results.truth_path, n_truth, results.input, frame + 1, true));
        const ImageView view = io::view_of(gray);
        const bool marker_present = results.truth[static_cast<std::size_t>(frame)].present;
        for (std::size_t k = 0; k < trackers.size(); ++k) {
            eval::MethodRun& run = results.methods[k];
            const auto t0 = Clock::now();
            const FrameResult& r = trackers[k].process(view);
            run.process_seconds += std::chrono::duration<double>(Clock::now() - t0).count();
            TrackState state;
            run.reports.push_back(report_of(r, state));
            run.states.push_back(state);
            if (run.filter_counted) {
                // A detection within the threshold of the truth: the detector accepted the marker.
                const eval::TruthPoint& t = results.truth[static_cast<std::size_t>(frame)];
                const eval::Report& rep = run.reports.back();
                const bool marker_accepted = state == TrackState::Detected && t.present &&
                                             std::hypot(rep.x - t.x, rep.y - t.y) <= results.threshold_px;
                run.filter_all.add(trackers[k].detector_stats(), marker_accepted);
                if (!marker_present) run.filter_marker_free.add(trackers[k].detector_stats());
            }
        }
        progress.update(++frame);
    }
    progress.finish();
    if (frame != n_truth)
        throw std::runtime_error(count_mismatch(results.truth_path, n_truth, results.input, frame));

    eval::compute_metrics(results);

    std::vector<std::string> names;
    std::vector<std::vector<double>> cdfs;
    for (const eval::MethodRun& m : results.methods) {
        names.push_back(m.name);
        cdfs.push_back(m.cdf);
    }
    io::write_png((out_dir / "cdf.png").string(),
                  io::render_cdf_plot(results.cdf_thresholds, names, cdfs, results.threshold_px));
    write_file(out_dir / "errors.csv", [&](std::ostream& o) { eval::write_errors_csv(o, results); });
    write_file(out_dir / "summary.csv", [&](std::ostream& o) { eval::write_summary_csv(o, results); });
    write_file(out_dir / "visibility.csv", [&](std::ostream& o) { eval::write_visibility_csv(o, results); });
    write_file(out_dir / "cdf.csv", [&](std::ostream& o) { eval::write_cdf_csv(o, results); });
    write_file(out_dir / "wilcoxon.csv", [&](std::ostream& o) { eval::write_wilcoxon_csv(o, results); });
    write_file(out_dir / "report.md", [&](std::ostream& o) { eval::write_report_md(o, results, "cdf.png"); });

    eval::write_console_summary(std::cout, results);
    std::cout << "wrote " << (out_dir / "report.md").string() << " and the CSV files beside it\n";
    return 0;
}

}  // namespace whycomb::cli
