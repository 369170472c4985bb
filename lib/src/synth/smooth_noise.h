// Smooth random fields for textures, haze and illumination.
#pragma once

#include <functional>
#include <random>
#include <vector>

namespace whycomb::synth {

// Value noise: random values on a square lattice of spacing `feature_px`, interpolated with a
// smoothstep, in -1..1. Cheap enough to evaluate per pixel.
class ValueNoise {
public:
    ValueNoise() = default;
    ValueNoise(int width, int height, double feature_px, std::mt19937& rng);
    float at(double x, double y) const;

private:
    int nx_ = 0, ny_ = 0;
    double inv_step_ = 1;
    std::vector<float> lattice_;
};

// A slowly varying field stored on a coarse grid and interpolated bilinearly, for maps that
// have no detail finer than a few pixels (vignetting, fog density, smudges on the glass).
class SmoothField {
public:
    static constexpr int kStep = 8;  // grid spacing, px
    SmoothField() = default;
    // Samples f(x, y) on the grid covering a width x height image.
    SmoothField(int width, int height, const std::function<double(double, double)>& f);
    // Fills out[0..width) with the interpolated values of image row y.
    void row(int y, float* out) const;

private:
    int width_ = 0, nx_ = 0, ny_ = 0;
    std::vector<float> grid_;
};

// A signal of time that drifts slowly and smoothly within [lo, hi]: a sum of three sinusoids of
// random phase with periods around `period` frames.
class SlowSignal {
public:
    SlowSignal() = default;
    SlowSignal(double lo, double hi, double period, std::mt19937& rng);
    double at(double t) const;

private:
    double lo_ = 0, hi_ = 0;
    double omega_[3] = {0, 0, 0}, phase_[3] = {0, 0, 0};
};

}  // namespace whycomb::synth
