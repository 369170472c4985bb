// Tunables of the WhyCode/WhyCon detector. Each says what it does, its unit and its trade-off;
// the element's property blurbs and docs/method.md mirror these texts. Defaults come from the
// measurements in docs/method.md.
#pragma once

#include "whycomb/marker_geometry.h"

namespace whycomb {

// Largest min_radius / max_radius accepted: larger than any marker a camera frame can hold; it
// bounds the search windows built from a radius.
constexpr double kMaxRadiusPx = 10000;

// Every number must be finite (validate() refuses NaN and infinities, whatever the field).
struct DetectorParams {
    // Marker family and code length. Markers of another family are not detected.
    MarkerFamily family = MarkerFamily::WhyCode;
    // WhyCode code bits (2..8). More bits give more IDs but need larger markers to decode.
    int bits = 2;
    // Minimum Hamming distance of the ID table (1 = all aperiodic words, as the reference default).
    int min_hamming = 1;

    // Most markers reported per frame. The search stops once this many are found.
    int max_markers = 1;

    // Smallest pixel count of either segment (ring, centre). Lower finds tinier markers but
    // examines more noise blobs.
    int min_segment_pixels = 8;
    // Largest outer semi-axis considered, px. Bounds the work spent on large dark regions
    // and rejects comb structures bigger than any marker. 0 = image size; at most 10000.
    double max_radius = 0;

    // Area-ratio test: |N_ring / (expected_ratio * N_centre) - 1| must stay below this.
    // Larger tolerates blur and heavy tilt on small markers; smaller rejects more blobs.
    double area_ratio_tolerance = 0.5;
    // Concentricity test on the centroids of the centre segment and the filled disc:
    // |offset| <= abs + ratio * outer diameter, per axis. WhyCode's code teeth move the centre
    // segment's centroid by up to 0.16 R, so the ratio cannot go much below 0.1.
    double concentricity_abs_px = 1.5;
    double concentricity_ratio = 0.12;
    // Circularity of ring and centre together: |pi*a*b / N - 1| below this (Eq. 5 of the
    // WhyCon paper). Small markers are digitised coarsely and need more tolerance.
    double circularity_tolerance = 0.12;

    // The inner-segment false-positive filter (paper Sec. III-B; see inner_filter.h).
    bool inner_filter = true;
    // Accepted range of d, the squared canonical radius of the centre segment's outermost pixel.
    // 0 selects the family's measured default (see docs/method.md).
    double inner_d_min = 0;
    double inner_d_max = 0;
    // Markers whose outer semi-major axis (the radius, unchanged by tilt) is below this are
    // rejected, px (paper: 10). Lower keeps smaller markers; higher rejects more small debris.
    // 0..10000.
    double min_radius = 5.0;

    // Radial structure check (marker_profile.h): lowest fraction of core samples that must be
    // bright and of ring samples that must be dark. 0 disables it. Higher rejects more comb
    // cells with curled larvae; lower tolerates specks of dirt on the marker.
    double min_profile = 0.8;
    // Outer-edge roundness (marker_profile.h): the edge's RMS deviation from the fitted ellipse
    // may be at most edge_rms_abs + edge_rms_px / radius (in radii). Printed discs stay near
    // 0.003-0.02, hexagonal comb cells near 0.04; small markers digitise coarsely.
    double edge_rms_abs = 0.005;
    double edge_rms_px = 0.3;

