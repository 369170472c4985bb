#include "whycomb/tracker.h"

#include "whycomb/appearance.h"
#include "whycomb/body_tracker.h"
#include "whycomb/comb_lattice.h"
#include "whycomb/conv_tracker.h"
#include "whycomb/court_flow.h"
#include "whycomb/edge_chains.h"
#include "whycomb/edge_tracker.h"
#include "whycomb/position_buffer.h"
#include "whycomb/print_span.h"
#include "whycomb/necklace.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace whycomb {

const char* to_string(Method m) {
    switch (m) {
    case Method::WhyCode: return "whycode";
    case Method::Convolution: return "convolution";
    case Method::WhyComb: return "whycomb";
    }
    return "?";
}

bool parse_method(const std::string& s, Method& out) {
    if (s == "whycode") { out = Method::WhyCode; return true; }
    if (s == "convolution") { out = Method::Convolution; return true; }
    if (s == "whycomb") { out = Method::WhyComb; return true; }
    return false;
}

const char* to_string(TrackState s) {
    switch (s) {
    case TrackState::Detected: return "detected";
    case TrackState::Tracked: return "tracked";
    case TrackState::Lost: return "lost";
    }
    return "?";
}

std::string validate(const TrackerParams& p) {
    std::string e = validate(p.detector);
    if (!e.empty()) return e;
    const std::pair<const char*, double> numbers[] = {
        {"search_window", p.search_window}, {"min_correlation", p.min_correlation},
        {"max_speed", p.max_speed},         {"min_appearance", p.min_appearance},
        {"min_rim_step", p.min_rim_step},   {"min_print_span", p.min_print_span},
    };
    for (const auto& [name, v] : numbers)
        if (!std::isfinite(v)) return std::string(name) + " must be a finite number, got " + std::to_string(v);
    if (p.target_id < 0) return "target_id must be >= 0";
    if (p.max_markers < 1 || p.max_markers > 64) return "max_markers must be 1..64";
    if (!(p.search_window >= 0.5 && p.search_window <= 20)) return "search_window must be 0.5..20 radii";
    if (!(p.min_correlation >= 0 && p.min_correlation <= 1)) return "min_correlation must be 0..1";
    if (p.lost_after < 0) return "lost_after must be >= 0";
    if (!(p.max_speed >= 0 && p.max_speed <= 100)) return "max_speed must be 0..100 radii per frame";
    if (p.rescan_interval < 0) return "rescan_interval must be >= 0";
    if (p.search_bands < 1 || p.search_bands > kMaxSearchBands)
        return "search_bands must be 1.." + std::to_string(kMaxSearchBands);
    if (!(p.min_appearance >= -1 && p.min_appearance <= 1)) return "min_appearance must be -1..1";
    if (!(p.min_rim_step >= 0 && p.min_rim_step <= 2)) return "min_rim_step must be 0..2";
    if (!(p.min_print_span >= 0 && p.min_print_span <= 1)) return "min_print_span must be 0..1";
    return {};
}

namespace {

constexpr int kCourtWindow = 4;        // frames over which the court must walk (court_flow.h)
constexpr int kCourtDriftWindow = 12;  // frames over which it must not drift off (drift())

// The last offsets of a held queen's patch from the held place (Impl::patch_leaves()).
struct PatchOffsets {
    static constexpr int kFrames = 4;
    std::array<double, kFrames> dx{}, dy{};
    int count = 0;
    void add(double x, double y) {
        dx[static_cast<std::size_t>(count % kFrames)] = x;
        dy[static_cast<std::size_t>(count % kFrames)] = y;
        ++count;
    }
    bool full() const { return count >= kFrames; }
    // The length of their mean, px: an offset held one way, not a jitter about the place.
    double mean_offset() const {
        double sx = 0, sy = 0;
        for (int k = 0; k < kFrames; ++k) {
            sx += dx[static_cast<std::size_t>(k)];
            sy += dy[static_cast<std::size_t>(k)];
        }
        return std::hypot(sx, sy) / kFrames;
    }
};

// What a hold has seen of her court: its steps and the held place's moves, each summed frame
// by frame, as a ring of the last kCourtDriftWindow + 1 sums, and whether they walked.
struct CourtPath {
    static constexpr int kRing = kCourtDriftWindow + 1;
    enum Axis { CourtX, CourtY, HeldX, HeldY, kAxes };
    std::array<double, kAxes * kRing> sums{};
    int frames = 0;       // frames measured in this hold
    bool walks = false;   // they walked in the last kCourtWindow frames
    int seen = 0;         // consecutive frames they were measured in
    bool drifted = false; // drift() reached kCourtDriftRadii in this hold
    // The sum `back` frames before the newest (0 before the hold's first frame), one axis.
    double sum(int back, int axis) const {
        const int f = frames - 1 - back;
        return f < 0 ? 0.0 : sums[static_cast<std::size_t>(kAxes * (f % kRing) + axis)];
    }
    // A frame's court step; the held place stays until moved().
    void add(double dx, double dy) {
        const std::array<double, kAxes> next = {sum(0, CourtX) + dx, sum(0, CourtY) + dy, sum(0, HeldX), sum(0, HeldY)};
        std::copy(next.begin(), next.end(), sums.begin() + kAxes * (frames % kRing));
        ++frames;
    }
    // The held place moved with them this frame.
    void moved(double dx, double dy) {
        sums[static_cast<std::size_t>(kAxes * ((frames - 1) % kRing) + HeldX)] += dx;
        sums[static_cast<std::size_t>(kAxes * ((frames - 1) % kRing) + HeldY)] += dy;
    }
    // Their sum over the last `window` frames, one axis.
    double over(int window, int axis) const { return sum(0, axis) - sum(window, axis); }
    // How far they walked in the last kCourtWindow frames, px.
    double walked() const { return std::hypot(over(kCourtWindow, CourtX), over(kCourtWindow, CourtY)); }
    // How far they went in the last kCourtDriftWindow frames without the held place, px.
    double drift() const {
        return std::hypot(over(kCourtDriftWindow, CourtX) - over(kCourtDriftWindow, HeldX),
                          over(kCourtDriftWindow, CourtY) - over(kCourtDriftWindow, HeldY));
    }
    // How far they have moved the held place in this hold, px.
    double led() const { return std::hypot(sum(0, HeldX), sum(0, HeldY)); }
    // How far they went in this whole hold without the held place, px.
    double strayed() const { return std::hypot(sum(0, CourtX) - sum(0, HeldX), sum(0, CourtY) - sum(0, HeldY)); }
};

// One followed marker: the paper's position buffer plus the convolution kernel.
struct Slot {
    bool active = false;      // has ever been initialised by a detection (and not dropped)
    MarkerResult r;           // last result
    double vx = 0, vy = 0;    // velocity, px per frame
    int threshold = -1;
    double quality = 0;       // how clearly the marker itself reads (quality()), slowly decaying max,
                              // relaxed while the marker is lost (the light may change meanwhile)
    double peak_quality = 0;  // the same, not relaxed: what a replacement must beat
    double best_print = NAN;  // the most its print has looked like the ideal one (appearance.h),
                              // measured where a track starts or jumps and in full-frame searches
    ConvTracker conv;         // the paper's intensity kernel (the convolution baseline)
    EdgeRingTracker edge;     // the occlusion-robust edge kernel (the fusion)
    int lost_frames = 0;      // consecutive lost frames: how long since it was last seen
    int frames_unseen = 0;    // frames since a detection or a plain view of it (lost_after)
    BodyTracker body;         // the queen's surroundings, for frames with the marker hidden
    ConvMatch body_now;       // where they are in the current frame (once body_checked)
    bool body_checked = false;
    int hidden_frames = 0;    // consecutive frames followed by the body alone
    int sliding_frames = 0;   // consecutive held frames whose surroundings slid on (kSlideRadii)
    int dipped_frames = 0;    // consecutive held frames whose surroundings matched under kBodyScore
    double hide_x = 0, hide_y = 0;  // where the marker was when the body alone took over
    bool held_still = false;        // the last report was that place, she resting there
    double hide_vx = 0, hide_vy = 0;  // and its velocity then, px per frame (trail.velocity())
    double hide_speed() const { return std::hypot(hide_vx, hide_vy); }
    double hide_speed_error = 0;      // its standard error (PositionBuffer::velocity_error())
    double body_along = 0;          // how far the body patch has moved that way since, px
    double body_across = 0;         // and across it (she turned under the cover), px
    CourtFlow court;                // her body and court around a held place (court_flow.h)
    CourtPath court_path;           // and how they moved in this hold
    PatchOffsets patch_offsets;     // where her patch matched off the held place, last frames
    bool patch_left = false;        // it kept off it one way: she may have walked off (patch_leaves())
    PositionBuffer trail;  // the last reported positions (the paper's position buffer)
    double gone_vx = 0, gone_vy = 0;  // its velocity when it was lost (trail.velocity()) ...
    double gone_speed_error = 0;      // ... and that velocity's standard error
    bool cut = false;         // lost because the view around it changed (a cut, a camera move)
    EdgeChains chains;        // faint edges around it while lost (edge_chains.h) ...
    bool chain_led = false;   // ... and whether it is followed by the one that walked steadily
    // A marker seen in part beyond the motion gate that did not read clearly, waiting for the
    // next frame to read there again (Impl::seen_twice()): where it was, and in which frame
    // (0: none waits; frames count from 1 while one is processed).
    double seen_jump_x = 0, seen_jump_y = 0;
    std::uint64_t seen_jump_frame = 0;
};

}  // namespace

