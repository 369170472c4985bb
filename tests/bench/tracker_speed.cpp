// Per-frame cost of the tracking stages on a synthetic comb frame with one 22-px marker:
// the convolution kernels (ours, and OpenCV's FFT-backed matchTemplate on the same window for
// comparison), the detector's local search from the last position, and full-frame searches (with
// the marker, and without it at the tracker's six thresholds, with and without ring splitting),
// the queen-body patch and her court's blocks (held frames), and the whole tracker on a frame
// without the marker.
// Usage: tracker_speed [width height]   (prints a markdown table; docs/evaluation.md)
#include "whycomb/appearance.h"
#include "whycomb/body_tracker.h"
#include "whycomb/circle_detector.h"
#include "whycomb/comb_lattice.h"
#include "whycomb/conv_tracker.h"
#include "whycomb/court_flow.h"
#include "whycomb/edge_tracker.h"
#include "whycomb/marker_renderer.h"
#include "whycomb/necklace.h"
#include "whycomb/synth_comb.h"
#include "whycomb/tracker.h"

#include <opencv2/imgproc.hpp>

#include <chrono>
#include <cstdio>
#include <thread>
#include <cstdlib>
#include <functional>

using namespace whycomb;

namespace {

double time_ms(const std::function<void()>& f, int reps) {
    f();  // warm up
    const auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < reps; ++i) f();
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count() / reps;
}

}  // namespace

