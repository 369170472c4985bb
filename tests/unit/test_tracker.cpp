// The convolution tracker and the fusion's states on rendered sequences.
#include "render_helpers.h"

#include "whycomb/conv_tracker.h"
#include "whycomb/synth_hive.h"
#include "whycomb/tracker.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <random>

using namespace whycomb;

namespace {

// The tests' comb: noise blurred by 3 px.
Canvas textured(int w, int h, std::mt19937& rng) { return test::textured(w, h, rng, 3.0); }
using test::draw_bee;

struct Frame {
    Image8 image;
    double x, y;
};

// The tests' marker: 22 px, turned by 0.3 rad.
void draw_test_marker(Canvas& c, double x, double y, const MarkerLook& look = {}, double radius = 11) {
    MarkerPose pose;
    pose.x = x;
    pose.y = y;
    pose.radius = radius;
    pose.angle = 0.3;
    draw_marker(c, pose, look, 3);
}

// The camera: a little defocus and sensor noise.
Image8 photograph(Canvas c, std::mt19937& rng, double noise = 3) {
    gaussian_blur(c, 0.7);
    add_noise(c, noise, rng);
    return to_image8(c);
}

Frame render(std::mt19937& rng, const Canvas& bg, double x, double y, double occluder_offset, double bee_length) {
    Canvas c = bg;
    draw_test_marker(c, x, y);
    if (bee_length > 0) draw_bee(c, x + occluder_offset, y, bee_length, 0.45 * bee_length, 0.2);
    return {photograph(c, rng), x, y};
}

}  // namespace

TEST(ConvTracker, RecoversThePositionUnderHalfOcclusion) {
    std::mt19937 rng(21);
    const Canvas bg = textured(160, 120, rng);
    const Frame clean = render(rng, bg, 80.3, 60.6, 0, 0);
    CircleDetector det;
    const auto d = det.detect(clean.image.view());
    ASSERT_EQ(d.size(), 1u);
    ConvTracker conv;
    conv.init(d[0].outer, MarkerFamily::WhyCode);
    // A bee covers half of the marker (52 % of its disc: her tail end at the centre, 50 x 22 px).
    // A narrower one (40 x 18 px, 28 % of the disc) no longer defeats the detector, which splits
    // the ring from her.
    const Frame hidden = render(rng, bg, 81.7, 59.2, 20, 50);
    EXPECT_TRUE(det.detect(hidden.image.view()).empty()) << "the occluded marker should defeat the detector";
    const ConvMatch m = conv.match(hidden.image.view(), 80.3, 60.6, 2 * 11);
    ASSERT_TRUE(m.valid);
    EXPECT_LT(std::hypot(m.x - hidden.x, m.y - hidden.y), 1.0);
    EXPECT_GT(m.score, 0.4);
}

TEST(ConvTracker, PeakIsSubPixel) {
    std::mt19937 rng(22);
    const Canvas bg = textured(120, 120, rng);
    const Frame clean = render(rng, bg, 60.0, 60.0, 0, 0);
    CircleDetector det;
    const auto d = det.detect(clean.image.view());
    ASSERT_EQ(d.size(), 1u);
    ConvTracker conv;
    conv.init(d[0].outer, MarkerFamily::WhyCode);
    double worst = 0;
    for (double shift : {0.0, 0.25, 0.5, 0.75}) {
        const Frame f = render(rng, bg, 60.0 + shift, 60.0 - shift, 0, 0);
        const ConvMatch m = conv.match(f.image.view(), 58, 62, 8);
        ASSERT_TRUE(m.valid);
        EXPECT_GT(m.score, 0.8);
        worst = std::max(worst, std::hypot(m.x - f.x, m.y - f.y));
    }
    EXPECT_LT(worst, 0.35) << "a whole-pixel peak would be off by up to 0.7 px";
}

TEST(Tracker, StatesGoDetectedTrackedLostAndDetectedAgain) {
    std::mt19937 rng(23);
    const Canvas bg = textured(200, 160, rng);
    TrackerParams p;
    p.lost_after = 8;
    Tracker tracker(p);
    std::vector<TrackState> states;
    std::vector<double> errors;
    auto step = [&](double x, double y, double offset, double bee) {
        const Frame f = render(rng, bg, x, y, offset, bee);
        const FrameResult& r = tracker.process(f.image.view());
        ASSERT_EQ(r.markers.size(), 1u);
        states.push_back(r.markers[0].state);
        errors.push_back(std::hypot(r.markers[0].x - x, r.markers[0].y - y));
    };
    double x = 70, y = 80;
    for (int i = 0; i < 4; ++i) step(x += 1.0, y, 0, 0);            // visible
    for (int i = 0; i < 4; ++i) step(x += 1.0, y, 24, 50);          // a third hidden by a bee (the detector fails)
    for (int i = 0; i < 14; ++i) step(x, y, 0, 60);                 // fully hidden
    for (int i = 0; i < 3; ++i) step(x += 1.0, y, 0, 0);            // visible again
    for (int i = 0; i < 4; ++i) {
        EXPECT_EQ(states[i], TrackState::Detected) << i;
        EXPECT_LT(errors[i], 0.2);
    }
    for (int i = 4; i < 8; ++i) {
        EXPECT_EQ(states[i], TrackState::Tracked) << i;
        EXPECT_LT(errors[i], 1.5) << i;
    }
    int lost = 0;
    for (int i = 8; i < 22; ++i) lost += states[i] == TrackState::Lost;
    EXPECT_GE(lost, 6) << "a fully hidden marker must end up lost, not drift";
    EXPECT_EQ(states[21], TrackState::Lost);
    for (int i = 22; i < 25; ++i) EXPECT_EQ(states[i], TrackState::Detected) << i;
}

namespace {

// Markers with IDs 1, 2 and 3 of a `bits`-bit code in a row, at x = 50, 120 and 190 (+ f), y = 80.
Image8 three_coded_markers(int bits, int f) {
    Canvas c(240, 160, 140);
    for (int id = 1; id <= 3; ++id) {
        MarkerPose pose;
        pose.x = 50.0 + 70 * (id - 1) + f;
        pose.y = 80.0;
        pose.radius = 18;
        MarkerLook look;
        look.bits = bits;
        look.word = Necklace(bits).word(id);
        draw_marker(c, pose, look, 3);
    }
    return to_image8(c);
}

}  // namespace

TEST(Tracker, TargetIdFollowsTheQueenAmongOtherMarkers) {
    const int bits = 4;
    TrackerParams p;
    p.detector.bits = bits;
    p.target_id = 2;
    Tracker tracker(p);
    for (int f = 0; f < 5; ++f) {
        const Image8 img = three_coded_markers(bits, f);
        const FrameResult& r = tracker.process(img.view());
        ASSERT_EQ(r.markers.size(), 1u);
        EXPECT_EQ(r.markers[0].id, 2);
        EXPECT_EQ(r.markers[0].state, TrackState::Detected);
        EXPECT_NEAR(r.markers[0].x, 120.0 + f, 0.1);
    }
}

// Without a target ID, markers whose codes read apart are not each other's look-alikes: among
// three markers of one contrast, each with its own 4-bit ID, a track starts at once and stays
// on its marker, though none reads better than the others.
TEST(Tracker, MarkersWithDifferentIdsStartATrackWithoutATargetId) {
    const int bits = 4;
    TrackerParams p;
    p.detector.bits = bits;
    Tracker tracker(p);
    int followed = -1;
    for (int f = 0; f < 5; ++f) {
        const Image8 img = three_coded_markers(bits, f);
        const FrameResult& r = tracker.process(img.view());
        ASSERT_EQ(r.markers.size(), 1u) << "frame " << f;
        EXPECT_EQ(r.markers[0].state, TrackState::Detected) << "frame " << f;
        if (f == 0) followed = r.markers[0].id;
        EXPECT_EQ(r.markers[0].id, followed) << "frame " << f;
        EXPECT_NEAR(r.markers[0].x, 50.0 + 70 * (followed - 1) + f, 0.1) << "frame " << f;
    }
}

TEST(Tracker, ConvolutionBaselineKeepsReportingWithoutReinitialising) {
    std::mt19937 rng(24);
    const Canvas bg = textured(200, 160, rng);
    TrackerParams p;
    p.method = Method::Convolution;
    Tracker tracker(p);
    double x = 80, y = 70;
    for (int i = 0; i < 6; ++i) {
        const Frame f = render(rng, bg, x += 1.5, y, 0, i >= 3 ? 60 : 0);
        const FrameResult& r = tracker.process(f.image.view());
        ASSERT_EQ(r.markers.size(), 1u);
        // The first frame initialises it from a detection; afterwards only the kernel reports.
        EXPECT_EQ(r.markers[0].state, i == 0 ? TrackState::Detected : TrackState::Tracked) << i;
    }
}

TEST(Tracker, FollowsSeveralMarkersInStableSlots) {
    TrackerParams p;
    p.max_markers = 3;
    Tracker tracker(p);
    for (int f = 0; f < 4; ++f) {
        Canvas c(300, 120, 140);
        for (int k = 0; k < 3; ++k) {
            MarkerPose pose;
            pose.x = 50.0 + 100 * k + 2 * f;
            pose.y = 60.0 - f;
            pose.radius = 14;
            MarkerLook look;
            draw_marker(c, pose, look, 3);
        }
        const Image8 img = to_image8(c);
        const FrameResult& r = tracker.process(img.view());
        ASSERT_EQ(r.markers.size(), 3u);
        for (const auto& m : r.markers) {
            EXPECT_EQ(m.state, TrackState::Detected);
            // Slot k keeps the marker it started with.
            if (f > 0) {
                EXPECT_NEAR(m.x, tracker.last().markers[static_cast<std::size_t>(m.slot)].x, 1e-9);
            }
        }
    }
}

TEST(Tracker, ResetForgetsTracksAndRestartsFrameNumbers) {
    std::mt19937 rng(25);
    Tracker tracker;
    const auto s = test::render_one(rng, 30);
    tracker.process(s.image.view());
    tracker.process(s.image.view());
    EXPECT_EQ(tracker.last().frame, 1u);
    tracker.reset();
    const FrameResult& r = tracker.process(s.image.view());
    EXPECT_EQ(r.frame, 0u);
    ASSERT_EQ(r.markers.size(), 1u);
    EXPECT_EQ(r.markers[0].state, TrackState::Detected);
}

TEST(Tracker, RefusesInvalidParameters) {
    TrackerParams p;
    p.min_correlation = 1.5;
    EXPECT_THROW(Tracker{p}, std::invalid_argument);
    Tracker t;
    p = TrackerParams{};
    p.max_markers = 0;
    EXPECT_THROW(t.set_params(p), std::invalid_argument);
    p = TrackerParams{};
    for (const int bands : {0, -1, kMaxSearchBands + 1}) {
        p.search_bands = bands;
        EXPECT_THROW(t.set_params(p), std::invalid_argument) << bands;
    }
}

