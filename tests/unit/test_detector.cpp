#include "whycomb/circle_detector.h"
#include "whycomb/marker_renderer.h"
#include "whycomb/necklace.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace whycomb;

TEST(Detector, FindsARenderedMarker) {
    Canvas c(200, 160, 128);
    MarkerPose pose;
    pose.x = 97.3;
    pose.y = 80.6;
    pose.radius = 20;
    pose.angle = 0.7;
    MarkerLook look;
    look.word = Necklace(2).word(1);
    draw_marker(c, pose, look);
    Image8 img = to_image8(c);
    CircleDetector det;
    auto d = det.detect(img.view());
    ASSERT_EQ(d.size(), 1u);
    EXPECT_NEAR(d[0].x, pose.x, 0.1);
    EXPECT_NEAR(d[0].y, pose.y, 0.1);
    EXPECT_NEAR(d[0].radius(), 20, 0.5);
    EXPECT_EQ(d[0].id, 1);
    EXPECT_NEAR(std::remainder(d[0].angle - pose.angle, 2 * M_PI), 0, 0.05);
}
