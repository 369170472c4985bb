// Bees as a handful of anti-aliased ellipses in the body frame (head forward, mm), composited
// front to back into one opacity per pixel, which is both what is drawn and what hides the
// marker.
#include "shapes.h"
#include "whycomb/synth_hive.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace whycomb::synth {
namespace {

struct Part {
    double u = 0, v = 0;                  // centre in the body frame, mm (u towards the head, v to the right)
    double a = 1, b = 1;                  // semi-axes along and across the part, mm
    double cos_angle = 1, sin_angle = 0;  // direction of the part's a axis, from the body axis
    double grey = 40;
    double shine = 0;    // brightening towards the middle of a rounded part
    double opacity = 1;  // wings are semi-transparent
    int bands = 0;       // lighter hair bands across the part, front to back
    bool veins = false;
};

Part part(double u, double v, double a, double b, double angle, double grey, double shine = 0) {
    Part p;
    p.u = u;
    p.v = v;
    p.a = a;
    p.b = b;
    p.cos_angle = std::cos(angle);
    p.sin_angle = std::sin(angle);
    p.grey = grey;
    p.shine = shine;
    return p;
}

std::vector<Part> body_parts(const Bee& bee) {
    const bool queen = bee.kind == BeeKind::Queen;
    const double legs = queen ? 1.25 : 1.0;
    const double t = bee.tone;
    std::vector<Part> parts;
    // Legs and antennae first: the body lies on them.
    const double leg_u[3] = {1.1, 0.0, -1.2}, leg_v[3] = {2.4, 2.8, 2.6}, leg_angle[3] = {0.9, 1.6, 2.3};
    for (int side : {-1, 1})
        for (int k = 0; k < 3; ++k)
            parts.push_back(
                part(leg_u[k] * legs, side * leg_v[k] * legs, 1.5 * legs, 0.11, side * leg_angle[k], 50 + t));
    const double head_u = queen ? 3.3 : 2.9;
    for (int side : {-1, 1}) parts.push_back(part(head_u + 1.9, side * 0.8, 1.2, 0.08, side * 0.5, 40 + t));
    Part abdomen = queen ? part(-8.2, 0, 6.2, 2.7, 0, 38 + t, 18) : part(-5.5, 0, 3.9, 2.3, 0, 42 + t, 18);
    abdomen.bands = queen ? 6 : 5;
    parts.push_back(abdomen);
    // The queen's thorax is shiny with little hair; a worker's is hairy and lighter.
    parts.push_back(queen ? part(0, 0, 2.3, 2.2, 0, 40 + t, 25) : part(0, 0, 1.9, 1.85, 0, 55 + t, 12));
    parts.push_back(queen ? part(head_u, 0, 1.4, 1.9, 0, 36 + t, 12)
                          : part(head_u, 0, 1.2, 1.75, 0, 36 + t, 10));
    // Wings last, rooted behind the thorax and pointing back, spread by wing_spread each.
    const double wing_a = queen ? 3.8 : 3.6;
    for (int side : {-1, 1}) {
        const double dir = M_PI - side * bee.wing_spread;
        Part wing =
            part(-0.4 + wing_a * std::cos(dir), side * 0.6 + wing_a * std::sin(dir), wing_a, 1.1, dir, 185);
        wing.opacity = 0.25;
        wing.veins = true;
        parts.push_back(wing);
    }
    return parts;
}

// Premultiplied grey and opacity of the bee at body-frame point (U, V), mm.
void shade(const std::vector<Part>& parts, double U, double V, double px_per_mm, double& colour,
           double& alpha) {
    colour = 0;
    alpha = 0;
    for (const Part& p : parts) {
        const double du = U - p.u, dv = V - p.v;
        const double reach = std::max(p.a, p.b) + 1 / px_per_mm;
        if (du * du + dv * dv > reach * reach) continue;
        const double pu = p.cos_angle * du + p.sin_angle * dv, pv = -p.sin_angle * du + p.cos_angle * dv;
        const double a = p.opacity * coverage(ellipse_distance(pu, pv, p.a, p.b) * px_per_mm);
        if (a <= 0) continue;
        const double r2 = std::min(1.0, (pu * pu) / (p.a * p.a) + (pv * pv) / (p.b * p.b));
        double grey = p.grey + p.shine * (1 - r2) - 10 * r2 * r2;
        if (p.bands > 0) {
            // Segments counted from the front; the front of each carries a band of light hair.
            const double f = 0.5 * (1 - pu / p.a) * p.bands;
            const double band = 0.5 + 0.5 * std::cos(2 * M_PI * (f - std::floor(f) - 0.15));
            grey += 28 * smoothstep(0.35, 0.75, band);
        }
        if (p.veins) {
            double vein = std::exp(-std::pow((pu - 0.2 * p.a) * px_per_mm, 2) / 0.5);
            for (double k : {-0.35, 0.0, 0.35})
                vein = std::max(vein, std::exp(-std::pow((pv - k * p.b) * px_per_mm, 2) / 0.5));
            grey -= 45 * vein;
        }
        colour = colour * (1 - a) + grey * a;
        alpha = alpha * (1 - a) + a;
    }
}

// Calls sink(x, y, colour, alpha) for every pixel of [x0, x1] x [y0, y1] the bee touches,
// averaging positions along the exposure's motion when the bee is smeared.
template <class Sink>
void rasterise(const Bee& bee, int x0, int y0, int x1, int y1, Sink&& sink) {
    const std::vector<Part> parts = body_parts(bee);
    const double blur = std::hypot(bee.blur_dx, bee.blur_dy);
    const int samples = std::clamp(static_cast<int>(std::ceil(blur)), 1, 8);
    const double c = std::cos(bee.heading), s = std::sin(bee.heading), inv = 1 / bee.px_per_mm;
    for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) {
            double colour = 0, alpha = 0;
            for (int k = 0; k < samples; ++k) {
                const double f = samples == 1 ? 0 : double(k) / (samples - 1) - 0.5;
                const double dx = (x - bee.x - f * bee.blur_dx) * inv,
                             dy = (y - bee.y - f * bee.blur_dy) * inv;
                double ck, ak;
                shade(parts, c * dx + s * dy, -s * dx + c * dy, bee.px_per_mm, ck, ak);
                colour += ck;
                alpha += ak;
            }
            if (alpha > 0) sink(x, y, colour / samples, alpha / samples);
        }
}