int main(int argc, char** argv) {
    const int w = argc > 2 ? std::atoi(argv[1]) : 1600, h = argc > 2 ? std::atoi(argv[2]) : 1200;
    synth::CombParams cp;
    synth::Comb comb = synth::render_comb(w, h, cp);
    MarkerPose pose;
    pose.x = w * 0.4 + 0.3;
    pose.y = h * 0.55 - 0.2;
    pose.radius = 11;
    MarkerLook look;
    draw_marker(comb.canvas, pose, look, 3);
    gaussian_blur(comb.canvas, 0.9);
    std::mt19937 rng(1);
    add_noise(comb.canvas, 3, rng);
    const Image8 img = to_image8(comb.canvas);
    const ImageView view(img.view());

    DetectorParams dp;
    dp.max_radius = 16;  // a hive set-up: the marker's size is known
    CircleDetector det(dp);
    const auto found = det.detect(view);
    if (found.empty()) {
        std::fprintf(stderr, "the marker was not found\n");
        return 1;
    }
    const Detection d = found.front();
    ConvTracker conv;
    conv.init(d.outer, MarkerFamily::WhyCode);
    EdgeRingTracker edge;
    Ellipse at = d.outer;
    at.x = d.x;
    at.y = d.y;
    edge.init(at, view);
    const double half = 2.0 * d.outer.a;  // the default search window: 2 radii

    // OpenCV's normalised cross-correlation on the same window, with a square template of the
    // same kernel (it cannot leave the comb around the sticker out, so it is not equivalent).
    const int reach = static_cast<int>(std::ceil(d.outer.a * 1.14));
    cv::Mat frame(h, w, CV_8UC1, const_cast<std::uint8_t*>(img.pixels.data()));
    const int cx = static_cast<int>(d.x), cy = static_cast<int>(d.y);
    const cv::Mat templ = frame(cv::Rect(cx - reach, cy - reach, 2 * reach + 1, 2 * reach + 1)).clone();
    const int hw = static_cast<int>(half);
    const cv::Rect search(cx - hw - reach, cy - hw - reach, 2 * (hw + reach) + 1, 2 * (hw + reach) + 1);
    cv::Mat result;

    const SearchHint hint{d.x + 1.5, d.y - 1.0, d.radius(), d.threshold};
    std::vector<Detection> out;
    std::printf("| stage (%dx%d, 22 px marker) | ms per frame | pixels compared |\n|---|---|---|\n", w, h);
    std::printf("| intensity kernel, ZNCC, 2-px grid + climb + parabola (ours) | %.3f | |\n",
                time_ms([&] { conv.match(view, d.x + 1, d.y - 1, half); }, 200));
    std::printf("| cv::matchTemplate TM_CCOEFF_NORMED, same window | %.3f | |\n",
                time_ms([&] { cv::matchTemplate(frame(search), templ, result, cv::TM_CCOEFF_NORMED); }, 200));
    std::printf("| edge-ring kernel, 2-px grid + climb + parabola (ours, the fusion's) | %.3f | |\n",
                time_ms([&] { edge.match(view, d.x + 1, d.y - 1, half); }, 200));
    // The queen-body patch of the fusion: 5 radii, every R/4 px, +-7 px (max-speed 0.5 R + 2).
    BodyTracker body;
    body.capture(view, d.x, d.y, static_cast<int>(std::ceil(5 * d.outer.a)),
                 std::max(1, static_cast<int>(std::lround(d.outer.a / 4))));
    const int shift = static_cast<int>(std::ceil(0.5 * d.outer.a + 2));
    std::printf("| queen-body patch, weighted ZNCC, %d px shifts (ours, the fusion's) | %.3f | |\n", shift,
                time_ms([&] { body.match(view, d.x + 1, d.y - 1, shift); }, 200));
    // Her court while she is held: the ring of blocks taken and found again, once a held frame.
    CourtFlow court;
    court.capture(view, d.x, d.y, d.outer.a);
    std::printf("| queen's court, blocks of the ring found again and the rigid step (ours, held frames) | %.3f | |\n",
                time_ms([&] {
                    court.measure(view);
                    court.capture(view, d.x, d.y, d.outer.a);
                }, 50));
    std::printf("| appearance and rim of one detection (ours, acquisition test) | %.4f | |\n",
                time_ms([&] { appearance_match(view, at, d.angle, MarkerFamily::WhyCode, 2, 1); }, 2000));
    std::printf("| comb-cell lattice of one detection (ours, acquisition test) | %.3f | |\n",
                time_ms([&] { own_size_lattice(view, d.x, d.y, d.radius()); }, 200));
    const double near_ms = time_ms([&] { det.detect(view, {hint}, out, false); }, 200);
    std::printf("| detector from the last position | %.3f | %lld |\n", near_ms,
                static_cast<long long>(det.stats().pixels_classified));
    det.set_params(dp);
    const double full_ms = time_ms([&] { det.detect(view, {}, out, true); }, 5);
    std::printf("| detector, full frame, marker present | %.2f | %lld |\n", full_ms,
                static_cast<long long>(det.stats().pixels_classified));
    // The tracker's search while no marker is held, over a frame without one: six thresholds,
    // nine candidates wanted (one marker and the tracker's spares), so look-alikes found on
    // the comb do not end it early.
    // The sweep's passes run on `threads` threads (DetectorParams::threads): one, and one per
    // core of this machine (the default), with the same result.
    const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    const std::vector<int> thread_counts = cores > 1 ? std::vector<int>{1, cores} : std::vector<int>{1};
    const Image8 empty = to_image8(synth::render_comb(w, h, cp).canvas);
    for (const bool split : {false, true}) {
        for (const int threads : thread_counts) {
            DetectorParams tp = tracking_detector_params();
            tp.max_markers = 9;
            tp.split_touching_rings = split;
            tp.threads = threads;
            CircleDetector lost(tp);
            const double ms = time_ms([&] { lost.detect(empty.view(), {}, out, true, 6); }, 3);
            std::printf("| detector, full frame, no marker, 6 thresholds%s, %d thread%s, look-alikes found: %zu | %.2f | %lld |\n",
                        split ? ", rings split from touching neighbours" : "", threads, threads > 1 ? "s" : "",
                        out.size(), ms, static_cast<long long>(lost.stats().pixels_classified));
        }
    }
    // The whole fusion while nothing is held: every frame of a shot without the queen costs this.
    for (const int threads : thread_counts) {
        TrackerParams tp;
        tp.detector.threads = threads;
        Tracker tracker(tp);
        const double lost_ms = time_ms([&] { tracker.process(empty.view()); }, 3);
        std::printf("| tracker, frame without the marker (lost: full sweep, rings split), %d thread%s | %.2f | %lld |\n",
                    threads, threads > 1 ? "s" : "", lost_ms,
                    static_cast<long long>(tracker.detector_stats().pixels_classified));
    }
    // The same with the marker's size known (max_radius 16, as README's live camera sets it):
    // comb cells are rejected as rings by size, and larger segments are only searched for a
    // ring merged with a neighbour (the split).
    for (const int threads : thread_counts) {
        TrackerParams tp;
        tp.detector.threads = threads;
        tp.detector.max_radius = 16;
        Tracker tracker(tp);
        const double lost_ms = time_ms([&] { tracker.process(empty.view()); }, 3);
        std::printf("| tracker, frame without the marker (lost: full sweep, rings split), max-radius 16, %d thread%s | %.2f | %lld |\n",
                    threads, threads > 1 ? "s" : "", lost_ms,
                    static_cast<long long>(tracker.detector_stats().pixels_classified));
    }
    // The same with the search cut into bands of rows (TrackerParams::search_bands), each frame
    // reading one, and with one threshold per frame (threshold_attempts 1: the sweep goes on in
    // the next frame): the mean over a round of the bands and its slowest frame (a live camera's
    // budget); the pixel count is the last band's.
    const int settings[][2] = {{6, 4}, {6, 8}, {6, 16}, {1, 1}, {1, 4}, {1, 8}};  // attempts, bands
    for (const auto& [attempts, bands] : settings) {
        TrackerParams tp;
        tp.search_bands = bands;
        tp.detector.threshold_attempts = attempts;
        tp.detector.threads = cores;
        Tracker tracker(tp);
        tracker.process(empty.view());  // warm up
        double total = 0, worst = 0;
        for (int i = 0; i < bands; ++i) {
            const auto t0 = std::chrono::steady_clock::now();
            tracker.process(empty.view());
            const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
            total += ms;
            worst = std::max(worst, ms);
        }
        std::printf("| tracker, frame without the marker, threshold-attempts %d, search-bands %d (slowest frame of a round of the bands %.2f ms), %d thread%s | %.2f | %lld |\n",
                    attempts, bands, worst, cores, cores > 1 ? "s" : "", total / bands,
                    static_cast<long long>(tracker.detector_stats().pixels_classified));
    }
    return 0;
}
