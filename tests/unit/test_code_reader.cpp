// The code reader on rendered markers whose teeth are partly under a cover (a worker's body),
// read where the rim shows (CodeReader::read with visible_rays).
#include "render_helpers.h"

#include "whycomb/appearance.h"
#include "whycomb/code_reader.h"
#include "whycomb/necklace.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

using namespace whycomb;
using whycomb::test::angle_error;

namespace {

constexpr double kBlack = 25, kWhite = 225;

struct CoveredMarker {
    Image8 image;
    MarkerPose pose;
    std::uint32_t visible_rays = 0;  // directions whose rim the cover leaves in view
};

// A marker of `bits` bits and ID `id` at `angle`, and a cover as dark as its ring over every
// point whose direction from the centre lies within `half_width` of `cover_dir` (radians).
CoveredMarker covered(int bits, int id, double angle, double cover_dir, double half_width) {
    CoveredMarker m;
    const double radius = 12 + 4 * bits;  // half-cells of 2-8 bits keep a few px of arc
    Canvas c(static_cast<int>(4 * radius), static_cast<int>(4 * radius), 128);
    m.pose.x = c.width / 2.0 + 0.3;
    m.pose.y = c.height / 2.0 - 0.2;
    m.pose.radius = radius;
    m.pose.angle = angle;
    MarkerLook look;
    look.bits = bits;
    look.word = Necklace(bits).word(id);
    look.black = kBlack;
    look.white = kWhite;
    draw_marker(c, m.pose, look, 3);
    const auto hidden = [&](double dir) { return std::abs(std::remainder(dir - cover_dir, 2 * M_PI)) <= half_width; };
    for (int y = 0; y < c.height; ++y)
        for (int x = 0; x < c.width; ++x) {
            const double dx = x - m.pose.x, dy = y - m.pose.y;
            if (std::hypot(dx, dy) > 0.3 * radius && hidden(std::atan2(dy, dx))) c.at(x, y) = static_cast<float>(kBlack);
        }
    gaussian_blur(c, 0.8);
    m.image = to_image8(c);
    for (int k = 0; k < 32; ++k)
        if (!hidden(2 * M_PI * k / 32)) m.visible_rays |= 1u << visible_ray(2 * M_PI * k / 32);
    return m;
}

Ellipse outline(const MarkerPose& pose) {
    Ellipse e;
    e.x = pose.x;
    e.y = pose.y;
    e.a = e.b = pose.radius;
    return e;
}

}  // namespace

// A worker over part of the marker hides teeth that the whole code's reading needs. Read where
// the rim shows, a 2-bit code (one ID: the reading gives the angle) comes out with up to half of
// it hidden, clearly ahead of any other rotation (confidence >= 0.3, the detector's
// covered_min_visible_code_confidence) and with the seen half-cells at their printed levels.
// With more bits a part of the code is often also a part of another ID's, and the reading must
// then say so: whatever reads with that confidence is the right ID at the right angle.
TEST(CodeReader, ACodePartlyUnderACoverIsReadWhereItShows) {
    for (int bits = 2; bits <= 6; ++bits)
        for (const double hidden : {0.25, 0.4, 0.5}) {
            SCOPED_TRACE(std::to_string(bits) + " bits, " + std::to_string(hidden) + " hidden");
            const CodeReader reader(bits);
            const int count = reader.necklace().count();
            int whole_fails = 0, reads = 0, correct = 0;
            for (int id = 1; id <= count; ++id)
                for (int side = 0; side < 12; ++side) {
                    const double angle = 0.37 + 0.9 * id + 0.2 * side;
                    SCOPED_TRACE("ID " + std::to_string(id) + ", cover at " + std::to_string(30 * side) + " degrees");
                    const CoveredMarker m = covered(bits, id, angle, side * M_PI / 6, hidden * M_PI);
                    const Ellipse e = outline(m.pose);
                    const CodeReading whole = reader.read(m.image.view(), e, kBlack, kWhite);
                    whole_fails += whole.id != id || whole.confidence < 0.9 || whole.purity < 0.8;
                    const CodeReading seen = reader.read(m.image.view(), e, kBlack, kWhite, m.visible_rays);
                    ++reads;
                    if (seen.id == 0 || seen.confidence < 0.3) continue;
                    EXPECT_EQ(seen.id, id);
                    // A sample of the annulus is 3.75 degrees for 2 bits; blur at the cover's edge.
                    EXPECT_LT(angle_error(seen.angle, angle), 0.2);
                    correct += seen.id == id && angle_error(seen.angle, angle) < 0.2 && seen.purity >= 0.8;
                }
            std::printf("%d bits, %2.0f %% hidden: the whole code fails %3d of %3d, read where it shows %3d\n", bits,
                        100 * hidden, whole_fails, reads, correct);
            // The cover must matter for this test to mean anything.
            if (hidden >= 0.4) {
                EXPECT_GT(whole_fails, reads / 3);
            }
            if (bits == 2) {
                EXPECT_GE(correct, hidden < 0.5 ? reads : reads - 1);
            } else if (bits == 3 && hidden < 0.3) {
                EXPECT_GE(correct, reads / 2);
            }
        }
}

// An annulus without teeth (a look-alike's plain ring and disc) gives no confident reading from
// its visible part, however well its noise correlates with a code, and neither does a marker
// whose visible arc is shorter than a half-cell.
TEST(CodeReader, AVisibleArcWithoutTeethOrTooShortReadsNoCode) {
    const CodeReader reader(2);
    for (int side = 0; side < 8; ++side) {
        SCOPED_TRACE("cover at " + std::to_string(45 * side) + " degrees");
        CoveredMarker m = covered(2, 1, 0.5, side * M_PI / 4, M_PI / 2);
        // The same disc, its code annulus painted white: a ring around a plain bright centre.
        Canvas plain(m.image.width, m.image.height, 128);
        MarkerLook look;
        look.family = MarkerFamily::WhyCon;
        look.black = kBlack;
        look.white = kWhite;
        draw_marker(plain, m.pose, look, 3);
        gaussian_blur(plain, 0.8);
        const Image8 ring = to_image8(plain);
        const CodeReading r = reader.read(ring.view(), outline(m.pose), kBlack, kWhite, m.visible_rays);
        EXPECT_LT(r.confidence, 0.1);

        const CoveredMarker sliver = covered(2, 1, 0.5, side * M_PI / 4, 0.95 * M_PI);
        EXPECT_EQ(reader.read(sliver.image.view(), outline(sliver.pose), kBlack, kWhite, sliver.visible_rays).id, 0);
    }
}
