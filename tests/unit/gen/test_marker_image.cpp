// marker_image(): the raster sticker decodes as the ID it was made for, upright and turned.
#include "marker_check.h"

#include "whycomb/circle_detector.h"
#include "whycomb/marker_generator.h"
#include "whycomb/marker_renderer.h"
#include "whycomb/necklace.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

using namespace whycomb;

namespace {

constexpr int kSizePx = 160;  // black diameter at which 8-bit codes read reliably

// Runs `f` and returns the std::invalid_argument message it threw ("" when it did not throw).
template <class F>
std::string error_of(F f) {
    try {
        f();
    } catch (const std::invalid_argument& e) {
        return e.what();
    }
    return "";
}

}  // namespace

TEST(MarkerImage, IsTheWholeTileWithTheBlackDiscAtTheAskedDiameter) {
    const Image8 img = marker_image(MarkerFamily::WhyCode, 5, 3, kSizePx);
    ASSERT_EQ(img.width, 206);  // round(160 * 1800 / 1400)
    ASSERT_EQ(img.height, 206);
    const double c = 0.5 * (img.width - 1);
    const auto at = [&](double dx, double dy) {
        return img.at(static_cast<int>(std::lround(c + dx)), static_cast<int>(std::lround(c + dy)));
    };
    EXPECT_EQ(at(0, 0), 255);       // white core
    EXPECT_EQ(at(0.8 * 80, 0), 0);  // black ring
    EXPECT_EQ(at(-0.8 * 80, 0), 0);
    EXPECT_EQ(at(0, 1.2 * 80), 255);  // paper margin
    EXPECT_EQ(img.at(0, 0), 255);     // tile corner
    // The diameter: count dark pixels along WhyCon's middle row, black from 0.41 R to R on both
    // sides (anti-aliased edges count by coverage).
    const Image8 whycon = marker_image(MarkerFamily::WhyCon, 0, 0, kSizePx);
    double dark_whycon = 0;
    for (int x = 0; x < whycon.width; ++x) dark_whycon += 1.0 - whycon.at(x, whycon.height / 2) / 255.0;
    EXPECT_NEAR(dark_whycon, kSizePx * (1 - geometry::kWhyConInnerRadius), 0.6);
}

TEST(MarkerImage, EveryIdOfEveryBitCountDecodesUprightAndEvery15Degrees) {
    std::vector<std::string> failures;
    double worst_angle = 0;
    int cases = 0;
    for (int bits = geometry::kMinBits; bits <= geometry::kMaxBits; ++bits) {
        DetectorParams p;
        p.bits = bits;
        CircleDetector detector(p);
        const Necklace necklace(bits);
        for (int id = 1; id <= necklace.count(); ++id) {
            const Image8 img = marker_image(MarkerFamily::WhyCode, bits, id, kSizePx);
            test::Expected e;
            e.id = id;
            e.x = e.y = 0.5 * (img.width - 1);
            e.radius = 0.5 * kSizePx;
            const std::string what = std::to_string(bits) + "-bit id " + std::to_string(id);
            std::string f = test::check_marker(detector, img.view(), e, what + " upright", &worst_angle);
            if (!f.empty()) failures.push_back(f);
            ++cases;
            // Turned copies, drawn by the same renderer marker_image uses.
            for (int deg = 15; deg < 360; deg += 15) {
                Canvas canvas(img.width, img.height, 255.f);
                MarkerPose pose;
                pose.x = pose.y = e.x;
                pose.radius = e.radius;
                pose.angle = deg * M_PI / 180;
                MarkerLook look;
                look.bits = bits;
                look.word = necklace.word(id);
                look.black = 0;
                look.white = 255;
                look.paper_margin = false;  // the canvas is paper already
                draw_marker(canvas, pose, look, 2);
                const Image8 turned = to_image8(canvas);
                e.angle = pose.angle;
                f = test::check_marker(detector, turned.view(), e,
                                       what + " at " + std::to_string(deg) + " deg", &worst_angle);
                if (!f.empty()) failures.push_back(f);
                ++cases;
            }
        }
    }
    EXPECT_EQ(cases, 69 * 24);
    EXPECT_TRUE(failures.empty()) << failures.size() << " of " << cases << " cases failed:\n"
                                  << test::join(failures);
    RecordProperty("worst_angle_error_rad", std::to_string(worst_angle));
    std::printf("[ info     ] worst angle error %.4f rad over %d renders\n", worst_angle, cases);
}

TEST(MarkerImage, LegacyWhyConIsDetectedAsWhyCon) {
    const Image8 img = marker_image(MarkerFamily::WhyCon, 0, 0, kSizePx);
    DetectorParams p;
    p.family = MarkerFamily::WhyCon;
    CircleDetector detector(p);
    test::Expected e;
    e.x = e.y = 0.5 * (img.width - 1);
    e.radius = 0.5 * kSizePx;
    EXPECT_EQ(test::check_marker(detector, img.view(), e, "WhyCon"), "");
}

TEST(MarkerImage, RejectsBadArgumentsSayingWhatIsAllowed) {
    EXPECT_EQ(error_of([] { marker_image(MarkerFamily::WhyCode, 3, 4, 100); }),
              "id 4 is out of range: 3 bits give IDs 1..2");
    EXPECT_EQ(error_of([] { marker_image(MarkerFamily::WhyCode, 2, 2, 100); }),
              "id 2 is out of range: 2 bits give only ID 1");
    EXPECT_EQ(error_of([] { marker_image(MarkerFamily::WhyCode, 5, 0, 100); }),
              "id 0 is out of range: 5 bits give IDs 1..6");
    EXPECT_EQ(error_of([] { marker_image(MarkerFamily::WhyCode, 9, 1, 100); }), "bits must be 2..8, got 9");
    EXPECT_EQ(error_of([] { marker_image(MarkerFamily::WhyCode, 1, 1, 100); }), "bits must be 2..8, got 1");
    EXPECT_EQ(error_of([] { marker_image(MarkerFamily::WhyCode, 5, 1, 0); }),
              "size must be 1..20000 px, got 0");
    EXPECT_EQ(error_of([] { marker_image(MarkerFamily::WhyCode, 6, 6, 100, 2); }),
              "id 6 is out of range: 6 bits at minimum Hamming distance 2 give IDs 1..5");
    EXPECT_EQ(error_of([] { marker_image(MarkerFamily::WhyCon, 99, 99, 100); }), "");  // WhyCon has no ID
}