// A lost marker searched one band of rows per frame: of the 4 bands of a 400-row frame
// (0-159, 80-239, 160-319, 240-399), the marker at row 300 lies in the third and fourth, so it
// is found in the third frame and followed from there; each frame before reads one band only.
// The whole-frame search finds it at once.
TEST(Tracker, ALostMarkerIsSearchedOneBandOfRowsPerFrame) {
    std::mt19937 rng(47);
    const Canvas bg = textured(200, 400, rng);
    TrackerParams p;
    p.search_bands = 4;
    Tracker banded(p), whole;
    for (int i = 0; i < 6; ++i) {
        const Frame f = render(rng, bg, 100.0 + 0.5 * i, 300.0, 0, 0);
        const MarkerResult& w = whole.process(f.image.view()).markers.at(0);
        EXPECT_EQ(w.state, TrackState::Detected) << i;
        const FrameResult& r = banded.process(f.image.view());
        const DetectorStats& st = banded.detector_stats();
        if (i < 2) {
            EXPECT_TRUE(r.markers.empty()) << "frame " << i << " reads a band above the marker";
            // Every pass of the sweep read the band's 160 rows (and the fills a few more pixels).
            EXPECT_GE(st.full_frame_passes, 1) << i;
            EXPECT_LE(st.pixels_classified, st.full_frame_passes * 200 * 160 * 5 / 4) << i;
            continue;
        }
        ASSERT_EQ(r.markers.size(), 1u) << i;
        const MarkerResult& b = r.markers[0];
        EXPECT_EQ(b.state, TrackState::Detected) << i;
        EXPECT_LT(std::hypot(b.x - f.x, b.y - f.y), 0.5) << i;
        EXPECT_LT(std::hypot(b.x - w.x, b.y - w.y), 1e-9) << "the same detection as the whole frame's, " << i;
    }
}

namespace {

// A plain textured frame: the view after a cut, without the marker.
Image8 without_marker(std::mt19937& rng, const Canvas& bg) { return photograph(bg, rng); }

}  // namespace

TEST(Tracker, ACutToAViewWithoutTheMarkerIsLostAtOnce) {
    std::mt19937 rng(31);
    const Canvas here = textured(200, 160, rng), elsewhere = textured(200, 160, rng);
    Tracker tracker;
    double x = 70, y = 80;
    for (int i = 0; i < 5; ++i) {
        const Frame f = render(rng, here, x += 1.0, y, 0, 0);
        const FrameResult& r = tracker.process(f.image.view());
        ASSERT_EQ(r.markers.size(), 1u);
        EXPECT_EQ(r.markers[0].state, TrackState::Detected) << i;
    }
    // The kernel would find some edge at the old place in any texture; the queen's
    // surroundings are gone, so nothing is reported.
    for (int i = 0; i < 6; ++i) {
        const Image8 img = without_marker(rng, elsewhere);
        const FrameResult& r = tracker.process(img.view());
        ASSERT_EQ(r.markers.size(), 1u);
        EXPECT_EQ(r.markers[0].state, TrackState::Lost) << "frame " << i << " after the cut";
    }
}

TEST(Tracker, ACutToAnotherPlaceJumpsToTheMarkerInTheFirstFrame) {
    std::mt19937 rng(32);
    const Canvas here = textured(220, 170, rng), elsewhere = textured(220, 170, rng);
    Tracker tracker;
    for (int i = 0; i < 5; ++i) {
        const Frame f = render(rng, here, 60.0 + i, 70.0, 0, 0);
        EXPECT_EQ(tracker.process(f.image.view()).markers.at(0).state, TrackState::Detected) << i;
    }
    for (int i = 0; i < 3; ++i) {
        const Frame f = render(rng, elsewhere, 150.0 + i, 110.0, 0, 0);
        const MarkerResult m = tracker.process(f.image.view()).markers.at(0);
        EXPECT_EQ(m.state, TrackState::Detected) << "frame " << i << " after the cut";
        EXPECT_LT(std::hypot(m.x - f.x, m.y - f.y), 0.5) << i;
    }
}

// A cut keeps the camera and its scale. After a cut to a shot without the queen, a ring of
// debris with a leg across it, 0.75-0.8 of her size, read as her 2-bit code and took her track
// for 101 frames (unseen `falsepos` seed 15); a jump must find her size again. Her own
// detections stay within -8..+3 % of it, so a marker 7 % smaller is still taken.
TEST(Tracker, ACutDoesNotJumpToAMarkerOfAnotherSize) {
    for (const double radius : {8.6, 10.2}) {
        SCOPED_TRACE("radius " + std::to_string(radius));
        std::mt19937 rng(34);
        const Canvas here = textured(220, 170, rng), elsewhere = textured(220, 170, rng);
        Tracker tracker;
        for (int i = 0; i < 3; ++i) {
            const Frame f = render(rng, here, 60.0 + i, 70.0, 0, 0);
            ASSERT_EQ(tracker.process(f.image.view()).markers.at(0).state, TrackState::Detected) << i;
        }
        for (int i = 0; i < 4; ++i) {
            Canvas c = elsewhere;
            const double x = 150.0 + i, y = 110.0;
            draw_test_marker(c, x, y, MarkerLook{}, radius);
            const Image8 img = photograph(c, rng);
            const MarkerResult m = tracker.process(img.view()).markers.at(0);
            if (radius < 9) {
                EXPECT_EQ(m.state, TrackState::Lost) << "frame " << i << " after the cut";
            } else {
                EXPECT_EQ(m.state, TrackState::Detected) << "frame " << i << " after the cut";
                EXPECT_LT(std::hypot(m.x - x, m.y - y), 0.5) << i;
            }
        }
    }
}

// The same cut, to a view in which a worker leaving the marker still touches its ring (she
// covers the paper on one side, not the print): the detector splits the ring from her, and the
// track jumps there in the first frame (docs/evaluation.md: falsepos seed 12).
TEST(Tracker, ACutToAMarkerTouchedByAWorkerFindsItInTheFirstFrame) {
    for (const bool split : {false, true}) {
        SCOPED_TRACE(split ? "split" : "no split");
        std::mt19937 rng(33);
        const Canvas here = textured(220, 170, rng), elsewhere = textured(220, 170, rng);
        TrackerParams p;
        p.detector.split_touching_rings = split;
        Tracker tracker(p);
        for (int i = 0; i < 3; ++i) {
            const Frame f = render(rng, here, 60.0 + i, 70.0, 0, 0);
            ASSERT_EQ(tracker.process(f.image.view()).markers.at(0).state, TrackState::Detected) << i;
        }
        Canvas c = elsewhere;
        const double x = 150.3, y = 110.6;
        draw_test_marker(c, x, y);
        for (int py = 0; py < c.height; ++py)
            for (int px = 0; px < c.width; ++px) {
                const double u = (px - x - 24.0) / 16.0, v = (py - y + 3.0) / 9.0;
                if (u * u + v * v <= 1 && std::hypot(px - x, py - y) > 11) c.at(px, py) = 18;
            }
        const Image8 img = photograph(c, rng);
        const MarkerResult m = tracker.process(img.view()).markers.at(0);
        if (!split) {
            EXPECT_EQ(m.state, TrackState::Lost) << "the worker must defeat the whole ring";
            continue;
        }
        EXPECT_EQ(m.state, TrackState::Detected);
        EXPECT_LT(std::hypot(m.x - x, m.y - y), 0.5);
        EXPECT_EQ(tracker.detector_stats().split_rings, 1);
    }
}

namespace {

// The queen of the body tests: a textured body under the marker, over the static comb, and a
// dark worker over her at (bee_x, bee_y) when bee_length > 0.
struct QueenScene {
    Canvas comb, queen;
    MarkerLook look;
    QueenScene(std::mt19937& rng, int w, int h) : comb(textured(w, h, rng)), queen(120, 120, 80) {
        add_noise(queen, 50, rng);
        gaussian_blur(queen, 1.5);
    }
    // `extra` draws more of the scene (another marker) before the worker.
    Image8 frame(std::mt19937& rng, double x, double y, double bee_x, double bee_y, double bee_length,
                 const std::function<void(Canvas&)>& extra = {}) const {
        Canvas c = comb;
        const int qx = static_cast<int>(std::lround(x)), qy = static_cast<int>(std::lround(y));
        for (int j = 0; j < queen.height; ++j)
            for (int i = 0; i < queen.width; ++i)
                if (std::hypot(i - 60.0, j - 60.0) < 45) c.at(qx - 60 + i, qy - 60 + j) = queen.at(i, j);
        draw_test_marker(c, x, y, look);
        if (extra) extra(c);
        if (bee_length > 0) draw_bee(c, bee_x, bee_y, bee_length, 0.45 * bee_length, 0.2);
        return photograph(c, rng);
    }
};

}  // namespace

TEST(Tracker, FollowsTheQueensBodyWhileAWorkerHidesTheWholeMarker) {
    std::mt19937 rng(33);
    // The queen: a textured body under the marker that moves with it, over the static comb.
    const QueenScene scene(rng, 240, 200);
    Tracker tracker;
    auto frame = [&](int x, int y, double bee_offset, double bee_length) {
        return scene.frame(rng, x, y, x + bee_offset, y, bee_length);
    };
    int x = 90, y = 100;
    for (int i = 0; i < 4; ++i) EXPECT_EQ(tracker.process(frame(++x, y, 0, 0).view()).markers.at(0).state, TrackState::Detected);
    // A worker crawls onto her marker and stays on it while she walks on, 1 px per frame.
    for (double offset : {30.0, 20.0, 12.0, 6.0}) {
        const MarkerResult m = tracker.process(frame(++x, y, offset, 60).view()).markers.at(0);
        EXPECT_NE(m.state, TrackState::Lost) << "bee at " << offset;
        EXPECT_LT(std::hypot(m.x - x, m.y - y), 2.0) << "bee at " << offset;
    }
    for (int i = 0; i < 10; ++i) {
        const MarkerResult m = tracker.process(frame(++x, y, 0, 60).view()).markers.at(0);
        // The body follows her while it stays within half a radius of where the marker
        // vanished; once she has walked a radius on, its lag makes it a guess: lost.
        if (i < 4) {
            EXPECT_EQ(m.state, TrackState::Tracked) << "hidden frame " << i;
        }
        if (i >= 8) {
            EXPECT_EQ(m.state, TrackState::Lost) << "hidden frame " << i;
        }
        if (m.state == TrackState::Lost) continue;
        // Within the evaluation's 7-px threshold; the body lags a walking queen a little.
        EXPECT_LT(std::hypot(m.x - x, m.y - y), 5.0) << "hidden frame " << i;
        EXPECT_LT(m.confidence, 0.5) << "a position from the body alone is a weak one";
    }
    const MarkerResult back = tracker.process(frame(++x, y, 0, 0).view()).markers.at(0);
    EXPECT_EQ(back.state, TrackState::Detected);
    EXPECT_LT(std::hypot(back.x - x, back.y - y), 0.3);
}

