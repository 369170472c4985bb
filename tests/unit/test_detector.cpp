// The detector against rendered markers with exact ground truth (issue: tracking library core).
#include "render_helpers.h"

#include "whycomb/circle_detector.h"
#include "whycomb/synth_hive.h"
#include "whycomb/tracker.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <random>

using namespace whycomb;
using whycomb::test::angle_error;
using whycomb::test::render_one;

namespace {

double rms_centre_error(double diameter, int trials, std::mt19937& rng, int* found_out = nullptr) {
    CircleDetector det;
    double se = 0;
    int found = 0;
    for (int t = 0; t < trials; ++t) {
        const auto s = render_one(rng, diameter);
        const auto d = det.detect(s.image.view());
        if (d.size() != 1) continue;
        ++found;
        se += std::pow(d[0].x - s.pose.x, 2) + std::pow(d[0].y - s.pose.y, 2);
    }
    if (found_out) *found_out = found;
    return found ? std::sqrt(se / found) : 1e9;
}

}  // namespace

TEST(Detector, CentreErrorIsUnderATenthOfAPixelForNoiseFreeMarkersOf20pxAndMore) {
    std::mt19937 rng(11);
    for (double diameter : {20.0, 24.0, 30.0, 45.0, 70.0, 120.0}) {
        int found = 0;
        const double rms = rms_centre_error(diameter, 20, rng, &found);
        EXPECT_EQ(found, 20) << diameter << " px";
        EXPECT_LT(rms, 0.1) << diameter << " px";
    }
}

TEST(Detector, CentreErrorIsUnderThreeTenthsOfAPixelAt12To14px) {
    std::mt19937 rng(12);
    for (double diameter : {12.0, 13.0, 14.0}) {
        int found = 0;
        const double rms = rms_centre_error(diameter, 40, rng, &found);
        EXPECT_EQ(found, 40) << diameter << " px";
        EXPECT_LT(rms, 0.3) << diameter << " px";
    }
}

TEST(Detector, FindsFrontalMarkersFrom12To400pxDiameter) {
    std::mt19937 rng(13);
    CircleDetector det;
    for (double diameter : {12.0, 16.0, 25.0, 50.0, 100.0, 200.0, 400.0}) {
        for (int t = 0; t < 3; ++t) {
            const auto s = render_one(rng, diameter, 2, 1, 0, 0.6, 2, diameter > 150 ? 2 : 4);
            const auto d = det.detect(s.image.view());
            ASSERT_EQ(d.size(), 1u) << diameter << " px";
            EXPECT_NEAR(d[0].radius(), diameter / 2, 0.05 * diameter / 2 + 0.5) << diameter << " px";
            EXPECT_LT(std::hypot(d[0].x - s.pose.x, d[0].y - s.pose.y), 0.2) << diameter << " px";
            EXPECT_EQ(d[0].id, 1);
        }
    }
}

TEST(Detector, FindsMarkersTiltedUpTo60Degrees) {
    std::mt19937 rng(14);
    CircleDetector det;
    for (double diameter : {20.0, 40.0, 120.0})
        for (double tilt_deg : {0.0, 20.0, 40.0, 50.0, 60.0}) {
            const auto s = render_one(rng, diameter, 2, 1, tilt_deg * M_PI / 180, 0.5, 2);
            const auto d = det.detect(s.image.view());
            ASSERT_EQ(d.size(), 1u) << diameter << " px, tilt " << tilt_deg;
            // A tilted disc keeps its major axis and shrinks its minor one by cos(tilt).
            EXPECT_NEAR(d[0].outer.a, diameter / 2, 0.06 * diameter / 2 + 0.3);
            EXPECT_NEAR(d[0].outer.b, diameter / 2 * std::cos(tilt_deg * M_PI / 180), 0.06 * diameter / 2 + 0.3);
            EXPECT_LT(std::hypot(d[0].x - s.pose.x, d[0].y - s.pose.y), 0.25);
            EXPECT_EQ(d[0].id, 1);
        }
}

TEST(Detector, AngleFollowsTheMarkersRotation) {
    std::mt19937 rng(15);
    CircleDetector det;
    for (int t = 0; t < 36; ++t) {
        const auto s = render_one(rng, 40);
        const auto d = det.detect(s.image.view());
        ASSERT_EQ(d.size(), 1u);
        EXPECT_LT(angle_error(d[0].angle, s.pose.angle), 0.05) << "true " << s.pose.angle;
    }
}