struct Tracker::Impl {
    TrackerParams p;
    CircleDetector detector;
    int marker_threshold = -1;  // threshold of the last accepted detection of a followed marker
    Necklace necklace{2};                  // the ID table, for the appearance of read codes
    const ImageView* frame_image = nullptr;  // the frame being processed
    std::vector<Slot> slots;
    FrameResult result;
    std::uint64_t frame = 0;
    int width = 0, height = 0;
    std::vector<SearchHint> hints;
    mutable std::vector<Detection> dets;  // this frame's; their appearance is measured on demand
    mutable std::vector<double> lattice_of;  // own_size_lattice() of each, measured on demand
    std::vector<char> used;
    bool searched_whole_frame = false;  // this frame's detections come from a full-frame search
    unsigned band_turn = 0;             // full-frame searches so far, for the band each reads
    std::vector<std::size_t> ranked, standing_out;  // start_tracks()' candidates

    explicit Impl(const TrackerParams& params)
        : p(checked(params)), detector(detector_params(p)), necklace(p.detector.bits, p.detector.min_hamming) {
        slots.resize(static_cast<std::size_t>(p.max_markers));
    }

    static TrackerParams checked(const TrackerParams& params) {
        const std::string e = validate(params);
        if (!e.empty()) throw std::invalid_argument(e);
        return params;
    }

    static DetectorParams detector_params(const TrackerParams& p) {
        DetectorParams d = p.detector;
        // A few candidates beyond the followed markers, so that look-alikes found first in the
        // scan do not hide the marker: association picks among them.
        d.max_markers = std::max(d.max_markers, p.max_markers + kSpareCandidates);
        // Without the IDs in the detections the tracker cannot draw the read code's print.
        if (!d.decode_id) d.measure_appearance = true;
        return d;
    }

    static constexpr int kSpareCandidates = 8;

    void reset() {
        for (Slot& s : slots) s = Slot{};
        marker_threshold = -1;
        frame = 0;
        band_turn = 0;
        result = FrameResult{};
    }

    void configure(const TrackerParams& params) {
        checked(params);
        const bool incompatible = params.method != p.method || params.detector.family != p.detector.family ||
                                  params.detector.bits != p.detector.bits || params.max_markers != p.max_markers ||
                                  params.target_id != p.target_id;
        p = params;
        detector.set_params(detector_params(p));
        necklace = Necklace(p.detector.bits, p.detector.min_hamming);
        if (incompatible) {
            slots.assign(static_cast<std::size_t>(p.max_markers), Slot{});
        }
    }

    bool id_acceptable(int id) const { return p.target_id == 0 || id == p.target_id || id == 0; }

    // How much a detection looks like a printed marker: its contrast and how clearly its code
    // reads. Picks the marker among look-alikes when nothing is followed yet.
    static double quality(const Detection& d) { return d.contrast * (0.5 + 0.5 * d.id_confidence); }

    // Whether a detection can be the marker a slot follows: the same ID when both are read, a
    // similar size, and a reading quality not far below the marker's own (`min_quality` of it).
    bool same_marker(const Slot& s, const Detection& d, double min_quality, double size_tolerance = kSizeTolerance) const {
        if (s.r.id != 0 && d.id != 0 && d.id != s.r.id) return false;
        if (s.r.a > 0 && std::abs(d.outer.a / s.r.a - 1.0) > size_tolerance) return false;
        if (s.quality > 0 && quality(d) < min_quality * s.quality) return false;
        return true;
    }
    static constexpr double kSizeTolerance = 0.3;   // marker radius may change by tilt and zoom
    // A jump across the frame keeps the camera and its scale: the queen's detected radius stays
    // within -8..+3 % of the printed one (`falsepos` seed 1, `occluded` seed 4), while a ring of
    // debris with a leg across it, 0.75-0.8 of her size, read as her code after a cut to a shot
    // without her (unseen `falsepos` seed 15).
    static constexpr double kFarSizeTolerance = 0.15;
    // ... and its view of the marker: her outline's axis ratio changes only as her thorax tilts
    // (0.93-1.0 in 102 jumps and re-acquisitions of a lost marker on 18 of our sequences), while
    // a ring larva in a cell, after a cut to a shot without her, read as her code with a ratio
    // of 0.81 and was followed for 43 frames (unseen `falsepos` seed 151: print 0.82, rim 0.21).
    bool same_aspect(const Slot& s, const Detection& d) const {
        if (!(s.r.a > 0 && s.r.b > 0 && d.outer.a > 0)) return true;
        return std::abs(d.outer.b / d.outer.a - s.r.b / s.r.a) <= kFarAspectTolerance;
    }
    static constexpr double kFarAspectTolerance = 0.1;
    static constexpr double kNearQuality = 0.5;     // partial occlusion halves a reading at most
    static constexpr double kFarQuality = 0.3;      // a re-acquisition elsewhere, perhaps under
                                                    // thicker fog (it must also look like a
                                                    // print: acquirable())
    static constexpr double kFarQualityDetectorOnly = 0.75;  // whycode: no appearance test
    static constexpr double kQualityDecay = 0.98;   // per detection: fog comes and goes slowly
    static constexpr double kLostQualityDecay = 0.99;  // per lost frame
    static constexpr double kReplaceQuality = 2.0;  // a far better reading replaces a followed one
    static constexpr int kTeleportFrames = 1;       // frames without a detection before a jump

    void accept_detection(Slot& s, int slot_index, Detection& d, const ImageView& img, bool jump) {
        marker_threshold = d.threshold;
        // After a jump the old position says nothing about the motion.
        const bool had_position = s.active && s.r.state != TrackState::Lost && !jump;
        const double px = s.r.x, py = s.r.y;
        s.active = true;
        s.r.slot = slot_index;
        if (d.id != 0) s.r.id = d.id;
        s.r.state = TrackState::Detected;
        s.r.x = d.x;
        s.r.y = d.y;
        s.r.angle = d.angle;
        s.r.a = d.outer.a;
        s.r.b = d.outer.b;
        s.r.axis_angle = d.outer.axis_angle;
        s.r.confidence = std::clamp(0.5 + 0.5 * d.id_confidence, 0.0, 1.0);
        if (p.detector.family == MarkerFamily::WhyCon || !p.detector.decode_id) s.r.confidence = 1.0;
        s.r.frames_since_detection = 0;
        s.frames_unseen = 0;
        s.threshold = d.threshold;
        // How the marker reads under the current light: fog changes it slowly, partial
        // occlusion lowers single readings, so keep a slowly decaying maximum.
        // After a jump the light is another place's: the reading starts afresh.
        s.quality = jump ? quality(d) : std::max(quality(d), kQualityDecay * s.quality);
        s.peak_quality = std::max(quality(d), kQualityDecay * s.peak_quality);
        if (std::isnan(d.appearance) && searched_whole_frame && p.method == Method::WhyComb) measure_appearance(d, img);
        if (jump) s.best_print = d.appearance;
        else if (d.appearance > s.best_print || std::isnan(s.best_print)) s.best_print = d.appearance;
        s.lost_frames = 0;
        const bool walked_off = leave_hold(s, px, py);
        update_velocity(s, had_position && !walked_off, px, py);
        // Each accepted detection re-initialises the convolution kernel (paper Fig. 7); the
        // convolution baseline keeps its first kernel. So do the kernels of a marker found
        // with its code read only where its rim shows: its edge was fitted on part of the rim,
        // and drawn through that ellipse the edge kernel followed `occluded` seed 4 1.7 px off
        // for 20 frames; the marker's last whole view is the better template.
        const bool keep_kernels = d.code_read_where_seen && s.edge.initialised();
        if ((p.method != Method::Convolution || !s.conv.initialised()) && !keep_kernels)
            s.conv.init(d.outer, p.detector.family);
        if (p.method == Method::WhyComb && !keep_kernels) {
            Ellipse at = d.outer;
            at.x = d.x;
            at.y = d.y;
            s.edge.init(at, img);
            s.edge.reserve(std::max(kFarWindowRadii, p.search_window) * std::max(at.a, 2.0));
            s.court.reserve(kCourtReserveScale * std::max(at.a, 2.0));
        }
        s.cut = false;
        s.chains.clear();
        s.chain_led = false;
        capture_body(s, img);
    }