// Comb cells and debris that pass every detector test (a 2-bit code has a single ID: its
// "teeth" are only which half of the annulus is brighter) must not start a track: they lack
// the printed marker's appearance or the sticker's edge (appearance.h), and whole cells with a
// larva, which have both at twice the marker's size, sit in a lattice of their own size
// (comb_lattice.h). A hive sequence whose queen carries no marker, through the infrared optics
// of the falsepos preset, with the tracker's defaults.
TEST(Tracker, LookAlikesInAHiveWithoutTheMarkerDoNotStartATrack) {
    synth::HiveConfig cfg = synth::preset_config(synth::HivePreset::FalsePos);
    cfg.width = 800;
    cfg.height = 600;
    cfg.frames = 60;
    cfg.seed = 7;
    cfg.scenario.no_marker = 1.0;
    synth::HiveSequence hive(cfg);
    TrackerParams whycomb;
    TrackerParams whycode = whycomb;
    whycode.method = Method::WhyCode;
    Tracker detector_only(whycode), fusion(whycomb);
    int detector_reports = 0, fusion_reports = 0;
    for (int f = 0; f < cfg.frames; ++f) {
        const Image8 img = hive.render(f);
        for (const MarkerResult& m : detector_only.process(img.view()).markers) detector_reports += m.state != TrackState::Lost;
        for (const MarkerResult& m : fusion.process(img.view()).markers) fusion_reports += m.state != TrackState::Lost;
    }
    std::printf("marker-free hive, %d frames: detector alone reports in %d, the fusion in %d\n", cfg.frames,
                detector_reports, fusion_reports);
    EXPECT_GE(detector_reports, 3) << "the hive must hold look-alikes for this test to mean anything";
    EXPECT_EQ(fusion_reports, 0);
}

// The comb holds ring-shaped edges that the edge kernel scores like a half-hidden marker: a
// cell's bright wall around a dark centre gives the marker's outer edge and the sticker's rim
// (score ~0.9). Taken for a lost marker, such a ring was followed for 160 frames in a hive
// sequence. A kernel match takes a lost marker back only where it looks like its print.
TEST(Tracker, ALostMarkerIsNotTakenBackByARingOfTheComb) {
    std::mt19937 rng(34);
    Canvas comb = textured(220, 160, rng);
    const double ring_x = 100, ring_y = 80;
    for (int y = 0; y < comb.height; ++y)
        for (int x = 0; x < comb.width; ++x) {
            const double d = std::hypot(x - ring_x, y - ring_y);
            if (d < 22) comb.at(x, y) = d < 7.7 ? 30 : d < 11 ? 160 : d < 14.1 ? 210 : 30;
        }
    Tracker tracker;
    for (int i = 0; i < 5; ++i) {
        const Frame f = render(rng, comb, 70, 80, 0, 0);
        EXPECT_EQ(tracker.process(f.image.view()).markers.at(0).state, TrackState::Detected) << i;
    }
    // The marker is gone (its bee left the view); the ring stays within the lost marker's reach.
    int lost = 0;
    for (int i = 0; i < 60; ++i) {
        const Image8 img = without_marker(rng, comb);
        const MarkerResult m = tracker.process(img.view()).markers.at(0);
        if (m.state == TrackState::Lost) { ++lost; continue; }
        EXPECT_GT(std::hypot(m.x - ring_x, m.y - ring_y), 10.0) << "frame " << i << ": the ring taken for the marker";
    }
    EXPECT_GE(lost, 40) << "the body may follow a vanished marker briefly, then it is lost";
}

// A worker that settles on a resting queen hides the marker for as long as it sits there; her
// surroundings stay where they were, and so does she: held at that place, not lost.
TEST(Tracker, ARestingQueenStaysTrackedWhileAWorkerSitsOnHerMarker) {
    std::mt19937 rng(41);
    const QueenScene scene(rng, 240, 200);
    Tracker tracker;
    const double x = 110, y = 100;
    for (int i = 0; i < 6; ++i)
        EXPECT_EQ(tracker.process(scene.frame(rng, x, y, 0, 0, 0).view()).markers.at(0).state, TrackState::Detected);
    for (double offset : {30.0, 20.0, 12.0, 6.0}) tracker.process(scene.frame(rng, x, y, x + offset, y, 60).view());
    for (int i = 0; i < 60; ++i) {  // four times as long as the body alone used to hold her
        const MarkerResult m = tracker.process(scene.frame(rng, x, y, x, y, 60).view()).markers.at(0);
        ASSERT_EQ(m.state, TrackState::Tracked) << "hidden frame " << i;
        EXPECT_LT(std::hypot(m.x - x, m.y - y), 1.5) << "hidden frame " << i;
        EXPECT_LT(m.confidence, 0.5) << "a position from the body alone is a weak one";
    }
    const MarkerResult back = tracker.process(scene.frame(rng, x, y, 0, 0, 0).view()).markers.at(0);
    EXPECT_EQ(back.state, TrackState::Detected);
}

// Workers hurrying over a resting queen held under the worker on her marker change her
// surroundings from one frame to the next: the match of her body patch dips for a frame or
// two, then recovers. She is held through such dips rather than given up.
TEST(Tracker, ARestingQueenIsHeldWhileAWorkerHurriesAcrossHer) {
    std::mt19937 rng(41);
    const QueenScene scene(rng, 240, 200);
    Tracker tracker;
    const double x = 110, y = 100;
    for (int i = 0; i < 6; ++i) tracker.process(scene.frame(rng, x, y, 0, 0, 0).view());
    for (double offset : {30.0, 20.0, 12.0, 6.0}) tracker.process(scene.frame(rng, x, y, x + offset, y, 60).view());
    for (int i = 0; i < 30; ++i) {
        // A worker of 60 px crosses her abdomen in two frames, 60 px a frame: the match dips to
        // about 0.68 in the second.
        const bool passing = i == 10 || i == 11;
        auto hurrying = [&](Canvas& c) {
            if (passing) draw_bee(c, x - 30 + (i - 10) * 60, y + 15, 60, 27, 0.0);
        };
        const MarkerResult m = tracker.process(scene.frame(rng, x, y, x, y, 60, hurrying).view()).markers.at(0);
        EXPECT_EQ(m.state, TrackState::Tracked) << "hidden frame " << i << (passing ? ", a worker hurrying across her" : "");
        EXPECT_LT(std::hypot(m.x - x, m.y - y), 1.5) << "hidden frame " << i;
    }
}

namespace {

// A preset's sequence of this seed at 1920x1080.
synth::HiveConfig full_hd(synth::HivePreset preset, std::uint32_t seed) {
    synth::HiveConfig cfg = synth::preset_config(preset);
    cfg.seed = seed;
    cfg.width = 1920;
    cfg.height = 1080;
    return cfg;
}

// Frames first..last of a rendered hive sequence through `tracker`, and `each(frame, truth,
// result)` for each. (The bees are simulated from the sequence's start; only frames from
// `first` on are rendered.)
void replay_frames(const synth::HiveConfig& cfg, Tracker& tracker, int first, int last,
                   const std::function<void(int, const synth::FrameTruth&, const FrameResult&)>& each) {
    synth::HiveSequence hive(cfg);
    for (int f = first; f <= last; ++f) {
        synth::FrameTruth truth;
        const Image8 img = hive.render(f, &truth);
        each(f, truth, tracker.process(img.view()));
        if (::testing::Test::HasFatalFailure()) return;
    }
}

// Whether a frame's result reports its (first) marker.
bool reports(const FrameResult& r) { return !r.markers.empty() && r.markers[0].state != TrackState::Lost; }

// replay_frames(), and from frame `checked_from` on, when the tracker has found the queen anew in
// the whole frame, `check(frame, truth, marker)` for each.
void replay_hive(const synth::HiveConfig& cfg, Tracker& tracker, int first, int checked_from, int last,
                 const std::function<void(int, const synth::FrameTruth&, const MarkerResult&)>& check) {
    replay_frames(cfg, tracker, first, last, [&](int f, const synth::FrameTruth& truth, const FrameResult& r) {
        if (f < checked_from) return;
        ASSERT_EQ(r.markers.size(), 1u) << "frame " << f;
        check(f, truth, r.markers[0]);
    });
}

}  // namespace

// Unseen `falsepos` seed 151: the queen, detected to frame 288, is cut away in frame 289 to a
// shot without her. In frame 317 a ring larva in a cell reads as her code (print 0.82, rim
// 0.21), the detector's outline of it 12.2 by 9.8 px where hers was 11.1 by 10.9: the larva
// took the lost track and was reported for the 43 frames to the end of the shot. A jump keeps
// the outline's axis ratio (same_aspect()): no frame of the shot is reported.
TEST(Tracker, ALookAlikeOfAnotherShapeDoesNotTakeHerAfterACut) {
    synth::HiveConfig cfg = synth::preset_config(synth::HivePreset::FalsePos);
    cfg.seed = 151;
    Tracker fusion;
    int seen = 0, shot_frames = 0;
    ASSERT_NO_FATAL_FAILURE(replay_frames(cfg, fusion, 270, 359, [&](int f, const synth::FrameTruth& truth, const FrameResult& r) {
        if (f <= 288) {
            seen += reports(r);
            return;
        }
        EXPECT_FALSE(truth.marker_present) << "frame " << f << ": the test needs the shot without her";
        ++shot_frames;
        EXPECT_FALSE(reports(r)) << "frame " << f << ": reported in a shot without her, at " << r.markers[0].x << ", "
                                 << r.markers[0].y;
    }));
    EXPECT_GE(seen, 10) << "the queen must be followed before the cut";
    EXPECT_EQ(shot_frames, 71);
}

// `falsepos` seed 29 with a 3-bit marker: the queen rests with her marker hidden from frame 88
// on and is held there; in frame 120 the view is cut to a shot without her. Her surroundings'
// match dips to 0.61 at the cut, as it does under shuffling workers, but the patch brightens as
// her dark body and court leave it: the hold ends there instead of running on into the shot
// without her (it ran 54 frames before the brightness test).
TEST(Tracker, AHiddenQueenIsNotHeldIntoAShotWithoutHer) {
    synth::HiveConfig cfg = synth::preset_config(synth::HivePreset::FalsePos);
    cfg.seed = 29;
    cfg.bits = 3;
    cfg.id = 2;
    TrackerParams p;
    p.detector.bits = 3;
    p.target_id = 2;
    Tracker fusion(p);
    int held = 0, false_reports = 0;
    ASSERT_NO_FATAL_FAILURE(replay_hive(cfg, fusion, 78, 80, 126, [&](int f, const synth::FrameTruth& truth, const MarkerResult& m) {
        if (!truth.marker_present) {
            if (m.state != TrackState::Lost) ++false_reports;
            return;
        }
        if (truth.visible == 0 && m.state != TrackState::Lost) ++held;
        if (m.state == TrackState::Lost) return;
        EXPECT_LT(std::hypot(m.x - truth.x, m.y - truth.y), 7.0) << "frame " << f;
    }));
    EXPECT_GE(held, 20) << "the resting queen must be held under the workers for this test to mean anything";
    EXPECT_EQ(false_reports, 0) << "held on into the shot without her";
}