    // Read the ID and orientation from the code teeth (WhyCode only).
    bool decode_id = true;
    // Lowest decision margin of the code reader (0..1, a fraction of the marker's contrast) for
    // an ID to be reported; below it the ID is 0.
    double min_code_confidence = 0.15;
    // Reject WhyCode candidates whose code annulus shows no readable code. Comb cells with
    // fully curled larvae and legacy WhyCon markers have the right rings but no teeth; costs
    // recall only on markers too small or blurred to read.
    bool require_code = true;
    // Code consistency (with require_code): the centre segment's centroid must sit where the read
    // code and angle put it, within abs + ratio * radius px. A misread texture puts it elsewhere.
    double code_residual_abs_px = 0.7;
    double code_residual_ratio = 0.02;
    // Code purity (with require_code): on every sampling radius, the worst half-cell must come
    // close to the printed black or white (0..1, against the ring and core levels). Required:
    // 1 - code_purity_px / b, at least min_code_purity and at most 0.7 (b = semi-minor axis,
    // px), since small or tilted markers blur their teeth. Bright blobs off the centre of a comb
    // cell shade the annulus half and half but fail it on some radius.
    double min_code_purity = 0.25;
    double code_purity_px = 6.5;
    // A code both impure and ambiguous (purity below weak_code_purity and confidence below
    // weak_code_confidence) is rejected even where the size-dependent limits above allow each,
    // for codes of 2 or 3 bits: small dark debris with an off-centre bright speck reads like
    // that, small markers rarely. (Longer codes are verification enough, and small markers with
    // many bits read weakly.)
    double weak_code_purity = 0.5;
    double weak_code_confidence = 0.7;
    // Full-frame search: split a ring from a dark neighbour it touches (a worker leaving the
    // marker). When a dark segment fails as a ring, each hole of it is tried as the white
    // centre, with the ring inside the outer edge found on rays from it. Finds a marker whose
    // ring runs into a worker's body in the first frame of a shot; makes a full-frame search
    // about 2.5 times as costly (docs/evaluation.md, Speed).
    bool split_touching_rings = true;
    // A split ring whose neighbour also covers part of the white centre is verified from its
    // fitted outer edge, the code and the print where that edge was seen
    // (Detection::visible_rays). Both must read more clearly than a whole marker's need to: a
    // half-seen comb structure reads a masked print of up to about 0.86 (docs/evaluation.md).
    bool accept_partly_covered = true;
    double covered_min_print = 0.9;            // print and code-annulus correlation (appearance.h)
    double covered_min_rim = 0.5;              // the sticker's edge on the thorax (appearance.h)
    double covered_min_code_confidence = 0.9;  // code_reader.h
    double covered_min_code_purity = 0.8;
    // When the cover also hides teeth that the whole code's reading needs, the code is read where
    // the rim is seen (CodeReader::read with visible_rays): the correlation there must beat any
    // other ID or rotation by covered_min_visible_code_confidence, and the seen half-cells reach
    // covered_min_code_purity. The print test above then decides (docs/evaluation.md). Such a
    // reading tells a followed marker's angle, not a marker from a look-alike, so it is tried
    // only for a candidate within 30 % of the radius of a search hint (SearchHint::radius): the
    // markers a tracker follows. Without hints it is never tried.
    bool read_visible_code = true;
    double covered_min_visible_code_confidence = 0.3;
    // Replace the binary centroid by an edge-weighted sub-pixel centre. Costs O(marker area).
    bool subpixel_refine = true;
    // Fill Detection::appearance, teeth_appearance and rim_step (appearance.h, 0.05 ms per
    // detection). Off: they are NaN; a tracker measures them only for the detections it may
    // acquire.
    bool measure_appearance = true;

    // Thresholds tried in one frame before giving up (the adaptive sweep of the reference tries
    // one per frame). More recovers faster from lighting changes; each try of a full-frame
    // search costs one pass over the image.
    int threshold_attempts = 4;
    // Threads a full-frame search runs its threshold passes on (0: one per core), at most
    // threshold_attempts. The result is the same for any number; each thread keeps its own
    // scratch: a label image (one byte per pixel) and the full-frame segmentation's run store
    // (about three bytes per pixel; docs/method.md).
    int threads = 0;
    // A tracked marker is first searched in a window of this many outer radii around its last
    // position before the whole frame is scanned. 1..100.
    double local_window_radii = 3.0;
    // Pixel step of the full-frame scan for seeds. 0 = automatic from min_radius (the ring of
    // the smallest accepted marker is always hit). 1 scans every pixel.
    int scan_step = 0;
};

}  // namespace whycomb
