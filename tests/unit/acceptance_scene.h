// The detector's acceptance scenario: one reference-geometry marker of 14-60 px at a random
// rotation and sub-pixel position, blur sigma 0.9 px and noise sigma 4, on a piece of synthetic
// comb. Shared by the acceptance test and the accuracy benchmark.
#pragma once

#include "whycomb/circle_detector.h"
#include "whycomb/marker_renderer.h"
#include "whycomb/necklace.h"
#include "whycomb/synth_comb.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace whycomb::test {

struct AcceptanceResult {
    int images = 0, found = 0, ids_right = 0, false_detections = 0;
    std::vector<double> errors;  // centre errors of the found markers, px
    double median_error() const {
        if (errors.empty()) return NAN;
        std::vector<double> e = errors;
        std::nth_element(e.begin(), e.begin() + e.size() / 2, e.end());
        return e[e.size() / 2];
    }
};

// Renders `images` scenes of width x height (a fresh comb every 5 images) and detects.
inline AcceptanceResult run_acceptance(int images, int bits, int width, int height, double min_diameter,
                                       double max_diameter, std::uint32_t seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(0, 1);
    const Necklace necklace(bits);
    DetectorParams p;
    p.bits = bits;
    p.max_markers = 8;
    CircleDetector det(p);
    AcceptanceResult r;
    synth::Comb comb;
    const int comb_w = std::max(width * 2, 800), comb_h = std::max(height * 2, 600);
    for (int t = 0; t < images; ++t) {
        if (t % 5 == 0) {
            synth::CombParams cp;
            cp.seed = seed * 1000 + static_cast<std::uint32_t>(t);
            comb = synth::render_comb(comb_w, comb_h, cp);
        }
        const int ox = static_cast<int>(u(rng) * (comb_w - width)), oy = static_cast<int>(u(rng) * (comb_h - height));
        Canvas c(width, height);
        for (int y = 0; y < height; ++y)
            for (int x = 0; x < width; ++x) c.at(x, y) = comb.canvas.at(ox + x, oy + y);
        MarkerPose pose;
        pose.x = width * (0.2 + 0.6 * u(rng));
        pose.y = height * (0.2 + 0.6 * u(rng));
        pose.radius = (min_diameter + (max_diameter - min_diameter) * u(rng)) / 2;
        pose.angle = u(rng) * 2 * M_PI - M_PI;
        MarkerLook look;
        look.bits = bits;
        const int id = 1 + static_cast<int>(u(rng) * necklace.count()) % necklace.count();
        look.word = necklace.word(id);
        draw_marker(c, pose, look, 4);
        gaussian_blur(c, 0.9);
        add_noise(c, 4, rng);
        const Image8 img = to_image8(c);
        ++r.images;
        bool hit = false;
        for (const Detection& d : det.detect(img.view())) {
            const double e = std::hypot(d.x - pose.x, d.y - pose.y);
            if (!hit && e < 0.5 * pose.radius) {
                hit = true;
                ++r.found;
                r.errors.push_back(e);
                r.ids_right += d.id == id;
            } else {
                ++r.false_detections;
            }
        }
    }
    return r;
}

}  // namespace whycomb::test
