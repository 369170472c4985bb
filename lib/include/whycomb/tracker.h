// The queen tracker: per-frame results from the detector, the convolution tracker or their
// fusion (the WhyComb method, paper Fig. 7), with an honest state per followed marker.
//
// One Tracker follows up to `max_markers` markers through a sequence of frames. process() takes a
// view of the frame (zero copy) and returns the frame's result; the tracker keeps its buffers
// between frames, so steady-state processing does not allocate.
#pragma once

#include "whycomb/circle_detector.h"
#include "whycomb/detector_params.h"
#include "whycomb/print_span.h"
#include "whycomb/image_view.h"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace whycomb {

enum class Method {
    WhyCode,      // detector and filter only
    Convolution,  // convolution tracker only, initialised by the first detection (paper baseline)
    WhyComb,      // detections re-initialise the convolution tracker; honest `lost` state
};
const char* to_string(Method m);
bool parse_method(const std::string& s, Method& out);

enum class TrackState {
    Detected,  // the detector found and accepted the marker in this frame
    Tracked,   // the convolution tracker followed it from the last position
    Lost,      // no trustworthy position in this frame
};
const char* to_string(TrackState s);

// The detector settings a tracker starts from: more thresholds per frame than for still images,
// since a marker hidden in the first frames must be found as soon as it shows, and association
// (same ID, size, reading quality, motion) keeps the look-alikes that more tries find away.
inline DetectorParams tracking_detector_params() {
    DetectorParams d;
    d.threshold_attempts = 6;
    d.measure_appearance = false;  // the tracker measures it for the detections it may acquire
    return d;
}

// Most bands a full-frame search may be cut into (TrackerParams::search_bands).
constexpr int kMaxSearchBands = 64;

// Every number must be finite (validate() refuses NaN and infinities, whatever the field).
struct TrackerParams {
    Method method = Method::WhyComb;
    DetectorParams detector = tracking_detector_params();
    // Follow only the marker with this ID (1..N); 0 follows any marker.
    int target_id = 0;
    // Markers followed at once (slots in the result). The detector's max_markers is raised to it.
    int max_markers = 1;
    // Convolution search window half-size, in marker radii around the predicted position.
    double search_window = 2.0;
    // Lowest match score for the kernel to hold a marker (0..1). For the fusion it is the
    // fraction of the marker's outer edge still seen (edge_tracker.h); for the convolution
    // baseline the correlation coefficient (conv_tracker.h), which the baseline never rejects.
    // Higher declares `lost` sooner under occlusion; lower drifts onto the comb.
    double min_correlation = 0.2;
    // Frames a marker may stay `tracked` without any detection before it is declared `lost`.
    // Bounds the drift of a fully hidden marker. Under the fusion a plain view of it (the edge
    // kernel's score >= 0.65 and clearly its print, >= 0.6) also starts the count over: fog and
    // defocus can keep the detector off a marker in view for longer.
    int lost_after = 300;
    // Fastest plausible motion of a hidden marker, in marker radii per frame. A lost marker is
    // re-acquired only within the window grown by this much per frame since it was last seen,
    // so look-alikes elsewhere on the comb are not taken for it. 0 = anywhere at once; at most 100.
    double max_speed = 0.5;
    // A full-frame search every this many frames even while every marker is held, so a track
    // that started on a look-alike gives way to a marker that reads far better. 0 = never
    // (tracking then costs only local searches; a full search costs one pass over the frame).
    int rescan_interval = 25;
    // Full-frame searches (a lost marker, a rescan, the look after a local miss) read one of
    // this many overlapping bands of rows per frame, in turn, instead of the whole frame: such a
    // frame costs about 2 / (search_bands + 1) of a full search, for a live camera that must
    // keep up while the queen is lost, and a marker that comes into view is found
    // within search_bands frames instead of at once. A marker larger than
    // height / (search_bands + 1) across may be missed. 1 = the whole frame every time.
    int search_bands = 1;
    // What a detection must look like to start a track, or to move one beyond the motion gate
    // (after a loss, a cut or a camera move), where a look-alike is likelier than the marker
    // (appearance.h). min_appearance: correlation with the ideal print of the read code.
    // min_rim_step: the step from the sticker's paper to the queen's darker thorax, in units of
    // the print's contrast; comb cells that pass every other test give none, however clearly
    // they read; 0 turns the rim test off (markers printed on a larger white sheet). Detections
    // next to a held marker need neither. min_print_span: how much of the grey range around it
    // (1.5-4 radii) its white-black difference must span (print_span.h); a capped cell that reads
    // like a print spans a fraction of it; 0 turns the test off.
    double min_appearance = 0.8;
    double min_rim_step = 0.15;
    double min_print_span = kMinPrintSpan;
};
// Empty when valid, else what is wrong.
std::string validate(const TrackerParams& params);

struct MarkerResult {
    int slot = 0;                 // 0..max_markers-1, stable while the marker is followed
    int id = 0;                   // code ID, 0 when not read (yet)
    TrackState state = TrackState::Lost;
    double x = 0, y = 0;          // centre, px (pixel-centre convention); meaningless when lost
    double angle = 0;             // orientation, radians, image coordinates
    double a = 0, b = 0;          // outer semi-axes, px
    double axis_angle = 0;        // major axis direction, radians
    double confidence = 0;        // 0..1: detection quality, or the correlation when tracked
    int frames_since_detection = 0;
};

struct FrameResult {
    std::uint64_t frame = 0;          // counts from 0 since the last reset
    Method method = Method::WhyComb;
    std::vector<MarkerResult> markers;  // one per slot in use, in slot order
};

class Tracker {
public:
    explicit Tracker(const TrackerParams& params = {});
    ~Tracker();
    Tracker(Tracker&&) noexcept;
    Tracker& operator=(Tracker&&) noexcept;

    const TrackerParams& params() const;
    // Applies new parameters; throws std::invalid_argument when invalid. Tracks survive
    // changes that keep their meaning (thresholds, windows); a new family, code length or
    // method resets them.
    void set_params(const TrackerParams& params);

    // Processes the next frame. A frame of another size than the last one resets the tracks.
    const FrameResult& process(const ImageView& frame);
    // Forgets all tracks and restarts frame numbering (seek, flush, discontinuity).
    void reset();

    const FrameResult& last() const;
    const DetectorStats& detector_stats() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace whycomb
