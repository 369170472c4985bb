#include "whycomb/circle_detector.h"
#include "whycomb/synth_hive.h"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>

using namespace whycomb;

namespace {

// A frame with the queen alone: no court, no workers.
synth::HiveConfig queen_alone(int width, int height) {
    synth::HiveConfig c = synth::preset_config(synth::HivePreset::Clean);
    c.width = width;
    c.height = height;
    c.scenario.court_min = c.scenario.court_max = 0;
    c.scenario.workers_per_100cm2 = 0;
    return c;
}

// By value: callers pass the detector's result straight in, a temporary.
std::optional<Detection> nearest(const std::vector<Detection>& found, double x, double y) {
    const Detection* best = nullptr;
    for (const Detection& d : found)
        if (!best || std::hypot(d.x - x, d.y - y) < std::hypot(best->x - x, best->y - y)) best = &d;
    if (!best) return std::nullopt;
    return *best;
}

MarkerPose marker_at(double x, double y) {
    MarkerPose m;
    m.x = x;
    m.y = y;
    m.radius = 11;
    m.tilt = 0.2;
    return m;
}

}  // namespace

TEST(SynthHive, TruthIsTheCentreOfTheRenderedMarker) {
    for (int bits : {2, 3}) {
        synth::HiveConfig c = queen_alone(800, 600);
        c.bits = bits;
        c.id = bits - 1;  // 2 bits have one ID; the second of 3 bits tests the code word
        synth::HiveSequence seq(c);
        DetectorParams params;
        params.bits = bits;
        params.max_markers = 64;
        CircleDetector detector(params);
        for (int frame : {0, 7}) {
            synth::FrameTruth t;
            const Image8 img = seq.render(frame, &t);
            ASSERT_TRUE(t.marker_present);
            EXPECT_EQ(t.visible, 1.0);
            const std::optional<Detection> d = nearest(detector.detect(img.view()), t.x, t.y);
            ASSERT_TRUE(d.has_value()) << "frame " << frame;
            EXPECT_NEAR(d->x, t.x, 0.3) << "frame " << frame;
            EXPECT_NEAR(d->y, t.y, 0.3) << "frame " << frame;
            EXPECT_NEAR(d->radius(), t.radius, 1.0);
            EXPECT_EQ(d->id, c.id);
        }
    }
}

TEST(SynthHive, VisibleIsZeroUnderABeeAndOneWithout) {
    const MarkerPose m = marker_at(100.3, 90.6);
    synth::OcclusionMask clear(m);
    EXPECT_EQ(synth::visible_fraction(m, clear, 200, 200), 1.0);

    synth::Bee bee;  // thorax 3.7 mm across at 8 px/mm: wider than the 22 px marker
    bee.x = m.x;
    bee.y = m.y;
    bee.heading = 0.4;
    synth::OcclusionMask hidden(m);
    synth::add_occlusion(bee, hidden);
    EXPECT_EQ(synth::visible_fraction(m, hidden, 200, 200), 0.0);

    bee.y = m.y + 25;  // the flank of the bee over part of the disc
    bee.heading = 0;
    synth::OcclusionMask partly(m);
    synth::add_occlusion(bee, partly);
    const double v = synth::visible_fraction(m, partly, 200, 200);
    EXPECT_GT(v, 0.05);
    EXPECT_LT(v, 0.95);
}

TEST(SynthHive, DrawnBeesHideWhatTheirOcclusionSays) {
    const MarkerPose m = marker_at(60, 60);
    synth::Bee bee;
    bee.x = 60;
    bee.y = 80;
    bee.heading = 0.3;
    Canvas canvas(120, 120, 200);
    synth::OcclusionMask drawn(m), computed(m);
    synth::draw_bee(canvas, bee, &drawn);
    synth::add_occlusion(bee, computed);
    for (int y = drawn.y0(); y < drawn.y0() + drawn.height(); ++y)
        for (int x = drawn.x0(); x < drawn.x0() + drawn.width(); ++x) {
            ASSERT_EQ(drawn.at(x, y), computed.at(x, y));
            if (drawn.at(x, y) == 1) {
                EXPECT_LT(canvas.at(x, y), 150);  // a dark bee over bright paper
            }
        }
}