    // A hold ends with the marker in sight at s.r. Where she was held at rest and shows away
    // from the held place (px, py), she walked off under the cover, and the held reports in the
    // trail are where she was not: left there, their mean would pull her back to it once she
    // hid again (`occluded` seed 68: taken back 26 px from her hold, then reported 26 px back
    // there for two frames with 62-78 % of her marker in view). A walking queen's reports
    // (followed by her body or carried on) are kept: they give her heading. True when the trail
    // was cleared so.
    bool leave_hold(Slot& s, double px, double py) const {
        const bool held = held_at_rest(s);
        s.hidden_frames = 0;
        s.held_still = false;
        if (!held) return false;
        const double r = std::max(s.r.a, 2.0);
        if (std::hypot(s.r.x - px, s.r.y - py) <= kRestRadii * r) return false;
        s.trail.clear();
        return true;
    }

    // Whether the slot's last report was the held place of a queen held at rest.
    static bool held_at_rest(const Slot& s) { return s.hidden_frames > 0 && s.held_still; }

    void update_velocity(Slot& s, bool had_position, double px, double py) {
        if (had_position) {
            const double k = 0.5;  // smoothing of the motion model
            s.vx = k * (s.r.x - px) + (1 - k) * s.vx;
            s.vy = k * (s.r.y - py) + (1 - k) * s.vy;
        } else {
            s.vx = s.vy = 0;
        }
    }

    void predict(const Slot& s, double& x, double& y) const {
        x = s.r.x + s.vx;
        y = s.r.y + s.vy;
    }

    void set_lost(Slot& s) {
        // The light may change while the marker is away: what it must read like relaxes.
        if (p.method == Method::WhyComb) s.quality *= kLostQualityDecay;
        // The body patch is kept: it tells whether a faint edge found later is the queen's.
        s.hidden_frames = 0;
        if (s.r.state != TrackState::Lost) {
            s.trail.velocity(s.gone_vx, s.gone_vy);
            s.gone_speed_error = s.trail.velocity_error();
        }
        s.r.state = TrackState::Lost;
        s.r.confidence = 0;
        s.vx = s.vy = 0;
        ++s.lost_frames;
    }

    // The motion gate of a slot: how far from its predicted position its marker can be now.
    double gate_of(const Slot& s) const {
        const double r = std::max(s.r.a, p.detector.min_radius);
        const double gate = (p.search_window + 1.0) * r;
        // A hidden marker may have walked on: the gate grows with the frames since it was seen.
        if (s.r.state != TrackState::Lost) return gate;
        return p.max_speed > 0 ? gate + p.max_speed * r * s.lost_frames : 1e300;
    }

    double far_quality() const { return p.method == Method::WhyComb ? kFarQuality : kFarQualityDetectorOnly; }

    // Whether a detection may start or move a track on its own: it must look like the print
    // (appearance.h), not only pass the segment and code tests a look-alike may pass, show the
    // sticker's rim, span most of the grey range around it (print_span.h), and not be a whole
    // comb cell.
    bool acquirable(std::size_t k) const {
        Detection& d = dets[k];
        if (std::isnan(d.appearance) && frame_image) measure_appearance(d, *frame_image);
        if (!(d.appearance >= p.min_appearance)) return false;
        if (!(p.min_rim_step <= 0 || d.rim_step >= p.min_rim_step)) return false;
        if (p.min_print_span > 0 && frame_image && print_span(*frame_image, d) < p.min_print_span) return false;
        return !comb_cell(k);
    }

    // Whether a detection is one of the comb's cells, with a larva that reads like a print of
    // twice the marker's size (comb_lattice.h).
    bool comb_cell(std::size_t k) const {
        if (std::isnan(lattice_of[k]) && frame_image)
            lattice_of[k] = own_size_lattice(*frame_image, dets[k].x, dets[k].y, dets[k].radius());
        return lattice_of[k] >= kCombCellLattice;
    }

    // Appearance and rim of a detection (appearance.h), when the detector left them out.
    void measure_appearance(Detection& d, const ImageView& img) const {
        Appearance a;
        if (!print_match(img, d.outer, d.x, d.y, d.angle, d.id, a)) return;
        d.appearance = a.print;
        d.teeth_appearance = a.teeth;
        d.rim_step = a.rim;
    }

    // The marker of this shape, centre, orientation and ID against its ideal print
    // (appearance.h); false when a code must be read to draw the print and was not.
    bool print_match(const ImageView& img, Ellipse shape, double x, double y, double angle, int id,
                     Appearance& out) const {
        const bool coded = p.detector.family == MarkerFamily::WhyCode;
        if (coded && id == 0) return false;
        shape.x = x;
        shape.y = y;
        out = appearance_match(img, shape, angle, p.detector.family, p.detector.bits, coded ? necklace.word(id) : 0u);
        return true;
    }

    // The nearest detection within the slot's motion gate that can be its marker, or -1. Right
    // around the marker a partly hidden reading is accepted; elsewhere in the gate (a lost
    // marker that may have walked on) only one that reads well and looks like a print.
    int near_candidate(const Slot& s) const {
        double px, py;
        predict(s, px, py);
        const double r = std::max(s.r.a, p.detector.min_radius);
        const double near = (p.search_window + 1.0) * r;
        const double gate = gate_of(s);
        int best = -1;
        double best_d = 1e300;
        for (std::size_t k = 0; k < dets.size(); ++k) {
            if (!id_acceptable(dets[k].id)) continue;
            // A code read only where the rim shows is for taking a lost marker back: while the
            // kernels hold her, their centre is the better one, since its edge is fitted on part
            // of the rim (`occluded` seed 4, frame 832: such a detection 1.01 px off, where the
            // kernel that took her back had 0.24 px).
            if (dets[k].code_read_where_seen && s.r.state != TrackState::Lost) continue;
            const double d = std::hypot(dets[k].x - px, dets[k].y - py);
            if (d > gate || d >= best_d) continue;
            const bool close = d <= near;
            if (!same_marker(s, dets[k], close ? kNearQuality : far_quality())) continue;
            if (!close && p.method == Method::WhyComb && !acquirable(k)) continue;
            best_d = d;
            best = static_cast<int>(k);
        }
        return best;
    }

    // The best-reading detection beyond the motion gate that can be the slot's marker, or -1.
    int far_candidate(const Slot& s) const {
        double px, py;
        predict(s, px, py);
        const double gate = gate_of(s);
        int best = -1;
        double best_q = -1;
        for (std::size_t k = 0; k < dets.size(); ++k) {
            if (used[k] || !id_acceptable(dets[k].id)) continue;
            if (std::hypot(dets[k].x - px, dets[k].y - py) <= gate) continue;
            if (!same_marker(s, dets[k], far_quality(), kFarSizeTolerance)) continue;
            if (p.method == Method::WhyComb && !(same_aspect(s, dets[k]) && acquirable(k))) continue;
            const double q = quality(dets[k]);
            if (q > best_q) { best_q = q; best = static_cast<int>(k); }
        }
        return best;
    }

    // Whether a jump to detection d may happen in this frame. A marker seen only in part
    // (Detection::partly_covered()) is the weakest reading that may move a track across the
    // frame: after a cut to a shot without the queen, a ring of debris in a dark cell, the cell's
    // wall fitted as its rim, read her code where that rim showed (print 0.90, code annulus 0.92,
    // rim 0.66) and was held for 62 frames (`falsepos` seed 38); and the cover itself can read as
    // teeth: a larva half under a bee's abdomen read the 2-bit code whole (print 0.93, rim 0.64)
    // and took a lost track 1540 px away (2592x1944 `occluded` seed 25). Unless its code annulus
    // and the sticker's edge read clearly (the queen after cuts: annulus 0.96 and 0.99, rim 1.14
    // and 0.93; the seed 38 look-alike in 13 readings at most 0.92 and 0.66), it must read again
    // at that place in the next frame, so or whole. Each frame waited costs a frame carried over
    // from the last shot.
    bool seen_twice(Slot& s, const Detection& d) const {
        if (!d.partly_covered() || reads_clearly(d)) {
            s.seen_jump_frame = 0;
            return true;
        }
        const bool again = s.seen_jump_frame != 0 && s.seen_jump_frame + 1 == frame &&
                           std::hypot(d.x - s.seen_jump_x, d.y - s.seen_jump_y) <= kSeenAgainRadii * d.radius();
        s.seen_jump_x = d.x;
        s.seen_jump_y = d.y;
        s.seen_jump_frame = again ? 0 : frame;
        return again;
    }
    // Whether a marker seen in part reads as clearly as the queen did after cuts (seen_twice()).
    static bool reads_clearly(const Detection& d) {
        return d.teeth_appearance >= kSeenClearTeeth && d.rim_step >= kSeenClearRim;
    }
    static constexpr double kSeenAgainRadii = 0.5;
    static constexpr double kSeenClearTeeth = 0.95, kSeenClearRim = 0.8;

    // The kernel's score at the slot's predicted position (NaN when it cannot tell).
    double kernel_score(Slot& s, const ImageView& img) const {
        if (!s.edge.initialised()) return NAN;
        double px, py;
        predict(s, px, py);
        const double r = std::max(s.conv.shape().a, 2.0);
        const ConvMatch m = s.edge.match(img, px, py, std::min(p.search_window * r, p.max_speed * r + 2.0));
        return m.valid ? m.score : NAN;
    }