TEST(Detector, DecodesEveryIdOf2To8BitsAtEvery5Degrees) {
    std::mt19937 rng(16);
    for (int bits = 2; bits <= 8; ++bits) {
        DetectorParams p;
        p.bits = bits;
        CircleDetector det(p);
        const int count = Necklace(bits).count();
        const double diameter = 28 + 9 * bits;  // 8-bit half-cells need ~5 px of arc
        int wrong = 0, angle_off = 0;
        for (int id = 1; id <= count; ++id)
            for (int deg = 0; deg < 360; deg += 5) {
                Canvas c(static_cast<int>(diameter * 1.5) + 10, static_cast<int>(diameter * 1.5) + 10, 128);
                MarkerPose pose;
                pose.x = c.width / 2.0 + 0.3;
                pose.y = c.height / 2.0 - 0.2;
                pose.radius = diameter / 2;
                pose.angle = deg * M_PI / 180;
                MarkerLook look;
                look.bits = bits;
                look.word = Necklace(bits).word(id);
                draw_marker(c, pose, look, 3);
                const Image8 img = to_image8(c);
                const auto d = det.detect(img.view());
                if (d.size() != 1 || d[0].id != id) {
                    ++wrong;
                    continue;
                }
                if (angle_error(d[0].angle, pose.angle) > 0.05) ++angle_off;
            }
        EXPECT_EQ(wrong, 0) << bits << " bits";
        EXPECT_EQ(angle_off, 0) << bits << " bits";
    }
}

TEST(Detector, FindsNothingInNoise) {
    std::mt19937 rng(17);
    CircleDetector det;
    for (int t = 0; t < 10; ++t) {
        Canvas c(320, 240, 128);
        add_noise(c, 20 + 10 * t, rng);
        if (t % 2) gaussian_blur(c, 1.0 + 0.3 * t);  // blobs of many sizes
        const Image8 img = to_image8(c);
        EXPECT_TRUE(det.detect(img.view()).empty()) << "noise image " << t;
    }
}

TEST(Detector, DegenerateImagesGiveNoDetectionAndNoCrash) {
    CircleDetector det;
    EXPECT_TRUE(det.detect(ImageView{}).empty());
    const std::uint8_t one = 0;
    EXPECT_TRUE(det.detect(ImageView(&one, 1, 1, 1)).empty());
    std::vector<std::uint8_t> black(64 * 48, 0), white(64 * 48, 255);
    EXPECT_TRUE(det.detect(ImageView(black.data(), 64, 48, 64)).empty());
    EXPECT_TRUE(det.detect(ImageView(white.data(), 64, 48, 64)).empty());
    std::vector<std::uint8_t> tiny(3 * 2, 0);
    EXPECT_TRUE(det.detect(ImageView(tiny.data(), 3, 2, 3)).empty());
    // A hint outside the image is ignored.
    EXPECT_TRUE(det.detect(ImageView(black.data(), 64, 48, 64), {SearchHint{-5, 1e9, 10, 128}}).empty());
}

TEST(Detector, ReadsOddStridesAnd16BitPixelsInPlace) {
    std::mt19937 rng(18);
    const auto s = render_one(rng, 30);
    const int w = s.image.width, h = s.image.height;
    // 8-bit with a padded, odd stride.
    const int stride = w + 13;
    std::vector<std::uint8_t> padded(static_cast<std::size_t>(stride) * h, 7);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) padded[static_cast<std::size_t>(y) * stride + x] = s.image.at(x, y);
    CircleDetector det;
    auto d8 = det.detect(ImageView(padded.data(), w, h, stride));
    ASSERT_EQ(d8.size(), 1u);
    // 16-bit, scaled to the full range, with its own padding.
    const int stride16 = (w + 3) * 2;
    std::vector<std::uint16_t> wide(static_cast<std::size_t>(w + 3) * h, 0);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) wide[static_cast<std::size_t>(y) * (w + 3) + x] = static_cast<std::uint16_t>(s.image.at(x, y) * 257);
    auto d16 = det.detect(ImageView(wide.data(), w, h, stride16));
    ASSERT_EQ(d16.size(), 1u);
    EXPECT_NEAR(d16[0].x, d8[0].x, 0.02);
    EXPECT_NEAR(d16[0].y, d8[0].y, 0.02);
    EXPECT_EQ(d16[0].id, d8[0].id);
    EXPECT_NEAR(d8[0].x, s.pose.x, 0.1);
}

