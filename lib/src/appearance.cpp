#include "whycomb/appearance.h"

#include "bilinear.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace whycomb {
namespace {

// Radii (units of R) in every printed zone, away from the zone edges that blur moves: core,
// code annulus, black ring, paper rim.
constexpr std::array<double, 10> kRadii = {0.08, 0.2, 0.42, 0.48, 0.54, 0.72, 0.82, 0.9, 1.12, 1.2};
constexpr int kAngles = 48;  // 3 per half-cell at 8 bits
// Either side of the sticker's cut edge (1.284 R), a blur's width away from it.
constexpr double kPaperSample = 1.17, kBeyondSample = 1.45;

// The print as the camera sees it: the ideal reflectance averaged over a small disc, a stand-in
// for the optics' blur, so the sharp zone edges do not dominate the correlation.
double seen_reflectance(MarkerFamily family, int bits, std::uint32_t word, double u, double v) {
    constexpr double kBlur = 0.07;
    double sum = 0;
    for (int j = -1; j <= 1; ++j)
        for (int i = -1; i <= 1; ++i) sum += marker_reflectance(family, bits, word, u + i * kBlur, v + j * kBlur);
    return sum / 9.0;
}

struct Zncc {
    double si = 0, sm = 0, sii = 0, smm = 0, sim = 0;
    int n = 0;
    void add(double v, double m) { si += v; sii += v * v; sm += m; smm += m * m; sim += v * m; ++n; }
    // Grey levels per unit of reflectance: the print's white-black difference in the image.
    double gain() const {
        const double vm = smm - sm * sm / n;
        return n > 1 && vm > 0 ? (sim - si * sm / n) / vm : 0.0;
    }
    double value() const {
        const double vi = sii - si * si / n, vm = smm - sm * sm / n;
        if (!(n > 1 && vi > 0 && vm > 0)) return 0.0;
        return (sim - si * sm / n) / std::sqrt(vi * vm);
    }
};

template <class Pixel>
Appearance match(const ImageViewT<Pixel>& img, const Ellipse& e, double angle, MarkerFamily family, int bits,
             std::uint32_t word, std::uint32_t visible_rays) {
    const double ux = std::cos(e.axis_angle), uy = std::sin(e.axis_angle);
    Zncc all, teeth;
    std::array<double, kAngles> rim_step{};
    int rims = 0;
    for (int k = 0; k < kAngles; ++k) {
        // Ellipse parameter t from the major axis; the marker-frame angle of that point is its
        // image direction less the marker's orientation (the affine view's angular distortion
        // is ignored, as the code reader does).
        const double t = 2.0 * M_PI * (k + 0.5) / kAngles;
        const double ct = std::cos(t), st = std::sin(t);
        const double phi = e.axis_angle + t - angle;
        const double cu = std::cos(phi), sv = std::sin(phi);
        if (visible_rays != ~0u) {
            if (!(visible_rays >> visible_ray(e.axis_angle + t) & 1u)) continue;
        }
        for (double f : kRadii) {
            const double x = e.x + f * (e.a * ct * ux - e.b * st * uy);
            const double y = e.y + f * (e.a * ct * uy + e.b * st * ux);
            double v;
            if (!detail::bilinear(img, x, y, v)) return {};
            const double m = seen_reflectance(family, bits, word, f * cu, f * sv);
            all.add(v, m);
            if (f > geometry::kCoreRadius && f < geometry::kTeethOuterRadius) teeth.add(v, m);
        }
        // Across the sticker's cut edge: its paper against what it is stuck on.
        double paper, beyond;
        const auto at = [&](double f, double& v) {
            return detail::bilinear(img, e.x + f * (e.a * ct * ux - e.b * st * uy), e.y + f * (e.a * ct * uy + e.b * st * ux), v);
        };
        if (!at(kPaperSample, paper) || !at(kBeyondSample, beyond)) return {};
        rim_step[static_cast<std::size_t>(rims++)] = paper - beyond;
    }
    if (rims == 0) return {};
    Appearance out;
    out.print = all.value();
    out.teeth = family == MarkerFamily::WhyCode ? teeth.value() : out.print;
    // The median step, so that bees and wings over part of the rim do not count.
    std::nth_element(rim_step.begin(), rim_step.begin() + rims / 2, rim_step.begin() + rims);
    const double span = all.gain();
    out.rim = span > 0 ? rim_step[static_cast<std::size_t>(rims / 2)] / span : 0.0;
    return out;
}

}  // namespace

Appearance appearance_match(const ImageView& image, const Ellipse& outer, double angle, MarkerFamily family,
                           int bits, std::uint32_t word, std::uint32_t visible_rays) {
    if (image.empty() || !(outer.a > 0 && outer.b > 0)) return {};
    if (image.format == PixelFormat::Gray8) return match(image.as8(), outer, angle, family, bits, word, visible_rays);
    return match(image.as16(), outer, angle, family, bits, word, visible_rays);
}

}  // namespace whycomb