// `falsepos` seed 38: a worker covers the queen's marker from frame 486 on, and in frame 491
// the view is cut to a shot without her in which the comb stays where it was. The edge kernel
// finds a faint edge by her last place (0.28) that looks nothing like her print (0.04), and her
// surroundings, mostly comb, still match at 0.68: it was followed onto a curled larva for the
// whole shot (65 frames). Now it is lost at the cut.
TEST(Tracker, AFaintEdgeUnlikeHerPrintIsNotFollowedIntoAShotWithoutHer) {
    synth::HiveConfig cfg = synth::preset_config(synth::HivePreset::FalsePos);
    cfg.seed = 38;
    Tracker fusion;
    int covered = 0, false_reports = 0;
    ASSERT_NO_FATAL_FAILURE(replay_hive(cfg, fusion, 480, 482, 500, [&](int f, const synth::FrameTruth& truth, const MarkerResult& m) {
        if (!truth.marker_present) {
            if (m.state != TrackState::Lost) ++false_reports;
            return;
        }
        ASSERT_NE(m.state, TrackState::Lost) << "frame " << f;
        EXPECT_LT(std::hypot(m.x - truth.x, m.y - truth.y), 7.0) << "frame " << f;
        if (truth.visible < 0.95) ++covered;
    }));
    EXPECT_GE(covered, 3) << "the worker must cover part of the marker before the cut for this test to mean anything";
    EXPECT_EQ(false_reports, 0) << "followed into the shot without her";
}

// `falsepos` seed 38 cuts in frame 491 to a shot without the queen. In frame 496 a ring of
// debris in a dark cell, the cell's wall fitted as a circle for its rim, read as her code where
// that rim shows (print 0.90, code annulus 0.92, rim 0.66) and took the lost track, which the
// kernel then held on the cell wall for 62 frames. A reading that weak must read again in the
// next frame to move a track; the queen after a cut reads clearly (next test).
TEST(Tracker, ACodeReadOnlyWhereTheRimShowsMustReadAgainToMoveATrack) {
    synth::HiveConfig cfg = synth::preset_config(synth::HivePreset::FalsePos);
    cfg.seed = 38;
    Tracker fusion;
    int marker_free = 0, false_reports = 0;
    ASSERT_NO_FATAL_FAILURE(replay_hive(cfg, fusion, 486, 486, 505, [&](int f, const synth::FrameTruth& truth, const MarkerResult& m) {
        if (truth.marker_present) {
            EXPECT_LT(f, 491) << "the shot without her must last for this test to mean anything";
            return;
        }
        ++marker_free;
        if (m.state != TrackState::Lost) ++false_reports;
    }));
    EXPECT_EQ(marker_free, 15);
    EXPECT_EQ(false_reports, 0) << "a look-alike read once took the track";
}

// `occluded` seed 14 opens with a leg over 3-4 % of the queen's marker: the ring split finds her
// seen in part. Reading as clearly as she does after cuts (code annulus and sticker's edge), she
// starts the track in the first frame; the look-alike of `falsepos` seed 67 (below) reads its
// rim at 0.67 and does not.
TEST(Tracker, AQueenSeenInPartWhoReadsClearlyStartsATrack) {
    synth::HiveConfig cfg = synth::preset_config(synth::HivePreset::Occluded);
    cfg.seed = 14;
    Tracker fusion;
    int first_report = -1;
    replay_frames(cfg, fusion, 0, 2, [&](int f, const synth::FrameTruth& truth, const FrameResult& r) {
        if (f == 0) {
            EXPECT_LT(truth.visible, 0.99) << "a leg must cover part of her marker for this test to mean anything";
        }
        if (!reports(r) || first_report >= 0) return;
        first_report = f;
        EXPECT_LT(std::hypot(r.markers[0].x - truth.x, r.markers[0].y - truth.y), 1.0);
    });
    EXPECT_EQ(first_report, 0);
}

// 2592x1944 `occluded` seed 25: the queen walks off wholly hidden and is `lost` from frame 363.
// In frame 387, 1540 px away, a larva in its cell with a bee's abdomen over half of it was split
// from the bee and fitted as a circle, and the cover read as the teeth of her 2-bit code (code
// read whole, print 0.93, rim 0.64): it took the lost track, held there for the 13 frames left.
// A marker seen only in part moves a track across the frame at once only where it reads
// clearly; else it must read again in the next frame.
TEST(Tracker, ALookAlikeSeenInPartMustReadAgainToMoveALostTrack) {
    synth::HiveConfig cfg = synth::preset_config(synth::HivePreset::Occluded);
    cfg.seed = 25;
    cfg.width = 2592;
    cfg.height = 1944;
    Tracker fusion;
    int lost = 0, far_reports = 0;
    ASSERT_NO_FATAL_FAILURE(replay_hive(cfg, fusion, 326, 330, 392, [&](int, const synth::FrameTruth& truth, const MarkerResult& m) {
        ASSERT_TRUE(truth.marker_present);
        if (m.state == TrackState::Lost) {
            ++lost;
            return;
        }
        if (std::hypot(m.x - truth.x, m.y - truth.y) > 7.0) ++far_reports;
    }));
    EXPECT_GE(lost, 20) << "she must be lost before frame 387 for this test to mean anything";
    EXPECT_EQ(far_reports, 0) << "a look-alike seen in part took the lost track";
}

// `falsepos` seed 67 begins without the queen; she first shows in frame 45. In frame 41 a comb
// cell with a pale disc, twice her size and half under a worker, was split from the worker and
// read her code whole, and a track started on it. A marker seen in part starts a track only where
// it reads clearly (its rim read 0.67), since the shape checks that tell a marker from such a
// look-alike need all of it.
TEST(Tracker, ALookAlikeSeenInPartDoesNotStartATrack) {
    synth::HiveConfig cfg = synth::preset_config(synth::HivePreset::FalsePos);
    cfg.seed = 67;
    Tracker fusion;
    int marker_free = 0, false_reports = 0, first_report = -1;
    replay_frames(cfg, fusion, 38, 47, [&](int f, const synth::FrameTruth& truth, const FrameResult& r) {
        if (!truth.marker_present) {
            ++marker_free;
            false_reports += reports(r);
            return;
        }
        if (!reports(r)) return;
        if (first_report < 0) first_report = f;
        EXPECT_LT(std::hypot(r.markers[0].x - truth.x, r.markers[0].y - truth.y), 1.0) << "frame " << f;
    });
    EXPECT_EQ(marker_free, 7) << "the sequence must begin without her for this test to mean anything";
    EXPECT_EQ(false_reports, 0) << "a track started on the look-alike";
    EXPECT_EQ(first_report, 45) << "she is found when she first shows";
}

// `falsepos` seed 37 cuts in frame 428 to a shot where the queen is 336 px away under a leaving
// worker. In frame 430, 39 % of her marker shows: the ring split fits her edge within 0.3 px,
// but the worker covers the teeth that the whole code's reading needs. Read where her rim shows
// (DetectorParams::read_visible_code), her code takes the track there, two frames before it
// would be read whole.
TEST(Tracker, AQueenHalfHiddenRightAfterACutIsFoundFromTheCodeThatShows) {
    synth::HiveConfig cfg = synth::preset_config(synth::HivePreset::FalsePos);
    cfg.seed = 37;
    for (const bool read_visible_code : {true, false}) {
        SCOPED_TRACE(read_visible_code ? "code read where it shows" : "whole code only");
        TrackerParams p;
        p.detector.read_visible_code = read_visible_code;
        Tracker fusion(p);
        int first_report = -1;
        ASSERT_NO_FATAL_FAILURE(replay_hive(cfg, fusion, 410, 428, 432, [&](int f, const synth::FrameTruth& truth, const MarkerResult& m) {
            ASSERT_TRUE(truth.marker_present);
            if (f == 428) {
                EXPECT_LT(truth.visible, 0.2) << "the cut must hide her for this test to mean anything";
            }
            if (m.state == TrackState::Lost) return;
            EXPECT_LT(std::hypot(m.x - truth.x, m.y - truth.y), 1.0) << "frame " << f;
            if (first_report < 0) first_report = f;
        }));
        EXPECT_EQ(first_report, read_visible_code ? 430 : 431);
    }
}

// `occluded` seed 59: the queen rests, and from frame 45 a worker hides all but a few per cent of
// her marker. The edge kernel's last matches on what shows stray by up to 1.65 px (frame 49), and
// the hold that follows from frame 50 used to report that last match for 46 frames. She is now
// held at the mean of her last positions, 0.2 px from her.
TEST(Tracker, ARestingQueenIsHeldAtTheMeanOfHerLastPositions) {
    synth::HiveConfig cfg = synth::preset_config(synth::HivePreset::Occluded);
    cfg.seed = 59;
    Tracker fusion;
    int held = 0;
    ASSERT_NO_FATAL_FAILURE(replay_hive(cfg, fusion, 25, 51, 75, [&](int f, const synth::FrameTruth& truth, const MarkerResult& m) {
        EXPECT_LT(truth.visible, 0.01) << "frame " << f << ": her marker must be hidden for this test to mean anything";
        if (m.state == TrackState::Lost) return;
        ++held;
        EXPECT_LT(std::hypot(m.x - truth.x, m.y - truth.y), 0.5) << "frame " << f;
    }));
    EXPECT_EQ(held, 25);
}

// `occluded` seed 32: the queen rests under a pile of workers, walks off under it from frame
// 391 with her marker wholly hidden, and from frame 404 it shows again 15 px from where she
// rested. The window around her held place does not reach her; she was reported there, 15-17 px
// off, until the detector found her in frame 410. A held queen is now looked for further away
// as a lost one is, and taken back where her marker shows clearly.
TEST(Tracker, AQueenWhoWalkedOffUnderAPileIsTakenBackWhereSheShowsAgain) {
    synth::HiveConfig cfg = synth::preset_config(synth::HivePreset::Occluded);
    cfg.seed = 32;
    Tracker fusion;
    int near_her = 0;
    double rest_x = 0, rest_y = 0;
    ASSERT_NO_FATAL_FAILURE(replay_hive(cfg, fusion, 356, 390, 410, [&](int f, const synth::FrameTruth& truth, const MarkerResult& m) {
        if (f == 390) {
            rest_x = truth.x;
            rest_y = truth.y;
        }
        if (f < 405) return;
        if (f == 405) {
            EXPECT_GT(std::hypot(truth.x - rest_x, truth.y - rest_y), 14.0) << "she must have walked off for this test to mean anything";
        }
        ASSERT_NE(m.state, TrackState::Lost) << "frame " << f;
        const double error = std::hypot(m.x - truth.x, m.y - truth.y);
        EXPECT_LT(error, 7.0) << "frame " << f;
        if (error < 2.0) ++near_her;
    }));
    EXPECT_EQ(near_her, 6);
}