TEST(SynthHive, MarkerPartlyOutsideTheImageIsPartlyVisible) {
    const MarkerPose m = marker_at(0, 0);  // a quarter of the disc lies in the image
    const synth::OcclusionMask clear(m);
    EXPECT_NEAR(synth::visible_fraction(m, clear, 100, 100), 0.25, 0.03);
}

TEST(SynthHive, SameSeedGivesTheSameFramesInAnyOrder) {
    synth::HiveConfig c = synth::preset_config(synth::HivePreset::Occluded);
    c.width = 320;
    c.height = 240;
    c.seed = 5;
    synth::HiveSequence a(c), b(c);
    std::vector<Image8> frames;
    std::vector<synth::FrameTruth> truths;
    for (int i = 0; i < 3; ++i) {
        synth::FrameTruth t;
        frames.push_back(a.render(i, &t));
        truths.push_back(t);
    }
    synth::FrameTruth t;
    EXPECT_EQ(b.render(2, &t).pixels, frames[2].pixels);  // skipping ahead
    EXPECT_EQ(t.x, truths[2].x);
    EXPECT_EQ(t.visible, truths[2].visible);
    EXPECT_EQ(b.render(1, &t).pixels, frames[1].pixels);  // going back
    EXPECT_EQ(t.y, truths[1].y);

    c.seed = 6;
    synth::HiveSequence other(c);
    EXPECT_NE(other.render(0).pixels, frames[0].pixels);
}

TEST(SynthHive, ShorterSequenceIsAPrefixOfALongerOne) {
    synth::HiveConfig c = synth::preset_config(synth::HivePreset::FalsePos);
    c.width = 320;
    c.height = 240;
    synth::HiveSequence whole(c);
    c.frames = 120;
    synth::HiveSequence part(c);
    for (int i = 0; i < part.frames(); ++i) {
        const synth::FrameTruth a = whole.truth(i), b = part.truth(i);
        ASSERT_EQ(a.marker_present, b.marker_present) << "frame " << i;
        ASSERT_EQ(a.x, b.x) << "frame " << i;
        ASSERT_EQ(a.visible, b.visible) << "frame " << i;
    }
}

TEST(SynthHive, TruthWithoutRenderingIsTheRenderedTruth) {
    synth::HiveConfig c = synth::preset_config(synth::HivePreset::Occluded);
    c.width = 480;
    c.height = 360;
    synth::HiveSequence seq(c);
    for (int frame : {0, 40, 41}) {
        synth::FrameTruth rendered;
        seq.render(frame, &rendered);
        const synth::FrameTruth computed = seq.truth(frame);
        EXPECT_EQ(computed.marker_present, rendered.marker_present);
        EXPECT_EQ(computed.x, rendered.x);
        EXPECT_EQ(computed.visible, rendered.visible) << "frame " << frame;
    }
}

TEST(SynthHive, PresetsHaveThePapersFrameCounts) {
    EXPECT_EQ(synth::preset_config(synth::HivePreset::Occluded).frames, 875);
    EXPECT_EQ(synth::preset_config(synth::HivePreset::FalsePos).frames, 635);
    EXPECT_EQ(synth::preset_config(synth::HivePreset::Clean).frames, 500);
    for (const char* name : {"occluded", "falsepos", "clean"}) {
        synth::HivePreset p;
        ASSERT_TRUE(synth::parse_preset(name, p));
        EXPECT_STREQ(synth::to_string(p), name);
        synth::HiveConfig c = synth::preset_config(p);
        c.width = 160;
        c.height = 120;
        synth::HiveSequence seq(c);
        EXPECT_EQ(seq.frames(), c.frames);
        EXPECT_EQ(seq.truth(seq.frames() - 1).frame, seq.frames() - 1);
        EXPECT_THROW(seq.truth(seq.frames()), std::out_of_range);
    }
    synth::HivePreset p;
    EXPECT_FALSE(synth::parse_preset("cluttered", p));
}

TEST(SynthHive, OccludedHidesTheMarkerOftenAndCleanRarely) {
    auto visibility = [](synth::HivePreset preset, int& hidden, int& partly) {
        synth::HiveConfig c = synth::preset_config(preset);
        c.width = 640;
        c.height = 480;
        synth::HiveSequence seq(c);
        double sum = 0;
        hidden = partly = 0;
        for (int i = 0; i < seq.frames(); ++i) {
            const synth::FrameTruth t = seq.truth(i);
            EXPECT_TRUE(t.marker_present);
            EXPECT_GE(t.visible, 0.0);
            EXPECT_LE(t.visible, 1.0);
            sum += t.visible;
            hidden += t.visible == 0;
            partly += t.visible > 0 && t.visible < 0.9;
        }
        return sum / seq.frames();
    };
    int hidden, partly;
    EXPECT_LT(visibility(synth::HivePreset::Occluded, hidden, partly), 0.8);
    EXPECT_GT(hidden, 0);
    EXPECT_GT(partly, 100);
    EXPECT_GT(visibility(synth::HivePreset::Clean, hidden, partly), 0.95);
    EXPECT_LT(hidden, 10);  // of 500 frames: a worker walking over the queen now and then
}