// Pixel box of everything the bee can touch.
void bee_box(const Bee& bee, int& x0, int& y0, int& x1, int& y1) {
    double reach = 0;
    for (const Part& p : body_parts(bee)) reach = std::max(reach, std::hypot(p.u, p.v) + std::max(p.a, p.b));
    reach = reach * bee.px_per_mm + 0.5 * std::hypot(bee.blur_dx, bee.blur_dy) + 2;
    x0 = static_cast<int>(std::floor(bee.x - reach));
    y0 = static_cast<int>(std::floor(bee.y - reach));
    x1 = static_cast<int>(std::ceil(bee.x + reach));
    y1 = static_cast<int>(std::ceil(bee.y + reach));
}

}  // namespace

void draw_bee(Canvas& canvas, const Bee& bee, OcclusionMask* over_marker) {
    int x0, y0, x1, y1;
    bee_box(bee, x0, y0, x1, y1);
    rasterise(bee, std::max(0, x0), std::max(0, y0), std::min(canvas.width - 1, x1),
              std::min(canvas.height - 1, y1), [&](int x, int y, double colour, double alpha) {
                  float& out = canvas.at(x, y);
                  out = static_cast<float>(out * (1 - alpha) + colour);
                  if (over_marker && over_marker->contains(x, y))
                      over_marker->cover(x, y, static_cast<float>(alpha));
              });
}

void add_occlusion(const Bee& bee, OcclusionMask& mask) {
    int x0, y0, x1, y1;
    bee_box(bee, x0, y0, x1, y1);
    x0 = std::max(x0, mask.x0());
    y0 = std::max(y0, mask.y0());
    x1 = std::min(x1, mask.x0() + mask.width() - 1);
    y1 = std::min(y1, mask.y0() + mask.height() - 1);
    rasterise(bee, x0, y0, x1, y1,
              [&](int x, int y, double, double alpha) { mask.cover(x, y, static_cast<float>(alpha)); });
}

}  // namespace whycomb::synth
