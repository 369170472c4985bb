#include "ir_optics.h"

#include "synth_random.h"

#include <algorithm>
#include <cmath>

namespace whycomb::synth {
namespace {

// Grey level of the veil that fog and wax scatter into the image (the infrared lamps).
constexpr double kHaze = 165;

}  // namespace

InfraredOptics::InfraredOptics(int width, int height, double px_per_mm, const HiveScenario& s,
                               std::uint32_t seed)
    : seed_(seed), blur_sigma_(s.blur_sigma), noise_sigma_(s.noise_sigma) {
    std::mt19937 rng = random_stream(seed, Stream::Optics);
    const double cx = 0.5 * (width - 1), cy = 0.5 * (height - 1), half_diag = std::hypot(cx, cy);
    const double light_angle = uniform(rng, 0, 2 * M_PI), light_slope = uniform(rng, 0.05, 0.15);
    const double vignetting = s.vignetting;
    gain_ = SmoothField(width, height, [&](double x, double y) {
        const double r2 = ((x - cx) * (x - cx) + (y - cy) * (y - cy)) / (half_diag * half_diag);
        const double along =
            ((x - cx) * std::cos(light_angle) + (y - cy) * std::sin(light_angle)) / half_diag;
        return (1 - vignetting * r2) * (1 + light_slope * along);
    });

    const ValueNoise fog_noise(width, height, 60 * px_per_mm, rng);
    fog_density_ =
        SmoothField(width, height, [&](double x, double y) { return 0.6 + 0.4 * fog_noise.at(x, y); });

    // Smudges: soft blobs of wax, 3..25 mm across, each a Gaussian of its own opacity.
    struct Blob {
        double x, y, sigma, opacity;
    };
    std::vector<Blob> blobs;
    const double area_100cm2 = width * height / (px_per_mm * px_per_mm) / 1e4;
    for (int n = poisson(rng, s.smudges_per_100cm2 * area_100cm2); n > 0; --n)
        blobs.push_back({uniform(rng, 0, width), uniform(rng, 0, height),
                         uniform(rng, 1.5, 12.5) * px_per_mm / 2, uniform(rng, 0.15, 0.5)});
    smudge_ = SmoothField(width, height, [&](double x, double y) {
        double clear = 1;
        for (const Blob& b : blobs) {
            const double d2 = ((x - b.x) * (x - b.x) + (y - b.y) * (y - b.y)) / (b.sigma * b.sigma);
            if (d2 < 16) clear *= 1 - b.opacity * std::exp(-0.5 * d2);
        }
        return 1 - clear;
    });
    fog_ = SlowSignal(s.fog_min, s.fog_max, s.fog_period, rng);

    for (int k = 0; k < s.defocus_patches; ++k)
        patches_.push_back({uniform(rng, 0, width), uniform(rng, 0, height), uniform(rng, 8, 25) * px_per_mm,
                            s.defocus_sigma * uniform(rng, 0.6, 1.0)});
}

void InfraredOptics::defocus_patches(Canvas& canvas) const {
    for (const Patch& p : patches_) {
        // Blur a copy of the patch's box (with a margin for the kernel) and blend it back.
        const int margin = static_cast<int>(std::ceil(3 * p.sigma)) + 1;
        const int x0 = std::max(0, static_cast<int>(p.x - 2 * p.r) - margin);
        const int y0 = std::max(0, static_cast<int>(p.y - 2 * p.r) - margin);
        const int x1 = std::min(canvas.width - 1, static_cast<int>(p.x + 2 * p.r) + margin);
        const int y1 = std::min(canvas.height - 1, static_cast<int>(p.y + 2 * p.r) + margin);
        if (x1 <= x0 || y1 <= y0) continue;
        Canvas box(x1 - x0 + 1, y1 - y0 + 1);
        for (int y = y0; y <= y1; ++y) std::copy_n(&canvas.at(x0, y), box.width, &box.at(0, y - y0));
        gaussian_blur(box, p.sigma);
        for (int y = y0; y <= y1; ++y)
            for (int x = x0; x <= x1; ++x) {
                const double d = std::hypot(x - p.x, y - p.y) / p.r;
                if (d >= 2) continue;
                const double w = d <= 1 ? 1 : 0.5 * (1 + std::cos(M_PI * (d - 1)));
                float& out = canvas.at(x, y);
                out = static_cast<float>(out + w * (box.at(x - x0, y - y0) - out));
            }
    }
}

void InfraredOptics::apply(Canvas& canvas, int frame) const {
    gaussian_blur(canvas, blur_sigma_);
    defocus_patches(canvas);

    // Haze: fog (density x level) and smudges scatter a veil of lamp light over the scene.
    const float fog = static_cast<float>(fog_.at(frame)), haze = static_cast<float>(kHaze);
    std::vector<float> gain(static_cast<std::size_t>(canvas.width)), density(gain.size()),
        smudge(gain.size());
    for (int y = 0; y < canvas.height; ++y) {
        gain_.row(y, gain.data());
        fog_density_.row(y, density.data());
        smudge_.row(y, smudge.data());
        float* row = &canvas.v[static_cast<std::size_t>(y) * canvas.width];
        for (int x = 0; x < canvas.width; ++x) {
            const float clear = (1 - fog * density[x]) * (1 - smudge[x]);
            row[x] = gain[x] * (row[x] * clear + haze * (1 - clear));
        }
    }
    std::mt19937 rng = random_stream(seed_, Stream::Noise, static_cast<std::uint32_t>(frame));
    add_noise(canvas, noise_sigma_, rng);
}

}  // namespace whycomb::synth