    // A jump across the frame is for a cut or a camera move, which replace the queen's
    // surroundings. While they still match where she was, she is only hidden there, and a
    // detection elsewhere that reads worse than she did is a look-alike: on 4000x3000 seed 11 a
    // larva curled in a cell 1132 px away (reading 0.78 of hers, print 0.90) took the track while
    // a worker covered her, her patch still matching 0.94.
    // (body_match() is invalid outside the fusion and without a patch.)
    bool look_alike_while_she_stays(Slot& s, const ImageView& img, const Detection& d) const {
        if (!(quality(d) < s.quality)) return false;
        const ConvMatch& b = body_match(s, img);
        return b.valid && b.score >= kStayScore;
    }
    static constexpr double kStayScore = 0.8;

    static constexpr int kQuickLookPasses = 2;         // thresholds of the look after a local miss
    static constexpr double kHoldScore = 0.5;           // kernel score that defers a jump a frame

    // The rows this frame's full-frame search reads: band k of n spans rows k H / (n + 1) to
    // (k + 2) H / (n + 1), half of each overlapping the next, so a marker up to H / (n + 1)
    // across lies wholly inside one of them.
    RowBand search_band(int h) const {
        const int n = p.search_bands;
        if (n <= 1) return {};
        const auto k = static_cast<std::int64_t>(band_turn % static_cast<unsigned>(n));
        return {static_cast<int>(k * h / (n + 1)), static_cast<int>((k + 2) * h / (n + 1))};
    }

    const FrameResult& process(const ImageView& img) {
        if (img.width != width || img.height != height) {
            if (width != 0) reset();
            width = img.width;
            height = img.height;
        }
        result.frame = frame++;
        frame_image = &img;
        result.method = p.method;
        result.markers.clear();

        // Where to look first: each active slot's predicted position.
        hints.clear();
        bool any_tracked_well = false;
        for (Slot& s : slots) {
            if (!s.active) continue;
            SearchHint h;
            predict(s, h.x, h.y);
            h.radius = s.r.a;
            h.threshold = s.threshold;
            hints.push_back(h);
            if (s.r.state != TrackState::Lost) any_tracked_well = true;
        }
        const bool all_active = std::all_of(slots.begin(), slots.end(), [](const Slot& s) { return s.active; });
        for (Slot& s : slots) s.body_checked = false;

        dets.clear();
        searched_whole_frame = false;
        const bool use_detector = p.method != Method::Convolution || !all_active;
        if (use_detector && !img.empty()) {
            // While every followed marker is held, a local search suffices; the whole frame is
            // scanned when one is missing or lost, and every rescan_interval frames in case a
            // slot follows a look-alike while the marker is elsewhere.
            const bool rescan = p.rescan_interval > 0 && result.frame % static_cast<std::uint64_t>(p.rescan_interval) == 0;
            const bool acquiring = !all_active || !any_tracked_well || p.method == Method::WhyCode ||
                                   std::any_of(slots.begin(), slots.end(), [](const Slot& s) {
                                       return s.active && s.r.state == TrackState::Lost;
                                   });
            const bool full = acquiring || rescan;
            // Rings are split from touching workers only to acquire a marker (docs/method.md):
            // while every marker is held, a split detection in a rescan changed which frames a
            // hidden queen was held in, for the worse, and added nothing the kernels lacked.
            const RowBand band = search_band(img.height);
            detector.detect(img, hints, dets, full, p.detector.threshold_attempts, acquiring,
                            acquiring && p.method == Method::WhyComb ? marker_threshold : -1, band);
            searched_whole_frame = full;
            // The local search found nothing for a followed marker: it is hidden, or the view was
            // cut or moved and the marker is elsewhere. Look at the whole frame before the kernel
            // holds a position that may be stale; in earnest when the queen's surroundings
            // collapsed (body_tracker.h), which means the view was cut or moved.
            bool missed = false, scene_changed = false;
            for (Slot& s : slots) {
                if (!s.active || near_candidate(s) >= 0) continue;
                missed = true;
                const ConvMatch& b = body_match(s, img);
                if (s.body.captured() && !(b.valid && b.score >= kCutScore)) scene_changed = true;
            }
            if (!full && p.method == Method::WhyComb && missed) {
                detector.detect(img, hints, dets, true, scene_changed ? p.detector.threshold_attempts : kQuickLookPasses,
                                scene_changed, scene_changed ? marker_threshold : -1, band);
                searched_whole_frame = true;
            }
            if (searched_whole_frame) ++band_turn;
        }
        used.assign(dets.size(), 0);
        lattice_of.assign(dets.size(), NAN);

        // Associate detections with slots: by ID when both are known, then by appearance (a
        // marker keeps its size and its print contrast), then the nearest within the motion gate.
        for (std::size_t si = 0; si < slots.size(); ++si) {
            Slot& s = slots[si];
            if (!s.active) continue;
            const int near = near_candidate(s);
            if (near >= 0 && !(p.method == Method::Convolution && s.conv.initialised())) {
                used[static_cast<std::size_t>(near)] = 1;
                accept_detection(s, static_cast<int>(si), dets[static_cast<std::size_t>(near)], img, false);
                continue;
            }
            // Beyond the motion gate: only a detection that reads like this marker and looks
            // like a print (the view may have been cut or the camera moved). It wins at once
            // when the kernel does not see the marker clearly where it was; the kernel alone
            // does not outweigh such a detection for long.
            const int far = p.method == Method::Convolution ? -1 : far_candidate(s);
            if (far >= 0) {
                const bool jump = (p.method == Method::WhyCode || s.r.frames_since_detection >= kTeleportFrames ||
                                   !(kernel_score(s, img) >= kHoldScore)) &&
                                  !look_alike_while_she_stays(s, img, dets[static_cast<std::size_t>(far)]);
                if (jump && seen_twice(s, dets[static_cast<std::size_t>(far)])) {
                    used[static_cast<std::size_t>(far)] = 1;
                    accept_detection(s, static_cast<int>(si), dets[static_cast<std::size_t>(far)], img, true);
                    continue;
                }
            }
            track_without_detection(s, img);
        }
        // Free slots start tracks: the baselines' on the detections that read best, the fusion's
        // only on those that stand out.
        if (p.method == Method::WhyComb) start_tracks(img);
        else start_tracks_on_best(img);
        // A slot that started on a look-alike (the marker hidden in the first frames) must not
        // keep it: a detection that reads far better than what a slot follows takes the slot.
        for (std::size_t k = 0; k < dets.size(); ++k) {
            if (used[k] || !may_start(k)) continue;
            Slot* weakest = nullptr;
            for (Slot& s : slots)
                if (s.active && (!weakest || s.peak_quality < weakest->peak_quality)) weakest = &s;
            // Against the best the slot's marker ever read (not what it must read after a loss):
            // a comb cell does not replace a marker that went missing for a while. Reading
            // 1.25 times as well suffices where the detection also looks more like the print
            // than the followed marker ever did: a larva followed from the start gives way to
            // the queen, who reads 1.7 times as well.
            if (!weakest) continue;
            const double q = quality(dets[k]);
            const bool far_better = q > kReplaceQuality * weakest->peak_quality;
            if (!far_better && !(q > kStandOut * weakest->peak_quality)) continue;
            if (p.method == Method::WhyComb && !acquirable(k)) continue;
            const bool better_print = dets[k].appearance > weakest->best_print;
            if (!far_better && !better_print) continue;
            used[k] = 1;
            const int index = weakest->r.slot;
            *weakest = Slot{};
            accept_detection(*weakest, index, dets[k], img, true);
        }
        for (Slot& s : slots) {
            if (!s.active) continue;
            if (s.r.state == TrackState::Lost) s.trail.clear();
            else s.trail.push(s.r.x, s.r.y);
            result.markers.push_back(s.r);
            // Held there, but her court or her patch says she may have left it (court_drifts(),
            // court_led_far(), court_stays_off(), patch_leaves()).
            const double r = std::max(s.conv.shape().a, 2.0);
            if (held_at_rest(s) &&
                (court_drifts(s, r) || court_led_far(s, r) || court_stays_off(s, r) || s.patch_left)) {
                result.markers.back().state = TrackState::Lost;
                result.markers.back().confidence = 0;
            }
        }
        frame_image = nullptr;
        return result;
    }

    // Free slots take the best remaining detections (a target ID must match when known).
    void start_tracks_on_best(const ImageView& img) {
        for (std::size_t si = 0; si < slots.size(); ++si) {
            if (slots[si].active) continue;
            int best = -1;
            double best_q = -1;
            for (std::size_t k = 0; k < dets.size(); ++k) {
                if (used[k] || !may_start(k)) continue;
                const double q = quality(dets[k]);
                if (q > best_q) { best_q = q; best = static_cast<int>(k); }
            }
            if (best < 0) break;
            start_track(si, static_cast<std::size_t>(best), img);
        }
    }

