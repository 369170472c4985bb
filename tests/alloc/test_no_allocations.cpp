// The tracker allocates nothing per frame once it follows the queen: a 12-Mpx camera at frame
// rate leaves no room for the heap in the hot loop, and a GStreamer element should not churn it.
// Its own executable, since it replaces the global operator new to count calls.
#include "whycomb/synth_hive.h"
#include "whycomb/tracker.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <vector>

namespace {
std::atomic<long> g_allocations{0};
std::atomic<bool> g_counting{false};
}  // namespace

void* operator new(std::size_t n) {
    if (g_counting) ++g_allocations;
    if (void* p = std::malloc(n ? n : 1)) return p;
    throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

using namespace whycomb;

// `occluded` seed 1, frames 40-100: the queen walks in view (detected) and then under her
// court (tracked, frames 61-100), with full-frame rescans every 25 frames in between; and the
// same with the full-frame searches cut into bands of rows (TrackerParams::search_bands).
TEST(Allocations, NoneWhileTheQueenIsDetectedOrTracked) {
    synth::HiveConfig cfg = synth::preset_config(synth::HivePreset::Occluded);
    cfg.seed = 1;
    synth::HiveSequence hive(cfg);
    std::vector<Image8> frames;
    for (int f = 40; f <= 100; ++f) frames.push_back(hive.render(f));

    for (const int bands : {1, 4}) {
        TrackerParams p;
        p.search_bands = bands;
        Tracker tracker(p);
        const int warm_up = 10;
        int detected = 0, tracked = 0;
        long allocations = 0;
        for (std::size_t i = 0; i < frames.size(); ++i) {
            g_allocations = 0;
            g_counting = i >= warm_up;
            const FrameResult& r = tracker.process(frames[i].view());
            g_counting = false;
            if (i < warm_up) continue;
            ASSERT_EQ(r.markers.size(), 1u);
            const TrackState s = r.markers[0].state;
            detected += s == TrackState::Detected;
            tracked += s == TrackState::Tracked;
            EXPECT_EQ(g_allocations, 0) << "frame " << 40 + i << " (" << to_string(s) << "), bands " << bands;
            allocations += g_allocations;
        }
        EXPECT_GE(detected, 5) << "the test needs frames in which the queen is detected";
        EXPECT_GE(tracked, 20) << "the test needs frames in which she is tracked under the workers";
        EXPECT_EQ(allocations, 0) << "bands " << bands;
    }
}

// `occluded` seed 144, frames 500-700: she is held hidden, `lost` from frame 666 while she walks
// on under the bees, and followed by the faint edge that walks steadily from frame 672
// (edge_chains.h). The lost search's window grows frame by frame: its scratch is reserved when
// the kernels are built, so neither it nor the chains allocate.
TEST(Allocations, NoneWhileTheQueenIsLostOrFollowedByHerSteadyEdge) {
    synth::HiveConfig cfg = synth::preset_config(synth::HivePreset::Occluded);
    cfg.seed = 144;
    synth::HiveSequence hive(cfg);
    Tracker tracker;
    int lost = 0, tracked = 0;
    long allocations = 0;
    for (int f = 500; f <= 700; ++f) {
        const Image8 img = hive.render(f);
        g_allocations = 0;
        g_counting = f >= 640;
        const FrameResult& r = tracker.process(img.view());
        g_counting = false;
        if (f < 640) continue;
        ASSERT_EQ(r.markers.size(), 1u) << "frame " << f;
        const TrackState s = r.markers[0].state;
        lost += s == TrackState::Lost;
        tracked += s == TrackState::Tracked && f >= 672 && f <= 697;
        EXPECT_EQ(g_allocations, 0) << "frame " << f << " (" << to_string(s) << ")";
        allocations += g_allocations;
    }
    EXPECT_GE(lost, 5) << "the test needs frames in which she is lost";
    EXPECT_GE(tracked, 20) << "the test needs frames in which her steady edge leads her";
    EXPECT_EQ(allocations, 0);
}
