// Where the cells of a synthetic comb lie and what each holds: every random choice of the comb,
// made once from its seed, so the distractor list and the rendering agree by construction.
#pragma once

#include "whycomb/synth_comb.h"

#include <vector>

namespace whycomb::synth {

// One cell. Lengths are in lattice units (q-space px, see CombLattice) unless noted.
struct CellSpec {
    double qx = 0, qy = 0;  // jittered centre in lattice space
    DistractorKind content = DistractorKind::EmptyCell;
    // Shading of the cell itself, grey levels.
    double wall = 170;      // wax wall brightness
    double floor = 60;      // darkest interior
    double side_glow = 35;  // extra brightness of the inner wall faces, decaying inwards
    double glow_decay = 4;  // px
    double light = 8;       // one-sided illumination across the interior
    // The content (larva, cap, pollen, glint), centred at the cell centre + (ox, oy).
    double ox = 0, oy = 0;
    // Disc radius (ring larva, pollen, glint), curl radius (C larva) or crevice width (cap, px).
    double body = 0;
    double tube = 0;                   // half thickness of a C-shaped larva
    double gap_dir = 0, gap_half = 0;  // direction and half-angle of the C's opening, radians
    double grey = 0;                   // content brightness
    bool dimple = false;               // dark dot in the middle of a fully curled larva
};

// Debris and bee parts lying on the comb, in image px.
struct DebrisSpec {
    DistractorKind kind = DistractorKind::DarkDebris;
    double x = 0, y = 0, a = 0, b = 0, angle = 0;  // outer ellipse
    double grey = 0;                               // body brightness
    double opacity = 1;
    // Inner parts, grey `inner_grey`: the bright spots of dark debris, the bright face of bright
    // debris (inside a dark rim), the veins of a wing.
    int spots = 0;
    double spot_x[2] = {0, 0}, spot_y[2] = {0, 0}, spot_r[2] = {0, 0};  // relative to the centre, px
    double inner_grey = 0;
    double inner_fraction = 0;  // bright face radius / outer radius (bright debris)
};

// The lattice frame: image point p maps to q = S^-1 R(-theta) (p - origin), where cells are
// regular hexagons of spacing `spacing`; S stretches lattice y by `stretch`.
struct CombLattice {
    double origin_x = 0, origin_y = 0, theta = 0, stretch = 1, spacing = 42;
    double wall_half = 1.8;              // px
    int i0 = 0, j0 = 0, ni = 0, nj = 0;  // index range of the stored cells
    double row_height() const;
    void to_lattice(double x, double y, double& qx, double& qy) const;
    void to_image(double qx, double qy, double& x, double& y) const;
    double inner_radius() const { return 0.5 * spacing - wall_half; }  // of a cell, lattice px
};

struct CombLayout {
    int width = 0, height = 0;
    CombParams params;
    CombLattice lattice;
    std::vector<CellSpec> cells;  // nj rows of ni cells
    std::vector<DebrisSpec> debris;
    const CellSpec& cell(int i, int j) const {
        return cells[static_cast<std::size_t>(j - lattice.j0) * lattice.ni + (i - lattice.i0)];
    }
};

CombLayout lay_out_comb(int width, int height, const CombParams& params);
std::vector<Distractor> distractors_of(const CombLayout& layout);

}  // namespace whycomb::synth