    // Whether detection k may start a track or take a slot from what it follows: the target's ID
    // when one is set, and a code read whole. A code read only where a cover leaves the rim
    // (Detection::code_read_where_seen) names a followed marker whose ID and size are known; on
    // its own, a look-alike 2.3 times her size read that way in a marker-free hive before the
    // detector kept such readings to followed sizes (docs/method.md). The fusion also starts
    // on a marker seen only in part only where it reads clearly (reads_clearly()): the checks
    // that tell a marker from a look-alike by its shape (area ratio, circularity, centre offset,
    // code residual) need all of it. Before the queen first showed, a comb cell with a pale disc,
    // twice her size and half under a worker, read her code whole (print 0.91, code annulus
    // 0.96, rim 0.67) and was followed for 4 frames (`falsepos` seed 67); the queen under a leg
    // at the start of 4000x3000 `occluded` seed 7 read 0.96 and 1.02.
    bool may_start(std::size_t k) const {
        if (p.method == Method::WhyComb && dets[k].partly_covered() && !reads_clearly(dets[k])) return false;
        return !(p.target_id > 0 && dets[k].id != p.target_id) && !dets[k].code_read_where_seen;
    }

    // Free slot `si` starts a track on detection k.
    void start_track(std::size_t si, std::size_t k, const ImageView& img) {
        used[k] = 1;
        slots[si].r = MarkerResult{};
        accept_detection(slots[si], static_cast<int>(si), dets[k], img, true);
    }

    // Free slots start on the detections that stand out from the frame's other print-like ones
    // that read the same code: ranked by how well they read, the top ones above the first clear
    // gap (kStandOut). With the queen hidden, a ring of debris and a larva in its cell read alike,
    // and neither starts a track; she reads far better than either once she shows. Markers whose
    // codes read apart are not each other's look-alikes. Those above the gap start a track, the
    // best first, when they also pass the acquisition test (a look-alike may still rank there).
    void start_tracks(const ImageView& img) {
        std::size_t free = static_cast<std::size_t>(
            std::count_if(slots.begin(), slots.end(), [](const Slot& s) { return !s.active; }));
        if (free == 0) return;
        ranked.clear();
        for (std::size_t k = 0; k < dets.size(); ++k) {
            if (used[k] || !may_start(k)) continue;
            if (std::isnan(dets[k].appearance)) measure_appearance(dets[k], img);
            if (dets[k].appearance >= p.min_appearance && !comb_cell(k)) ranked.push_back(k);
        }
        const auto better = [&](std::size_t a, std::size_t b) { return quality(dets[a]) > quality(dets[b]); };
        std::sort(ranked.begin(), ranked.end(), [&](std::size_t a, std::size_t b) {
            return dets[a].id != dets[b].id ? dets[a].id < dets[b].id : better(a, b);
        });
        standing_out.clear();
        for (std::size_t first = 0, end = 0; first < ranked.size(); first = end) {
            while (end < ranked.size() && dets[ranked[end]].id == dets[ranked[first]].id) ++end;
            const auto q = [&](std::size_t i) { return first + i < end ? quality(dets[ranked[first + i]]) : 0.0; };
            std::size_t above = std::min(free, end - first);
            while (above > 0 && !(q(above - 1) >= kStandOut * q(above))) --above;
            standing_out.insert(standing_out.end(), ranked.begin() + first, ranked.begin() + first + above);
        }
        std::sort(standing_out.begin(), standing_out.end(), better);
        std::size_t si = 0;
        for (std::size_t k : standing_out) {
            if (free == 0) break;
            if (!acquirable(k)) continue;
            while (slots[si].active) ++si;
            start_track(si, k, img);
            --free;
        }
    }
    static constexpr double kStandOut = 1.25;  // reading of the last one started over the next

