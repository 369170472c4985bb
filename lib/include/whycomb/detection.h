// What the detector reports for one marker.
#pragma once

#include <cstdint>

namespace whycomb {

// An ellipse in image coordinates (pixel-centre convention, see image_view.h).
struct Ellipse {
    double x = 0, y = 0;   // centre, px
    double a = 0, b = 0;   // semi-major and semi-minor axes, px (a >= b)
    double axis_angle = 0; // direction of the major axis, radians in image coordinates
};

struct Detection {
    Ellipse outer;            // the whole marker (black disc), from the filled disc's moments
    double x = 0, y = 0;      // sub-pixel centre, px (refined when enabled; else outer.x/y)
    int id = 0;               // 1..N from the necklace table; 0 when no code was read
    double angle = 0;         // marker orientation, radians, image coordinates (x right, y down)
    double id_confidence = 0; // 0..1: decision margin of the code reader
    double radius() const { return outer.a; }  // outer semi-major axis, px

    // Diagnostics of the segmentation, useful for tuning and for the sidecar outputs.
    int threshold = 0;             // the segmentation threshold that found it (image units)
    double inner_d = 0;            // Eq. 2 of the paper in our normalisation (see inner_filter.h)
    double area_ratio = 0;         // ring/centre pixel ratio over the family's ideal (1 = ideal)
    double circularity = 0;        // pi*a*b over the disc's pixel count (1 = ideal ellipse)
    double centre_offset = 0;      // centre segment's centroid offset from the disc's, in radii
    double code_residual = 0;      // centre segment's centroid against the one the read code
                                   // implies, in radii (code_reader.h)
    double code_purity = 0;        // worst half-cell's closeness to printed black/white, 0..1
    double core_bright = 0;        // radial structure check (marker_profile.h)
    double ring_dark = 0;
    double edge_rms = 0;           // outer edge's deviation from the ellipse, in radii
    double contrast = 0;           // (mean white - mean black) / full scale
    double appearance = 0;         // correlation with the ideal print of the read code, -1..1,
    double teeth_appearance = 0;   // and of its code annulus alone (appearance.h)
    double rim_step = 0;           // the sticker's cut edge (appearance.h)
    std::int64_t outer_pixels = 0; // pixels of the dark ring segment (with the code teeth)
    std::int64_t inner_pixels = 0; // pixels of the bright centre segment
    // Of 32 directions from the centre (bit k: image angle 2 pi k / 32, x right, y down; see
    // visible_ray() in appearance.h), those in which the marker's rim was seen: all for a whole
    // marker, fewer for one found with a worker covering part of it (detector_params.h,
    // accept_partly_covered). Its appearance
    // fields and edge_rms then cover only those directions, and area_ratio, circularity,
    // centre_offset and code_residual, which the cover would falsify, are NaN.
    std::uint32_t visible_rays = 0xffffffffu;
    bool partly_covered() const { return visible_rays != 0xffffffffu; }
    // The cover also hid teeth that the whole code's reading needs, so the code was read only in
    // those directions (read_visible_code): enough to tell a followed marker's ID and angle, not
    // to tell a new marker from a look-alike (Tracker).
    bool code_read_where_seen = false;
};

}  // namespace whycomb