// `occluded` seed 68: the queen rests under a pile from frame 71 and walks off under it from
// frame 86; in frame 102 her marker shows again 28 px from where she was held, and the kernel
// takes her back there. With 62-78 % of it in view in frames 103-104 the edge does not hold, a
// new hold starts, and it used to start at the mean of her last positions: the held place seven
// times and her new one once, 26 px back toward the old hold. Where a hold ends away from the
// held place, those reports are forgotten.
TEST(Tracker, AQueenTakenBackAfterWalkingOffIsNotPulledBackToWhereSheWasHeld) {
    synth::HiveConfig cfg = synth::preset_config(synth::HivePreset::Occluded);
    cfg.seed = 68;
    Tracker fusion;
    double held_x = 0, held_y = 0;
    ASSERT_NO_FATAL_FAILURE(replay_hive(cfg, fusion, 44, 80, 105, [&](int f, const synth::FrameTruth& truth, const MarkerResult& m) {
        if (f == 80) {
            ASSERT_NE(m.state, TrackState::Lost) << "she must be held for this test to mean anything";
            held_x = m.x;
            held_y = m.y;
        }
        if (f < 102) return;
        if (f == 102) {
            EXPECT_GT(std::hypot(truth.x - held_x, truth.y - held_y), 20.0) << "she must have walked off for this test to mean anything";
        }
        ASSERT_NE(m.state, TrackState::Lost) << "frame " << f;
        EXPECT_LT(std::hypot(m.x - truth.x, m.y - truth.y), 2.0) << "frame " << f;
    }));
}

// `occluded` seed 68 again, before her marker shows: she rests under a pile, walks off under it
// from frame 86, 28 px by frame 101, and her court's steps add up to a third of that, never to
// the 4-frame walk that moves the held place. Held where she rested, she was reported 7.7-28 px
// off in frames 91-101. From frame 95 her court has drifted more than 0.6 radii over the last
// 12 frames with the held place left behind, and she is reported lost there; she is still
// held, and taken back in frame 102.
TEST(Tracker, AHeldQueenWhoseCourtDriftsOffIsReportedLost) {
    synth::HiveConfig cfg = synth::preset_config(synth::HivePreset::Occluded);
    cfg.seed = 68;
    Tracker fusion;
    double rest_x = 0, rest_y = 0;
    ASSERT_NO_FATAL_FAILURE(replay_hive(cfg, fusion, 44, 80, 102, [&](int f, const synth::FrameTruth& truth, const MarkerResult& m) {
        if (f == 80) {
            rest_x = truth.x;
            rest_y = truth.y;
        }
        if (f <= 85) {
            ASSERT_NE(m.state, TrackState::Lost) << "frame " << f << ": resting, she is held and reported";
            EXPECT_LT(std::hypot(m.x - truth.x, m.y - truth.y), 1.0) << "frame " << f;
        } else if (f >= 95 && f <= 98) {
            EXPECT_LT(truth.visible, 0.01) << "frame " << f << ": her marker must be hidden for this test to mean anything";
            EXPECT_GT(std::hypot(truth.x - rest_x, truth.y - rest_y), 14.0) << "frame " << f << ": she must have walked off";
            EXPECT_EQ(m.state, TrackState::Lost) << "frame " << f << ": reported " << std::hypot(m.x - truth.x, m.y - truth.y) << " px off";
        }
        if (f == 102) {
            EXPECT_NE(m.state, TrackState::Lost) << "taken back where her marker shows";
            EXPECT_LT(std::hypot(m.x - truth.x, m.y - truth.y), 2.0);
        }
    }));
}

// `occluded` seed 68 a third time: she rests under a pile from frame 510 and walks off under it
// from about frame 520 (a faint edge shows her in frame 522, and a new hold starts at the place
// she rested). Her court's steps move the held place this time, but late and short of her walk:
// it was reported 7.1-7.8 px off in frames 529-534 with at most 8 % of her marker in view. Once
// the court has led the hold 0.6 radii from where she rested she is still held, but reported
// lost; she is taken back where her marker shows. (Frames 526-528, before the court leads the
// hold at all, are still reported 7.3-9.3 px off.)
TEST(Tracker, AHeldQueenLedFarByHerCourtIsReportedLost) {
    synth::HiveConfig cfg = synth::preset_config(synth::HivePreset::Occluded);
    cfg.seed = 68;
    Tracker fusion;
    int held_hidden = 0, withheld = 0, back = 0;
    ASSERT_NO_FATAL_FAILURE(replay_hive(cfg, fusion, 490, 505, 540, [&](int f, const synth::FrameTruth& truth, const MarkerResult& m) {
        if (m.state == TrackState::Lost) {
            if (f >= 529 && f <= 534) ++withheld;
            return;
        }
        const double error = std::hypot(m.x - truth.x, m.y - truth.y);
        if (f <= 521 && truth.visible < 0.01) ++held_hidden;
        if (f <= 521 || f >= 529) {
            EXPECT_LT(error, 7.0) << "frame " << f << " (" << truth.visible << " in view)";
        }
        if (f >= 535 && error < 2.0) ++back;
    }));
    EXPECT_GE(held_hidden, 8) << "she must be held hidden for this test to mean anything";
    EXPECT_GE(withheld, 5);
    EXPECT_EQ(back, 6) << "taken back where her marker shows";
}

// `occluded` seed 59 again: held at rest from frame 50, she walks off under the worker from
// frame 76, 9 px by frame 92, too slowly for her court's steps to move the hold. Her court
// drifts 0.62 radii off the held place over the 12 frames to frame 87, which is reported lost,
// and then slows with her (0.13-0.41 radii over 12 frames), and she was reported 8-9 px off
// again in frames 88-92. Over the whole hold her court stays 0.45-0.58 radii off: the hold stays
// reported lost until her marker shows again.
TEST(Tracker, AHeldQueenWhoseCourtStaysOffIsReportedLost) {
    synth::HiveConfig cfg = synth::preset_config(synth::HivePreset::Occluded);
    cfg.seed = 59;
    Tracker fusion;
    int held = 0, withheld = 0, back = 0;
    ASSERT_NO_FATAL_FAILURE(replay_hive(cfg, fusion, 25, 51, 100, [&](int f, const synth::FrameTruth& truth, const MarkerResult& m) {
        if (f >= 87 && f <= 92) {
            EXPECT_LT(truth.visible, 0.1) << "frame " << f << ": her marker must be hidden for this test to mean anything";
        }
        if (m.state == TrackState::Lost) {
            if (f >= 87 && f <= 92) ++withheld;
            return;
        }
        const double error = std::hypot(m.x - truth.x, m.y - truth.y);
        if (f <= 75) ++held;
        if (f >= 87) {
            EXPECT_LT(error, 7.0) << "frame " << f;
        }
        if (f >= 94 && error < 1.0) ++back;
    }));
    EXPECT_EQ(held, 25) << "she must be held at rest for this test to mean anything";
    EXPECT_EQ(withheld, 6);
    EXPECT_EQ(back, 7) << "taken back where her marker shows";
}

// `occluded` seed 110: the queen is held at rest under a pile from frame 212, her marker hidden,
// and walks off under it at about a pixel a frame. The held place was reported 6.3-9.0 px off
// her in frames 215-223 (seven reports beyond 7 px): her patch, taken at the held place each
// frame, matched off it on her side (1.4 px on average over frames 212-215, a radius is
// 11 px), but its steps fell short of the slide test. Once it has kept off one way by a tenth
// of a radius over four frames she is still held, but reported lost; she is taken back where
// her marker shows (frame 224).
TEST(Tracker, AHeldQueenWhosePatchKeepsOffTheHeldPlaceIsReportedLost) {
    synth::HiveConfig cfg = synth::preset_config(synth::HivePreset::Occluded);
    cfg.seed = 110;
    Tracker fusion;
    int withheld = 0, back = 0;
    ASSERT_NO_FATAL_FAILURE(replay_hive(cfg, fusion, 150, 200, 232, [&](int f, const synth::FrameTruth& truth, const MarkerResult& m) {
        if (f >= 215 && f <= 223) {
            EXPECT_LT(truth.visible, 0.15) << "frame " << f << ": her marker must be hidden for this test to mean anything";
        }
        if (m.state == TrackState::Lost) {
            if (f >= 215 && f <= 223) ++withheld;
            return;
        }
        const double error = std::hypot(m.x - truth.x, m.y - truth.y);
        EXPECT_LT(error, 7.0) << "frame " << f;
        if (f >= 224 && error < 1.0) ++back;
    }));
    EXPECT_EQ(withheld, 9);
    EXPECT_EQ(back, 9) << "taken back where her marker shows";
}

// `occluded` seed 70: the queen rests from frame 846 on while a worker crawls over her and
// then off her, 95 % of her marker hidden from frame 854. The edge kernel's faint match (0.24)
// went with the worker, 1.3 px from where she rested and then 5.7 px (0.54 radii), each step
// from the last report under the half radius a faint edge may step, and she was reported 10 px
// off for 17 frames. Measured from where she rests, that match is the worker's: she is held at
// her rest place instead, 1 px off.
TEST(Tracker, AFaintEdgeLeavingARestingQueenIsNotFollowed) {
    synth::HiveConfig cfg = synth::preset_config(synth::HivePreset::Occluded);
    cfg.seed = 70;
    Tracker fusion;
    int hidden = 0, reported = 0;
    ASSERT_NO_FATAL_FAILURE(replay_hive(cfg, fusion, 820, 846, 870, [&](int f, const synth::FrameTruth& truth, const MarkerResult& m) {
        if (f >= 856) {
            EXPECT_LT(truth.visible, 0.1) << "frame " << f << ": her marker must be hidden for this test to mean anything";
            if (truth.visible < 0.1) ++hidden;
        }
        if (m.state == TrackState::Lost) return;
        EXPECT_LT(std::hypot(m.x - truth.x, m.y - truth.y), 7.0) << "frame " << f;
        if (f >= 856) ++reported;
    }));
    EXPECT_EQ(hidden, 15);
    EXPECT_GE(reported, 12) << "held where she rests";
}

// `occluded` seed 84: the queen sets off under a worker just as her hold begins (frame 572) and
// is held behind her. From frame 579 half of her marker shows 11-15 px on, beyond the window
// around the held place, its edge scoring 0.42-0.43 from frame 580: under the 0.65 of a
// clearly visible marker, but clearly her print (0.66-0.70). She was reported at the held place
// 10-13 px off, then lost; now she is taken back there.
TEST(Tracker, AHalfShownQueenBeyondHerHoldIsTakenBackByHerPrint) {
    synth::HiveConfig cfg = synth::preset_config(synth::HivePreset::Occluded);
    cfg.seed = 84;
    Tracker fusion;
    int back = 0;
    ASSERT_NO_FATAL_FAILURE(replay_hive(cfg, fusion, 510, 580, 590, [&](int f, const synth::FrameTruth& truth, const MarkerResult& m) {
        EXPECT_GT(truth.visible, 0.3) << "frame " << f << ": half her marker must show for this test to mean anything";
        EXPECT_NE(m.state, TrackState::Lost) << "frame " << f;
        if (m.state == TrackState::Lost) return;
        EXPECT_LT(std::hypot(m.x - truth.x, m.y - truth.y), 2.0) << "frame " << f;
        if (m.state == TrackState::Tracked) ++back;
    }));
    EXPECT_EQ(back, 11) << "followed by the kernel from where she shows";
}

