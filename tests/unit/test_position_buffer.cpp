// The position buffer's velocity: exact on a steady walk, not fooled by one jittery position.
#include "whycomb/position_buffer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <utility>

using namespace whycomb;

TEST(PositionBuffer, ASteadyWalkGivesItsVelocityAlsoAfterTheBufferWraps) {
    PositionBuffer b;
    for (int k = 0; k < 3 * PositionBuffer::kSize + 1; ++k) {
        b.push(100 + 0.7 * k, 50 - 0.2 * k);
        double vx, vy;
        b.velocity(vx, vy);
        if (k == 0) {
            EXPECT_EQ(vx, 0);  // one position says nothing about motion
            continue;
        }
        EXPECT_NEAR(vx, 0.7, 1e-9) << k;
        EXPECT_NEAR(vy, -0.2, 1e-9) << k;
    }
    EXPECT_EQ(b.size(), PositionBuffer::kSize);
    b.clear();
    double vx, vy;
    b.velocity(vx, vy);
    EXPECT_EQ(b.size(), 0);
    EXPECT_EQ(std::hypot(vx, vy), 0);
}

// The edge kernel's positions of a resting queen in occluded seed 17 (frames 562-569) while a
// worker covered her marker: the truth moved 0.05 px a frame, the kernel's peak wandered by up
// to 3 px, most in the last frame. The first-to-last mean made her a walker (0.35 px a frame,
// over the 0.03 radii = 0.32 px resting limit of the tracker); the fit does not.
TEST(PositionBuffer, OneJitteryNewestPositionDoesNotMakeARestingMarkerWalk) {
    const double xs[] = {675.724, 674.563, 674.602, 674.047, 673.863, 673.791, 675.065, 675.356};
    const double ys[] = {902.637, 902.433, 902.450, 902.678, 902.647, 902.904, 901.894, 905.024};
    PositionBuffer b;
    for (int k = 0; k < 8; ++k) b.push(xs[k], ys[k]);
    double vx, vy;
    b.velocity(vx, vy);
    const double mean_speed = std::hypot(xs[7] - xs[0], ys[7] - ys[0]) / 7;
    EXPECT_GT(mean_speed, 0.32);
    EXPECT_LT(std::hypot(vx, vy), 0.2);
}

// The same trail, and a worker-covered resting queen's in occluded seed 4 (frames 180-187),
// whose fitted slope (0.5 px a frame) came from one 3.7-px jump: within two standard errors of
// rest. A walk that detections follow to a few hundredths of a pixel is far outside them.
TEST(PositionBuffer, TheVelocityErrorTellsAJitteryTrailFromAWalk) {
    const double xs17[] = {675.724, 674.563, 674.602, 674.047, 673.863, 673.791, 675.065, 675.356};
    const double ys17[] = {902.637, 902.433, 902.450, 902.678, 902.647, 902.904, 901.894, 905.024};
    const double xs4[] = {398.381, 398.469, 398.555, 398.340, 398.938, 398.943, 398.166, 397.993};
    const double ys4[] = {403.809, 403.150, 402.458, 401.498, 405.203, 404.883, 406.249, 406.016};
    const double rest = 0.32;  // the tracker's resting limit for these 10.5-px markers
    for (const auto& [xs, ys] : {std::pair{xs17, ys17}, std::pair{xs4, ys4}}) {
        PositionBuffer b;
        for (int k = 0; k < 8; ++k) b.push(xs[k], ys[k]);
        double vx, vy;
        b.velocity(vx, vy);
        EXPECT_LE(std::hypot(vx, vy) - 2 * b.velocity_error(), rest);
    }
    PositionBuffer walk;
    const double jitter[] = {0.03, -0.02, 0.04, 0.0, -0.03, 0.02, -0.04, 0.01};
    for (int k = 0; k < 8; ++k) walk.push(500 + 0.4 * k + jitter[k], 300 - 0.3 * k - jitter[7 - k]);
    double vx, vy;
    walk.velocity(vx, vy);
    EXPECT_NEAR(std::hypot(vx, vy), 0.5, 0.02);
    EXPECT_LT(walk.velocity_error(), 0.02);
    EXPECT_GT(std::hypot(vx, vy) - 2 * walk.velocity_error(), rest);
}

// A resting queen's place: the mean of the positions, also once the buffer has wrapped (the
// oldest ones are dropped), and nothing when it is empty.
TEST(PositionBuffer, TheMeanIsThatOfTheLastPositions) {
    PositionBuffer b;
    double x, y;
    b.mean(x, y);
    EXPECT_EQ(x, 0);
    EXPECT_EQ(y, 0);
    for (int k = 0; k < PositionBuffer::kSize + 3; ++k) b.push(k, 2.0 * k);
    // Held: k = 3 .. kSize + 2, whose mean is (kSize + 5) / 2.
    b.mean(x, y);
    EXPECT_NEAR(x, 0.5 * (PositionBuffer::kSize + 5), 1e-12);
    EXPECT_NEAR(y, PositionBuffer::kSize + 5, 1e-12);
}
