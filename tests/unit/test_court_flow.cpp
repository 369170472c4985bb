// The court's step under a hidden marker: the rigid motion of the ring of blocks around it.
#include "whycomb/court_flow.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <functional>
#include <vector>

using namespace whycomb;

namespace {

// A band-limited texture, so that a sub-pixel shift of it is exact: a sum of plane waves.
double texture(double x, double y) {
    return 128 + 38 * std::sin(0.31 * x + 0.17 * y) + 30 * std::sin(-0.23 * x + 0.41 * y + 1.0) +
           24 * std::sin(0.53 * x - 0.29 * y + 2.0) + 16 * std::sin(0.11 * x + 0.67 * y + 0.5);
}

constexpr int kSize = 320;
constexpr double kCx = 160.3, kCy = 158.7, kRadius = 11;

// The frame with the ring between `inner` and `outer` px of the marker drawn as `moved` maps
// each point back to where its content was; the rest stays where it was.
std::vector<std::uint8_t> frame(double inner, double outer, const std::function<void(double&, double&)>& moved) {
    std::vector<std::uint8_t> px(static_cast<std::size_t>(kSize) * kSize);
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x) {
            double sx = x, sy = y;
            const double d = std::hypot(x - kCx, y - kCy);
            if (d >= inner && d <= outer) moved(sx, sy);
            px[static_cast<std::size_t>(y) * kSize + x] = static_cast<std::uint8_t>(std::lround(texture(sx, sy)));
        }
    return px;
}

ImageView view(const std::vector<std::uint8_t>& px) { return ImageView(px.data(), kSize, kSize, kSize); }

}  // namespace

// Her body and court walk 1.3 px right and 0.8 px up while the pile on the marker (the inner
// disc) and the comb beyond (outside the ring) stay: the step is hers, to a tenth of a pixel.
TEST(CourtFlow, TheRingAroundAHiddenMarkerGivesHerStep) {
    const auto still = frame(0, 0, [](double&, double&) {});
    const auto walked = frame(30, 90, [](double& x, double& y) {
        x -= 1.3;
        y += 0.8;
    });
    CourtFlow flow;
    flow.capture(view(still), kCx, kCy, kRadius);
    ASSERT_TRUE(flow.captured());
    const CourtStep step = flow.measure(view(walked));
    ASSERT_TRUE(step.valid);
    EXPECT_NEAR(step.dx, 1.3, 0.1);
    EXPECT_NEAR(step.dy, -0.8, 0.1);
    EXPECT_NEAR(step.turn, 0, 0.003);
    EXPECT_GE(step.support, 30);
}

// A resting queen turning in place swings her court about the marker: a turn, and no step.
TEST(CourtFlow, AQueenTurningInPlaceTurnsButDoesNotStep) {
    const double turn = 0.02;
    const auto still = frame(0, 0, [](double&, double&) {});
    const auto turned = frame(30, 90, [&](double& x, double& y) {
        const double dx = x - kCx, dy = y - kCy, c = std::cos(-turn), s = std::sin(-turn);
        x = kCx + c * dx - s * dy;
        y = kCy + s * dx + c * dy;
    });
    CourtFlow flow;
    flow.capture(view(still), kCx, kCy, kRadius);
    const CourtStep step = flow.measure(view(turned));
    ASSERT_TRUE(step.valid);
    EXPECT_NEAR(step.turn, turn, 0.002);
    EXPECT_LT(std::hypot(step.dx, step.dy), 0.15);
}

// Nothing moved: the still comb votes for no step, and no step is made up.
TEST(CourtFlow, AStillSceneHasNoStep) {
    const auto still = frame(0, 0, [](double&, double&) {});
    CourtFlow flow;
    flow.capture(view(still), kCx, kCy, kRadius);
    EXPECT_FALSE(flow.measure(view(still)).valid);
    flow.clear();
    EXPECT_FALSE(flow.measure(view(still)).valid);
}

// A flat frame has no texture to follow: nothing is captured, nothing measured; nor off the image.
TEST(CourtFlow, FlatOrOffTheImageCapturesNothing) {
    const std::vector<std::uint8_t> flat(static_cast<std::size_t>(kSize) * kSize, 90);
    CourtFlow flow;
    flow.capture(view(flat), kCx, kCy, kRadius);
    EXPECT_FALSE(flow.captured());
    EXPECT_FALSE(flow.measure(view(flat)).valid);
    const auto still = frame(0, 0, [](double&, double&) {});
    flow.capture(view(still), -500, -500, kRadius);
    EXPECT_FALSE(flow.captured());
}

// A 16-bit camera (the same scene at 257 times the grey levels, as a 12-bit sensor scaled up
// gives) gives the same step: the correlation ignores scale, and a flat block is flat at any
// bit depth.
TEST(CourtFlow, A16BitFrameGivesTheSameStep) {
    const auto still = frame(0, 0, [](double&, double&) {});
    const auto walked = frame(30, 90, [](double& x, double& y) {
        x -= 1.3;
        y += 0.8;
    });
    const auto wide = [](const std::vector<std::uint8_t>& px) {
        std::vector<std::uint16_t> out(px.size());
        for (std::size_t i = 0; i < px.size(); ++i) out[i] = static_cast<std::uint16_t>(257 * px[i]);
        return out;
    };
    const auto still16 = wide(still), walked16 = wide(walked);
    CourtFlow flow8, flow16;
    flow8.capture(view(still), kCx, kCy, kRadius);
    flow16.capture(ImageView(still16.data(), kSize, kSize, 2 * kSize), kCx, kCy, kRadius);
    const CourtStep s8 = flow8.measure(view(walked));
    const CourtStep s16 = flow16.measure(ImageView(walked16.data(), kSize, kSize, 2 * kSize));
    ASSERT_TRUE(s8.valid);
    ASSERT_TRUE(s16.valid);
    EXPECT_NEAR(s16.dx, s8.dx, 0.01);
    EXPECT_NEAR(s16.dy, s8.dy, 0.01);
    EXPECT_NEAR(s16.dx, 1.3, 0.1);
    EXPECT_NEAR(s16.dy, -0.8, 0.1);
    EXPECT_EQ(s16.support, s8.support);
}
