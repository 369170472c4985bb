// Printable markers: SVG stickers at an exact size in mm, sheets of them, and raster images.
//
// Every sticker uses the reference generator's layout (whycode_gen, see
// shared/reference/whycode-method.md Sec. 6) in its own units: an 1800-unit square centred on
// (900, 900) holding a white paper disc r = 899 with a thin black cutting circle and four 25-unit
// ticks at the square's edge midpoints, the black disc r = 700 and, for WhyCode, the white disc
// r = 420, one black path of code wedges (triangles from the centre to radius 650) and the white
// core r = 240; legacy WhyCon has a white disc r = 287 instead. The code follows
// marker_geometry.h, so a reference file and ours decode identically, with angle 0 as printed.
//
// Sizes always name the OUTER BLACK DIAMETER (2 R); the white margin adds 1800/1400 of it.
// Invalid arguments throw std::invalid_argument with a message that says what is allowed.
#pragma once

#include "whycomb/image_view.h"
#include "whycomb/marker_geometry.h"

#include <string>
#include <vector>

namespace whycomb {

struct SvgOptions {
    // ID table the id refers to (necklace.h); must match the detector's min_hamming.
    int min_hamming = 1;
    // "5-bit id 3" in the top-right corner of the sticker, outside the paper disc. It scales
    // with the marker (the reference's font size 44 of 1800), so it is legible from ~40 mm up.
    bool label = true;
    // A thin black cross on the centre (helps placing a marker by hand; the code is untouched).
    bool centre_cross = false;
    // The cutting circle on the paper disc's edge and the four ticks.
    bool cutting_guide = true;
    // Stroke width of the guide and the cross, mm as printed (capped on tiny markers so the
    // guide stays in the margin and the cross thin against the core).
    double guide_width_mm = 0.1;
};

// One sticker. The document is width = height = size_mm * 1800/1400 mm, viewBox 0 0 1800 1800,
// so the black disc r = 700 prints exactly size_mm across at 100 % scale. WhyCon ignores
// bits and id (pass any).
std::string marker_svg(MarkerFamily family, int bits, int id, double size_mm, const SvgOptions& options = {});

struct SheetOptions {
    int min_hamming = 1;         // as in SvgOptions
    double page_width_mm = 210;  // A4 portrait by default
    double page_height_mm = 297;
    double margin_mm = 10;  // kept free on every side of the page
    double gap_mm = 2;      // between neighbouring stickers (outside their paper discs)
    int copies = 1;         // each ID (or the WhyCon marker) this many times
    bool centre_cross = false;
    double guide_width_mm = 0.1;  // cutting circles and crosses, mm
    // Length of the printer-scaling check bar, mm, drawn in 10 mm (or 1 mm if shorter) steps.
    double scale_bar_mm = 50;
};

// A page of stickers in rows, each labelled with its ID underneath, a header naming the family,
// bits and size, and a scale bar to check that the printer did not rescale. The page is
// page_width_mm x page_height_mm with a viewBox in mm. `ids` empty = every ID of `bits`; for
// WhyCon `ids` must be empty and `copies` says how many. Throws when the stickers do not fit,
// saying how many would.
std::string marker_sheet_svg(MarkerFamily family, int bits, const std::vector<int>& ids, double size_mm,
                             const SheetOptions& options = {});

// The sticker as a grey image, black 0 on white 255, anti-aliased by draw_marker(): size_px is
// the outer black diameter in px, the image is round(size_px * 1800/1400) px square (the whole
// tile, white margin included, no cutting guide) with the marker centred and at angle 0.
// size_px must be 1..20000.
Image8 marker_image(MarkerFamily family, int bits, int id, int size_px, int min_hamming = 1);

// Sanity checks shared by the functions above: bits 2..8 and id 1..N of that table for WhyCode
// (nothing for WhyCon). Throws std::invalid_argument, e.g. "id 4 is out of range: 3 bits give
// IDs 1..2".
void check_marker_id(MarkerFamily family, int bits, int id, int min_hamming = 1);

}  // namespace whycomb
