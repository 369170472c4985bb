// Faint edges followed over frames (edge_chains.h): the one that walks steadily is the marker.
#include "whycomb/edge_chains.h"

#include "render_helpers.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace whycomb;
using namespace whycomb::test;

namespace {

constexpr double kRadius = 11, kY = 100;

// A marker of kRadius at (x, y), face on, as the scenes below draw it.
void draw_marker_at(Canvas& c, double x, double y) {
    MarkerPose pose;
    pose.radius = kRadius;
    pose.x = x;
    pose.y = y;
    draw_marker(c, pose, MarkerLook{}, 3);
}

// A 22-px marker on a blurred comb texture, its middle band hidden under a worker lying along
// it, 22 px wide: only slivers of its rim show above and below the bee (edge score 0.32, under
// what takes a lost marker back). Two look-alikes rest 55 px off her path, mostly hidden under
// bees of their own: 0.24 with the bees 6 px off their centres, 0.50 with them 16 px off.
struct HiddenWalk {
    std::mt19937 rng{7};
    Canvas comb = textured(360, 200, rng, 2.0);
    double look_alike_shown = 6;

    Image8 frame(double queen_x, bool covered) {
        Canvas c = comb;
        draw_marker_at(c, queen_x, kY);
        for (double ly : {kY - 55, kY + 55}) {
            draw_marker_at(c, 190, ly);
            draw_bee(c, 190 + look_alike_shown, ly, 60, 24, 0);
        }
        if (covered) draw_bee(c, queen_x + 4, kY, 70, 22, 0);
        add_noise(c, 3, rng);
        return to_image8(c);
    }
};

// Follows the chains into frame f and starts new ones on the peaks of the window of nine radii
// around (x, kY), as the tracker does around a lost marker.
void seed(EdgeChains& chains, const EdgeRingTracker& edge, const Image8& img, int f, double x) {
    EdgeRingTracker::Peaks peaks;
    peaks.apart = kRadius;
    edge.match(img.view(), x, kY, 9 * kRadius, &peaks);
    chains.seed(peaks, f, kRadius);
}

}  // namespace

// She walks on at 2 px a frame under the worker: the chain on her rim is steady within a few
// frames and stays on her; the look-alikes never are.
TEST(EdgeChains, TheEdgeThatWalksOnSteadilyIsTheHiddenMarker) {
    HiddenWalk scene;
    EdgeRingTracker edge;
    double x = 120;
    const Image8 clear = scene.frame(x, false);
    edge.init(Ellipse{x, kY, kRadius, kRadius, 0}, clear.view());
    ASSERT_TRUE(edge.initialised());
    EdgeChains chains;
    int steady_from = -1;
    for (int f = 1; f <= 20; ++f) {
        x += 2;
        const Image8 img = scene.frame(x, true);
        if (f == 1) {
            EXPECT_LT(edge.match(img.view(), x, kY, 2).score, 0.4) << "her edge must be faint";
            EXPECT_GT(edge.match(img.view(), 190, kY - 55, 2).score, 0.15) << "the look-alikes must be followed";
        }
        chains.follow(edge, img.view(), f, kRadius);
        seed(chains, edge, img, f, 120);
        const int i = chains.steady(f, kRadius);
        if (i < 0) continue;
        if (steady_from < 0) steady_from = f;
        EXPECT_LT(std::hypot(chains.last(i).x - x, chains.last(i).y - kY), 2.0) << "frame " << f;
        double vx = 0, vy = 0;
        chains.velocity(i, vx, vy);
        EXPECT_NEAR(vx, 2.0, 0.6) << "frame " << f;
    }
    EXPECT_GE(steady_from, 6) << "steady only after kSteadyHits frames in which it was followed";
    EXPECT_LE(steady_from, 10);
}

// Resting under the worker she shows the same slivers, but nothing walks: no chain is steady.
TEST(EdgeChains, NothingIsSteadyWhereNothingWalks) {
    HiddenWalk scene;
    EdgeRingTracker edge;
    const double x = 120;
    edge.init(Ellipse{x, kY, kRadius, kRadius, 0}, scene.frame(x, false).view());
    EdgeChains chains;
    for (int f = 1; f <= 30; ++f) {
        const Image8 img = scene.frame(x, true);
        chains.follow(edge, img.view(), f, kRadius);
        seed(chains, edge, img, f, x);
        EXPECT_LT(chains.steady(f, kRadius), 0) << "frame " << f;
    }
    EXPECT_FALSE(chains.empty()) << "the edges are followed all the same";
    chains.clear();
    EXPECT_TRUE(chains.empty());
}

// A faint edge is trusted only as the clearest around: with the look-alikes showing more edge
// than she does, her walk alone does not make her chain steady.
TEST(EdgeChains, AClearerEdgeAroundHoldsOffAFaintWalker) {
    HiddenWalk scene;
    scene.look_alike_shown = 16;
    EdgeRingTracker edge;
    double x = 120;
    edge.init(Ellipse{x, kY, kRadius, kRadius, 0}, scene.frame(x, false).view());
    EdgeChains chains;
    for (int f = 1; f <= 20; ++f) {
        x += 2;
        const Image8 img = scene.frame(x, true);
        if (f == 1) {
            EXPECT_GT(edge.match(img.view(), 190, kY - 55, 2).score, edge.match(img.view(), x, kY, 2).score);
        }
        chains.follow(edge, img.view(), f, kRadius);
        seed(chains, edge, img, f, 120);
        EXPECT_LT(chains.steady(f, kRadius), 0) << "frame " << f;
    }
}

// An edge that walks into a still one: its chain reaches the same edge as the still one's, and
// the two are one chain from then on (the younger goes), not two that take two of the places
// new edges need.
TEST(EdgeChains, TwoChainsThatReachTheSameEdgeAreOne) {
    std::mt19937 rng{11};
    const Canvas comb = textured(360, 200, rng, 2.0);
    const double still_x = 150;
    auto frame = [&](double walker_x) {
        Canvas c = comb;
        draw_marker_at(c, still_x, kY);
        if (walker_x - still_x >= 4) draw_marker_at(c, walker_x, kY);  // closer, it has gone under the still one
        add_noise(c, 3, rng);
        return to_image8(c);
    };
    EdgeRingTracker edge;
    edge.init(Ellipse{still_x, kY, kRadius, kRadius, 0}, frame(still_x).view());
    ASSERT_TRUE(edge.initialised());
    EdgeChains chains;
    int on_still = 0;
    for (int f = 1; f <= 10; ++f) {
        const Image8 img = frame(still_x + 17 - 3.5 * (f - 1));
        chains.follow(edge, img.view(), f, kRadius);
        seed(chains, edge, img, f, still_x);
        on_still = 0;
        for (int i = 0; i < chains.size(); ++i) {
            if (std::hypot(chains.last(i).x - still_x, chains.last(i).y - kY) < 2.0) ++on_still;
        }
        if (f == 1) {
            ASSERT_EQ(chains.size(), 4) << "the still edge, the walker and two comb edges";
            bool walker_followed = false;
            for (int i = 0; i < chains.size(); ++i) {
                walker_followed = walker_followed || std::hypot(chains.last(i).x - still_x - 17, chains.last(i).y - kY) < 2.0;
            }
            ASSERT_TRUE(walker_followed) << "both edges must be followed for this test to mean anything";
        }
        EXPECT_LE(on_still, 1) << "frame " << f;
    }
    EXPECT_EQ(on_still, 1);
}