    void track_without_detection(Slot& s, const ImageView& img) {
        const double px0 = s.r.x, py0 = s.r.y;
        s.r.frames_since_detection++;
        s.frames_unseen++;
        if (p.method == Method::WhyCode || !s.conv.initialised() || img.empty()) {
            set_lost(s);
            return;
        }
        const bool fusion = p.method == Method::WhyComb;
        // A bound on how long the kernel alone may hold a marker it has not seen plainly
        // (below) since the last detection.
        const bool beyond_bound = fusion && s.frames_unseen > p.lost_after;
        if (beyond_bound && s.r.state == TrackState::Lost) {
            set_lost(s);
            return;
        }
        double px, py;
        predict(s, px, py);
        const double r = std::max(s.conv.shape().a, 2.0);
        // The marker cannot have moved further than its plausible speed allows since it was
        // last seen; the window is no larger, so the kernel cannot jump to a look-alike. A lost
        // marker is taken back by the kernel only close to where it vanished and on clear
        // evidence; further away only the detector, which reads its code, re-acquires it.
        if (fusion && s.chain_led && follow_chain(s, img, r)) return;
        const bool lost = s.r.state == TrackState::Lost;
        double half = p.search_window * r;
        double needed = p.min_correlation;
        if (fusion && p.max_speed > 0) half = std::min(half, p.max_speed * r + 2.0);
        // A lost marker may have walked on under the bee: look for its edge a little further
        // each frame, at half its plausible speed, up to kLostNearRadii.
        if (fusion && lost && p.max_speed > 0)
            half = std::min(kLostNearRadii * r, p.max_speed * r * (1 + 0.5 * s.lost_frames) + 2.0);
        if (fusion && lost) needed = std::min(1.0, p.min_correlation + kFaintReacquireMargin);
        // Where the last frames' faint edges went (edge_chains.h); not after a cut, where the
        // old position says little. The window's peaks start new chains.
        const bool chained = fusion && lost && !s.cut && s.edge.initialised() && p.max_speed > 0;
        EdgeRingTracker::Peaks peaks;
        peaks.apart = r;
        ConvMatch m = fusion && s.edge.initialised() ? s.edge.match(img, px, py, half, chained ? &peaks : nullptr)
                                                     : s.conv.match(img, px, py, half);
        int steady = -1;
        if (chained) {
            s.chains.follow(s.edge, img, result.frame, r);
            for (int i = 0; i < s.chains.size(); ++i) {
                const EdgeChains::Hit& h = s.chains.last(i);
                if (h.frame == result.frame) s.chains.set_print(i, print_correlation(s, img, ConvMatch{true, h.x, h.y, h.score}));
            }
            s.chains.seed(peaks, result.frame, r);
            steady = s.chains.steady(result.frame, r);
        } else {
            s.chains.clear();
        }
        if (m.valid && fusion && m.score < needed) m.valid = false;
        // Fog and defocus can keep the detector off a marker in plain view for longer than the
        // bound (1920x1080 seed 62: frames 42-351, the kernel 0.2-1.1 px off her at edge scores
        // of 0.60-0.79 and print correlations of 0.66-0.75; given up in frame 342 with 67 % of
        // her marker in view): there a kernel match with most of its edge showing that is clearly
        // her print, as where it takes her back after a cut, starts the bound over.
        if (beyond_bound) {
            if (!(m.valid && m.score >= kFarScore && print_correlation(s, img, m) >= kCutAppearance)) {
                set_lost(s);
                return;
            }
            s.frames_unseen = 0;
        }
        // A queen held under a worker may have walked off under it: where she shows again, beyond
        // the window around her held place, look for her as for a lost marker, a little further
        // each frame, and take only a clearly visible marker that looks like her print
        // (`occluded` seed 32: her marker showed again 15 px from where she rested, and she was
        // reported there, 15-17 px off, for six frames with 9-95 % of it in view). Half of a
        // marker in view scores only 0.3-0.45; an edge that is no longer faint (kWeakKernel) is
        // taken where it is clearly her print, as after a cut: `occluded` seed 84 set off as her
        // hold began and was held 8-13 px behind her in frames 577-581, half her marker in view
        // 11-15 px on (edge 0.42-0.43, print 0.66-0.70, from frame 580). In holds on 70
        // sequences, no edge of that score beyond the window that was not hers read over 0.47
        // like her print.
        if (fusion && !lost && s.hidden_frames > 0 && p.max_speed > 0 && s.edge.initialised() &&
            !(m.valid && m.score >= kWeakKernel)) {
            const ConvMatch shown = clear_marker_within(s, img, px, py, r, s.hidden_frames, half, kWeakKernel);
            const double print = shown.valid ? print_correlation(s, img, shown) : 0.0;
            if (shown.valid && print >= (shown.score >= kFarScore ? kReacquireAppearance : kCutAppearance)) m = shown;
        }
        // A faint edge where a lost marker may be now counts only amid the queen's surroundings,
        // and those only near where she was lost or ahead along her walk: a faint edge 3.4 radii
        // off, with her surroundings matching 0.38 around it, took a queen back 44 px off her
        // (1920x1080 seed 63); the faint edges that were hers lay within 0.8 radii or ahead.
        if (m.valid && fusion && lost && m.score < p.min_correlation + kReacquireMargin) {
            const bool ahead = ahead_of_walk(s, m.x, m.y, r);
            const bool near = std::hypot(m.x - px, m.y - py) <= kFaintNearRadii * r;
            const bool amid_her =
                (near || ahead) && s.body.captured() && s.body.match(img, m.x, m.y, 2).score >= kQueenAround;
            if (!amid_her && !(ahead && print_correlation(s, img, m) >= kFaintAlonePrint)) m.valid = false;
        }
        // It may have walked on while hidden: look where it could be now, and take only a
        // clearly visible marker (most of its edge and rim seen).
        if (fusion && lost && !m.valid && p.max_speed > 0 && s.edge.initialised())
            m = clear_marker_within(s, img, px, py, r, s.lost_frames, half);
        // An edge found by the kernel alone takes a lost marker back only where it looks like
        // this marker's print at all: the comb holds ring-shaped edges that score like a half-hidden
        // marker for as long as one cares to look (it would be followed for hundreds of frames).
        const double print = m.valid && fusion && lost ? print_correlation(s, img, m) : 1.0;
        if (m.valid && fusion && lost && print < kReacquireAppearance) m.valid = false;
        // After a cut the old position says little, and a worker crossing the queen looks like one
        // (her surroundings vanish): only a marker in plain view there is taken back by the kernel,
        // most of its edge seen and clearly its print; else the detector, which reads the code.
        if (fusion && lost && s.cut) {
            if (!(m.valid && m.score >= kFarScore && print >= kCutAppearance)) {
                set_lost(s);
                return;
            }
            s.cut = false;
        }
        bool kernel_ok = m.valid && !(fusion && m.score < p.min_correlation);
        // No edge takes her back, but one of the faint edges around has walked on steadily.
        if (lost && !kernel_ok && steady >= 0) {
            take_chain(s, steady, img);
            return;
        }
        // A faint edge a frame's plausible step away from where the marker should be is another
        // bee's (a worker hurrying past the queen), not the marker's.
        if (kernel_ok && fusion && !lost && m.score < kWeakKernel && std::hypot(m.x - px, m.y - py) > kWeakStepRadii * r)
            kernel_ok = false;
        // The queen's surroundings where the marker was last seen clearly: they move with her
        // while the marker is hidden, and are replaced when the view is cut.
        const ConvMatch body = body_match(s, img);
        // The patch drags along with a worker crawling over a still queen and lags a walking
        // one by about as much as it moves: once it has gone half a radius from where the marker
        // vanished, its position is a guess (beyond the 7-px threshold as often as not).
        if (s.hidden_frames == 0) {
            s.trail.velocity(s.hide_vx, s.hide_vy);
            s.hide_speed_error = s.trail.velocity_error();
            // Where she rests, her place is the mean of her last positions: the kernel's last
            // matches on a marker all but hidden stray by a pixel or two (`occluded` seed 59:
            // the last one 1.65 px off, the mean 0.21 px), and a held queen is reported there.
            s.hide_x = px0;
            s.hide_y = py0;
            if (trail_rests(s, r) && s.trail.size() > 0) s.trail.mean(s.hide_x, s.hide_y);
            s.body_along = 0;
            s.body_across = 0;
            s.sliding_frames = 0;
            s.dipped_frames = 0;
            s.court.clear();
            s.court_path = {};
            s.patch_offsets = {};
            s.patch_left = false;
        }
        const double body_moved = std::hypot(body.x - s.hide_x, body.y - s.hide_y);
        const bool was_resting = trail_rests(s, r);
        // Where she rests, a faint edge is measured from her rest place too, not only from the
        // last report: a worker crawling off a still queen drags the kernel with it by steps
        // that each stay under the bound (`occluded` seed 70: 0.12 radii from where she rested,
        // then 0.54, then 0.78, reported 10 px off for 17 frames with 5 % of her marker in view).
        // A rest place far from the last report is not hers (a jump in the trail).
        if (kernel_ok && fusion && !lost && m.score < kWeakKernel && s.hidden_frames == 0 && was_resting &&
            std::hypot(s.hide_x - px0, s.hide_y - py0) <= kRestRadii * r &&
            std::hypot(m.x - s.hide_x, m.y - s.hide_y) > kWeakStepRadii * r)
            kernel_ok = false;
        // A queen that was walking when the marker vanished does not stop dead: surroundings that
        // stand still are a bee on top of her that does not move with her.
        const bool body_keeps_pace =
            was_resting || body_moved + kPaceSlackPx >= kPaceFraction * s.hide_speed() * (s.hidden_frames + 1);
        const bool body_holds = body.valid && s.hidden_frames < kMaxHiddenFrames &&
                                body_moved <= kBodyReachRadii * r && body_keeps_pace;
        const bool body_ok = body_holds && body.score >= kBodyScore;
        const bool resting = was_resting && body_moved <= kRestRadii * r;
        // Workers crowding over a resting queen change her surroundings fast: held there, the
        // match dips under kBodyScore for a frame or two and recovers (0.70-0.75 on 2592x1944
        // seed 20, where she was given up for 46 frames with her marker barely showing). A hold
        // where she rests rides out such dips while the match stays above the faint bound, and
        // while the patch keeps its brightness: bees shuffling over her leave it where it was,
        // a cut to a shot without her does not (her dark body and court gone, the comb shows).
        const bool dip = body_holds && !body_ok && resting && s.hidden_frames > 0 &&
                         body.score >= kFaintBodyScore && s.dipped_frames < kMaxDipFrames &&
                         same_brightness(s, img, body);
        if (body.valid && body.score < kCutScore) {
            set_lost(s);  // the kernel may hold some edge, but not in the scene it was in
            s.cut = true;
            s.body.clear();
            return;
        }
        // A faint edge match that strays from where the body says the queen is has latched
        // onto the bee over her.
        if (kernel_ok && m.score < kWeakKernel && body_ok && std::hypot(m.x - body.x, m.y - body.y) > kAgreeRadii * r)
            kernel_ok = false;
        // Nor does a faint edge count where her surroundings barely match any more: she may have
        // left the view (a shot without her, the patch at 0.51), and a curled larva where her
        // marker was scores as faintly (followed for 39 frames on falsepos seed 4).
        if (kernel_ok && fusion && !lost && m.score < kWeakKernel && !(body.valid && body.score >= kFaintBodyScore) &&
            !continues_walk(s, m, r))
            kernel_ok = false;
        // Nor a faint edge that does not look like her print at all, unless her surroundings
        // match as they do while she is held: a cut to a shot without her can leave the comb
        // where it was, and a curled larva by her last place was followed for 65 frames
        // (falsepos seed 38: edge 0.28, print 0.04, surroundings 0.68 in the first frame).
        if (kernel_ok && fusion && !lost && m.score < kWeakKernel && !(body.valid && body.score >= kBodyScore) &&
            print_correlation(s, img, m) < kFaintPrint)
            kernel_ok = false;
        if (!kernel_ok) {
            // The patch was taken where she was last reported: this is its step since.
            if (body.valid && s.hide_speed() > 0) {
                s.body_along += ((body.x - px0) * s.hide_vx + (body.y - py0) * s.hide_vy) / s.hide_speed();
                s.body_across += ((body.y - py0) * s.hide_vx - (body.x - px0) * s.hide_vy) / s.hide_speed();
            }
            if (body_ok || dip) {
                // No usable edge of the marker is left: follow the queen's body for a while. If she
                // was resting and it stays where the marker vanished, that place is the better
                // estimate (the patch jitters and drags with the bee crawling over her).
                s.dipped_frames = dip ? s.dipped_frames + 1 : 0;
                // Held where she rested, her surroundings jitter by about half a pixel a frame under
                // a crawling worker. When they slide on by more than a pixel frame after frame, she
                // is walking off under the bee: the place she rested is a stale report, so she is
                // lost (docs/evaluation.md: occluded seeds 1 and 17).
                // The patch was taken where she was last reported: the held place, except in a
                // hold's first frame, where it is her last position and not the mean.
                const double body_step = std::hypot(body.x - px0, body.y - py0);
                s.sliding_frames = resting && body_step >= kSlideRadii * r ? s.sliding_frames + 1 : 0;
                if (resting) {
                    const double held_x = s.hide_x, held_y = s.hide_y;
                    follow_court(s, img, r);
                    if (s.hide_x != held_x || s.hide_y != held_y) s.patch_offsets = {};
                    s.patch_offsets.add(body.x - s.hide_x, body.y - s.hide_y);
                    if (patch_leaves(s, r)) s.patch_left = true;
                } else {
                    s.patch_offsets = {};
                }
                // Unless her court, seen around her all along, stands still: then the bee over her
                // drags her surroundings and she rests on (`occluded` seed 62 with motion blur:
                // given up for 11 frames while she rested with 9-46 % of her marker showing).
                if (s.sliding_frames >= kSlideFrames && !court_rests(s, r)) {
                    set_lost(s);
                    return;
                }
                ++s.hidden_frames;
                s.r.state = TrackState::Tracked;
                s.r.x = resting ? s.hide_x : body.x;
                s.r.y = resting ? s.hide_y : body.y;
                s.held_still = resting;
                // Her court is followed from frame to frame only while she is held at rest.
                if (resting) s.court.capture(img, s.r.x, s.r.y, r);
                else s.court.clear();
                s.r.confidence = 0.5 * body.score * (1.0 - double(s.hidden_frames) / kMaxHiddenFrames);
                update_velocity(s, true, px0, py0);
                capture_body(s, img);
                return;
            }
            if (coast(s, img, body, r)) return;
            set_lost(s);
            return;
        }
        const bool had_position = s.r.state != TrackState::Lost;
        s.r.state = TrackState::Tracked;
        s.r.x = m.x;
        s.r.y = m.y;
        s.r.confidence = std::clamp(m.score, 0.0, 1.0);
        s.lost_frames = 0;
        const bool walked_off = leave_hold(s, px0, py0);
        update_velocity(s, had_position && !walked_off, px0, py0);
        capture_body(s, img);
    }