TEST(Detector, FindsSeveralMarkersWithoutWritingTheImage) {
    const int bits = 4;
    Canvas c(400, 300, 140);
    const double xs[] = {60, 200, 330, 120, 280};
    const double ys[] = {60, 80, 70, 220, 230};
    for (int k = 0; k < 5; ++k) {
        MarkerPose pose;
        pose.x = xs[k];
        pose.y = ys[k];
        pose.radius = 24;
        pose.angle = 0.4 * k;
        MarkerLook look;
        look.bits = bits;
        look.word = Necklace(bits).word(1 + k % 3);
        draw_marker(c, pose, look, 3);
    }
    const Image8 img = to_image8(c);
    const Image8 before = img;
    DetectorParams p;
    p.bits = bits;
    p.max_markers = 10;
    CircleDetector det(p);
    const auto d = det.detect(img.view());
    ASSERT_EQ(d.size(), 5u);
    EXPECT_EQ(img.pixels, before.pixels) << "the detector must not write into the caller's image";
    for (int k = 0; k < 5; ++k) {
        bool matched = false;
        for (const auto& m : d)
            if (std::hypot(m.x - xs[k], m.y - ys[k]) < 0.2) matched = m.id == 1 + k % 3;
        EXPECT_TRUE(matched) << "marker " << k;
    }
}

TEST(Detector, TrackingSearchTouchesOnlyTheMarkersNeighbourhood) {
    // The same marker in a 640x480 and a 4000x3000 frame: the search from its last position
    // must touch a number of pixels proportional to the marker's area, not to the frame.
    auto touched = [](int w, int h) {
        std::vector<std::uint8_t> pixels(static_cast<std::size_t>(w) * h);
        Canvas c(w, h, 150);
        MarkerPose pose;
        pose.x = w * 0.61 + 0.3;
        pose.y = h * 0.42 - 0.2;
        pose.radius = 11;
        MarkerLook look;
        draw_marker(c, pose, look, 3);
        const Image8 img = to_image8(c);
        CircleDetector det;
        const auto first = det.detect(img.view());
        EXPECT_EQ(first.size(), 1u);
        const std::int64_t full = det.stats().pixels_classified;
        EXPECT_GE(full, static_cast<std::int64_t>(w) * h / 4) << "a full-frame search reads the frame";
        // The marker moved by 2 px since the last frame.
        SearchHint hint{pose.x - 2, pose.y + 1, first[0].radius(), first[0].threshold};
        const auto again = det.detect(img.view(), {hint});
        EXPECT_EQ(again.size(), 1u);
        EXPECT_EQ(det.stats().full_frame_passes, 0);
        return det.stats().pixels_classified;
    };
    const std::int64_t small = touched(640, 480);
    const std::int64_t large = touched(4000, 3000);
    const double marker_box = 22.0 * 22.0;
    EXPECT_LT(small, 12 * marker_box);
    EXPECT_LT(large, 12 * marker_box);
    EXPECT_LT(std::abs(large - small), 0.2 * small) << "cost must not grow with the frame";
}

