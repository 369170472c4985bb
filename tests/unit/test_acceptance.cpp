// The detector issue's acceptance criteria on rendered reference-geometry markers on comb.
#include "acceptance_scene.h"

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