// `occluded` 1920x1080 seed 62: fog and defocus keep the detector off her marker from frame 42
// to 351 while most of it is in view, and the kernel follows her. With the bound at five frames,
// she was given up in frame 47 with 86 % of it showing; now a plain view of her print (most of
// the edge, clearly her print) starts the bound over, and where it is not plain when the bound
// runs out again (frame 53, two thirds in view), she is lost as before.
TEST(Tracker, APlainViewOfHerPrintStartsTheBoundOver) {
    const synth::HiveConfig cfg = full_hd(synth::HivePreset::Occluded, 62);
    TrackerParams p;
    p.lost_after = 5;
    Tracker fusion(p);
    int held = 0, lost = 0;
    ASSERT_NO_FATAL_FAILURE(replay_hive(cfg, fusion, 36, 42, 56, [&](int f, const synth::FrameTruth& truth, const MarkerResult& m) {
        EXPECT_NE(m.state, TrackState::Detected) << "frame " << f << ": the detector must miss her for this test to mean anything";
        if (f <= 52) {
            EXPECT_GT(truth.visible, 0.7) << "frame " << f;
            EXPECT_EQ(m.state, TrackState::Tracked) << "frame " << f;
            if (m.state != TrackState::Tracked) return;
            EXPECT_LT(std::hypot(m.x - truth.x, m.y - truth.y), 1.5) << "frame " << f;
            if (f >= 47) ++held;
        } else if (m.state == TrackState::Lost) {
            ++lost;
        }
    }));
    EXPECT_EQ(held, 6) << "held beyond the bound while she is in plain view";
    EXPECT_EQ(lost, 4) << "lost where the bound runs out and she is not";
}

// `occluded` 1920x1080 seed 62 is above. Seed 63: the queen walks off wholly hidden and is lost
// in frame 296. In frame 304 a faint edge 36 px (3.4 radii) from where she was lost, not ahead
// along her walk, with her surroundings matching 0.38 around it, took her back 44 px off her for
// five frames. A faint edge counts amid her surroundings only near where she was lost (2 radii)
// or ahead of her walk.
TEST(Tracker, AFaintEdgeFarFromWhereSheWasLostDoesNotTakeHerBack) {
    const synth::HiveConfig cfg = full_hd(synth::HivePreset::Occluded, 63);
    Tracker fusion;
    int hidden_lost = 0;
    ASSERT_NO_FATAL_FAILURE(replay_hive(cfg, fusion, 262, 296, 311, [&](int f, const synth::FrameTruth& truth, const MarkerResult& m) {
        if (f >= 303 && f <= 308) {
            EXPECT_LT(truth.visible, 0.01) << "frame " << f << ": her marker must be hidden for this test to mean anything";
            if (m.state == TrackState::Lost) ++hidden_lost;
        }
        if (m.state == TrackState::Lost) return;
        EXPECT_LT(std::hypot(m.x - truth.x, m.y - truth.y), 7.0) << "frame " << f;
    }));
    EXPECT_EQ(hidden_lost, 6) << "lost while wholly hidden, not taken back elsewhere";
}

// `occluded` 4000x3000 seed 23 (150 frames): a queen walking slowly under a worker (2 px a
// frame, under the speed at which a hidden queen is carried on) is lost in frame 133. From frame
// 141 her marker shows again a step from where she was lost, 24-39 % of it, and the kernel finds
// its edge (0.30-0.39), but her surroundings no longer match there (0.19 -> 0.00: the worker
// that hid her has moved on), so that faint edge did not count: she stayed lost to the end, 20-37
// px away. It lies ahead along the way she walked when lost and correlates clearly with her
// print (0.44 in frame 142), and that now takes her back.
TEST(Tracker, ALostQueenShowingAgainUnlikeHerSurroundingsIsTakenBackByHerPrint) {
    synth::HiveConfig cfg = synth::preset_config(synth::HivePreset::Occluded);
    cfg.seed = 23;
    cfg.frames = 150;
    cfg.width = 4000;
    cfg.height = 3000;
    Tracker fusion;
    int lost_hidden = 0, back = 0;
    ASSERT_NO_FATAL_FAILURE(replay_hive(cfg, fusion, 114, 133, 149, [&](int f, const synth::FrameTruth& truth, const MarkerResult& m) {
        if (f <= 140) {
            if (truth.visible < 0.01 && m.state == TrackState::Lost) ++lost_hidden;
            return;
        }
        EXPECT_GT(truth.visible, 0.2) << "frame " << f << ": her marker must show for this test to mean anything";
        if (f < 143) return;
        ASSERT_NE(m.state, TrackState::Lost) << "frame " << f << ": she shows again a step from where she was lost";
        EXPECT_LT(std::hypot(m.x - truth.x, m.y - truth.y), 2.0) << "frame " << f;
        ++back;
    }));
    EXPECT_GE(lost_hidden, 5) << "she must be lost while hidden for this test to mean anything";
    EXPECT_EQ(back, 7);
}

// `occluded` seed 67: a resting queen is lost under a worker in frame 38. In frame 43 the edge
// kernel finds a ring of the comb 23 px away, as faint (0.30) and as like her print (0.48) as
// the walking queen of the test above, with her surroundings not there either (0.04). A resting
// queen has no way she walked: followed there, the ring was reported for 80 frames while her
// marker, 85 % in view at times, was 23 px away.
TEST(Tracker, AFaintRingAwayFromAResterLostIsNotTakenForHer) {
    synth::HiveConfig cfg = synth::preset_config(synth::HivePreset::Occluded);
    cfg.seed = 67;
    Tracker fusion;
    int lost = 0, reports = 0;
    ASSERT_NO_FATAL_FAILURE(replay_hive(cfg, fusion, 0, 38, 60, [&](int f, const synth::FrameTruth& truth, const MarkerResult& m) {
        if (m.state == TrackState::Lost) {
            ++lost;
            return;
        }
        ++reports;
        EXPECT_LT(std::hypot(m.x - truth.x, m.y - truth.y), 7.0) << "frame " << f;
    }));
    EXPECT_GE(lost, 5) << "she must be lost for this test to mean anything";
    EXPECT_GE(reports, 5) << "she is taken back where her marker shows";
}

// `occluded` seed 28: the queen walks on at 2-2.5 px a frame under a pile of workers that leaves
// at most 7 % of her marker in view for 40 frames. The edge kernel stays on her (0.22-0.28, within
// 2 px), but from frame 62 her surroundings match under 0.6, where a faint edge counted as hers
// no longer (she may have left the view): lost there, she walked 60 px before she was found
// again in frame 102, the carried-over error reaching 60 px (mean error 2.39 px). An edge just
// where her walk puts her this frame is hers: she is followed while she walks on.
TEST(Tracker, AWalkingQueenUnderAPileIsFollowedByTheEdgeThatKeepsHerPace) {
    synth::HiveConfig cfg = synth::preset_config(synth::HivePreset::Occluded);
    cfg.seed = 28;
    Tracker fusion;
    int followed = 0;
    ASSERT_NO_FATAL_FAILURE(replay_hive(cfg, fusion, 20, 62, 100, [&](int f, const synth::FrameTruth& truth, const MarkerResult& m) {
        if (f <= 82) {
            EXPECT_LT(truth.visible, 0.1) << "frame " << f << ": her marker must be all but hidden for this test to mean anything";
        }
        if (m.state == TrackState::Lost) return;
        EXPECT_LT(std::hypot(m.x - truth.x, m.y - truth.y), 7.0) << "frame " << f;
        if (f <= 82) ++followed;
    }));
    EXPECT_EQ(followed, 21) << "followed under the pile";
}

// `occluded` seed 32 again, before her marker shows: from frame 391 she walks off under the pile
// that hides her, 16 px by frame 403, and her patch (the pile) never slides. Held where she
// rested, she was reported 7-15 px off in frames 397-403. Her body and court walk with her, and
// the held place now moves with them; from frame 398, led 0.6 radii, it is too uncertain to
// report (AHeldQueenLedFarByHerCourtIsReportedLost), and in frame 403 the kernel finds her edge.
// The replay starts in frame 330, where the whole sequence's track and a fresh one agree on her
// to 2-3 px by frame 390. Started in frames 340-353 (her marker 30-59 % in view, the track begun
// on other readings of it), the held place is led two frames later and frames 397-398 are
// reported 8.5-10.3 px off, with split rims fitted as circles or not; whole, the sequence
// has no report beyond 7 px there.
TEST(Tracker, AQueenWhoWalksOffUnderAPileIsFollowedByHerCourt) {
    synth::HiveConfig cfg = synth::preset_config(synth::HivePreset::Occluded);
    cfg.seed = 32;
    Tracker fusion;
    int reports = 0;
    double rest_x = 0, rest_y = 0;
    ASSERT_NO_FATAL_FAILURE(replay_hive(cfg, fusion, 330, 390, 403, [&](int f, const synth::FrameTruth& truth, const MarkerResult& m) {
        if (f == 390) {
            rest_x = truth.x;
            rest_y = truth.y;
        }
        if (f == 403) {
            EXPECT_GT(std::hypot(truth.x - rest_x, truth.y - rest_y), 14.0) << "she must have walked off for this test to mean anything";
        }
        if (f >= 392) {
            EXPECT_LT(truth.visible, 0.01) << "frame " << f << ": her marker must be hidden for this test to mean anything";
        }
        if (m.state == TrackState::Lost) {
            EXPECT_TRUE(f >= 398 && f <= 402) << "frame " << f;
            return;
        }
        ++reports;
        EXPECT_LT(std::hypot(m.x - truth.x, m.y - truth.y), 7.0) << "frame " << f;
    }));
    EXPECT_EQ(reports, 9) << "she must be held while she walks off for this test to mean anything";
}

// A queen walks on under a large worker that stands still: once it covers the marker, the patch
// around her is mostly the worker and stands still too. She does not stop dead, so the tracker
// declares her lost rather than report the worker's place.
TEST(Tracker, AWalkingQueenIsNotHeldWhereAStillWorkerCoversHer) {
    std::mt19937 rng(42);
    const QueenScene scene(rng, 320, 200);
    Tracker tracker;
    const double y = 100, speed = 1.5, bee_x = 170, bee_length = 140;
    int reports = 0, lost = 0;
    for (int i = 0; i < 50; ++i) {
        const double x = 80 + speed * i;
        const MarkerResult m = tracker.process(scene.frame(rng, x, y, bee_x, y, bee_length).view()).markers.at(0);
        if (m.state == TrackState::Lost) {
            ++lost;
            continue;
        }
        ++reports;
        EXPECT_LT(std::hypot(m.x - x, m.y - y), 7.0) << "frame " << i << ": a report beyond the 7-px threshold";
    }
    EXPECT_GT(reports, 20);
    EXPECT_GT(lost, 0) << "held under the worker all along";
}