// A full-frame search cut to a band of rows finds the markers wholly inside it, none cut by its
// edges or outside it, reads only its rows, and searches a hint wherever it is. Both the
// one-sweep segmentation (every pixel a seed) and the coarser seed grid.
TEST(Detector, AFullFrameSearchCutToABandOfRowsReadsOnlyThoseRows) {
    const int w = 300, h = 400;
    Canvas c(w, h, 140);
    const double ys[] = {40, 130, 200, 330};  // the band 100..220 holds the second and third
    for (const double y : ys) {
        MarkerPose pose;
        pose.x = 80 + y / 2;
        pose.y = y;
        pose.radius = 14;
        pose.angle = 0.2;
        draw_marker(c, pose, MarkerLook{}, 3);
    }
    const Image8 img = to_image8(c);
    for (const int step : {0, 3}) {
        DetectorParams p;
        p.max_markers = 10;
        p.scan_step = step;
        CircleDetector det(p);
        std::vector<Detection> d;
        det.detect(img.view(), {}, d, true, 1, true, -1, RowBand{100, 220});
        ASSERT_EQ(d.size(), 2u) << "scan step " << step;
        std::vector<double> found_y;
        for (const Detection& m : d) found_y.push_back(m.y);
        std::sort(found_y.begin(), found_y.end());
        EXPECT_NEAR(found_y[0], 130, 0.2);
        EXPECT_NEAR(found_y[1], 200, 0.2);
        EXPECT_EQ(det.stats().full_frame_passes, 1);
        // A band that cuts the marker at row 200 through its centre: it is not found.
        det.detect(img.view(), {}, d, true, 1, true, -1, RowBand{200, 400});
        ASSERT_EQ(d.size(), 1u) << "scan step " << step;
        EXPECT_NEAR(d[0].y, 330, 0.2);
        // The hint is searched outside the band; the band holds no other marker.
        const SearchHint hint{80 + 20, 40, 14, -1};
        det.detect(img.view(), {hint}, d, true, 1, true, -1, RowBand{250, 300});
        ASSERT_EQ(d.size(), 1u) << "scan step " << step;
        EXPECT_NEAR(d[0].y, 40, 0.2);
        // An empty band reads nothing.
        det.detect(img.view(), {}, d, true, 1, true, -1, RowBand{150, 150});
        EXPECT_TRUE(d.empty());
        EXPECT_EQ(det.stats().full_frame_passes, 0);
    }
    // The one-sweep pass reads every pixel of the band's rows once and no other.
    CircleDetector det;
    std::vector<Detection> d;
    det.detect(img.view(), {}, d, true, 1, true, -1, RowBand{250, 300});
    EXPECT_TRUE(d.empty());
    EXPECT_EQ(det.stats().pixels_classified, std::int64_t{w} * 50);
}

TEST(Detector, RefusesInvalidParameters) {
    DetectorParams p;
    p.bits = 9;
    EXPECT_THROW(CircleDetector{p}, std::invalid_argument);
    p = DetectorParams{};
    p.inner_d_min = 0.6;
    p.inner_d_max = 0.4;
    EXPECT_THROW(CircleDetector{p}, std::invalid_argument);
    p = DetectorParams{};
    p.max_markers = 0;
    CircleDetector det;
    EXPECT_THROW(det.set_params(p), std::invalid_argument);
}

TEST(Detector, FindsLegacyWhyConMarkers) {
    DetectorParams p;
    p.family = MarkerFamily::WhyCon;
    CircleDetector det(p);
    Canvas c(120, 120, 130);
    MarkerPose pose;
    pose.x = 60.4;
    pose.y = 58.7;
    pose.radius = 18;
    MarkerLook look;
    look.family = MarkerFamily::WhyCon;
    draw_marker(c, pose, look);
    const Image8 img = to_image8(c);
    const auto d = det.detect(img.view());
    ASSERT_EQ(d.size(), 1u);
    EXPECT_NEAR(d[0].x, pose.x, 0.1);
    EXPECT_NEAR(d[0].y, pose.y, 0.1);
    EXPECT_EQ(d[0].id, 0);
    // And a WhyCode detector does not take it for a WhyCode marker.
    CircleDetector whycode;
    EXPECT_TRUE(whycode.detect(img.view()).empty());
}

// A large dark region of the comb around a marker is examined first (it comes first in the scan)
// and seeds its own centre fill in the marker's white core. Rejected, it must give the core back:
// the marker's ring, examined later, needs it.
TEST(Detector, ALargeDarkRegionAroundAMarkerDoesNotTakeItsCentre) {
    Canvas c(200, 200, 150);
    for (int y = 0; y < c.height; ++y)
        for (int x = 0; x < c.width; ++x) {
            const double r = std::hypot(x - 100.0, y - 100.0), a = std::atan2(y - 100.0, x - 100.0);
            if (r >= 20 && r <= 60 && std::abs(a - M_PI / 2) > 0.3) c.at(x, y) = 60;  // open at the bottom
        }
    MarkerPose pose;
    pose.x = 100.2;
    pose.y = 99.7;
    pose.radius = 11;
    pose.angle = 0.4;
    draw_marker(c, pose, MarkerLook{}, 5);
    gaussian_blur(c, 0.8);
    const Image8 img = to_image8(c);
    CircleDetector det;
    const std::vector<Detection> d = det.detect(img.view());
    ASSERT_EQ(d.size(), 1u);
    EXPECT_LT(std::hypot(d[0].x - pose.x, d[0].y - pose.y), 0.2);
}

