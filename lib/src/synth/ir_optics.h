// The infrared camera behind the hive's glass: defocus, fog and wax smudges on the glass,
// vignetting and uneven illumination, sensor noise (paper Sec. II lists what degrades the images).
#pragma once

#include "smooth_noise.h"
#include "whycomb/marker_renderer.h"
#include "whycomb/synth_hive.h"

#include <cstdint>
#include <vector>

namespace whycomb::synth {

class InfraredOptics {
public:
    InfraredOptics() = default;
    InfraredOptics(int width, int height, double px_per_mm, const HiveScenario& scenario, std::uint32_t seed);
    // Turns the scene of frame `frame` into what the sensor records (before quantisation).
    void apply(Canvas& canvas, int frame) const;

private:
    void defocus_patches(Canvas& canvas) const;

    // An area of the comb out of focus: blurred by `sigma` inside radius r, fading out to 2r.
    struct Patch {
        double x, y, r, sigma;
    };
    std::uint32_t seed_ = 0;
    double blur_sigma_ = 0, noise_sigma_ = 0;
    std::vector<Patch> patches_;
    SmoothField gain_;         // vignetting and uneven infrared illumination
    SmoothField fog_density_;  // where fog condenses on the glass, 0..1
    SmoothField smudge_;       // opacity of wax smudges on the glass, 0..1
    SlowSignal fog_;           // the fog's level over time
};

}  // namespace whycomb::synth
