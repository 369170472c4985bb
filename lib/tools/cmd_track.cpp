// whycomb track: per-frame tracking of a sequence, one CSV row per frame (per followed marker).
#include "args.h"
#include "commands.h"
#include "detector_options.h"
#include "frame_source.h"
#include "progress.h"
#include "track_csv.h"

#include "whycomb/tracker.h"

#include <chrono>
#include <cstdio>
#include <fstream>

namespace whycomb::cli {

namespace {

void usage(std::FILE* f) {
    std::fprintf(f,
                 "usage: whycomb track [--method whycode|convolution|whycomb] [--target-id K] [options] INPUT --csv OUT\n\n"
                 "INPUT is a directory of images (sorted by name), a printf-style pattern (frames/%%05d.png)\n"
                 "or a video file. OUT gets a header line and one row per frame and followed marker:\n"
                 "  %s\n"
                 "frame counts from 0 in input order; x, y are empty when state is lost.\n\n"
                 "tracking options:\n"
                 "  --method M            whycode (detector only), convolution (paper baseline) or whycomb (default)\n"
                 "  --target-id K         follow only the marker with this ID (default 0: any)\n"
                 "  --markers N           markers followed at once (default 1)\n"
                 "  --search-window R     convolution search half-window, in marker radii (default %.1f)\n"
                 "  --min-correlation C   lowest match score of the tracker kernel, 0..1 (default %.2f)\n"
                 "  --lost-after N        frames tracked without a detection (or a plain view of\n"
                 "                        its print) before `lost` (default %d)\n"
                 "  --max-speed V         fastest motion of a hidden marker, radii per frame (default %.2f)\n"
                 "  --rescan-interval N   full-frame search every N frames while tracking (default %d, 0 = never)\n"
                 "  --search-bands N      a full-frame search reads one of N overlapping bands of rows per\n"
                 "                        frame, in turn (default %d: the whole frame; up to %d): a lost\n"
                 "                        marker costs less per frame, and is found up to N frames later\n"
                 "  --min-appearance A    correlation with the ideal print to start or move a track (default %.2f)\n"
                 "  --min-rim S           sticker-to-thorax step to start or move a track (default %.2f;\n"
                 "                        0 for markers printed on a white sheet)\n"
                 "  --min-print-span F    share of the grey range around it a print must span to start\n"
                 "                        or move a track (default %.2f; 0 = off)\n"
                 "  --quiet               no progress bar\n\n"
                 "detector options:\n%s",
                 track_csv_header(), TrackerParams{}.search_window, TrackerParams{}.min_correlation,
                 TrackerParams{}.lost_after, TrackerParams{}.max_speed, TrackerParams{}.rescan_interval,
                 TrackerParams{}.search_bands, kMaxSearchBands,
                 TrackerParams{}.min_appearance, TrackerParams{}.min_rim_step, TrackerParams{}.min_print_span,
                 detector_option_help().c_str());
}

}  // namespace

int cmd_track(int argc, char** argv) {
    auto names = tracker_option_names();
    names.insert("csv");
    Args args(argc, argv, names, {"no-filter", "quiet"});
    if (args.help()) {
        usage(stdout);
        return 0;
    }
    if (args.positional().size() != 1 || !args.has("csv")) {
        usage(stderr);
        return 2;
    }
    const TrackerParams params = tracker_params_from(args);
    auto source = io::FrameSource::open(args.positional()[0]);
    const std::string out_path = args.str("csv");
    std::ofstream out(out_path);
    if (!out) throw std::runtime_error(out_path + ": cannot open for writing");
    out << track_csv_header() << '\n';

    Tracker tracker(params);
    io::Progress progress("track", source->count(), !args.flag("quiet"));
    cv::Mat frame;
    double pts = 0;
    long n = 0;
    long states[3] = {0, 0, 0};
    double seconds = 0;
    while (source->next(frame, pts)) {
        const ImageView view = io::view_of(frame);
        const auto t0 = std::chrono::steady_clock::now();
        const FrameResult& r = tracker.process(view);
        seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        write_track_rows(out, r, static_cast<std::uint64_t>(n), pts);  // input order, across resets
        if (r.markers.empty()) ++states[static_cast<int>(TrackState::Lost)];
        else ++states[static_cast<int>(r.markers.front().state)];
        progress.update(++n);
    }
    progress.finish();
    out.flush();
    if (!out) throw std::runtime_error(out_path + ": write failed");
    std::fprintf(stderr, "whycomb track: %ld frames (%s): detected %ld, tracked %ld, lost %ld; %.2f ms per frame\n", n,
                 to_string(params.method), states[0], states[1], states[2], n ? 1000.0 * seconds / n : 0.0);
    return 0;
}

}  // namespace whycomb::cli
