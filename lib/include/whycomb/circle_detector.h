// The WhyCode/WhyCon detector: threshold segmentation by flood fill, candidate tests, ellipse
// from second moments, the inner-segment filter and the code reader.
//
// Stages for one candidate (see docs/method.md):
//   dark seed -> fill the dark ring (lazy thresholding, span fill) -> size test
//   -> fill the bright centre from the ring's centroid -> enclosure, area-ratio and
//   concentricity tests -> ellipse of ring + centre (Eigen 2x2 eigen-decomposition)
//   -> circularity test -> inner-segment filter -> ID and angle -> sub-pixel centre
//   -> next threshold = mean of ring and centre brightness.
//
// Pixels are classified only when a scan or a fill reaches them, and the label buffer is stamped
// with a pass number instead of being cleared, so a marker found near its last position costs
// O(marker area) whatever the frame size. The caller's image is never written.
#pragma once

#include "whycomb/code_reader.h"
#include "whycomb/detection.h"
#include "whycomb/detector_params.h"
#include "whycomb/image_view.h"
#include "whycomb/segment.h"

#include <cstdint>
#include <memory>
#include <vector>

namespace whycomb {

// Where to look first: the last known state of a marker.
struct SearchHint {
    double x = 0, y = 0;  // last centre, px
    double radius = 0;    // last outer semi-major axis, px
    int threshold = -1;   // last successful threshold, -1 = unknown
};

// Work counters of the last detect() call: what the search touched, and why candidates failed.
struct DetectorStats {
    std::int64_t pixels_classified = 0;  // threshold comparisons (each reads one pixel)
    std::int64_t pixels_filled = 0;      // pixels added to segments
    std::int64_t passes = 0;             // threshold passes (local or full frame)
    std::int64_t full_frame_passes = 0;
    std::int64_t candidates = 0;         // dark segments examined as rings
    std::int64_t rejected_size = 0, rejected_no_centre = 0, rejected_area_ratio = 0,
                 rejected_concentricity = 0, rejected_circularity = 0, rejected_inner_filter = 0,
                 rejected_radius = 0, rejected_profile = 0, rejected_code = 0, rejected_duplicate = 0;
    std::int64_t accepted = 0;
    std::int64_t split_rings = 0;        // of those, rings split from a touching dark neighbour
    std::int64_t partly_covered = 0;     // of those, with part of the centre covered too
    std::int64_t visible_code = 0;       // of those, with the code read only where the rim shows
    std::int64_t circle_rims = 0;        // split rings whose rim, seen part of the way round, was fitted as a circle
    void clear() { *this = DetectorStats{}; }
    DetectorStats& operator+=(const DetectorStats& o);
};

// The rows a full-frame search reads: begin .. end - 1 (end -1: to the last row). Segments are
// cut at its edges, so only a marker whose ring lies wholly inside is found.
struct RowBand {
    int begin = 0;
    int end = -1;
};

class CircleDetector {
public:
    explicit CircleDetector(const DetectorParams& params = {});
    ~CircleDetector();
    CircleDetector(CircleDetector&&) noexcept;
    CircleDetector& operator=(CircleDetector&&) noexcept;

    const DetectorParams& params() const;
    // Throws std::invalid_argument on values out of range (bits, tolerances, counts).
    void set_params(const DetectorParams& params);

    // Finds up to params().max_markers markers into `out` (cleared first). Each hint is searched
    // locally first; the whole frame is scanned only while markers are still missing and
    // `full_frame` allows it. Empty or degenerate images give no detection.
    void detect(const ImageView& image, const std::vector<SearchHint>& hints,
                std::vector<Detection>& out, bool full_frame = true);
    std::vector<Detection> detect(const ImageView& image, const std::vector<SearchHint>& hints = {});
    // The same with the full-frame sweep cut to at most `max_passes` thresholds (>= 1): a quick
    // look at the whole frame, for a tracker that only checks whether a marker jumped. With
    // `split_rings` false this call splits no ring from a touching neighbour
    // (params().split_touching_rings): a tracker that holds its marker needs none.
    void detect(const ImageView& image, const std::vector<SearchHint>& hints, std::vector<Detection>& out,
                bool full_frame, int max_passes, bool split_rings = true, int marker_threshold = -1,
                RowBand rows = {});
    // `marker_threshold` (>= 0): the level the followed marker was last detected at. When the
    // full-frame search's start (the threshold of its last detection, which may be a look-alike's)
    // has drifted two sweep steps or more from it, that level is tried second. `rows`: the band
    // the full-frame search reads (the hints are searched wherever they are).

    // Local search only: around the hint, at its threshold and then the sweep. No full frame.
    bool detect_near(const ImageView& image, const SearchHint& hint, Detection& out);

    const DetectorStats& stats() const;

    // The threshold the next full-frame search starts from (image units).
    int global_threshold() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

// Checks the parameters; returns an empty string when valid, else what is wrong.
std::string validate(const DetectorParams& params);

// The code purity a candidate with this semi-minor axis (px) must reach (detector_params.h).
double required_purity(const DetectorParams& params, double semi_minor);

}  // namespace whycomb
