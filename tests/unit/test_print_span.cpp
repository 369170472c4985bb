// How much of its surroundings' grey range a detection's print spans (print_span.h): the
// queen's marker on the comb, clear and fogged, against a capped cell that reads like a print
// of twice her size and started a track in a shot without her (falsepos seed 18).
#include "render_helpers.h"

#include "whycomb/circle_detector.h"
#include "whycomb/print_span.h"
#include "whycomb/synth_comb.h"
#include "whycomb/synth_hive.h"
#include "whycomb/tracker.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace whycomb;

namespace {

Image8 photograph(Canvas c, std::mt19937& rng, double fog) {
    for (float& v : c.v) v = static_cast<float>(fog * 200 + (1 - fog) * v);  // milky glass: contrast lost
    gaussian_blur(c, 0.8);
    add_noise(c, 2.5, rng);
    return to_image8(c);
}

}  // namespace

// The marker (22 px) on a queen's thorax laid on a rendered comb at many places, with and
// without fog: its white-black difference is most of the grey range around it.
TEST(PrintSpan, TheQueensMarkerSpansMostOfTheGreyAroundItFogOrNot) {
    std::mt19937 rng(61);
    synth::CombParams params;
    params.seed = 61;
    const synth::Comb comb = synth::render_comb(900, 700, params);
    const Canvas thorax = test::thorax_texture(rng);
    std::uniform_real_distribution<double> ux(120, 780), uy(120, 580);
    CircleDetector detector;
    int measured = 0;
    for (int i = 0; i < 24; ++i) {
        Canvas c = comb.canvas;
        const double x = ux(rng), y = uy(rng);
        test::queen_marker_on(c, thorax, x, y, 0.3 * i);
        const double fog = i % 2 ? 0.6 : 0.0;
        const Image8 img = photograph(c, rng, fog);
        SearchHint hint;
        hint.x = x, hint.y = y, hint.radius = 11;
        const std::vector<Detection> found = detector.detect(img.view(), {hint});
        ASSERT_FALSE(found.empty()) << "marker at (" << x << ", " << y << "), fog " << fog;
        ASSERT_LT(std::hypot(found[0].x - x, found[0].y - y), 1.0);
        const double span = print_span(img.view(), found[0]);
        EXPECT_GE(span, 1.5 * kMinPrintSpan) << "marker at (" << x << ", " << y << "), fog " << fog;
        ++measured;
    }
    EXPECT_EQ(measured, 24);
}

// The image decides, not the frame size or the pixel format: a 16-bit copy gives the same span.
TEST(PrintSpan, SixteenBitFramesGiveTheSameSpan) {
    std::mt19937 rng(62);
    Canvas c = test::textured(200, 200, rng, 2.0);
    MarkerPose pose;
    pose.x = 100, pose.y = 100, pose.radius = 11;
    draw_marker(c, pose, MarkerLook{}, 3);
    const Image8 img = to_image8(c);
    std::vector<std::uint16_t> wide(img.pixels.size());
    for (std::size_t k = 0; k < wide.size(); ++k) wide[k] = static_cast<std::uint16_t>(img.pixels[k] * 257);
    const ImageView view16(wide.data(), img.width, img.height, img.width * 2);
    const std::vector<Detection> found = CircleDetector().detect(img.view());
    ASSERT_EQ(found.size(), 1u);
    EXPECT_NEAR(print_span(view16, found[0]), print_span(img.view(), found[0]), 1e-9);
    Detection none = found[0];
    none.contrast = 0;
    EXPECT_TRUE(std::isnan(print_span(img.view(), none)));
}

// falsepos seed 18 opens with a shot without the queen. In frame 19 a capped cell at
// (114, 535), reading like a 2-bit print of twice her size (radius 20), its lattice partly
// hidden by bees (0.135-0.167, under kCombCellLattice), stood out from the other look-alikes
// and was followed for 92 frames. It spans 0.3 of the grey around it; the fusion starts no
// track on it now, while the detector alone still reports it.
TEST(PrintSpan, ACappedCellThatReadsLikeAPrintStartsNoTrack) {
    synth::HiveConfig cfg = synth::preset_config(synth::HivePreset::FalsePos);
    cfg.seed = 18;
    synth::HiveSequence hive(cfg);
    CircleDetector detector;
    SearchHint cell;  // where the track started, at the threshold that found it
    cell.x = 114, cell.y = 535, cell.radius = 20, cell.threshold = 98;
    Tracker fusion;
    int cell_reports = 0;
    for (int f = 0; f < 25; ++f) {  // the tracker's threshold sweep as it was in frame 19
        ASSERT_FALSE(hive.truth(f).marker_present) << "frame " << f;
        const Image8 img = hive.render(f);
        if (f >= 17)
            for (const Detection& d : detector.detect(img.view(), {cell}))
                if (std::hypot(d.x - 114, d.y - 535) < 3) {
                    ++cell_reports;
                    EXPECT_GT(d.radius(), 18);
                    EXPECT_LT(print_span(img.view(), d), kMinPrintSpan);
                }
        for (const MarkerResult& m : fusion.process(img.view()).markers)
            EXPECT_EQ(m.state, TrackState::Lost) << "frame " << f << ": a track at (" << m.x << ", " << m.y << "), radius " << m.a;
    }
    EXPECT_GE(cell_reports, 3) << "the detector alone must report the cell for this test to mean anything";
}

// The tracker's min_print_span is a share: 0 turns the test off, above 1 is refused.
TEST(PrintSpan, TheTrackersBoundIsAShare) {
    TrackerParams p;
    p.min_print_span = 0;
    EXPECT_EQ(validate(p), "");
    p.min_print_span = 1.5;
    EXPECT_EQ(validate(p), "min_print_span must be 0..1");
    EXPECT_THROW(Tracker{p}, std::invalid_argument);
}