namespace {

// A 40-px marker in the middle of a 200x160 frame, its print from `black` to `white` grey.
Image8 dim_marker(int black, int white) {
    Canvas c(200, 160, white);
    MarkerPose pose;
    pose.x = 100.3;
    pose.y = 80.6;
    pose.radius = 20;
    MarkerLook look;
    look.word = Necklace(2).word(1);
    look.black = black;
    look.white = white;
    draw_marker(c, pose, look, 3);
    gaussian_blur(c, 0.8);
    return to_image8(c);
}

}  // namespace

// After frames with nothing to find, the threshold sweep has moved on to levels far from the
// last good one; the frame in which the marker returns, a little darker, must still try the
// nearest levels (docs/evaluation.md: a queen in plain view missed after a marker-free shot).
TEST(Detector, AMarkerBackAfterEmptyFramesIsFoundOneLevelDarker) {
    DetectorParams p;
    p.threshold_attempts = 6;
    CircleDetector det(p);
    std::vector<Detection> out;
    det.detect(dim_marker(112, 144).view(), {}, out);
    ASSERT_EQ(out.size(), 1u);
    const int base = det.global_threshold();
    ASSERT_GT(base, 126);
    ASSERT_LE(base, 140);
    const Image8 empty(200, 160, 128);
    det.detect(empty.view(), {}, out);
    EXPECT_TRUE(out.empty());
    // Only thresholds in (98, 126] segment this print: the base misses it, base - 1/16 does not.
    det.detect(dim_marker(98, 126).view(), {}, out);
    ASSERT_EQ(out.size(), 1u) << "base threshold " << base;
    EXPECT_NEAR(out[0].x, 100.3, 0.3);
    EXPECT_NEAR(out[0].y, 80.6, 0.3);
}

// A worker leaving the marker still covers the paper on one side, and her body touches the
// dark ring: the ring's segment runs into her, its centroid leaves the white centre, and no
// threshold separates the two. The split finds the centre as a hole of that segment and the
// ring's edge on the rays that reach the paper (docs/evaluation.md: falsepos 12, 4000x3000 seed 7).
TEST(Detector, ARingTouchingADarkNeighbourIsSplitFromIt) {
    for (int side = 0; side < 6; ++side) {
        SCOPED_TRACE("worker at " + std::to_string(60 * side + 20) + " degrees");
        Canvas c(180, 180, 150);
        MarkerPose pose;
        pose.x = 90.4;
        pose.y = 89.8;
        pose.radius = 11;
        pose.angle = 0.9 + side;
        draw_marker(c, pose, MarkerLook{}, 5);
        const double t = (60 * side + 20) * M_PI / 180, ct = std::cos(t), st = std::sin(t);
        for (int y = 0; y < c.height; ++y)
            for (int x = 0; x < c.width; ++x) {
                const double dx = x - pose.x, dy = y - pose.y;
                const double along = ct * dx + st * dy, across = -st * dx + ct * dy;
                const double u = (along - 2.3 * pose.radius) / (1.5 * pose.radius), v = across / (0.8 * pose.radius);
                // Over the paper, up to the ring's edge, never over the print itself.
                if (u * u + v * v <= 1.0 && std::hypot(dx, dy) > pose.radius) c.at(x, y) = 55;
            }
        gaussian_blur(c, 0.8);
        const Image8 img = to_image8(c);

        DetectorParams p;
        p.split_touching_rings = false;
        CircleDetector whole(p);
        EXPECT_TRUE(whole.detect(img.view()).empty()) << "the ring must touch the worker";

        // The same with the marker's size known (max_radius, as a hive set-up gives it): the
        // ring and the worker together are far larger, yet the ring is split from her. Below
        // the marker's size nothing is found.
        for (const double max_radius : {0.0, 16.0, 9.0}) {
            SCOPED_TRACE("max_radius " + std::to_string(max_radius));
            DetectorParams q;
            q.max_radius = max_radius;
            CircleDetector det(q);
            const std::vector<Detection> d = det.detect(img.view());
            if (max_radius == 9.0) {
                EXPECT_TRUE(d.empty());
                continue;
            }
            ASSERT_EQ(d.size(), 1u);
            EXPECT_EQ(det.stats().split_rings, 1);
            EXPECT_LT(std::hypot(d[0].x - pose.x, d[0].y - pose.y), 0.25);
            EXPECT_NEAR(d[0].outer.a, pose.radius, 0.6);
            EXPECT_EQ(d[0].id, 1);
        }
    }
}