TEST(SynthHive, FalsePosHasFramesWithoutTheMarker) {
    synth::HiveConfig c = synth::preset_config(synth::HivePreset::FalsePos);
    c.width = 640;
    c.height = 480;
    synth::HiveSequence seq(c);
    int absent = 0;
    for (int i = 0; i < seq.frames(); ++i) absent += !seq.truth(i).marker_present;
    EXPECT_GT(absent, 30);
    EXPECT_LT(absent, seq.frames() - 30);
}

TEST(SynthHive, FullyHiddenMarkerIsNotDetected) {
    synth::HiveConfig c = synth::preset_config(synth::HivePreset::Occluded);
    c.width = 640;
    c.height = 480;
    synth::HiveSequence seq(c);
    int frame = 0;
    while (frame < seq.frames() && seq.truth(frame).visible > 0) ++frame;
    ASSERT_LT(frame, seq.frames());
    synth::FrameTruth t;
    const Image8 img = seq.render(frame, &t);
    DetectorParams params;
    params.max_markers = 64;
    CircleDetector detector(params);
    const std::optional<Detection> d = nearest(detector.detect(img.view()), t.x, t.y);
    if (d) {
        EXPECT_GT(std::hypot(d->x - t.x, d->y - t.y), t.radius) << "frame " << frame;
    }
}

TEST(SynthHive, InvalidConfigsAreRejectedWithTheirField) {
    synth::HiveConfig c;
    EXPECT_EQ(synth::validate(c), "");
    c.id = 2;  // 2 bits have one ID
    EXPECT_NE(synth::validate(c).find("id"), std::string::npos);
    EXPECT_THROW(synth::HiveSequence{c}, std::invalid_argument);
    c = synth::HiveConfig{};
    c.width = 10;
    EXPECT_NE(synth::validate(c).find("width"), std::string::npos);
    c = synth::HiveConfig{};
    c.scenario.court_min = 5;
    c.scenario.court_max = 3;
    EXPECT_NE(synth::validate(c).find("court"), std::string::npos);
}

// In a hive the court gives way to a walking queen: no worker stands on her back while she walks,
// so she rarely walks far with the marker hidden. With the court riding on her (the stress case)
// she does, for tens of frames.
TEST(SynthHive, TheCourtGivesWayToAWalkingQueen) {
    auto walked_hidden = [](bool court_rides, double& longest) {
        double total = 0;
        longest = 0;
        for (std::uint32_t seed : {1u, 2u, 3u}) {
            synth::HiveConfig c = synth::preset_config(synth::HivePreset::Occluded);
            c.width = 640;
            c.height = 480;
            c.seed = seed;
            c.scenario.court_rides_walking_queen = court_rides;
            synth::HiveSequence seq(c);
            synth::FrameTruth last = seq.truth(0);
            double run = 0;  // distance walked since the marker was last half visible
            for (int i = 1; i < seq.frames(); ++i) {
                const synth::FrameTruth t = seq.truth(i);
                const double step = std::hypot(t.x - last.x, t.y - last.y);
                run = t.visible >= 0.5 ? 0 : run + step;
                if (t.visible < 0.2) total += step;
                longest = std::max(longest, run);
                last = t;
            }
        }
        return total;
    };
    double longest_giving_way, longest_riding;
    const double giving_way = walked_hidden(false, longest_giving_way);
    const double riding = walked_hidden(true, longest_riding);
    std::printf("[ info     ] walked with the marker hidden, 3 sequences: %.0f px (court gives way), %.0f px "
                "(court rides); longest walk under cover %.0f px / %.0f px\n",
                giving_way, riding, longest_giving_way, longest_riding);
    EXPECT_LT(giving_way, 0.5 * riding);
    EXPECT_LT(longest_giving_way, longest_riding);
}
