// A synthetic honeycomb as an infrared camera sees it through the glass of an observation hive,
// with the ground truth of everything on it that looks like a marker.
//
// Cells are slightly elliptical hexagons (a jittered hexagonal lattice, stretched) with bright
// wax walls and dark interiors shaded by their depth. Their contents are the classic false
// positives of a dark-ring/bright-centre detector (paper Sec. III-B): curled larvae (bright
// C-shapes), fully curled larvae (nearly concentric bright blobs in a dark cell), capped cells,
// pollen and empty cells, some with a bright glint at the bottom. Debris lies on top: dark discs
// with bright spots, bright discs with dark rims, dark elongated bee parts, and semi-transparent
// wings. Grey levels are those of the scene before the optics (ir_optics in the hive renderer).
#pragma once

#include "whycomb/marker_renderer.h"

#include <cstdint>
#include <vector>

namespace whycomb::synth {

enum class DistractorKind {
    EmptyCell,     // dark cell; some have a small bright glint at the bottom
    CurledLarva,   // bright C-shaped larva in a dark cell
    RingLarva,     // fully curled larva: a nearly concentric bright blob in a dark cell
    CappedCell,    // bright wax cap inside a thin dark crevice
    PollenCell,    // cell partly filled with mid-grey pollen
    DarkDebris,    // dark disc with one or two bright spots
    BrightDebris,  // bright disc with a dark rim
    BeePart,       // dark elongated blob (legs, heads, dead bees' remains)
    Wing,          // semi-transparent bright wing with veins
};
const char* to_string(DistractorKind kind);

// One cell or piece of debris, in the pixel-centre convention (image_view.h).
struct Distractor {
    DistractorKind kind = DistractorKind::EmptyCell;
    double x = 0, y = 0;              // centre of the dark part (cell interior, debris disc), px
    double radius = 0;                // its outer radius (cell interior, debris disc, half length), px
    double inner_x = 0, inner_y = 0;  // centre of the bright part inside it, px
    double inner_radius = 0;          // radius of the bright part (larva, cap, glint, spot); 0 = none
};

struct CombParams {
    double px_per_mm = 8.0;     // scale of the image; 8 px/mm puts half a comb in 1600x1200
    double cell_mm = 5.3;       // distance between neighbouring cell centres (worker brood cells)
    double wall_mm = 0.5;       // apparent wall thickness in infrared
    double ellipticity = 0.06;  // cells are stretched by 1 + ellipticity along one lattice axis
    // Fractions of the cells holding each content; the rest are empty.
    double curled_larvae = 0.18;
    double ring_larvae = 0.06;
    double capped = 0.25;
    double pollen = 0.06;
    double empty_glint = 0.3;  // fraction of the empty cells with a glint at the bottom
    // Pieces of debris on top of the cells, per 100 cm^2 of comb.
    double dark_debris = 5;
    double bright_debris = 4;
    double bee_parts = 4;
    double wings = 3;
    std::uint32_t seed = 1;
};

struct Comb {
    Canvas canvas;                        // grey levels 0..255, before the optics
    std::vector<Distractor> distractors;  // every cell, then every piece of debris
};

// Renders a width x height comb; the same parameters (seed included) give the same comb.
Comb render_comb(int width, int height, const CombParams& params);
// The distractors of that comb without rendering it (the same list as render_comb's).
std::vector<Distractor> comb_distractors(int width, int height, const CombParams& params);

}  // namespace whycomb::synth
