#include "whycomb/code_reader.h"

#include "whycomb/appearance.h"
#include "whycomb/marker_geometry.h"

#include "bilinear.h"

#include <algorithm>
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

// The code read where it shows, the annulus' samples `signal` in directions `seen` (n of them):
// the seen samples are correlated (ZNCC) with each ID's printed pattern at every shift. The
// runner-up is another ID or a shift three quarters of a half-cell or more away (closer ones
// are the best's own peak), so the confidence is how much better the best reads than any other
// way to lay the code over what shows. False when too little shows to read.
bool match_where_seen(const Necklace& necklace, const std::vector<double>& signal, const std::vector<char>& seen,
                      double reference, int& id_out, int& shift, double& confidence) {
    const int bits = necklace.bits();
    const int halves = 2 * bits;
    const int n = static_cast<int>(signal.size());
    // Prefix sums over two turns of the seen samples and their values: a half-cell's sums at
    // any shift in two lookups.
    thread_local std::vector<double> value_sum, seen_count;
    value_sum.assign(static_cast<std::size_t>(2 * n + 1), 0.0);
    seen_count.assign(static_cast<std::size_t>(2 * n + 1), 0.0);
    double sx = 0, sxx = 0;
    for (int i = 0; i < 2 * n; ++i) {
        const auto k = static_cast<std::size_t>(i % n);
        const double v = seen[k] ? signal[k] : 0.0;
        value_sum[static_cast<std::size_t>(i) + 1] = value_sum[static_cast<std::size_t>(i)] + v;
        seen_count[static_cast<std::size_t>(i) + 1] = seen_count[static_cast<std::size_t>(i)] + (seen[k] ? 1 : 0);
        if (i < n) { sx += v; sxx += v * v; }
    }
    const double n_seen = seen_count[static_cast<std::size_t>(n)];
    if (n_seen < kSamplesPerHalfCell) return false;
    const double var_x = sxx - sx * sx / n_seen;
    if (!(var_x > 0)) return false;
    thread_local std::vector<double> score_of;
    score_of.assign(static_cast<std::size_t>(n), 0.0);
    double best = -1e300, second = -1e300, best_amplitude = 0;
    for (int id = 1; id <= necklace.count(); ++id) {
        const std::uint32_t c = necklace.word(id);
        double id_best = -1e300, id_amplitude = 0;
        int id_shift = 0;
        for (int sh = 0; sh < n; ++sh) {
            // Canonical half-cell j spans samples sh + j K .. sh + (j + 1) K; printed +1
            // white, -1 black (bit 1: white then black).
            double se = 0, sxe = 0;
            for (int j = 0; j < halves; ++j) {
                const auto from = static_cast<std::size_t>((sh + j * kSamplesPerHalfCell) % n);
                const auto to = from + kSamplesPerHalfCell;
                const bool bit = (c >> (bits - 1 - j / 2)) & 1u;
                const double sign = bit == (j % 2 == 0) ? 1.0 : -1.0;
                se += sign * (seen_count[to] - seen_count[from]);
                sxe += sign * (value_sum[to] - value_sum[from]);
            }
            const double var_e = n_seen - se * se / n_seen;
            const double cov = sxe - sx * se / n_seen;
            const double z = var_e > 0 ? cov / std::sqrt(var_x * var_e) : 0.0;
            score_of[static_cast<std::size_t>(sh)] = z;
            if (z > id_best) {
                id_best = z;
                id_shift = sh;
                id_amplitude = var_e > 0 ? cov / var_e : 0.0;  // half of white less black
            }
        }
        // This ID's best away from its own peak, then the ranking against the other IDs.
        double id_second = -1e300;
        for (int sh = 0; sh < n; ++sh) {
            const int dist = std::min((sh - id_shift + n) % n, (id_shift - sh + n) % n);
            if (4 * dist >= 3 * kSamplesPerHalfCell) id_second = std::max(id_second, score_of[static_cast<std::size_t>(sh)]);
        }
        if (id_best > best) {
            second = std::max(best, id_second);
            best = id_best; id_out = id; shift = id_shift;
            best_amplitude = id_amplitude;
        } else {
            second = std::max(second, id_best);
        }
    }
    // A correlation does not see contrast: the gap counts in proportion to how much of the
    // print's contrast the pattern found has (a plain ring's noise correlates too).
    confidence = std::clamp(2 * best_amplitude / reference, 0.0, 1.0) * (best - second);
    return true;
}

