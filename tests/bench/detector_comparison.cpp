// WhyCode (ours) against AprilTag 3 (tag36h11) and OpenCV's ArUco (DICT_4X4_50) on the same
// synthetic comb frame: one marker of each kind, of the same footprint (WhyCode: the outer
// black ring's diameter; the tags: the black square's side), rotated 0.3 rad, at the same
// place, with the same blur and noise. Prints whether each detector finds its marker, the
// centre error and the time per frame (median of the runs), at each marker size.
// Usage: detector_comparison [width height [runs]]   (default 4000 3000 5; docs/evaluation.md)
#include "whycomb/circle_detector.h"
#include "whycomb/marker_renderer.h"
#include "whycomb/necklace.h"
#include "whycomb/synth_comb.h"

extern "C" {
#include <apriltag/apriltag.h>
#include <apriltag/tag36h11.h>
}
#include <opencv2/aruco.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <random>
#include <vector>

using namespace whycomb;

namespace {

constexpr double kAngle = 0.3;  // rad: no detector gets an axis-aligned marker

double median_ms(const std::function<void()>& f, int runs) {
    f();  // warm up
    std::vector<double> t;
    for (int i = 0; i < runs; ++i) {
        const auto t0 = std::chrono::steady_clock::now();
        f();
        t.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    }
    std::sort(t.begin(), t.end());
    return t[t.size() / 2];
}

// A square grid of cells (0 black, 1 white) drawn centred at (cx, cy), `cell` px per cell,
// rotated by kAngle, supersampled 6x6 per pixel; pixel i covers [i - 0.5, i + 0.5).
void draw_grid(Canvas& c, const std::vector<std::vector<int>>& grid, double cx, double cy, double cell,
               const MarkerLook& look) {
    const int n = static_cast<int>(grid.size());
    const double half = n * cell / 2, reach = half * std::sqrt(2.0) + 2;
    const double ca = std::cos(kAngle), sa = std::sin(kAngle);
    for (int y = static_cast<int>(cy - reach); y <= static_cast<int>(cy + reach); ++y)
        for (int x = static_cast<int>(cx - reach); x <= static_cast<int>(cx + reach); ++x) {
            double sum = 0;
            int inside = 0;
            for (int sy = 0; sy < 6; ++sy)
                for (int sx = 0; sx < 6; ++sx) {
                    const double px = x - 0.5 + (sx + 0.5) / 6 - cx, py = y - 0.5 + (sy + 0.5) / 6 - cy;
                    const double u = (ca * px + sa * py + half) / cell, v = (-sa * px + ca * py + half) / cell;
                    if (u < 0 || v < 0 || u >= n || v >= n) continue;
                    sum += grid[static_cast<std::size_t>(v)][static_cast<std::size_t>(u)] ? look.white : look.black;
                    ++inside;
                }
            if (inside > 0) c.at(x, y) = static_cast<float>((sum + (36 - inside) * c.at(x, y)) / 36);
        }
}

// tag36h11 id 0 as cells: 10x10, a white border, the black square of 8.
std::vector<std::vector<int>> apriltag_cells(apriltag_family_t* tf) {
    image_u8_t* im = apriltag_to_image(tf, 0);
    std::vector<std::vector<int>> g(static_cast<std::size_t>(im->height), std::vector<int>(static_cast<std::size_t>(im->width)));
    for (int y = 0; y < im->height; ++y)
        for (int x = 0; x < im->width; ++x) g[y][x] = im->buf[y * im->stride + x] > 127;
    // image_u8_destroy is not exported by Debian's libapriltag; it frees these two blocks.
    std::free(im->buf);
    std::free(im);
    return g;
}

// DICT_4X4_50 id 0 as cells: a white border of one cell around its black-bordered 6x6.
std::vector<std::vector<int>> aruco_cells(const cv::Ptr<cv::aruco::Dictionary>& dict) {
    cv::Mat img;
    cv::aruco::drawMarker(dict, 0, 6 * 20, img, 1);
    std::vector<std::vector<int>> g(8, std::vector<int>(8, 1));
    for (int y = 0; y < 6; ++y)
        for (int x = 0; x < 6; ++x) g[y + 1][x + 1] = img.at<std::uint8_t>(y * 20 + 10, x * 20 + 10) > 127;
    return g;
}

Image8 finish(Canvas c) {
    gaussian_blur(c, 0.9);
    std::mt19937 rng(1);
    add_noise(c, 3, rng);
    return to_image8(c);
}

// dx, dy: the reported centre minus the true one, px.
void row(const char* what, bool found, double dx, double dy, double ms) {
    if (found)
        std::printf("| %s | yes | %+.3f, %+.3f | %.3f |\n", what, dx, dy, ms);
    else
        std::printf("| %s | no | | %.3f |\n", what, ms);
}

}  // namespace

