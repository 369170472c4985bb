// Telling a whole comb cell with a larva from the queen's marker by the lattice around it
// (comb_lattice.h), on a rendered comb through a little defocus and sensor noise.
#include "render_helpers.h"

#include "whycomb/comb_lattice.h"
#include "whycomb/synth_comb.h"
#include "whycomb/synth_hive.h"
#include "whycomb/tracker.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace whycomb;
using synth::DistractorKind;

namespace {

Image8 photograph(Canvas c, std::mt19937& rng) {
    gaussian_blur(c, 0.8);
    add_noise(c, 2.5, rng);
    return to_image8(c);
}

// Larvae that read like a print: bright blobs in dark cells, away from the image border.
bool larva_cell_inside(const synth::Distractor& d, int w, int h) {
    const bool larva = d.kind == DistractorKind::RingLarva || d.kind == DistractorKind::CurledLarva;
    const double m = 8 * d.radius;
    return larva && d.x > m && d.y > m && d.x < w - m && d.y < h - m;
}

}  // namespace

TEST(CombLattice, WholeCellsWithALarvaSitInALatticeOfTheirOwnSize) {
    std::mt19937 rng(51);
    synth::CombParams params;
    params.seed = 51;
    const synth::Comb comb = synth::render_comb(900, 700, params);
    const Image8 img = photograph(comb.canvas, rng);
    int cells = 0, caught = 0;
    for (const synth::Distractor& d : comb.distractors) {
        if (!larva_cell_inside(d, img.width, img.height)) continue;
        ++cells;
        caught += own_size_lattice(img.view(), d.x, d.y, d.radius) >= kCombCellLattice;
    }
    std::printf("%d of %d larva cells taken for cells\n", caught, cells);
    ASSERT_GE(cells, 10);
    EXPECT_GE(caught, 0.9 * cells);
}

// The marker (22 px, half a cell) on a queen's textured thorax, laid on the same comb at many
// places: the comb around it repeats at a cell's pitch, not at its own size.
TEST(CombLattice, TheQueensMarkerOnTheCombIsNoCell) {
    std::mt19937 rng(52);
    synth::CombParams params;
    params.seed = 52;
    const synth::Comb comb = synth::render_comb(900, 700, params);
    const Canvas thorax = test::thorax_texture(rng);
    std::uniform_real_distribution<double> ux(120, 780), uy(120, 580);
    for (int i = 0; i < 20; ++i) {
        Canvas c = comb.canvas;
        const double x = ux(rng), y = uy(rng);
        test::queen_marker_on(c, thorax, x, y, 0.3 * i);
        const Image8 img = photograph(c, rng);
        EXPECT_LT(own_size_lattice(img.view(), x, y, 11), kCombCellLattice) << "marker at (" << x << ", " << y << ")";
    }
}

// falsepos seed 5 opens with a shot whose queen carries no marker, and its comb holds whole cells
// with a larva that the detector reports: through the tracker with its defaults, no track
// starts on them (before this test, one did in frame 0 and was followed for 96 frames).
TEST(CombLattice, WholeCellsInAShotWithoutTheMarkerStartNoTrack) {
    synth::HiveConfig cfg = synth::preset_config(synth::HivePreset::FalsePos);
    cfg.seed = 5;
    synth::HiveSequence hive(cfg);
    TrackerParams whycode;
    whycode.method = Method::WhyCode;
    Tracker detector_only(whycode), fusion;
    int cell_reports = 0;
    for (int f = 0; f < 6; ++f) {
        ASSERT_FALSE(hive.truth(f).marker_present) << "frame " << f;
        const Image8 img = hive.render(f);
        for (const MarkerResult& m : detector_only.process(img.view()).markers)
            cell_reports += m.state != TrackState::Lost && m.a > 15;  // twice the 11-px marker
        for (const MarkerResult& m : fusion.process(img.view()).markers)
            EXPECT_EQ(m.state, TrackState::Lost) << "frame " << f << ": a track at (" << m.x << ", " << m.y << "), radius " << m.a;
    }
    EXPECT_GE(cell_reports, 3) << "the detector alone must report whole cells for this test to mean anything";
}