template <class Pixel>
CodeReading read_impl(const Necklace& necklace, const ImageViewT<Pixel>& img, const Ellipse& e,
                      double dark, double bright, double min_confidence, std::uint32_t visible_rays) {
    const bool masked = visible_rays != ~0u;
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
    thread_local std::vector<char> seen;  // sample k lies in a visible direction
    signal.assign(static_cast<std::size_t>(n), 0.0);
    seen.assign(static_cast<std::size_t>(n), 1);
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
        if (masked) {
            // Seen when the rays on both sides of its direction found the rim: a ray only
            // tells that the cover ends somewhere before the next one, and the cover's edge
            // across the annulus would read as a code edge.
            const double dx = e.a * ct * ux + e.b * st * vx, dy = e.a * ct * uy + e.b * st * vy;
            const double dir = std::atan2(dy, dx), half_ray = M_PI / 32;
            seen[static_cast<std::size_t>(k)] = (visible_rays >> visible_ray(dir - half_ray) & 1u) &&
                                                (visible_rays >> visible_ray(dir + half_ray) & 1u);
        }
    }
    CodeReading out;

    int best_id = 0, best_rot = 0, best_p = 0;
    double phase = 0, confidence = 0;
    // Mean brightness of the middle half of each half-cell, of its samples in visible
    // directions; it is seen when they are at least half of them.
    std::array<bool, 2 * geometry::kMaxBits> half_seen{};
    auto half_cells = [&](const std::vector<double>& sig, std::array<double, 2 * geometry::kMaxBits>& out_h,
                          int margin) {
        for (int j = 0; j < halves; ++j) {
            const double start = phase + j * kSamplesPerHalfCell;
            double sum = 0;
            int cnt = 0, total = 0;
            for (int q = margin; q < kSamplesPerHalfCell - margin; ++q) {
                const int k = static_cast<int>(std::floor(start + q + 0.5)) % n;
                ++total;
                if (!seen[static_cast<std::size_t>(k)]) continue;
                sum += sig[static_cast<std::size_t>(k)];
                ++cnt;
            }
            out_h[static_cast<std::size_t>(j)] = cnt > 0 ? sum / cnt : NAN;
            half_seen[static_cast<std::size_t>(j)] = 2 * cnt >= total;
        }
    };
    if (masked) {
        // Part of the annulus is covered, perhaps all of some half-cells and a bit with them.
        int shift = 0;
        if (!(reference > 0) || !match_where_seen(necklace, signal, seen, reference, best_id, shift, confidence))
            return out;
        phase = shift;  // canonical cell 0 starts there
    } else {
        // Half-cell boundary phase: edge energy at one cycle per half-cell.
        std::complex<double> z = 0;
        for (int k = 0; k < n; ++k) {
            const double g = std::abs(signal[(k + 1) % n] - signal[(k + n - 1) % n]);
            z += g * std::polar(1.0, 2.0 * M_PI * (k + 0.0) / kSamplesPerHalfCell);
        }
        // Boundaries sit at sample positions phase + j*K (fractional).
        phase = std::arg(z) / (2.0 * M_PI) * kSamplesPerHalfCell;
        if (phase < 0) phase += kSamplesPerHalfCell;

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
        // Half the score gap to the runner-up hypothesis (any other ID, rotation or cell
        // alignment): for a competitor one bit away it is that bit's half-cell contrast, 1 for a
        // clean code.
        confidence = 0.5 * (best - second);
    }
    out.confidence = std::max(0.0, std::min(1.0, confidence));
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
                // Bit 1: white then black; bit 0: black then white. Hidden half-cells say nothing.
                if (half_seen[static_cast<std::size_t>((2 * m + best_p) % halves)])
                    purity = std::min(purity, bit ? first : 1 - first);
                if (half_seen[static_cast<std::size_t>((2 * m + 1 + best_p) % halves)])
                    purity = std::min(purity, bit ? 1 - second : second);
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

CodeReading CodeReader::read(const ImageView& image, const Ellipse& outer, double dark, double bright,
                             std::uint32_t visible_rays) const {
    if (image.empty() || !(outer.a > 0) || !(outer.b > 0)) return {};
    if (image.format == PixelFormat::Gray8)
        return read_impl(necklace_, image.as8(), outer, dark, bright, min_confidence_, visible_rays);
    return read_impl(necklace_, image.as16(), outer, dark, bright, min_confidence_, visible_rays);
}

}  // namespace whycomb