// A marker on a queen's thorax, darker than the sticker's paper, with a worker over part of it:
// her centre 2 radii out along `heading` (radians), `length` by `width` radii.
static Image8 marker_under_worker(const MarkerPose& pose, double heading, double length, double width) {
    Canvas c(180, 180, 150);
    for (int y = 0; y < c.height; ++y)
        for (int x = 0; x < c.width; ++x)
            if (std::hypot(x - pose.x, y - pose.y) < 2.2 * pose.radius) c.at(x, y) = 80;
    draw_marker(c, pose, MarkerLook{}, 5);
    whycomb::test::draw_bee(c, pose.x + 2.0 * pose.radius * std::cos(heading),
                            pose.y + 2.0 * pose.radius * std::sin(heading), length * pose.radius,
                            width * pose.radius, heading);
    gaussian_blur(c, 0.8);
    return to_image8(c);
}

// A worker over one side of the marker that also covers part of its white centre (4000x3000
// seed 7, frame 14): the ring and centre tests count her in, so the marker is verified from the
// outer edge on the rays that reach the paper, the code, and the print where its rim is seen.
// Where she also hides teeth that the whole code's reading needs, the code of the marker
// followed is read where the rim shows (read_visible_code): without that, none of the sides
// the plain tests miss is found (the two whose whole code shows pass them as circles).
TEST(Detector, AMarkerWithPartOfItsCentreCoveredIsFoundFromWhatShows) {
    int found = 0, found_whole_code = 0, found_plain = 0;
    for (int side = 0; side < 16; ++side) {
        SCOPED_TRACE("worker at " + std::to_string(22.5 * side + 10) + " degrees");
        MarkerPose pose;
        pose.x = 90.3;
        pose.y = 89.6;
        pose.radius = 11;
        pose.angle = 0.4;
        // Her body's edge crosses the white centre 0.15 radii from the middle.
        const Image8 img = marker_under_worker(pose, (22.5 * side + 10) * M_PI / 180, 3.7, 3.0);

        DetectorParams p;
        p.accept_partly_covered = false;
        CircleDetector whole(p);
        const std::vector<Detection> plain = whole.detect(img.view());
        if (!plain.empty()) {  // she leaves enough of the centre: the rim is fitted as a circle
            ++found_plain;
            EXPECT_LT(std::hypot(plain[0].x - pose.x, plain[0].y - pose.y), 1.0);
            continue;
        }

        // The code is read where the rim shows only for a marker the caller follows: its last
        // place and size, as a tracker gives them.
        SearchHint followed;
        followed.x = pose.x + 3;
        followed.y = pose.y - 2;
        followed.radius = pose.radius;
        DetectorParams q;
        q.read_visible_code = false;
        CircleDetector whole_code(q);
        found_whole_code += !whole_code.detect(img.view(), {followed}).empty();
        CircleDetector unfollowed;
        EXPECT_EQ(unfollowed.detect(img.view()).size(), whole_code.detect(img.view()).size());

        CircleDetector det;
        const std::vector<Detection> d = det.detect(img.view(), {followed});
        ASSERT_LE(d.size(), 1u);
        if (d.empty()) continue;
        ++found;
        EXPECT_TRUE(d[0].partly_covered());
        EXPECT_EQ(det.stats().partly_covered, 1);
        EXPECT_EQ(det.stats().visible_code, d[0].code_read_where_seen ? 1 : 0);
        // Her blurred edge bends the rays beside her: less exact than a whole marker's fit.
        EXPECT_LT(std::hypot(d[0].x - pose.x, d[0].y - pose.y), 1.0);
        EXPECT_NEAR(d[0].outer.a, pose.radius, 1.2);
        EXPECT_EQ(d[0].id, 1);
        EXPECT_LT(angle_error(d[0].angle, pose.angle), 0.4);
        EXPECT_GE(d[0].appearance, 0.9);
        const int rays = __builtin_popcount(d[0].visible_rays);
        EXPECT_GE(rays, 16);
        EXPECT_LE(rays, 24) << "her side is not seen";
    }
    std::printf("found from %d of 16 sides, %d more by the plain tests, %d with the whole code read\n", found,
                found_plain, found_whole_code);
    // Where the whole code shows, the ring split as a circle passes the plain tests: 6 sides,
    // 4 before the circle fit (2 more were then found with the whole code read).
    EXPECT_EQ(found_plain, 6);
    EXPECT_EQ(found_whole_code, 0);
    EXPECT_GE(found, 8);
}