// A worker settles on a resting queen, and a fainter print of her code (a look-alike that reads
// like her, at half her contrast) shows far across the comb. Her surroundings still match where
// she was, so the view was not cut: the track stays with her and never jumps to the look-alike.
TEST(Tracker, AFainterLookAlikeFarAwayDoesNotTakeAHiddenQueen) {
    std::mt19937 rng(48);
    const QueenScene scene(rng, 400, 200);
    Tracker tracker;
    const double x = 100, y = 100, far_x = 300;
    MarkerLook faint = scene.look;
    faint.black = 80;
    faint.white = 180;
    const auto look_alike = [&](Canvas& c) { draw_test_marker(c, far_x, y, faint); };
    int queen_id = 0;
    for (int i = 0; i < 6; ++i) {
        const MarkerResult m = tracker.process(scene.frame(rng, x, y, 0, 0, 0).view()).markers.at(0);
        EXPECT_EQ(m.state, TrackState::Detected);
        queen_id = m.id;
    }
    // The look-alike is a marker the detector reads, with her ID.
    CircleDetector det(tracking_detector_params());
    const auto seen = det.detect(scene.frame(rng, x, y, x, y, 60, look_alike).view());
    ASSERT_EQ(seen.size(), 1u);
    EXPECT_LT(std::hypot(seen[0].x - far_x, seen[0].y - y), 1.0);
    EXPECT_EQ(seen[0].id, queen_id);
    int reports = 0;
    // The worker walks onto her at 2 px a frame and settles.
    for (int i = 0; i < 30; ++i) {
        const double offset = std::max(30.0 - 2 * i, 0.0);
        const MarkerResult m = tracker.process(scene.frame(rng, x, y, x + offset, y, 60, look_alike).view()).markers.at(0);
        if (m.state == TrackState::Lost) continue;
        ++reports;
        EXPECT_LT(std::hypot(m.x - x, m.y - y), 7.0) << "worker at +" << offset << ": the track left her";
    }
    EXPECT_GT(reports, 10);
}

// Unseen `occluded` seed 144: the queen rests with her marker hidden from frame 656 and walks
// off under the bees in frame 661, 2-3 px a frame. Her body patch's match dips under 0.75 from
// frame 664 (0.60-0.75 for nine frames) while the court's blocks, which see the bees over her
// and not her, stand still. Riding out that dip (a rule tried for `occluded` seed 119, whose
// queen rested through such a dip) held her 7-17 px behind her in frames 667-672; she is
// given up instead, after two dip frames.
TEST(Tracker, AQueenWhoWalksOffDuringALongDipIsNotHeldBehind) {
    synth::HiveConfig cfg = synth::preset_config(synth::HivePreset::Occluded);
    cfg.seed = 144;
    Tracker fusion;
    double start_x = 0, start_y = 0, walked = 0;
    ASSERT_NO_FATAL_FAILURE(replay_hive(cfg, fusion, 500, 502, 675, [&](int f, const synth::FrameTruth& truth, const MarkerResult& m) {
        if (f == 660) start_x = truth.x, start_y = truth.y;
        if (f == 672) walked = std::hypot(truth.x - start_x, truth.y - start_y);
        if (m.state == TrackState::Lost) return;
        EXPECT_LT(std::hypot(m.x - truth.x, m.y - truth.y), 7.0) << "frame " << f << ", " << truth.visible << " of the marker showing";
    }));
    EXPECT_GE(walked, 14.0) << "she must walk off hidden for this test to mean anything";
}

// Unseen `occluded` seed 144, after the frames above: given up in frame 666, she walks on 2 px a
// frame under the bees, 55 px by frame 697, with at most a tenth of her marker showing until
// frame 685. Every frame the edge kernel's best faint match lay elsewhere (the comb's cells, the
// heads around her), and she was taken back only in frame 698, the carried-over report 24-55 px
// behind her. Followed from frame to frame, the sliver of her edge walks on steadily and the
// others do not (edge_chains.h): she is reported again from frame 672, within 7 px.
TEST(Tracker, AQueenWhoWalksOnHiddenIsFollowedByHerSteadyEdge) {
    synth::HiveConfig cfg = synth::preset_config(synth::HivePreset::Occluded);
    cfg.seed = 144;
    Tracker fusion;
    int reported = 0, found_at = -1;
    double start_x = 0, start_y = 0, walked = 0;
    ASSERT_NO_FATAL_FAILURE(replay_frames(cfg, fusion, 500, 700, [&](int f, const synth::FrameTruth& truth, const FrameResult& r) {
        if (f == 666) start_x = truth.x, start_y = truth.y;
        if (f == 697) walked = std::hypot(truth.x - start_x, truth.y - start_y);
        if (r.markers.empty()) return;  // until a track starts on her in the whole frame
        if (found_at < 0) found_at = f;
        const MarkerResult& m = r.markers[0];
        if (m.state == TrackState::Lost) return;
        if (f >= 672 && f <= 697) ++reported;
        EXPECT_LT(std::hypot(m.x - truth.x, m.y - truth.y), 7.0) << "frame " << f << ", " << truth.visible << " of the marker showing";
    }));
    EXPECT_GE(found_at, 0);
    EXPECT_LE(found_at, 510) << "found where the test of the dip above finds her";
    EXPECT_GE(walked, 40.0) << "she must walk off hidden for this test to mean anything";
    EXPECT_GE(reported, 20) << "of the 26 frames 672-697";
}

// A resting queen held under the worker sitting on her marker walks off, the worker riding on
// her. The patch around the place she rested now slides on with her, 1.5 px a frame: she is
// given up within a few frames instead of being reported where she rested.
TEST(Tracker, ARestingQueenWhoWalksOffUnderTheWorkerIsGivenUp) {
    std::mt19937 rng(47);
    const QueenScene scene(rng, 320, 200);
    Tracker tracker;
    double x = 110;
    const double y = 100;
    for (int i = 0; i < 6; ++i) tracker.process(scene.frame(rng, x, y, 0, 0, 0).view());
    for (double offset : {30.0, 20.0, 12.0, 6.0}) tracker.process(scene.frame(rng, x, y, x + offset, y, 60).view());
    int held = 0;
    for (int i = 0; i < 20; ++i)
        held += tracker.process(scene.frame(rng, x, y, x, y, 60).view()).markers.at(0).state == TrackState::Tracked;
    EXPECT_EQ(held, 20) << "resting under the worker she is held";
    int lost = 0, first_lost = -1;
    for (int i = 0; i < 30; ++i) {
        x += 1.5;
        const MarkerResult m = tracker.process(scene.frame(rng, x, y, x, y, 60).view()).markers.at(0);
        if (m.state == TrackState::Lost) {
            if (first_lost < 0) first_lost = i;
            ++lost;
            continue;
        }
        EXPECT_LT(std::hypot(m.x - x, m.y - y), 7.0) << "walking frame " << i << ": a report beyond the 7-px threshold";
    }
    EXPECT_GT(lost, 0) << "held where she rested all along";
    EXPECT_GE(first_lost, 0);
    EXPECT_LE(first_lost, 4) << "given up only after she had gone beyond the 7-px threshold";
}

namespace {

// The queen of the next two tests walks 2 px per frame towards a large worker 75 px ahead that
// walks her way at 0.8 px per frame; the first eight frames, the worker still well clear of her.
struct QueenBehindAWorker {
    std::mt19937 rng{44};
    QueenScene scene{rng, 480, 200};
    Tracker tracker;
    static constexpr double y = 100, bee_length = 80;
    double x = 70, bee_x = x + 75;
    int detected_at_start = 0;
    QueenBehindAWorker() {
        for (int i = 0; i < 8; ++i, x += 2.0, bee_x += 0.8) detected_at_start += frame().state == TrackState::Detected;
    }
    MarkerResult frame() { return tracker.process(scene.frame(rng, x, y, bee_x, y, bee_length).view()).markers.at(0); }
};

}  // namespace

// A queen walking 2 px per frame catches up with a large worker walking her way, which then keeps
// nearly her pace and her whole marker hidden. Her body patch lags her but keeps moving her way:
// she is carried on along her heading, within the 7-px threshold, for three radii of her walk,
// then lost there rather than where the marker vanished.
TEST(Tracker, AWalkingQueenIsCarriedOnWhileAWorkerWalkingWithHerHidesTheMarker) {
    QueenBehindAWorker walk;
    double& x = walk.x;
    double& bee_x = walk.bee_x;
    const double y = walk.y;
    EXPECT_EQ(walk.detected_at_start, 8);
    int carried = 0;
    double vanished_x = -1, last_x = -1;
    for (int i = 0; i < 80; ++i, x += 2.0) {
        // She catches up with it; once it covers her whole marker it keeps nearly her pace.
        bee_x += bee_x - x > 25 ? 0.8 : 1.6;
        const MarkerResult m = walk.frame();
        if (bee_x - x > 25) continue;  // not yet wholly covered
        if (vanished_x < 0) vanished_x = x;
        if (m.state == TrackState::Lost) continue;
        ++carried;
        last_x = m.x;
        EXPECT_LT(std::hypot(m.x - x, m.y - y), 7.0) << "hidden frame " << i << ": beyond the 7-px threshold";
        EXPECT_LT(m.confidence, 0.5) << "a position from her heading alone is a weak one";
    }
    // The kernel holds the marker's last faint edge up to 23 px on; the body alone would add 3 px.
    EXPECT_GE(carried, 20);
    EXPECT_GT(last_x - vanished_x, 4 * 11.0) << "the track ends well along her way";
}

// occluded seed 37: the queen walks 2.5 px a frame; in frames 81-88 a worker hides her whole
// marker while she turns 35 degrees. Carried on along her old heading she was 7.8-17 px off in
// frames 86-92. Her body patch turns with her: once it has gone off her heading she is lost
// instead, and no report strays beyond the 7-px threshold.
TEST(Tracker, AQueenWhoTurnsUnderAWorkerIsLostRatherThanCarriedStraightOn) {
    synth::HiveConfig cfg = synth::preset_config(synth::HivePreset::Occluded);
    cfg.seed = 37;
    Tracker fusion;
    int hidden_reports = 0, hidden_lost = 0;
    ASSERT_NO_FATAL_FAILURE(replay_hive(cfg, fusion, 30, 32, 95, [&](int f, const synth::FrameTruth& truth, const MarkerResult& m) {
        if (f < 80) {
            EXPECT_NE(m.state, TrackState::Lost) << "frame " << f << ": she walks in view";
            return;
        }
        if (truth.visible == 0) (m.state == TrackState::Lost ? hidden_lost : hidden_reports)++;
        if (m.state == TrackState::Lost) return;
        EXPECT_LT(std::hypot(m.x - truth.x, m.y - truth.y), 7.0) << "frame " << f << ", " << truth.visible << " of the marker showing";
    }));
    EXPECT_GE(hidden_reports, 2) << "carried on while the patch goes her way";
    EXPECT_GE(hidden_lost, 3) << "the worker must hide her long enough for this test to mean anything";
}

