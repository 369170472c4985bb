// The acquisition tests of the tracker (appearance.h) and the queen-body patch (body_tracker.h)
// on rendered markers and textures.
#include "render_helpers.h"

#include "whycomb/appearance.h"
#include "whycomb/body_tracker.h"
#include "whycomb/circle_detector.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace whycomb;

namespace {

// One 22-px 2-bit marker at (60.3, 59.6) on a flat background of grey `ground`.
Image8 marker_on(double ground, double blur, std::mt19937& rng, MarkerPose* pose_out = nullptr) {
    Canvas c(120, 120, static_cast<float>(ground));
    MarkerPose pose;
    pose.x = 60.3;
    pose.y = 59.6;
    pose.radius = 11;
    pose.angle = 0.7;
    MarkerLook look;
    draw_marker(c, pose, look, 5);
    gaussian_blur(c, blur);
    add_noise(c, 2, rng);
    if (pose_out) *pose_out = pose;
    return to_image8(c);
}

Detection detect_one(const Image8& img) {
    CircleDetector det;
    const std::vector<Detection> d = det.detect(img.view());
    EXPECT_EQ(d.size(), 1u);
    return d.empty() ? Detection{} : d[0];
}

}  // namespace

TEST(Appearance, APrintReadsAsItsCodeAndNotAsTheCodeTurnedHalfWay) {
    std::mt19937 rng(5);
    const Image8 img = marker_on(150, 0.9, rng);
    const Detection d = detect_one(img);
    ASSERT_EQ(d.id, 1);
    EXPECT_GT(d.appearance, 0.9);
    EXPECT_GT(d.teeth_appearance, 0.9);
    Ellipse at = d.outer;
    at.x = d.x;
    at.y = d.y;
    // Turned by pi a 2-bit code swaps its black and white halves: the teeth anti-correlate.
    const Appearance turned = appearance_match(img.view(), at, d.angle + M_PI, MarkerFamily::WhyCode, 2,
                                               Necklace(2).word(1));
    EXPECT_LT(turned.teeth, 0.0);
    EXPECT_LT(turned.print, d.appearance - 0.1);
}

TEST(Appearance, RimStepSeesTheStickerOnADarkThoraxButNotOnWhitePaper) {
    std::mt19937 rng(6);
    const Detection on_thorax = detect_one(marker_on(150, 0.9, rng));
    const Detection on_sheet = detect_one(marker_on(225, 0.9, rng));  // paper as white as the sticker
    EXPECT_GT(on_thorax.rim_step, 0.25);  // (225 - 150) / (225 - 25) = 0.375 before blur
    EXPECT_LT(std::abs(on_sheet.rim_step), 0.1);
    // Both are the print, whatever is around it.
    EXPECT_GT(on_sheet.appearance, 0.9);
}

TEST(Appearance, OutsideTheImageIsNotANumber) {
    std::mt19937 rng(7);
    const Image8 img = marker_on(150, 0.9, rng);
    Ellipse e;
    e.x = 5;
    e.y = 60;
    e.a = e.b = 11;
    EXPECT_TRUE(std::isnan(appearance_match(img.view(), e, 0, MarkerFamily::WhyCode, 2, 1).print));
}

namespace {

Canvas texture(int w, int h, std::mt19937& rng) { return test::textured(w, h, rng, 2.0); }

// The canvas moved by (dx, dy) px, bilinear.
Canvas shifted(const Canvas& c, double dx, double dy) {
    Canvas out(c.width, c.height, 120);
    for (int y = 0; y < c.height; ++y)
        for (int x = 0; x < c.width; ++x) {
            const double sx = x - dx, sy = y - dy;
            const int x0 = static_cast<int>(std::floor(sx)), y0 = static_cast<int>(std::floor(sy));
            if (x0 < 0 || y0 < 0 || x0 + 1 >= c.width || y0 + 1 >= c.height) continue;
            const double fx = sx - x0, fy = sy - y0;
            out.at(x, y) = static_cast<float>((c.at(x0, y0) * (1 - fx) + c.at(x0 + 1, y0) * fx) * (1 - fy) +
                                              (c.at(x0, y0 + 1) * (1 - fx) + c.at(x0 + 1, y0 + 1) * fx) * fy);
        }
    return out;
}

}  // namespace

TEST(BodyTracker, FollowsAMovedPatchToASubPixelAndCollapsesOnNewContent) {
    std::mt19937 rng(8);
    const Canvas a = texture(200, 200, rng);
    const Image8 first = to_image8(a);
    const Image8 moved = to_image8(shifted(a, 3.4, -2.3));
    const Image8 other = to_image8(texture(200, 200, rng));
    BodyTracker body;
    body.capture(first.view(), 100.0, 100.0, 40, 2);
    ASSERT_TRUE(body.captured());
    const ConvMatch m = body.match(moved.view(), 100.0, 100.0, 6);
    ASSERT_TRUE(m.valid);
    EXPECT_GT(m.score, 0.9);
    EXPECT_NEAR(m.x, 103.4, 0.3);
    EXPECT_NEAR(m.y, 97.7, 0.3);
    // A cut: the same place shows something else.
    const ConvMatch cut = body.match(other.view(), 100.0, 100.0, 6);
    ASSERT_TRUE(cut.valid);
    EXPECT_LT(cut.score, 0.5);
    // A patch that would leave the image is not taken.
    body.capture(first.view(), 20.0, 100.0, 40, 2);
    EXPECT_FALSE(body.captured());
}
