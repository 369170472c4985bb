// The detector issue's acceptance criteria on rendered reference-geometry markers on comb.
#include "acceptance_scene.h"

using namespace whycomb;

#include <gtest/gtest.h>

using whycomb::test::run_acceptance;

TEST(Acceptance, MarkersOf14To60pxOnCombAreFoundAccuratelyWithTheirIds) {
    for (int bits : {2, 4}) {
        const auto r = run_acceptance(150, bits, 480, 360, 14, 60, 31 + bits);
        EXPECT_GE(r.found, 0.98 * r.images) << bits << " bits";
        EXPECT_GE(r.ids_right, 0.99 * r.found) << bits << " bits";
        EXPECT_LE(r.median_error(), 0.15) << bits << " bits";
        EXPECT_LE(r.false_detections, r.images / 20) << bits << " bits: at most one false detection per 20 images";
    }
}

TEST(Acceptance, MarkerFreeCombImagesGiveFewFalseDetections) {
    // 40 marker-free 640x480 views of the synthetic comb (curled larvae, capped and pollen
    // cells, debris, bee parts), blur 0.9 px, noise 4. The 2-bit code ("half of the annulus
    // white") is the weakest verification: a fully curled larva slightly off the centre of its
    // cell can pass, about one image in ten; 4 bits leave at most one in 20 (docs/method.md).
    std::mt19937 rng(41);
    for (int bits : {2, 4}) {
        DetectorParams p;
        p.bits = bits;
        p.max_markers = 8;
        CircleDetector det(p);
        int false_detections = 0;
        for (int k = 0; k < 40; ++k) {
            synth::CombParams cp;
            cp.seed = 4100 + static_cast<std::uint32_t>(k);
            synth::Comb comb = synth::render_comb(640, 480, cp);
            gaussian_blur(comb.canvas, 0.9);
            add_noise(comb.canvas, 4, rng);
            const Image8 img = to_image8(comb.canvas);
            false_detections += static_cast<int>(det.detect(img.view()).size());
        }
        EXPECT_LE(false_detections, bits == 2 ? 4 : 2) << bits << " bits, 40 images";
    }
}
