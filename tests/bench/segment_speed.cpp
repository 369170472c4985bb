// The full-frame pass's segmentation alone (lib/src/dark_segments.h): the bench comb at three
// thresholds, each segment handed to a visitor that examines nothing, so the time is the
// sweep's own (finding the runs and joining them), without the detector's tests.
// Usage: segment_speed [width height [runs]]   (default 4000 3000 5; docs/evaluation.md, Speed)
#include "dark_segments.h"
#include "whycomb/synth_comb.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>

using namespace whycomb;

namespace {

struct Count final : detail::DarkSegments::Visitor {
    long segments = 0;
    bool visit(const detail::DarkSegments::Component&) override {
        ++segments;
        return true;
    }
};

}  // namespace

int main(int argc, char** argv) {
    const int w = argc > 2 ? std::atoi(argv[1]) : 4000, h = argc > 2 ? std::atoi(argv[2]) : 3000;
    const int runs = argc > 3 ? std::max(1, std::atoi(argv[3])) : 5;
    synth::CombParams cp;
    const Image8 img = to_image8(synth::render_comb(w, h, cp).canvas);
    detail::DarkSegments seg;
    std::printf("| %dx%d, threshold | segments | ms per pass (best of %d) |\n|---|---|---|\n", w, h, runs);
    for (const int t : {96, 128, 160}) {
        Count warm;
        seg.segment(img.view(), t, warm);  // scratch grows here, not in the timed passes
        double best = 1e300;
        for (int r = 0; r < runs; ++r) {
            Count v;
            const auto t0 = std::chrono::steady_clock::now();
            seg.segment(img.view(), t, v);
            best = std::min(best, std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
        }
        std::printf("| %d | %ld | %.2f |\n", t, warm.segments, best);
    }
    return 0;
}
