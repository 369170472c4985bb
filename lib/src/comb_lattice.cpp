#include "whycomb/comb_lattice.h"

#include "bilinear.h"

#include <array>
#include <cmath>

namespace whycomb {
namespace {

constexpr int kSamplesPerRadius = 6;  // sample spacing: a sixth of a radius
constexpr int kWindowRadii = 5;       // half-width of the neighbourhood compared
constexpr int kHalf = kSamplesPerRadius * kWindowRadii;
constexpr double kLags[] = {1.9, 2.05, 2.2, 2.35};  // a cell's pitch over its radius: 1.97-2.28
constexpr int kAngles = 12;  // over 60 degrees: the hexagonal lattice repeats every 60
constexpr int kMinSamples = 300;

// The image at (x, y) less its mean a quarter radius around: the cells' walls and edges, without
// the fog, the vignetting and what fills each cell.
template <class Pixel>
bool band(const ImageViewT<Pixel>& img, double x, double y, double d, double& out) {
    double c, l, r, u, w;
    if (!detail::bilinear(img, x, y, c) || !detail::bilinear(img, x - d, y, l) || !detail::bilinear(img, x + d, y, r) ||
        !detail::bilinear(img, x, y - d, u) || !detail::bilinear(img, x, y + d, w))
        return false;
    out = c - 0.25 * (l + r + u + w);
    return true;
}

template <class Pixel>
double lattice(const ImageViewT<Pixel>& img, double x, double y, double radius) {
    const double step = radius / kSamplesPerRadius, d = 0.25 * radius;
    // The neighbourhood once: positions and band values.
    std::array<float, (2 * kHalf + 1) * (2 * kHalf + 1)> px{}, py{}, pa{};
    int n = 0;
    for (int j = -kHalf; j <= kHalf; ++j)
        for (int i = -kHalf; i <= kHalf; ++i) {
            if (i * i + j * j > kHalf * kHalf) continue;
            double a;
            if (!band(img, x + i * step, y + j * step, d, a)) continue;
            px[n] = static_cast<float>(x + i * step);
            py[n] = static_cast<float>(y + j * step);
            pa[n] = static_cast<float>(a);
            ++n;
        }
    if (n < kMinSamples) return NAN;
    double best = NAN;
    for (double lag : kLags)
        for (int k = 0; k < kAngles; ++k) {
            const double t = M_PI / 3 * k / kAngles;
            const double dx = lag * radius * std::cos(t), dy = lag * radius * std::sin(t);
            double sa = 0, sb = 0, saa = 0, sbb = 0, sab = 0;
            int count = 0;
            for (int s = 0; s < n; ++s) {
                double b;
                if (!band(img, px[s] + dx, py[s] + dy, d, b)) continue;
                const double a = pa[s];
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