// Unseen `falsepos` seed 61: after a cut the queen's body and a worker covered the left half of
// her marker and a little of its white centre for 19 frames. The rays from the centre reach the
// paper on the right half only, and an ellipse through that arc ran its long axis out along the
// hidden side (1.2-1.6 times the radius); the same points as a circle give her marker. A clean
// worker's edge lets the ellipse find it more often than that sequence's did.
TEST(Detector, AMarkerHalfUnderAWorkerIsSplitAsACircle) {
    int found = 0, as_circle = 0;
    for (int side = 0; side < 8; ++side) {
        SCOPED_TRACE("worker at " + std::to_string(45 * side + 20) + " degrees");
        MarkerPose pose;
        pose.x = 90.4;
        pose.y = 89.7;
        pose.radius = 11;
        pose.angle = 0.4 + side;
        // A broad worker whose front crosses the white centre 0.2 radii from the middle hides
        // about half of the rim.
        const Image8 img = marker_under_worker(pose, (45 * side + 20) * M_PI / 180, 3.6, 5.0);

        SearchHint followed;  // the tracker's lost marker: its size, from another shot
        followed.x = 20;
        followed.y = 160;
        followed.radius = pose.radius;
        CircleDetector det;
        const std::vector<Detection> d = det.detect(img.view(), {followed});
        ASSERT_LE(d.size(), 1u);
        if (d.empty()) continue;
        ++found;
        EXPECT_EQ(det.stats().split_rings, 1);
        as_circle += det.stats().circle_rims;
        EXPECT_LT(std::hypot(d[0].x - pose.x, d[0].y - pose.y), 1.0);
        EXPECT_NEAR(d[0].outer.a, pose.radius, 1.0);
        EXPECT_EQ(d[0].id, 1);
        const int rays = __builtin_popcount(d[0].visible_rays);
        std::printf("side %d: %d rays, error %.2f px, radius %.2f, rim as a circle %d\n", side, rays,
                    std::hypot(d[0].x - pose.x, d[0].y - pose.y), d[0].outer.a, int(det.stats().circle_rims));
    }
    std::printf("found from %d of 8 sides, %d with the rim fitted as a circle\n", found, as_circle);
    EXPECT_EQ(found, 8);
    EXPECT_GE(as_circle, 3);  // the ellipse alone finds it from 6 sides
}

namespace {

// An 800x600 frame of the `occluded` preset (seed 3, frame 30): comb, bees, look-alikes.
Image8 hive_frame() {
    synth::HiveConfig cfg = synth::preset_config(synth::HivePreset::Occluded);
    cfg.width = 800;
    cfg.height = 600;
    cfg.seed = 3;
    return synth::HiveSequence(cfg).render(30);
}

}  // namespace

