#include "whycomb/comb_lattice.h"

#include "bilinear.h"

#include <array>
#include <cmath>

namespace whycomb {
namespace {

constexpr int kSamplesPerRadius = 6;  // grid spacing: a sixth of a radius
constexpr int kWindowRadii = 5;       // half-width of the neighbourhood compared
constexpr double kLags[] = {1.9, 2.05, 2.2, 2.35};  // a cell's pitch over its radius: 1.97-2.28
constexpr int kAngles = 12;  // over 60 degrees: the hexagonal lattice repeats every 60
constexpr int kMinSamples = 300;
constexpr int kHalf = kSamplesPerRadius * kWindowRadii;              // the neighbourhood, grid units
constexpr int kExtent = kHalf + static_cast<int>(kLags[3] * kSamplesPerRadius) + 2;  // and its shifts
constexpr int kSide = 2 * kExtent + 1;

// The image at (x, y) less its mean a quarter radius around: the cells' walls and edges, without
// the fog, the vignetting and what fills each cell. NaN outside the image.
template <class Pixel>
float band(const ImageViewT<Pixel>& img, double x, double y, double d) {
    double c, l, r, u, w;
    if (!detail::bilinear(img, x, y, c) || !detail::bilinear(img, x - d, y, l) || !detail::bilinear(img, x + d, y, r) ||
        !detail::bilinear(img, x, y - d, u) || !detail::bilinear(img, x, y + d, w))
        return NAN;
    return static_cast<float>(c - 0.25 * (l + r + u + w));
}

// The band-passed image on a grid around the detection, sampled once; shifted neighbourhoods
// are interpolated in it.
struct BandGrid {
    std::array<float, kSide * kSide> v;
    float& at(int i, int j) { return v[static_cast<std::size_t>((j + kExtent) * kSide + (i + kExtent))]; }
    float at(int i, int j) const { return v[static_cast<std::size_t>((j + kExtent) * kSide + (i + kExtent))]; }
    // Bilinear in grid units; NaN where any corner is.
    float interpolate(double gx, double gy) const {
        const int i = static_cast<int>(std::floor(gx)), j = static_cast<int>(std::floor(gy));
        if (i < -kExtent || j < -kExtent || i + 1 > kExtent || j + 1 > kExtent) return NAN;
        const float fx = static_cast<float>(gx - i), fy = static_cast<float>(gy - j);
        return (at(i, j) * (1 - fx) + at(i + 1, j) * fx) * (1 - fy) + (at(i, j + 1) * (1 - fx) + at(i + 1, j + 1) * fx) * fy;
    }
};

template <class Pixel>
double lattice(const ImageViewT<Pixel>& img, double x, double y, double radius) {
    const double step = radius / kSamplesPerRadius, d = 0.25 * radius;
    BandGrid grid;
    for (int j = -kExtent; j <= kExtent; ++j)
        for (int i = -kExtent; i <= kExtent; ++i)
            grid.at(i, j) = band(img, x + i * step, y + j * step, d);
    double best = NAN;
    for (double lag : kLags)
        for (int k = 0; k < kAngles; ++k) {
            const double t = M_PI / 3 * k / kAngles;
            const double gx = lag * kSamplesPerRadius * std::cos(t), gy = lag * kSamplesPerRadius * std::sin(t);
            double sa = 0, sb = 0, saa = 0, sbb = 0, sab = 0;
            int count = 0;
            for (int j = -kHalf; j <= kHalf; ++j)
                for (int i = -kHalf; i <= kHalf; ++i) {
                    if (i * i + j * j > kHalf * kHalf) continue;
                    const double a = grid.at(i, j), b = grid.interpolate(i + gx, j + gy);
                    if (std::isnan(a) || std::isnan(b)) continue;
                    sa += a, sb += b, saa += a * a, sbb += b * b, sab += a * b;
                    ++count;
                }
            if (count < kMinSamples) continue;
            const double va = saa - sa * sa / count, vb = sbb - sb * sb / count;
            if (!(va > 0 && vb > 0)) continue;
            const double r = (sab - sa * sb / count) / std::sqrt(va * vb);
            if (!(r <= best)) best = r;
        }
    return best;
}

}  // namespace

double own_size_lattice(const ImageView& img, double x, double y, double radius) {
    if (!(radius > 0)) return NAN;
    if (img.format == PixelFormat::Gray16) return lattice(img.as16(), x, y, radius);
    return lattice(img.as8(), x, y, radius);
}

}  // namespace whycomb
