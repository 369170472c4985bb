// Pixels of the synthetic comb: the cell walls and interiors from the lattice, then the debris.
#include "comb_layout.h"
#include "shapes.h"
#include "smooth_noise.h"
#include "synth_random.h"

#include <algorithm>
#include <cmath>

namespace whycomb::synth {
namespace {

struct CombTextures {
    ValueNoise wax, fine;
    double light_x = 1, light_y = 0;  // direction the infrared light comes from, lattice space
};

// What a cell holds, composited over its interior grey `base`. (dx, dy): lattice px from the
// content's centre; e: distance from the cell's wall centre line, px.
double cell_content(const CellSpec& c, double base, double dx, double dy, double e, double wall_half,
                    double r_in, float fine) {
    const double rho = std::hypot(dx, dy);
    switch (c.content) {
        case DistractorKind::CurledLarva: {
            if (rho > c.body + c.tube + 2) return base;
            // Angle from the end of the C; s is the arc length from that end, negative in the gap.
            double phi = std::atan2(dy, dx) - c.gap_dir;
            phi = std::abs(std::remainder(phi, 2 * M_PI));
            const double s = (phi - c.gap_half) * c.body;
            const double radial = rho - c.body;
            const double tube = c.tube * (0.55 + 0.45 * smoothstep(0, 2.5 * c.tube, s));
            const double sd = s >= 0 ? std::abs(radial) - tube : std::hypot(s, radial) - 0.55 * c.tube;
            const double alpha = coverage(sd);
            if (alpha <= 0) return base;
            // Round tube, lit from above, with the segments of the larva's body.
            const double across = std::clamp(radial / tube, -1.0, 1.0);
            const double segments = 0.5 + 0.5 * std::cos(2 * M_PI * s / (0.35 * r_in));
            const double grey =
                c.grey * (0.8 + 0.2 * (1 - across * across)) * (1 - 0.08 * segments) + 4 * fine;
            return base + alpha * (grey - base);
        }
        case DistractorKind::RingLarva: {
            const double alpha = coverage(rho - c.body);
            if (alpha <= 0) return base;
            double grey = c.grey * (0.85 + 0.15 * (1 - std::min(1.0, rho * rho / (c.body * c.body))));
            // The fold where the curled body meets itself: a faint darker arc on one side.
            const double fold = rho - 0.55 * c.body;
            if (dy > 0) grey -= 14 * std::exp(-fold * fold / 2);
            if (c.dimple) grey += (c.floor - grey) * coverage(rho - 0.18 * c.body);
            return base + alpha * (grey + 4 * fine - base);
        }
        case DistractorKind::CappedCell: {
            const double start = wall_half + c.body;
            const double t = smoothstep(start - 0.7, start + 0.7, e);
            const double dome = 18 * (1 - std::min(1.0, rho * rho / (r_in * r_in)));
            const double cap = c.grey + dome + 8 * fine;
            const double crevice = c.floor * 0.8;
            return crevice + t * (cap - crevice);
        }
        case DistractorKind::PollenCell: {
            const double alpha = coverage(rho - c.body * (1 + 0.12 * fine));
            return base + alpha * (c.grey + 15 * fine - base);
        }
        case DistractorKind::EmptyCell: {
            if (c.body <= 0) return base;
            const double alpha =
                coverage(rho - c.body) * (0.6 + 0.4 * (1 - std::min(1.0, rho * rho / (c.body * c.body))));
            return base + alpha * (c.grey - base);
        }
        default:
            return base;
    }
}

void draw_cells(Canvas& canvas, const CombLayout& L, const CombTextures& tex) {
    const CombLattice& g = L.lattice;
    const double rh = g.row_height(), r_in = g.inner_radius(), wh = g.wall_half;
    for (int y = 0; y < canvas.height; ++y) {
        float* row = &canvas.v[static_cast<std::size_t>(y) * canvas.width];
        for (int x = 0; x < canvas.width; ++x) {
            double qx, qy;
            g.to_lattice(x, y, qx, qy);
            // The nearest centre among the candidates of the four rows around qy (jitter moves
            // centres by a fraction of a cell, so the true nearest is always among them).
            const CellSpec* cand[12];
            int n = 0;
            const int jr = static_cast<int>(std::floor(qy / rh));
            for (int j = jr - 1; j <= jr + 2; ++j) {
                const int ic = static_cast<int>(std::lround(qx / g.spacing - 0.5 * (j & 1)));
                for (int i = ic - 1; i <= ic + 1; ++i) cand[n++] = &L.cell(i, j);
            }
            double d2[12];
            int best = 0;
            for (int k = 0; k < n; ++k) {
                d2[k] = (qx - cand[k]->qx) * (qx - cand[k]->qx) + (qy - cand[k]->qy) * (qy - cand[k]->qy);
                if (d2[k] < d2[best]) best = k;
            }
            const CellSpec& c = *cand[best];
            // Distance to the cell's Voronoi boundary: the nearest of the bisectors, with the
            // two nearest rounded together: wax fills the corners, so cells look rounded.
            double e1 = 1e300, e2 = 1e300;
            const CellSpec* wall_nb = &c;
            for (int k = 0; k < n; ++k) {
                if (k == best) continue;
                const double ex = cand[k]->qx - c.qx, ey = cand[k]->qy - c.qy;
                const double e = (d2[k] - d2[best]) / (2 * std::sqrt(ex * ex + ey * ey));
                if (e < e1) {
                    e2 = e1;
                    e1 = e;
                    wall_nb = cand[k];
                } else if (e < e2) {
                    e2 = e;
                }
            }
            const double e = smooth_min(e1, e2, 0.35 * r_in);
            const float wax = tex.wax.at(x, y), fine = tex.fine.at(x, y);

            const double on_wall = 1 - smoothstep(wh - 0.7, wh + 0.7, e);
            const double ridge = 1 - 0.12 * std::min(1.0, (e / wh) * (e / wh));
            const double wall = 0.5 * (c.wall + wall_nb->wall) * ridge + 10 * wax;

            const double lx = qx - c.qx, ly = qy - c.qy;
            double inside = c.floor + c.side_glow * std::exp(-std::max(0.0, e - wh) / c.glow_decay) +
                            c.light * (lx * tex.light_x + ly * tex.light_y) / r_in + 4 * fine;
            if (on_wall < 1) inside = cell_content(c, inside, lx - c.ox, ly - c.oy, e, wh, r_in, fine);
            row[x] = static_cast<float>(inside + on_wall * (wall - inside));
        }
    }
}

void draw_debris(Canvas& canvas, const DebrisSpec& d) {
    const double reach = d.a + 2;
    const int x0 = std::max(0, static_cast<int>(std::floor(d.x - reach)));
    const int x1 = std::min(canvas.width - 1, static_cast<int>(std::ceil(d.x + reach)));
    const int y0 = std::max(0, static_cast<int>(std::floor(d.y - reach)));
    const int y1 = std::min(canvas.height - 1, static_cast<int>(std::ceil(d.y + reach)));
    const double c = std::cos(d.angle), s = std::sin(d.angle);
    for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) {
            const double px = x - d.x, py = y - d.y;
            const double u = c * px + s * py, v = -s * px + c * py;
            const double alpha = coverage(ellipse_distance(u, v, d.a, d.b)) * d.opacity;
            if (alpha <= 0) continue;
            const double across = std::min(1.0, (u * u) / (d.a * d.a) + (v * v) / (d.b * d.b));
            double grey = d.grey;
            switch (d.kind) {
                case DistractorKind::DarkDebris:
                    grey += 12 * (1 - across);
                    for (int k = 0; k < d.spots; ++k)
                        grey += (d.inner_grey - grey) *
                                coverage(std::hypot(u - d.spot_x[k], v - d.spot_y[k]) - d.spot_r[k]);
                    break;
                case DistractorKind::BrightDebris: {
                    const double face =
                        coverage(ellipse_distance(u, v, d.a * d.inner_fraction, d.b * d.inner_fraction));
                    grey += face * (d.inner_grey - 10 * across - grey);
                    break;
                }
                case DistractorKind::BeePart:
                    grey += 15 * (1 - across);
                    break;
                case DistractorKind::Wing: {
                    // Three veins along the wing and one across it.
                    double vein = 0;
                    for (double k : {-0.45, 0.0, 0.4})
                        vein = std::max(vein, std::exp(-std::pow(v - k * d.b, 2) / 0.5));
                    vein = std::max(vein, std::exp(-std::pow(u - 0.3 * d.a, 2) / 0.5));
                    grey += vein * (d.inner_grey - grey);
                    break;
                }
                default:
                    break;
            }
            float& out = canvas.at(x, y);
            out = static_cast<float>(out + alpha * (grey - out));
        }
}

}  // namespace

Comb render_comb(int width, int height, const CombParams& params) {
    const CombLayout layout = lay_out_comb(width, height, params);
    std::mt19937 rng = random_stream(params.seed, Stream::Comb, 1);
    CombTextures tex;
    tex.wax = ValueNoise(width, height, 1.2 * params.px_per_mm, rng);
    tex.fine = ValueNoise(width, height, 0.35 * params.px_per_mm, rng);
    const double light_angle = uniform(rng, 0, 2 * M_PI);
    tex.light_x = std::cos(light_angle);
    tex.light_y = std::sin(light_angle);

    Comb comb;
    comb.canvas = Canvas(width, height);
    draw_cells(comb.canvas, layout, tex);
    for (const DebrisSpec& d : layout.debris) draw_debris(comb.canvas, d);
    comb.distractors = distractors_of(layout);
    return comb;
}

std::vector<Distractor> comb_distractors(int width, int height, const CombParams& params) {
    return distractors_of(lay_out_comb(width, height, params));
}

}  // namespace whycomb::synth
