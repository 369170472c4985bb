// Rendering helpers shared by the unit tests: one marker on a plain background, with its truth.
#pragma once

#include "whycomb/marker_renderer.h"
#include "whycomb/necklace.h"

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

namespace whycomb::test {

struct Scene {
    Image8 image;
    MarkerPose pose;
    int id = 1;
};

// A marker of `diameter` px at a random sub-pixel position and rotation near the centre of a
// plain grey image big enough for it.
inline Scene render_one(std::mt19937& rng, double diameter, int bits = 2, int id = 1, double tilt = 0,
                        double blur = 0, double noise = 0, int supersample = 5) {
    std::uniform_real_distribution<double> u(0, 1);
    const int size = static_cast<int>(diameter * 1.5) + 24;
    Canvas c(size, size, 128);
    Scene s;
    s.pose.x = size / 2.0 + u(rng) - 0.5;
    s.pose.y = size / 2.0 + u(rng) - 0.5;
    s.pose.radius = diameter / 2;
    s.pose.angle = u(rng) * 2 * M_PI - M_PI;
    s.pose.tilt = tilt;
    s.pose.tilt_axis = u(rng) * M_PI;
    s.id = id;
    MarkerLook look;
    look.bits = bits;
    look.word = Necklace(bits).word(id);
    draw_marker(c, s.pose, look, supersample);
    gaussian_blur(c, blur);
    add_noise(c, noise, rng);
    s.image = to_image8(c);
    return s;
}

// A textured grey background (noise blurred by `blur` px), like an out-of-focus comb.
inline Canvas textured(int w, int h, std::mt19937& rng, double blur) {
    Canvas c(w, h, 120);
    add_noise(c, 60, rng);
    gaussian_blur(c, blur);
    return c;
}

// A dark worker bee as an ellipse of `length` px along `heading`, drawn over the canvas.
inline void draw_bee(Canvas& c, double x, double y, double length, double width, double heading) {
    const double ch = std::cos(heading), sh = std::sin(heading);
    for (int py = 0; py < c.height; ++py)
        for (int px = 0; px < c.width; ++px) {
            const double dx = px - x, dy = py - y;
            const double u = (ch * dx + sh * dy) / (length / 2), v = (-sh * dx + ch * dy) / (width / 2);
            if (u * u + v * v <= 1) c.at(px, py) = 18;  // darker than the print: no threshold separates them
        }
}

// A queen's mottled dark thorax, to lay her marker on (queen_marker_on()).
inline Canvas thorax_texture(std::mt19937& rng) {
    Canvas t(120, 120, 70);
    add_noise(t, 40, rng);
    gaussian_blur(t, 1.5);
    return t;
}

// The 22-px marker at (x, y), turned by `angle`, on a disc of `thorax` 8 mm (64 px) across.
inline void queen_marker_on(Canvas& c, const Canvas& thorax, double x, double y, double angle) {
    for (int j = 0; j < thorax.height; ++j)
        for (int k = 0; k < thorax.width; ++k)
            if (std::hypot(k - 60.0, j - 60.0) < 32)
                c.at(static_cast<int>(x) - 60 + k, static_cast<int>(y) - 60 + j) = thorax.at(k, j);
    MarkerPose pose;
    pose.x = x, pose.y = y, pose.radius = 11, pose.angle = angle;
    draw_marker(c, pose, MarkerLook{}, 3);
}

inline double angle_error(double a, double b) { return std::abs(std::remainder(a - b, 2 * M_PI)); }

}  // namespace whycomb::test