int main(int argc, char** argv) {
    const int w = argc > 2 ? std::atoi(argv[1]) : 4000, h = argc > 2 ? std::atoi(argv[2]) : 3000;
    const int runs = argc > 3 ? std::max(1, std::atoi(argv[3])) : 5;
    const synth::Comb comb = synth::render_comb(w, h, synth::CombParams{});
    const double cx = w * 0.4 + 0.3, cy = h * 0.55 - 0.2;  // true centre, px
    MarkerLook look;
    look.word = Necklace(2).word(1);

    apriltag_family_t* tf = tag36h11_create();
    apriltag_detector_t* td = apriltag_detector_create();
    apriltag_detector_add_family(td, tf);
    td->nthreads = 1;
    const auto dict = cv::aruco::getPredefinedDictionary(cv::aruco::DICT_4X4_50);
    const auto aruco_params = cv::aruco::DetectorParameters::create();

    cv::setNumThreads(1);  // every detector on one thread
    std::printf("| %dx%d, one thread | found | centre error dx, dy [px] | ms per frame |\n|---|---|---|---|\n", w, h);
    {
        // The floor of any full-frame search: reading every pixel once.
        const Image8 frame = finish(comb.canvas);
        volatile std::uint64_t sink = 0;
        const double ms = median_ms(
            [&] {
                std::uint64_t sum = 0;
                for (const std::uint8_t p : frame.pixels) sum += p;
                sink = sink + sum;
            },
            5 * runs);
        std::printf("| reading every pixel once (a sum: the memory floor of a full-frame search) | | | %.3f |\n", ms);
    }
    for (const double size : {22.0, 44.0}) {
        // WhyCode: outer black ring of diameter `size`, on its paper disc.
        Canvas c = comb.canvas;
        MarkerPose pose;
        pose.x = cx;
        pose.y = cy;
        pose.radius = size / 2;
        pose.angle = kAngle;
        draw_marker(c, pose, look, 6);
        const Image8 why = finish(c);
        DetectorParams dp;
        dp.max_radius = 0.75 * size;  // a hive set-up knows the marker's size
        dp.threads = 1;
        CircleDetector det(dp);
        std::vector<Detection> out;
        const auto report = [&](const char* how, double ms) {
            char what[160];
            std::snprintf(what, sizeof what, "WhyCode %g px, %s (ours)", size, how);
            row(what, !out.empty(), out.empty() ? 0 : out[0].x - cx, out.empty() ? 0 : out[0].y - cy, ms);
        };
        report("full frame, the pass ends at the marker", median_ms([&] { det.detect(why.view(), {}, out, true); }, runs));
        if (out.empty()) continue;
        const SearchHint hint{out[0].x + 1.5, out[0].y - 1.0, out[0].radius(), out[0].threshold};
        DetectorParams all = dp;
        all.max_markers = 9;  // keeps looking: one pass classifies every pixel of the frame
        all.threshold_attempts = 1;
        CircleDetector whole(all);
        report("full frame, one pass over the whole frame",
               median_ms([&] { whole.detect(why.view(), {}, out, true); }, runs));
        report("tracking: the search from the last position",
               median_ms([&] { det.detect(why.view(), {hint}, out, false); }, 50 * runs));

        // AprilTag: the black square of 8 cells is `size` px.
        c = comb.canvas;
        draw_grid(c, apriltag_cells(tf), cx, cy, size / 8, look);
        const Image8 tag = finish(c);
        image_u8_t im{tag.width, tag.height, tag.width, const_cast<std::uint8_t*>(tag.pixels.data())};
        for (const float decimate : {2.0f, 1.0f}) {
            td->quad_decimate = decimate;
            bool tag_found = false;
            double tag_dx = 0, tag_dy = 0;
            const double ms = median_ms(
                [&] {
                    zarray_t* dets = apriltag_detector_detect(td, &im);
                    tag_found = false;
                    for (int i = 0; i < zarray_size(dets); ++i) {
                        apriltag_detection_t* d;
                        zarray_get(dets, i, &d);
                        if (d->id == 0) {
                            tag_found = true;
                            tag_dx = d->c[0] - cx;
                            tag_dy = d->c[1] - cy;
                        }
                    }
                    apriltag_detections_destroy(dets);
                },
                runs);
            char what[160];
            std::snprintf(what, sizeof what, "AprilTag 3 tag36h11 %g px, quad_decimate %g", size, decimate);
            row(what, tag_found, tag_dx, tag_dy, ms);
        }

        // ArUco: the black square of 6 cells is `size` px.
        c = comb.canvas;
        draw_grid(c, aruco_cells(dict), cx, cy, size / 6, look);
        const Image8 aru = finish(c);
        const cv::Mat frame(aru.height, aru.width, CV_8UC1, const_cast<std::uint8_t*>(aru.pixels.data()));
        // Its defaults skip markers whose perimeter is under 3 % of the frame's larger side (120 px
        // at 4000 px, a 30-px square); the second run lowers that to 1 %.
        for (const double min_perimeter : {0.03, 0.01}) {
            aruco_params->minMarkerPerimeterRate = min_perimeter;
            std::vector<std::vector<cv::Point2f>> corners;
            std::vector<int> ids;
            const double ms = median_ms([&] { cv::aruco::detectMarkers(frame, dict, corners, ids, aruco_params); }, runs);
            bool aruco_found = false;
            double aruco_dx = 0, aruco_dy = 0;
            for (std::size_t i = 0; i < ids.size(); ++i)
                if (ids[i] == 0) {
                    cv::Point2f m(0, 0);
                    for (const auto& p : corners[i]) m += p / 4;
                    aruco_found = true;
                    aruco_dx = m.x - cx;
                    aruco_dy = m.y - cy;
                }
            char what[160];
            std::snprintf(what, sizeof what, "OpenCV ArUco DICT_4X4_50 %g px, %s", size,
                          min_perimeter == 0.03 ? "default parameters" : "minMarkerPerimeterRate 0.01");
            row(what, aruco_found, aruco_dx, aruco_dy, ms);
        }
    }
    apriltag_detector_destroy(td);
    tag36h11_destroy(tf);
    return 0;
}
