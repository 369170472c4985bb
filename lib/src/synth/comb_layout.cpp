#include "comb_layout.h"

#include "synth_random.h"

#include <algorithm>
#include <cmath>

namespace whycomb::synth {

const char* to_string(DistractorKind kind) {
    switch (kind) {
        case DistractorKind::EmptyCell:
            return "empty-cell";
        case DistractorKind::CurledLarva:
            return "curled-larva";
        case DistractorKind::RingLarva:
            return "ring-larva";
        case DistractorKind::CappedCell:
            return "capped-cell";
        case DistractorKind::PollenCell:
            return "pollen-cell";
        case DistractorKind::DarkDebris:
            return "dark-debris";
        case DistractorKind::BrightDebris:
            return "bright-debris";
        case DistractorKind::BeePart:
            return "bee-part";
        case DistractorKind::Wing:
            return "wing";
    }
    return "?";
}

double CombLattice::row_height() const {
    return spacing * std::sqrt(3.0) / 2;
}

void CombLattice::to_lattice(double x, double y, double& qx, double& qy) const {
    const double c = std::cos(theta), s = std::sin(theta);
    const double dx = x - origin_x, dy = y - origin_y;
    qx = c * dx + s * dy;
    qy = (-s * dx + c * dy) / stretch;
}

void CombLattice::to_image(double qx, double qy, double& x, double& y) const {
    const double c = std::cos(theta), s = std::sin(theta);
    const double v = qy * stretch;
    x = origin_x + c * qx - s * v;
    y = origin_y + s * qx + c * v;
}

namespace {

void fill_content(CellSpec& c, const CombParams& p, double r_in, std::mt19937& rng) {
    const double u = uniform(rng, 0, 1);
    double acc = p.curled_larvae;
    auto offset = [&](double max_fraction) {
        const double r = max_fraction * r_in * std::sqrt(uniform(rng, 0, 1)), a = uniform(rng, 0, 2 * M_PI);
        c.ox = r * std::cos(a);
        c.oy = r * std::sin(a);
    };
    if (u < acc) {
        c.content = DistractorKind::CurledLarva;
        // From young larvae curled small at the bottom to grown ones touching the walls.
        c.tube = uniform(rng, 0.12, 0.35) * r_in;
        c.body = std::min(uniform(rng, 0.25, 0.55) * r_in, 1.05 * r_in - c.tube);
        c.gap_dir = uniform(rng, 0, 2 * M_PI);
        c.gap_half = uniform(rng, 0.25, 1.3);
        c.grey = uniform(rng, 150, 210);
        offset(0.15);
        return;
    }
    if (u < (acc += p.ring_larvae)) {
        c.content = DistractorKind::RingLarva;
        c.body = uniform(rng, 0.35, 0.75) * r_in;
        c.grey = uniform(rng, 150, 205);
        c.dimple = chance(rng, 0.25);
        offset(0.08);
        return;
    }
    if (u < (acc += p.capped)) {
        c.content = DistractorKind::CappedCell;
        c.grey = uniform(rng, 135, 185);
        c.body = uniform(rng, 0.15, 0.3) * p.px_per_mm;  // crevice width between wall and cap
        return;
    }
    if (u < (acc += p.pollen)) {
        c.content = DistractorKind::PollenCell;
        c.body = uniform(rng, 0.55, 0.95) * r_in;
        c.grey = uniform(rng, 85, 125);
        offset(0.2);
        return;
    }
    c.content = DistractorKind::EmptyCell;
    if (chance(rng, p.empty_glint)) {
        c.body = uniform(rng, 0.08, 0.2) * r_in;
        c.grey = uniform(rng, 120, 190);
        offset(0.3);
    }
}

DebrisSpec make_debris(DistractorKind kind, int width, int height, const CombParams& p, std::mt19937& rng) {
    const double mm = p.px_per_mm;
    DebrisSpec d;
    d.kind = kind;
    d.x = uniform(rng, 0, width - 1);
    d.y = uniform(rng, 0, height - 1);
    d.angle = uniform(rng, 0, M_PI);
    switch (kind) {
        case DistractorKind::DarkDebris:
            d.a = uniform(rng, 0.7, 1.8) * mm;
            d.b = d.a / uniform(rng, 1.0, 1.3);
            d.grey = uniform(rng, 25, 55);
            d.inner_grey = uniform(rng, 150, 220);
            d.spots = chance(rng, 0.7) ? 1 : 2;
            for (int s = 0; s < d.spots; ++s) {
                d.spot_r[s] = uniform(rng, 0.2, 0.5) * d.b / d.spots;
                const double r = uniform(rng, 0, 0.3) * d.b, a = uniform(rng, 0, 2 * M_PI);
                d.spot_x[s] = r * std::cos(a);
                d.spot_y[s] = r * std::sin(a);
            }
            break;
        case DistractorKind::BrightDebris:
            d.a = uniform(rng, 0.8, 2.0) * mm;
            d.b = d.a / uniform(rng, 1.0, 1.3);
            d.grey = uniform(rng, 30, 70);          // the rim
            d.inner_grey = uniform(rng, 170, 220);  // the face
            d.inner_fraction = 1 - uniform(rng, 0.15, 0.4);
            break;
        case DistractorKind::BeePart:
            d.a = uniform(rng, 1.0, 3.0) * mm;
            d.b = d.a / uniform(rng, 2.5, 4.0);
            d.grey = uniform(rng, 20, 50);
            break;
        case DistractorKind::Wing:
            d.a = uniform(rng, 3.0, 4.5) * mm;
            d.b = d.a * uniform(rng, 0.28, 0.38);
            d.grey = uniform(rng, 180, 210);
            d.inner_grey = d.grey - uniform(rng, 40, 70);  // veins
            d.opacity = uniform(rng, 0.25, 0.45);
            break;
        default:
            break;
    }
    return d;
}

}  // namespace

CombLayout lay_out_comb(int width, int height, const CombParams& params) {
    CombLayout L;
    L.width = width;
    L.height = height;
    L.params = params;
    std::mt19937 rng = random_stream(params.seed, Stream::Comb);

    CombLattice& g = L.lattice;
    g.spacing = params.cell_mm * params.px_per_mm;
    g.wall_half = 0.5 * params.wall_mm * params.px_per_mm;
    g.stretch = 1 + params.ellipticity;
    // Hexagons repeat every 60 degrees; combs are built with rows roughly horizontal.
    g.theta = uniform(rng, -0.2, 0.2);
    g.origin_x = uniform(rng, 0, g.spacing);
    g.origin_y = uniform(rng, 0, g.spacing);

    // Index range covering the image corners, with a margin for the neighbour search.
    double qmin_x = 1e300, qmax_x = -1e300, qmin_y = 1e300, qmax_y = -1e300;
    for (double cx : {0.0, width - 1.0})
        for (double cy : {0.0, height - 1.0}) {
            double qx, qy;
            g.to_lattice(cx, cy, qx, qy);
            qmin_x = std::min(qmin_x, qx);
            qmax_x = std::max(qmax_x, qx);
            qmin_y = std::min(qmin_y, qy);
            qmax_y = std::max(qmax_y, qy);
        }
    g.i0 = static_cast<int>(std::floor(qmin_x / g.spacing)) - 3;
    g.j0 = static_cast<int>(std::floor(qmin_y / g.row_height())) - 3;
    g.ni = static_cast<int>(std::ceil(qmax_x / g.spacing)) + 4 - g.i0;
    g.nj = static_cast<int>(std::ceil(qmax_y / g.row_height())) + 4 - g.j0;

    const double r_in = g.inner_radius();
    const double jitter = 0.05 * g.spacing;
    L.cells.resize(static_cast<std::size_t>(g.ni) * g.nj);
    for (int j = 0; j < g.nj; ++j)
        for (int i = 0; i < g.ni; ++i) {
            CellSpec& c = L.cells[static_cast<std::size_t>(j) * g.ni + i];
            const int jj = j + g.j0, ii = i + g.i0;
            c.qx = (ii + 0.5 * (jj & 1)) * g.spacing + uniform(rng, -jitter, jitter);
            c.qy = jj * g.row_height() + uniform(rng, -jitter, jitter);
            c.wall = uniform(rng, 150, 200);
            c.floor = uniform(rng, 40, 90);
            c.side_glow = uniform(rng, 20, 55);
            c.glow_decay = uniform(rng, 0.35, 0.7) * params.px_per_mm;
            c.light = uniform(rng, 0, 12);
            fill_content(c, params, r_in, rng);
        }

    const double area_100cm2 = width * height / (params.px_per_mm * params.px_per_mm) / 1e4;
    auto scatter = [&](DistractorKind kind, double density) {
        for (int n = poisson(rng, density * area_100cm2); n > 0; --n)
            L.debris.push_back(make_debris(kind, width, height, params, rng));
    };
    scatter(DistractorKind::DarkDebris, params.dark_debris);
    scatter(DistractorKind::BrightDebris, params.bright_debris);
    scatter(DistractorKind::BeePart, params.bee_parts);
    scatter(DistractorKind::Wing, params.wings);
    return L;
}

std::vector<Distractor> distractors_of(const CombLayout& L) {
    std::vector<Distractor> out;
    const CombLattice& g = L.lattice;
    const double r_in = g.inner_radius() * (1 + 0.5 * (g.stretch - 1));  // mean of the two axes, px
    for (const CellSpec& c : L.cells) {
        Distractor d;
        d.kind = c.content;
        g.to_image(c.qx, c.qy, d.x, d.y);
        if (d.x < -0.5 || d.y < -0.5 || d.x > L.width - 0.5 || d.y > L.height - 0.5) continue;
        d.radius = r_in;
        g.to_image(c.qx + c.ox, c.qy + c.oy, d.inner_x, d.inner_y);
        switch (c.content) {
            case DistractorKind::CurledLarva:
                d.inner_radius = c.body + c.tube;
                break;
            case DistractorKind::CappedCell:
                d.inner_radius = r_in - c.body;
                break;
            default:
                d.inner_radius = c.body;
                break;
        }
        out.push_back(d);
    }
    for (const DebrisSpec& s : L.debris) {
        Distractor d;
        d.kind = s.kind;
        d.x = d.inner_x = s.x;
        d.y = d.inner_y = s.y;
        d.radius = s.a;
        if (s.kind == DistractorKind::DarkDebris) {
            const double c = std::cos(s.angle), sn = std::sin(s.angle);
            d.inner_x = s.x + c * s.spot_x[0] - sn * s.spot_y[0];
            d.inner_y = s.y + sn * s.spot_x[0] + c * s.spot_y[0];
            d.inner_radius = s.spot_r[0];
        } else if (s.kind == DistractorKind::BrightDebris) {
            d.inner_radius = s.inner_fraction * s.a;
        }
        out.push_back(d);
    }
    return out;
}

}  // namespace whycomb::synth
