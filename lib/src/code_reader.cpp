#include "whycomb/code_reader.h"

#include "whycomb/marker_geometry.h"

#include "bilinear.h"

#include <array>
#include <cmath>
#include <complex>
#include <vector>

namespace whycomb {
namespace {

constexpr int kSamplesPerHalfCell = 24;
constexpr int kRadii = 3;
// Radii across the code annulus (fractions of R), kept away from its edges, which blur and
// threshold shifts move.
constexpr std::array<double, kRadii> kRadiusFractions = {0.41, 0.47, 0.53};

template <class Pixel>
CodeReading read_impl(const Necklace& necklace, const ImageViewT<Pixel>& img, const Ellipse& e,
                      double dark, double bright, double min_confidence) {
    const double reference = std::isfinite(dark) && std::isfinite(bright) ? bright - dark : 0.0;
    const int bits = necklace.bits();
    const int halves = 2 * bits;
    const int n = halves * kSamplesPerHalfCell;
    // Point of the marker circle at angle t (radians, image sense) maps through the ellipse:
    // p = c + a cos(t) u + b sin(t) v, with v = u turned +90 deg, so the affine map keeps
    // handedness and t runs like an image angle.
    const double ux = std::cos(e.axis_angle), uy = std::sin(e.axis_angle);
    const double vx = -uy, vy = ux;

    // One signal per sampling radius (the code's edges are radial, so all must agree) and their
    // mean, which the decoding uses.
    thread_local std::array<std::vector<double>, kRadii> rings;
    thread_local std::vector<double> signal;
    signal.assign(static_cast<std::size_t>(n), 0.0);
    for (auto& r : rings) r.assign(static_cast<std::size_t>(n), 0.0);
    for (int k = 0; k < n; ++k) {
        // Walk towards decreasing image angle: the order in which the bits are printed.
        const double t = -2.0 * M_PI * k / n;
        const double ct = std::cos(t), st = std::sin(t);
        double sum = 0;
        for (int ri = 0; ri < kRadii; ++ri) {
            const double f = kRadiusFractions[static_cast<std::size_t>(ri)];
            const double px = e.x + f * (e.a * ct * ux + e.b * st * vx);
            const double py = e.y + f * (e.a * ct * uy + e.b * st * vy);
            double s;
            if (!detail::bilinear(img, px, py, s)) return CodeReading{};  // part of the code is outside
            rings[static_cast<std::size_t>(ri)][static_cast<std::size_t>(k)] = s;
            sum += s;
        }
        signal[static_cast<std::size_t>(k)] = sum / kRadii;
    }
    CodeReading out;

    // Half-cell boundary phase: edge energy at one cycle per half-cell.
    std::complex<double> z = 0;
    for (int k = 0; k < n; ++k) {
        const double g = std::abs(signal[(k + 1) % n] - signal[(k + n - 1) % n]);
        z += g * std::polar(1.0, 2.0 * M_PI * (k + 0.0) / kSamplesPerHalfCell);
    }
    // Boundaries sit at sample positions phase + j*K (fractional).
    double phase = std::arg(z) / (2.0 * M_PI) * kSamplesPerHalfCell;
    if (phase < 0) phase += kSamplesPerHalfCell;

    // Mean brightness of the middle half of each half-cell.
    auto half_cells = [&](const std::vector<double>& sig, std::array<double, 2 * geometry::kMaxBits>& out_h,
                          int margin) {
        for (int j = 0; j < halves; ++j) {
            const double start = phase + j * kSamplesPerHalfCell;
            double sum = 0;
            int cnt = 0;
            for (int q = margin; q < kSamplesPerHalfCell - margin; ++q) {
                const int k = static_cast<int>(std::floor(start + q + 0.5)) % n;
                sum += sig[static_cast<std::size_t>(k)];
                ++cnt;
            }
            out_h[static_cast<std::size_t>(j)] = sum / cnt;
        }
    };
    std::array<double, 2 * geometry::kMaxBits> h{};
    half_cells(signal, h, kSamplesPerHalfCell / 4);
    double lo = 1e300, hi = -1e300;
    for (int j = 0; j < halves; ++j) {
        lo = std::min(lo, h[static_cast<std::size_t>(j)]);
        hi = std::max(hi, h[static_cast<std::size_t>(j)]);
    }
    const double contrast = reference > 0 ? reference : hi - lo;
    if (!(contrast > 0) || !(hi > lo)) return out;

    // For both cell alignments p, soft bits d_m = first half - second half (positive = bit 1);
    // correlate with every ID at every rotation.
    double best = -1e300, second = -1e300;
    int best_id = 0, best_rot = 0, best_p = 0;
    for (int p = 0; p < 2; ++p) {
        std::array<double, geometry::kMaxBits> d{};
        for (int m = 0; m < bits; ++m)
            d[static_cast<std::size_t>(m)] =
                (h[static_cast<std::size_t>((2 * m + p) % halves)] -
                 h[static_cast<std::size_t>((2 * m + 1 + p) % halves)]) / contrast;
        for (int id = 1; id <= necklace.count(); ++id) {
            const std::uint32_t c = necklace.word(id);
            for (int r = 0; r < bits; ++r) {
                // Read cell m holds canonical cell (m + r) mod bits.
                double score = 0;
                for (int m = 0; m < bits; ++m) {
                    const bool bit = (c >> (bits - 1 - (m + r) % bits)) & 1u;
                    score += bit ? d[static_cast<std::size_t>(m)] : -d[static_cast<std::size_t>(m)];
                }
                if (score > best) {
                    second = best;
                    best = score; best_id = id; best_rot = r; best_p = p;
                } else if (score > second) {
                    second = score;
                }
            }
        }
    }
    // Half the score gap to the runner-up hypothesis (any other ID, rotation or cell alignment):
    // for a competitor one bit away it is that bit's half-cell contrast, 1 for a clean code.
    const double margin = 0.5 * (best - second);
    out.confidence = std::max(0.0, std::min(1.0, margin));
    // Canonical cell 0 starts where read cell (-r mod bits) starts.
    const int cell0 = (bits - best_rot) % bits;
    const double start_sample = phase + (2 * cell0 + best_p) * kSamplesPerHalfCell;
    const double t0 = -2.0 * M_PI * start_sample / n;
    const double dx = e.a * std::cos(t0) * ux + e.b * std::sin(t0) * vx;
    const double dy = e.a * std::cos(t0) * uy + e.b * std::sin(t0) * vy;
    out.angle = std::atan2(dy, dx);

    // Where the decoded code puts the centroid of the bright centre segment (core plus the white
    // half-cells): wedge centroids mapped through the same affine map, area-weighted.
    using namespace geometry;
    const double w = M_PI / bits;
    const double r1 = kCoreRadius, r2 = kTeethOuterRadius;
    const double wedge_area = 0.5 * w * (r2 * r2 - r1 * r1);
    const double wedge_rho = (2.0 / 3.0) * (r2 * r2 * r2 - r1 * r1 * r1) / (r2 * r2 - r1 * r1) * std::sin(w / 2) / (w / 2);
    const std::uint32_t word = necklace.word(best_id);
    double area = M_PI * r1 * r1, sx = 0, sy = 0;
    for (int j = 0; j < halves; ++j) {
        const bool bit = (word >> (bits - 1 - j / 2)) & 1u;
        const bool white = bit ? (j % 2 == 0) : (j % 2 == 1);  // 0 = black then white
        if (!white) continue;
        const double t = t0 - (j + 0.5) * w;  // printed angles run towards decreasing t
        sx += wedge_area * wedge_rho * (e.a * std::cos(t) * ux + e.b * std::sin(t) * vx);
        sy += wedge_area * wedge_rho * (e.a * std::cos(t) * uy + e.b * std::sin(t) * vy);
        area += wedge_area;
    }
    out.centre_dx = sx / area;
    out.centre_dy = sy / area;

    // Purity: how close the half-cells come to the printed black and white on every sampling
    // radius, judged against the marker's own levels (1 = as dark as the ring and as bright as
    // the core). The code's edges are radial; a bright blob off the centre also shades the
    // annulus half and half, but its edge crosses each radius at other angles.
    if (reference > 0) {
        const int purity_margin = kSamplesPerHalfCell / 4;
        double purity = 1.0;
        std::array<double, 2 * geometry::kMaxBits> hr{};
        for (const auto& ring : rings) {
            half_cells(ring, hr, purity_margin);
            for (int m = 0; m < bits; ++m) {
                const bool bit = (word >> (bits - 1 - (m + best_rot) % bits)) & 1u;
                const double first = (hr[static_cast<std::size_t>((2 * m + best_p) % halves)] - dark) / reference;
                const double second = (hr[static_cast<std::size_t>((2 * m + 1 + best_p) % halves)] - dark) / reference;
                // Bit 1: white then black; bit 0: black then white.
                purity = std::min(purity, bit ? std::min(first, 1 - second) : std::min(1 - first, second));
            }
        }
        out.purity = std::max(0.0, purity);
    }
    out.id = out.confidence >= min_confidence ? best_id : 0;
    return out;
}

}  // namespace

CodeReader::CodeReader(int bits, int min_hamming, double min_confidence)
    : necklace_(bits, min_hamming), min_confidence_(min_confidence) {}

CodeReading CodeReader::read(const ImageView& image, const Ellipse& outer, double dark, double bright) const {
    if (image.empty() || !(outer.a > 0) || !(outer.b > 0)) return {};
    if (image.format == PixelFormat::Gray8) return read_impl(necklace_, image.as8(), outer, dark, bright, min_confidence_);
    return read_impl(necklace_, image.as16(), outer, dark, bright, min_confidence_);
}

}  // namespace whycomb