// The segmentation's fast path (8-bit pixels, 16 at a time with SSE2 where the machine has it)
// and its plain path (16-bit pixels, one at a time) must fill the same pixels: on a rendered
// hive frame, scaled by 256 so that every threshold of the sweep maps exactly, the full-frame
// search of a lost marker (six thresholds, rings split) compares, fills and examines the same
// number of pixels and segments, and finds the same markers.
TEST(Detector, FastAndPlainSegmentationFillTheSamePixels) {
    const Image8 frame = hive_frame();
    const int w = frame.width, h = frame.height;
    std::vector<std::uint16_t> wide(static_cast<std::size_t>(w) * h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            wide[static_cast<std::size_t>(y) * w + x] = static_cast<std::uint16_t>(frame.view().at(x, y) * 256);

    DetectorParams p = tracking_detector_params();
    p.max_markers = 9;  // look-alikes do not end the sweep early
    CircleDetector fast(p), plain(p);
    std::vector<Detection> d8, d16;
    fast.detect(frame.view(), {}, d8, true, 6, true);
    plain.detect(ImageView(wide.data(), w, h, w * 2), {}, d16, true, 6, true);
    const DetectorStats &a = fast.stats(), &b = plain.stats();
    EXPECT_GT(a.pixels_filled, w * h) << "the sweep should fill most of the frame several times";
    EXPECT_EQ(a.passes, b.passes);
    EXPECT_EQ(a.pixels_classified, b.pixels_classified);
    EXPECT_EQ(a.pixels_filled, b.pixels_filled);
    EXPECT_EQ(a.candidates, b.candidates);
    ASSERT_EQ(d8.size(), d16.size());
    for (std::size_t k = 0; k < d8.size(); ++k) {
        EXPECT_NEAR(d8[k].x, d16[k].x, 1e-6);
        EXPECT_NEAR(d8[k].y, d16[k].y, 1e-6);
    }
}

namespace {

// Three 40-px markers side by side whose prints segment at different thresholds: a plain one,
// one whose ring is dark only above about 150 and one whose paper is bright only below 90.
Image8 three_contrasts() {
    Canvas c(420, 140, 170);
    const int levels[3][2] = {{25, 225}, {150, 240}, {10, 90}};
    for (int k = 0; k < 3; ++k) {
        MarkerPose pose;
        pose.x = 70.4 + 140 * k;
        pose.y = 70.7;
        pose.radius = 20;
        MarkerLook look;
        look.word = Necklace(2).word(1);
        look.black = levels[k][0];
        look.white = levels[k][1];
        draw_marker(c, pose, look, 3);
    }
    gaussian_blur(c, 0.8);
    return to_image8(c);
}

}  // namespace

// The full-frame sweep runs its threshold passes on several threads and merges them in sweep
// order: any number of threads must give what one gives, call after call (the sweep carries
// on from frame to frame), in the detections, the statistics and the next start threshold.
// The frames cover each way a sweep ends: prints found again by later passes while more
// markers are wanted (a pass that met a marker found before it runs again from what was found),
// a print that only the fifth threshold segments (the later passes are abandoned), a hive frame
// and empty frames with nothing to find (every pass runs, and the sweep moves on).
TEST(Detector, ASweepOnSeveralThreadsGivesTheSequentialResult) {
    const Image8 comb = hive_frame();
    const Image8 faint = dim_marker(150, 240);  // its ring is dark only above the sweep's start
    const Image8 empty(200, 160, 128);
    const Image8 three = three_contrasts();
    struct Call {
        const Image8* frame;
        int max_markers;
    };
    const std::vector<Call> calls = {{&comb, 9}, {&empty, 1}, {&faint, 1}, {&empty, 1}, {&empty, 1},
                                     {&three, 9}, {&comb, 9}, {&faint, 1}, {&three, 2}, {&comb, 1}};

    const auto run = [&](int threads) {
        std::vector<std::string> log;
        DetectorParams p = tracking_detector_params();
        p.threads = threads;
        CircleDetector det(p);
        for (const Call& c : calls) {
            p.max_markers = c.max_markers;
            det.set_params(p);
            std::vector<Detection> out;
            det.detect(c.frame->view(), {}, out, true, 6, true);
            const DetectorStats& s = det.stats();
            std::string line = "passes " + std::to_string(s.passes) + " full " + std::to_string(s.full_frame_passes) +
                               " classified " + std::to_string(s.pixels_classified) + " filled " +
                               std::to_string(s.pixels_filled) + " candidates " + std::to_string(s.candidates) +
                               " accepted " + std::to_string(s.accepted) + " duplicates " +
                               std::to_string(s.rejected_duplicate) + " next " + std::to_string(det.global_threshold());
            for (const Detection& d : out)
                line += " | " + std::to_string(d.x) + "," + std::to_string(d.y) + " thr " + std::to_string(d.threshold) +
                        " id " + std::to_string(d.id);
            log.push_back(line);
        }
        return log;
    };
    const std::vector<std::string> one = run(1);
    ASSERT_NE(one[2].find(" | "), std::string::npos) << "the faint print should be found: " << one[2];
    EXPECT_NE(one[2].find("full 5 "), std::string::npos) << "the faint print should need five passes: " << one[2];
    EXPECT_NE(one[0].find("full 6 "), std::string::npos) << "look-alikes should keep the sweep going: " << one[0];
    for (int threads : {2, 3, 6}) {
        const std::vector<std::string> many = run(threads);
        for (std::size_t k = 0; k < calls.size(); ++k)
            EXPECT_EQ(many[k], one[k]) << threads << " threads, call " << k;
    }
}
