#include "smooth_noise.h"

#include "shapes.h"
#include "synth_random.h"

#include <algorithm>
#include <cmath>

namespace whycomb::synth {

ValueNoise::ValueNoise(int width, int height, double feature_px, std::mt19937& rng)
    : nx_(static_cast<int>(width / feature_px) + 2),
      ny_(static_cast<int>(height / feature_px) + 2),
      inv_step_(1 / feature_px),
      lattice_(static_cast<std::size_t>(nx_) * ny_) {
    for (float& v : lattice_) v = static_cast<float>(uniform(rng, -1, 1));
}

float ValueNoise::at(double x, double y) const {
    const double gx = std::clamp(x * inv_step_, 0.0, nx_ - 1.001);
    const double gy = std::clamp(y * inv_step_, 0.0, ny_ - 1.001);
    const int ix = static_cast<int>(gx), iy = static_cast<int>(gy);
    const double fx = smoothstep(0, 1, gx - ix), fy = smoothstep(0, 1, gy - iy);
    const float* r0 = &lattice_[static_cast<std::size_t>(iy) * nx_ + ix];
    const float* r1 = r0 + nx_;
    const double top = r0[0] + fx * (r0[1] - r0[0]);
    const double bottom = r1[0] + fx * (r1[1] - r1[0]);
    return static_cast<float>(top + fy * (bottom - top));
}

SmoothField::SmoothField(int width, int height, const std::function<double(double, double)>& f)
    : width_(width),
      nx_(width / kStep + 2),
      ny_(height / kStep + 2),
      grid_(static_cast<std::size_t>(nx_) * ny_) {
    for (int j = 0; j < ny_; ++j)
        for (int i = 0; i < nx_; ++i)
            grid_[static_cast<std::size_t>(j) * nx_ + i] = static_cast<float>(f(i * kStep, j * kStep));
}

void SmoothField::row(int y, float* out) const {
    const int j = std::min(y / kStep, ny_ - 2);
    const float fy = static_cast<float>(y - j * kStep) / kStep;
    const float* g0 = &grid_[static_cast<std::size_t>(j) * nx_];
    const float* g1 = g0 + nx_;
    for (int i = 0; i + 1 < nx_; ++i) {
        const float left = g0[i] + fy * (g1[i] - g0[i]);
        const float right = g0[i + 1] + fy * (g1[i + 1] - g0[i + 1]);
        const int x0 = i * kStep, x1 = std::min(width_, x0 + kStep);
        for (int x = x0; x < x1; ++x) out[x] = left + (right - left) * static_cast<float>(x - x0) / kStep;
    }
}

SlowSignal::SlowSignal(double lo, double hi, double period, std::mt19937& rng) : lo_(lo), hi_(hi) {
    for (int k = 0; k < 3; ++k) {
        omega_[k] = 2 * M_PI / (period * uniform(rng, 0.5, 1.5) / (k + 1));
        phase_[k] = uniform(rng, 0, 2 * M_PI);
    }
}

double SlowSignal::at(double t) const {
    // Weights 1/2, 1/3, 1/6 keep the sum in [-1, 1].
    const double s = 0.5 * std::sin(omega_[0] * t + phase_[0]) + std::sin(omega_[1] * t + phase_[1]) / 3 +
                     std::sin(omega_[2] * t + phase_[2]) / 6;
    return lo_ + (hi_ - lo_) * 0.5 * (s + 1);
}

}  // namespace whycomb::synth