    // A lost marker taken back at the faint edge that walked steadily (edge_chains.h): it is
    // followed by that edge alone while the edge stays faint.
    void take_chain(Slot& s, int chain, const ImageView& img) {
        s.chains.keep_only(chain);
        s.chain_led = true;
        report_chain(s, img);
    }
    void report_chain(Slot& s, const ImageView& img) {
        const EdgeChains::Hit& h = s.chains.last(0);
        s.r.state = TrackState::Tracked;
        s.r.x = h.x;
        s.r.y = h.y;
        s.r.confidence = std::clamp(h.score, 0.0, 1.0);
        s.lost_frames = 0;
        s.hidden_frames = 0;
        s.held_still = false;
        s.chains.velocity(0, s.vx, s.vy);
        capture_body(s, img);
    }
    // Follows the chain that leads the slot. False when its edge has grown clear enough for the
    // kernel, which then follows it; the chain found nowhere near loses the marker again.
    bool follow_chain(Slot& s, const ImageView& img, double r) {
        s.chains.follow(s.edge, img, result.frame, r);
        const bool found = !s.chains.empty() && s.chains.last(0).frame == result.frame;
        if (found && s.chains.last(0).score < kWeakKernel) {
            report_chain(s, img);
            return true;
        }
        s.chains.clear();
        s.chain_led = false;
        if (found) return false;
        set_lost(s);
        return true;
    }

    // Whether (x, y) lies ahead of where a walking marker was lost, along the way it walked
    // (within about 27 degrees of it): where it would be had it walked on under the bee.
    bool ahead_of_walk(const Slot& s, double x, double y, double r) const {
        const double speed = std::hypot(s.gone_vx, s.gone_vy);
        if (!walking(speed, s.gone_speed_error, r)) return false;
        const double dx = x - s.r.x, dy = y - s.r.y;
        const double along = (dx * s.gone_vx + dy * s.gone_vy) / speed;
        const double across = std::abs(dx * s.gone_vy - dy * s.gone_vx) / speed;
        return along > 0 && across <= kAheadSlope * along + kPaceSlackPx;
    }
    static constexpr double kAheadSlope = 0.5;

    // Whether a kernel match lies where a walking marker's pace puts it this frame: the position
    // buffer's slope at kWalkSpeedRadii a frame or more, standing out of its scatter, carried one
    // frame on from the last report, within kOnPaceRadii.
    bool continues_walk(const Slot& s, const ConvMatch& m, double r) const {
        if (s.hidden_frames > 0) return false;
        const double speed = s.hide_speed();
        if (speed < kWalkSpeedRadii * r || trail_rests(s, r)) return false;
        return std::hypot(m.x - (s.r.x + s.hide_vx), m.y - (s.r.y + s.hide_vy)) <= kOnPaceRadii * r;
    }
    static constexpr double kOnPaceRadii = 0.2;

    // A resting queen held under the bees that hide her may walk off under them: the pile stays
    // and so does her patch, but her body and her court move with her (court_flow.h). Once they
    // have moved kCourtWalkRadii in the last kCourtWindow frames, the held place moves with
    // them, by that much and then frame by frame while they walk on (`occluded` seed 32: she
    // walked 16 px under a pile that never slid, reported 7-15 px off in seven frames). A slower
    // drift is the court's jitter and the bees crawling past, a few pixels over a long rest.
    void follow_court(Slot& s, const ImageView& img, double r) {
        if (!s.court.captured()) return;
        const CourtStep step = s.court.measure(img);
        // A queen walks up to about a third of a marker radius a frame; a larger step is most
        // often a worker crawling through the ring, a few blocks moving as one (6 px on
        // `occluded` seed 59, while she rested). Allowing half a radius let such steps move
        // resting queens (2592x1944 seed 20: three reports beyond 7 px).
        const bool plausible = step.valid && std::hypot(step.dx, step.dy) <= kCourtMaxStepRadii * r;
        const double sx = plausible ? step.dx : 0, sy = plausible ? step.dy : 0;
        CourtPath& c = s.court_path;
        c.add(sx, sy);
        const double wx = c.over(kCourtWindow, CourtPath::CourtX), wy = c.over(kCourtWindow, CourtPath::CourtY);
        // Once walking, she walks on while they keep half that pace (they jitter about it).
        const bool walks = c.walked() >= (c.walks ? 0.5 : 1.0) * kCourtWalkRadii * r;
        if (walks) {
            // The whole window's walk when she sets off, then each frame's step.
            const double mx = c.walks ? sx : wx, my = c.walks ? sy : wy;
            s.hide_x += mx;
            s.hide_y += my;
            c.moved(mx, my);
        }
        c.walks = walks;
        c.seen = step.valid ? c.seen + 1 : 0;
        if (c.drift() >= kCourtDriftRadii * r) c.drifted = true;
    }
    static constexpr double kCourtWalkRadii = 0.4;

    // Whether her court was seen in each of the last kCourtWindow frames and stood still (less
    // than half the walk that moves a hold).
    bool court_rests(const Slot& s, double r) const {
        return s.court_path.seen >= kCourtWindow && s.court_path.walked() < 0.5 * kCourtWalkRadii * r;
    }
    // Whether her court has gone kCourtDriftRadii one way over the last kCourtDriftWindow frames
    // of a hold at rest without the held place following (follow_court() moves it only with a
    // brisk walk). Its steps follow a walk by half to four fifths of it and miss a slow one
    // (court_flow.h), so the held place may have been left behind: she is still held (and taken
    // back as a held queen where her marker shows), but reported lost, the honest answer for a
    // robot arm, and the last report stays where she was seen to rest (docs/evaluation.md).
    bool court_drifts(const Slot& s, double r) const { return s.court_path.drift() >= kCourtDriftRadii * r; }
    // Whether her court has moved the held place kCourtDriftRadii from where she was seen to
    // rest: its steps come late and fall short of her walk, so she may be a radius or more on by
    // then, and is reported lost the same way (4000x3000 seed 6: the hold led 8 px while she
    // walked 15 px off, reported 7.3-12.3 px off in frames 112-114 with under 9 % in view).
    bool court_led_far(const Slot& s, double r) const { return s.court_path.led() >= kCourtDriftRadii * r; }
    // Whether her court, having drifted off in this hold, stays off: away from the held place,
    // over the whole hold, by a walk's length (kCourtWalkRadii) or more. A slow walk-off slows
    // the drift over the last 12 frames as she settles, and the held place was reported again
    // 8-9 px off (`occluded` seed 59: the drift 0.62 radii in frame 87, 0.13-0.41 after, while
    // the court stayed 0.45-0.58 radii off); where the court jitters about a resting queen it
    // comes back (2592x1944 seed 22: drifted 0.63 radii, 0.27-0.39 off the hold after).
    bool court_stays_off(const Slot& s, double r) const {
        return s.court_path.drifted && s.court_path.strayed() >= kCourtWalkRadii * r;
    }
    // Whether her patch, taken at the held place each frame, has matched off it one way over
    // the last PatchOffsets::kFrames frames of a hold at rest, by kPatchOffRadii on average: the
    // pile over a walking queen drags her patch after her by a pixel or so a frame, while
    // workers crawling over a resting one jitter it about the held place. The slide test
    // (kSlideRadii) misses such a walk-off when one frame's step falls short (`occluded` seed
    // 118: held 8-16 px off her in frames 351-355, her patch 0.9-1.5 px off the held place on
    // her side, 0.91 px in frame 353; reported lost from frame 352 now). She is still held, as
    // for court_drifts(), but reported lost (docs/evaluation.md).
    static bool patch_leaves(const Slot& s, double r) {
        return s.patch_offsets.full() && s.patch_offsets.mean_offset() >= kPatchOffRadii * r;
    }
    static constexpr double kPatchOffRadii = 0.1;

    static constexpr double kCourtDriftRadii = 0.6;
    static constexpr double kCourtMaxStepRadii = 0.3;
    static constexpr double kCourtReserveScale = 1.25;  // room for a marker that grows a little

    // The edge kernel's match where a hidden marker may have walked by now, `frames` frames at
    // its plausible speed from the prediction (up to kFarWindowRadii): valid only for a clearly
    // visible marker (min_score), and only when that window is larger than `half`.
    ConvMatch clear_marker_within(const Slot& s, const ImageView& img, double px, double py, double r, int frames,
                                  double half, double min_score = kFarScore) const {
        const double far = std::min(p.max_speed * r * (1 + frames) + 2.0, kFarWindowRadii * r);
        if (!(far > half)) return {};
        ConvMatch m = s.edge.match(img, px, py, far);
        if (m.valid && m.score < min_score) m.valid = false;
        return m;
    }