// The same walk, but she stops a few frames after the worker covered her marker, and it stops
// on her. Her body patch stops with her: she is no longer carried on, and no report strays
// beyond the 7-px threshold from where she stands.
TEST(Tracker, AQueenThatStopsUnderTheWorkerIsNotCarriedOn) {
    QueenBehindAWorker walk;
    double& x = walk.x;
    double& bee_x = walk.bee_x;
    const double y = walk.y;
    double speed = 2.0;
    int reports = 0;
    for (int i = 0; i < 80; ++i) {
        // Deep under the worker (the kernel has lost the marker's last edge) she stops.
        if (bee_x - x <= 18) speed = 0;
        x += speed;
        bee_x += speed == 0 ? 0 : bee_x - x <= 25 ? 1.6 : 0.8;
        const MarkerResult m = walk.frame();
        if (m.state == TrackState::Lost) continue;
        ++reports;
        EXPECT_LT(std::hypot(m.x - x, m.y - y), 7.0) << "frame " << i << (speed == 0 ? ", she stands" : "");
    }
    EXPECT_EQ(speed, 0.0) << "the worker must have covered her for this test to mean anything";
    EXPECT_GT(reports, 20);
}

// A worker crossing the queen replaces her surroundings as a cut would, and the track ends. When
// the marker is back in plain view where it vanished the kernel takes it back, even where the
// detector cannot see it (a leg across its core; here the detector's size range leaves it out).
TEST(Tracker, AMarkerInPlainViewIsTakenBackAfterAWorkerCrossedTheQueen) {
    std::mt19937 rng(43);
    const QueenScene scene(rng, 260, 220);
    Tracker tracker;
    const double x = 130, y = 110;
    for (int i = 0; i < 5; ++i)
        EXPECT_EQ(tracker.process(scene.frame(rng, x, y, 0, 0, 0).view()).markers.at(0).state, TrackState::Detected);
    bool lost = false;
    for (double offset : {-40.0, -20.0, 0.0, 20.0, 40.0}) {  // a large bee over her whole surroundings
        const MarkerResult m = tracker.process(scene.frame(rng, x, y, x + offset, y, 170).view()).markers.at(0);
        lost = lost || m.state == TrackState::Lost;
    }
    EXPECT_TRUE(lost) << "her surroundings were covered: the crossing ends the track";
    TrackerParams blind = tracker.params();
    blind.detector.min_radius = 30;  // the detector no longer finds the 11-px marker
    tracker.set_params(blind);
    int back_at = -1;
    for (int i = 0; i < 4; ++i) {
        const MarkerResult m = tracker.process(scene.frame(rng, x, y, 0, 0, 0).view()).markers.at(0);
        if (m.state == TrackState::Lost) continue;
        EXPECT_EQ(m.state, TrackState::Tracked);
        EXPECT_LT(std::hypot(m.x - x, m.y - y), 1.0) << "frame " << i;
        if (back_at < 0) back_at = i;
    }
    EXPECT_EQ(back_at, 0) << "taken back in the first frame in plain view";
}

// After a cut the marker may be under thicker fog than where it was: less than half the contrast
// (fog drifts across the glass). It reads like a print all the same and is taken at once.
TEST(Tracker, ACutToAFoggierPlaceStillJumpsToTheMarker) {
    std::mt19937 rng(44);
    const Canvas here = textured(220, 170, rng), elsewhere = textured(220, 170, rng);
    Tracker tracker;
    MarkerLook clear, foggy;
    foggy.black = 95;
    foggy.white = 175;  // 40 % of the clear print's contrast
    auto frame = [&](const Canvas& bg, const MarkerLook& look, double x, double y) {
        Canvas c = bg;
        draw_test_marker(c, x, y, look);
        return photograph(c, rng, 2);
    };
    for (int i = 0; i < 5; ++i)
        EXPECT_EQ(tracker.process(frame(here, clear, 60.0 + i, 70).view()).markers.at(0).state, TrackState::Detected);
    for (int i = 0; i < 3; ++i) {
        const MarkerResult m = tracker.process(frame(elsewhere, foggy, 150.0 + i, 110).view()).markers.at(0);
        EXPECT_EQ(m.state, TrackState::Detected) << "frame " << i << " after the cut";
        EXPECT_LT(std::hypot(m.x - 150.0 - i, m.y - 110), 0.5) << i;
    }
}

namespace {

// A queen hidden under a worker at (90, 100) as tracking begins, and beside her one or two
// look-alikes of her size, printed at half her contrast like the comb's rings: a ring of debris
// on a bright cell wall (no sticker rim), a larva in a dark cell (a rim), or both.
struct HiddenQueenAmongLookAlikes {
    std::mt19937 rng{45};
    QueenScene scene{rng, 360, 200};
    static constexpr double x = 90, y = 100, larva_x = 250, larva_y = 140;
    HiddenQueenAmongLookAlikes(bool debris, bool larva) {
        MarkerLook faint;
        faint.black = 85;
        faint.white = 185;
        faint.paper_margin = false;
        if (debris) look_alike(250, 60, 200, faint);
        faint.paper_margin = true;
        if (larva) look_alike(larva_x, larva_y, 40, faint);
    }
    // A look-alike in a cell of grey `cell`; `blur` px softens its edges, as a larva's are.
    void look_alike(double cx, double cy, float cell, const MarkerLook& look, double blur = 0) {
        Canvas c = scene.comb;
        for (int j = 0; j < c.height; ++j)
            for (int i = 0; i < c.width; ++i)
                if (std::hypot(i - cx, j - cy) < 20) c.at(i, j) = cell;
        MarkerPose pose;
        pose.x = cx, pose.y = cy, pose.radius = 11, pose.angle = 1.0;
        draw_marker(c, pose, look, 3);
        gaussian_blur(c, blur);
        for (int j = 0; j < c.height; ++j)
            for (int i = 0; i < c.width; ++i)
                if (std::hypot(i - cx, j - cy) < 20) scene.comb.at(i, j) = c.at(i, j);
    }
    Image8 hidden() { return scene.frame(rng, x, y, x, y, 60); }
    Image8 shown() { return scene.frame(rng, x, y, 0, 0, 0); }
};

// Thirty frames with the queen hidden: the fusion reports nothing; the detector alone reports
// look-alikes (returned, so that the test means something). Then the worker leaves her: found.
int expect_no_track_until_the_queen_shows(HiddenQueenAmongLookAlikes& hive) {
    TrackerParams whycode;
    whycode.method = Method::WhyCode;
    Tracker detector_only(whycode), fusion;
    int look_alike_reports = 0;
    for (int i = 0; i < 30; ++i) {
        const Image8 img = hive.hidden();
        for (const MarkerResult& m : detector_only.process(img.view()).markers)
            look_alike_reports += m.state != TrackState::Lost && std::hypot(m.x - hive.x, m.y - hive.y) > 20;
        for (const MarkerResult& m : fusion.process(img.view()).markers)
            EXPECT_EQ(m.state, TrackState::Lost) << "frame " << i << ": a track on a look-alike at (" << m.x << ", " << m.y << ")";
    }
    for (int i = 0; i < 5; ++i) {
        const FrameResult& r = fusion.process(hive.shown().view());
        EXPECT_EQ(r.markers.size(), 1u) << "frame " << i;
        if (r.markers.empty()) continue;
        EXPECT_EQ(r.markers[0].state, TrackState::Detected) << "frame " << i;
        EXPECT_LT(std::hypot(r.markers[0].x - hive.x, r.markers[0].y - hive.y), 1.0) << "frame " << i;
    }
    return look_alike_reports;
}

}  // namespace

// A look-alike followed from the start is kept for as long as the queen stays away, and it reads
// too little worse than her to be replaced when she shows (4000x3000 seed 7). A ring on the
// comb shows no sticker rim, however clearly it reads like her print: it starts no track.
TEST(Tracker, AClearRingOfDebrisStartsNoTrackWhileTheQueenIsHidden) {
    HiddenQueenAmongLookAlikes hive(true, false);
    EXPECT_GE(expect_no_track_until_the_queen_shows(hive), 25);
}

// A larva in a dark cell shows a rim; beside the ring of debris, it does not stand out: two
// look-alikes that read alike start no track. She reads far better than both.
TEST(Tracker, LookAlikesThatReadAlikeStartNoTrackWhileTheQueenIsHidden) {
    HiddenQueenAmongLookAlikes hive(true, true);
    EXPECT_GE(expect_no_track_until_the_queen_shows(hive), 25);
}

// A larva alone in view while the queen is hidden stands out and starts the track. Once she
// shows, she reads 1.65 times as well and looks more like the print than it ever did (its
// edges are soft): she takes the track at the next full-frame search, though she does not read
// twice as well.
TEST(Tracker, ALarvaFollowedWhileTheQueenWasHiddenGivesWayToHer) {
    HiddenQueenAmongLookAlikes hive(false, false);
    MarkerLook larva;
    larva.black = 35;
    larva.white = 215;
    hive.look_alike(hive.larva_x, hive.larva_y, 40, larva, 1.5);
    Tracker tracker;
    int on_larva = 0;
    for (int i = 0; i < 10; ++i)
        for (const MarkerResult& m : tracker.process(hive.hidden().view()).markers)
            on_larva += m.state != TrackState::Lost && std::hypot(m.x - hive.larva_x, m.y - hive.larva_y) < 2;
    EXPECT_EQ(on_larva, 10) << "the larva must start the track for this test to mean anything";
    const int rescan = TrackerParams{}.rescan_interval;
    int first_on_her = -1;
    for (int i = 0; i < 2 * rescan; ++i) {
        const MarkerResult m = tracker.process(hive.shown().view()).markers.at(0);
        const bool on_her = m.state == TrackState::Detected && std::hypot(m.x - hive.x, m.y - hive.y) < 1.0;
        if (on_her && first_on_her < 0) first_on_her = i;
        if (first_on_her >= 0) {
            EXPECT_TRUE(on_her) << "frame " << i << " after she showed";
        }
    }
    EXPECT_GE(first_on_her, 0);
    EXPECT_LE(first_on_her, rescan) << "she waited for more than one full-frame search";
}

// 1920x1080 `falsepos` seed 33: the queen is followed up to frame 94; frames 100-131 are a shot
// without her, in which look-alikes move the threshold the full-frame search starts from down
// to 61; frame 132 cuts back to her, resting in plain view but readable in a full-frame pass at
// 93-127 only. Her own last level is tried second while the start has drifted that far, so she
// is found in the first frame of the shot (she was found two frames late, 659 px carried over
// each, before).
TEST(Tracker, AfterLookAlikesMovedTheThresholdTheQueensOwnLevelIsTried) {
    const synth::HiveConfig cfg = full_hd(synth::HivePreset::FalsePos, 33);
    Tracker fusion;
    int detected_before = 0, false_reports = 0, found_again = -1;
    replay_frames(cfg, fusion, 75, 133, [&](int f, const synth::FrameTruth& truth, const FrameResult& r) {
        if (f < 100) {
            detected_before += reports(r) && r.markers[0].state == TrackState::Detected;
            return;
        }
        if (!truth.marker_present) {
            false_reports += reports(r);
            return;
        }
        if (!reports(r) || found_again >= 0) return;
        found_again = f;
        EXPECT_LT(std::hypot(r.markers[0].x - truth.x, r.markers[0].y - truth.y), 2.0);
    });
    EXPECT_GE(detected_before, 5) << "the queen must be followed before the shot without her";
    EXPECT_EQ(false_reports, 0);
    EXPECT_EQ(found_again, 132) << "she is in plain view from the cut back to her on";
}
