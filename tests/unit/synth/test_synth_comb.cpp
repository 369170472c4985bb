#include "whycomb/circle_detector.h"
#include "whycomb/synth_comb.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace whycomb;
using synth::DistractorKind;

namespace {

// The comb's structure alone: walls, empty cells, wax caps, bee parts and wings. Whatever has a
// bright centre in a dark surround (larvae, pollen, glints, spotted debris) is left out.
synth::CombParams bare_comb(std::uint32_t seed) {
    synth::CombParams p;
    p.seed = seed;
    p.curled_larvae = p.ring_larvae = p.pollen = p.empty_glint = 0;
    p.dark_debris = p.bright_debris = 0;
    return p;
}

// Something bright inside something dark: a larva, pollen or a glint in a cell, spotted debris.
bool mimics_a_marker(const synth::Distractor& d) {
    return d.inner_radius > 0 && d.kind != DistractorKind::CappedCell && d.kind != DistractorKind::BeePart &&
           d.kind != DistractorKind::Wing;
}

}  // namespace

TEST(SynthComb, SameSeedGivesTheSameCombAndAnotherSeedAnother) {
    synth::CombParams p;
    p.seed = 7;
    const synth::Comb a = synth::render_comb(240, 180, p), b = synth::render_comb(240, 180, p);
    EXPECT_EQ(a.canvas.v, b.canvas.v);
    p.seed = 8;
    EXPECT_NE(a.canvas.v, synth::render_comb(240, 180, p).canvas.v);
}

TEST(SynthComb, DistractorListIsTheRenderedOne) {
    synth::CombParams p;
    p.seed = 3;
    const synth::Comb comb = synth::render_comb(400, 300, p);
    const auto listed = synth::comb_distractors(400, 300, p);
    ASSERT_EQ(listed.size(), comb.distractors.size());
    for (std::size_t i = 0; i < listed.size(); ++i) {
        EXPECT_EQ(listed[i].kind, comb.distractors[i].kind);
        EXPECT_EQ(listed[i].x, comb.distractors[i].x);
        EXPECT_EQ(listed[i].y, comb.distractors[i].y);
    }
}

TEST(SynthComb, CellsAreDarkWithBrightLarvaeAndCapsAtTheListedPlaces) {
    synth::CombParams p;
    p.seed = 4;
    p.dark_debris = p.bright_debris = p.bee_parts = p.wings = 0;  // nothing on top of the cells
    p.empty_glint = 0;
    const synth::Comb comb = synth::render_comb(640, 480, p);
    double empty = 0, bright = 0;
    int n_empty = 0, n_bright = 0;
    for (const synth::Distractor& d : comb.distractors) {
        const int x = static_cast<int>(std::lround(d.inner_x)), y = static_cast<int>(std::lround(d.inner_y));
        if (x < 0 || y < 0 || x >= 640 || y >= 480) continue;
        const float v = comb.canvas.at(x, y);
        if (d.kind == DistractorKind::EmptyCell) empty += v, ++n_empty;
        if (d.kind == DistractorKind::RingLarva || d.kind == DistractorKind::CappedCell)
            bright += v, ++n_bright;
    }
    ASSERT_GT(n_empty, 20);
    ASSERT_GT(n_bright, 20);
    EXPECT_LT(empty / n_empty, 100);    // dark interiors
    EXPECT_GT(bright / n_bright, 130);  // larvae and wax caps
}

TEST(SynthComb, NeighbouringCellsAreACellSizeApart) {
    synth::CombParams p;
    p.seed = 5;
    const auto cells = synth::comb_distractors(480, 360, p);
    std::vector<double> nearest;
    for (const synth::Distractor& a : cells) {
        if (a.kind > DistractorKind::PollenCell) continue;
        double best = 1e9;
        for (const synth::Distractor& b : cells)
            if (&a != &b && b.kind <= DistractorKind::PollenCell)
                best = std::min(best, std::hypot(a.x - b.x, a.y - b.y));
        nearest.push_back(best);
    }
    std::nth_element(nearest.begin(), nearest.begin() + nearest.size() / 2, nearest.end());
    EXPECT_NEAR(nearest[nearest.size() / 2], p.cell_mm * p.px_per_mm, 0.1 * p.cell_mm * p.px_per_mm);
}

TEST(SynthComb, CombStructureAloneGivesNoDetectionWithTheDefaultDetector) {
    CircleDetector detector;
    for (std::uint32_t seed : {1u, 2u, 3u}) {
        const synth::Comb comb = synth::render_comb(800, 600, bare_comb(seed));
        const Image8 img = to_image8(comb.canvas);
        EXPECT_TRUE(detector.detect(img.view()).empty()) << "seed " << seed;
    }
}

// Larvae and debris are there to fool a dark-ring/bright-centre detector (paper Sec. III-B):
// some have a bright centre of the marker's proportions (0.6 of the dark disc's radius).
TEST(SynthComb, HoldsDistractorsWithTheMarkersProportions) {
    synth::CombParams p;
    p.seed = 1;
    int ring_larvae = 0, spotted_debris = 0;
    for (const synth::Distractor& d : synth::comb_distractors(1600, 1200, p)) {
        const double ratio = d.inner_radius / d.radius;
        if (ratio < 0.5 || ratio > 0.7) continue;
        ring_larvae += d.kind == DistractorKind::RingLarva;
        spotted_debris += d.kind == DistractorKind::DarkDebris || d.kind == DistractorKind::BrightDebris;
    }
    EXPECT_GT(ring_larvae, 10);
    EXPECT_GT(spotted_debris, 0);
}

// Whatever the detector takes for a marker on the comb is one of the listed distractors.
TEST(SynthComb, FalseDetectionsLieOnListedMarkerLikeDistractors) {
    DetectorParams params;
    params.max_markers = 200;
    params.inner_filter = false;
    CircleDetector detector(params);
    for (std::uint32_t seed : {1u, 2u}) {
        synth::CombParams p;
        p.seed = seed;
        const synth::Comb comb = synth::render_comb(800, 600, p);
        const Image8 img = to_image8(comb.canvas);
        for (const Detection& d : detector.detect(img.view())) {
            const auto on = std::find_if(
                comb.distractors.begin(), comb.distractors.end(), [&](const synth::Distractor& t) {
                    return mimics_a_marker(t) && std::hypot(t.x - d.x, t.y - d.y) < 0.5 * t.radius + 2;
                });
            EXPECT_NE(on, comb.distractors.end())
                << "detection at " << d.x << "," << d.y << " (seed " << seed << ")";
        }
    }
}