    // Whether the body patch, matched at `body`, is as bright as when it was taken in the last
    // frame, within kDipBrightness of its spread of grey levels (BodyTracker::brightness()).
    // Where a resting queen's match dipped on our sequences, the weighted mean moved by at most
    // 0.13 of it from one frame to the next; where a cut took her and her court away (falsepos
    // seed 29, 3-bit marker), it rose by 0.36.
    bool same_brightness(const Slot& s, const ImageView& img, const ConvMatch& body) const {
        const double change = s.body.brightness_at(img, body.x, body.y) - s.body.brightness();
        return std::abs(change) <= kDipBrightness * s.body.spread();
    }
    static constexpr double kDipBrightness = 0.2;

    // Whether the trail shows the marker resting: no walk beyond its own jitter (two standard
    // errors of its velocity).
    static bool trail_rests(const Slot& s, double r) {
        return !walking(s.hide_speed(), s.hide_speed_error, r);
    }
    // Whether a speed with that standard error is a walk: above resting by more than its scatter.
    static bool walking(double speed, double error, double r) {
        return speed - kWalkSignificance * error > kRestSpeedRadii * r;
    }

    // A walking queen whose marker is wholly hidden walks on: carry her along the velocity she had
    // when it vanished (the position buffer's mean), while her body patch keeps moving that way at
    // two thirds of her pace or more. Behind a straight walk the patch kept 0.9-1.1 of it on our
    // sequences; where she slowed or turned it fell to 0.5-0.6 and the heading had gone wrong by
    // 8-12 px. After kCoastRadii the estimate is a guess and she is lost there, the best place to
    // leave a robot arm or the evaluation's carry-over.
    // A slow or jittery trail (a partly hidden marker wanders by a pixel) is not a walk: a
    // worker crawling over a still queen drags the patch along with it.
    bool coast(Slot& s, const ImageView& img, const ConvMatch& body, double r) {
        if (s.hide_speed() < kWalkSpeedRadii * r || !body.valid || body.score < kFaintBodyScore || !s.body.captured())
            return false;
        const double n = s.hidden_frames + 1;
        if (s.hide_speed() * n > kCoastRadii * r) return false;
        if (s.body_along + kPaceSlackPx < kCoastPaceFraction * s.hide_speed() * n) return false;
        // Nor once the patch has gone off her heading (by more than a pixel and a quarter of its
        // way along it): she turns under the cover, and straight on she would soon be reported
        // off her (occluded seed 37: 35 degrees in nine frames, 7.8-17 px off). Steering by the
        // patch instead went wrong as often: a worker crawling across her pulls it sideways.
        if (std::abs(s.body_across) > kPaceSlackPx + kCoastTurn * s.body_along) return false;
        ++s.hidden_frames;
        s.held_still = false;
        s.r.state = TrackState::Tracked;
        s.r.x = s.hide_x + s.hide_vx * n;
        s.r.y = s.hide_y + s.hide_vy * n;
        s.r.confidence = kCoastConfidence * (1.0 - s.hide_speed() * n / (kCoastRadii * r));
        s.vx = s.hide_vx;
        s.vy = s.hide_vy;
        capture_body(s, img);
        return true;
    }

    // The appearance test (appearance.h) for a kernel match of a lost marker: its correlation
    // with the print of its code at its last size and orientation, 1 when there is nothing to
    // draw. Half hidden or turned, a marker still correlates clearly (0.24..0.78 where our
    // sequences took one back); comb structures do not (<= 0).
    double print_correlation(const Slot& s, const ImageView& img, const ConvMatch& m) const {
        Appearance a;
        if (!print_match(img, s.conv.shape(), m.x, m.y, s.r.angle, s.r.id, a)) return 1.0;
        return a.print;
    }

    // Where a held marker's surroundings went since the last frame: computed once per frame,
    // and only when the marker was not found right where it was expected.
    const ConvMatch& body_match(Slot& s, const ImageView& img) const {
        if (!s.body_checked) {
            s.body_checked = true;
            s.body_now = ConvMatch{};
            if (p.method == Method::WhyComb && s.active && s.r.state != TrackState::Lost && s.body.captured() &&
                !img.empty()) {
                double px, py;
                predict(s, px, py);
                s.body_now = s.body.match(img, px, py, body_shift(std::max(s.conv.shape().a, 2.0)));
            }
        }
        return s.body_now;
    }

    // The body patch: five marker radii around the marker (thorax, abdomen, the court's heads),
    // sampled at about a quarter of the radius.
    void capture_body(Slot& s, const ImageView& img) const {
        if (p.method != Method::WhyComb) return;
        const double r = std::max(s.r.a, 2.0);
        s.body.capture(img, s.r.x, s.r.y, static_cast<int>(std::ceil(kBodyRadii * r)),
                       std::max(1, static_cast<int>(std::lround(r / 4))));
    }
    int body_shift(double r) const {
        const double reach = p.max_speed > 0 ? p.max_speed * r + 2.0 : p.search_window * r;
        return static_cast<int>(std::ceil(std::min(reach, p.search_window * r)));
    }

    static constexpr double kBodyRadii = 5.0;
    static constexpr double kWeakKernel = 0.35;     // below it the kernel must agree with the body ...
    static constexpr double kAgreeRadii = 0.5;
    static constexpr double kWeakStepRadii = 0.5;   // ... and step no further from the prediction
    // Body match that follows a hidden marker. Under a worker over a resting queen with a sixth
    // of her marker showing it dips to 0.745-0.798 for a frame (occluded seed 20: at 0.8 she was
    // given up five times, 107 visible frames lost); 0.75 keeps her, at the price of holding a
    // queen who walks off under the worker a little longer (docs/evaluation.md).
    static constexpr double kBodyScore = 0.75;
    static constexpr int kMaxDipFrames = 2;         // frames in a row a resting hold may dip under it
    static constexpr double kCutScore = 0.5;        // body match below which the scene changed
    static constexpr double kFaintBodyScore = 0.6;  // below it a faint edge or a carried-on queen
                                                    // no longer counts as hers
    static constexpr int kMaxHiddenFrames = 100;    // longest run followed by the body alone
    static constexpr double kBodyReachRadii = 0.5;  // farthest it follows her from where it began
    static constexpr double kRestRadii = 0.25;      // within it she rests where the marker vanished
    static constexpr double kSlideRadii = 0.09;     // a held queen's patch sliding this far a frame ...
    static constexpr int kSlideFrames = 3;          // ... this many frames in a row: she walks off
    static constexpr double kRestSpeedRadii = 0.03; // per frame: slower than this is resting ...
    static constexpr double kWalkSignificance = 2.0;  // ... or within this many standard errors
    static constexpr double kPaceFraction = 0.5;    // ... else the body must move this share of her pace
    static constexpr double kPaceSlackPx = 1.0;
    static constexpr double kWalkSpeedRadii = 0.1;  // per frame: a queen this fast walks on when hidden
    static constexpr double kCoastRadii = 3.0;      // farthest she is carried along her heading
    static constexpr double kCoastConfidence = 0.3;
    static constexpr double kCoastPaceFraction = 2.0 / 3;  // share of her pace the patch must keep
    static constexpr double kCoastTurn = 0.25;     // patch's way across her heading per px along it

    static constexpr double kReacquireMargin = 0.2;   // extra edge score to resume from lost ...
    static constexpr double kFaintReacquireMargin = 0.1;  // ... or this much amid the queen's body
    static constexpr double kQueenAround = 0.3;       // body match that says the queen is still there
    static constexpr double kFaintNearRadii = 2.0;    // ... within this of where she was lost
    static constexpr double kFaintAlonePrint = 0.4;   // ... or print correlation that says it is her
    static constexpr double kLostNearRadii = 4.0;    // widest window at the lost threshold
    static constexpr double kFarWindowRadii = 8.0;    // widest kernel search for a lost marker
    static constexpr double kFarScore = 0.65;         // edge score to re-acquire it far away
    static constexpr double kReacquireAppearance = 0.2;  // print correlation to take it back
    // Print correlation under which a faint edge of a followed marker is not hers where her
    // surroundings match under kBodyScore: of 258 faint edges within 7 px of her on seven
    // sequences 22 read under it, one with surroundings under kBodyScore (docs/evaluation.md).
    static constexpr double kFaintPrint = 0.1;
    static constexpr double kCutAppearance = 0.6;        // ... after a cut
};

Tracker::Tracker(const TrackerParams& params) : impl_(std::make_unique<Impl>(params)) {}
Tracker::~Tracker() = default;
Tracker::Tracker(Tracker&&) noexcept = default;
Tracker& Tracker::operator=(Tracker&&) noexcept = default;

const TrackerParams& Tracker::params() const { return impl_->p; }
void Tracker::set_params(const TrackerParams& params) { impl_->configure(params); }
const FrameResult& Tracker::process(const ImageView& frame) { return impl_->process(frame); }
void Tracker::reset() { impl_->reset(); }
const FrameResult& Tracker::last() const { return impl_->result; }
const DetectorStats& Tracker::detector_stats() const { return impl_->detector.stats(); }

}  // namespace whycomb
