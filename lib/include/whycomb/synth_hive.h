// Synthetic observation-hive sequences with ground truth (the scenes of paper Sec. IV).
//
// A sequence is a fixed comb (synth_comb.h) seen through glass by an infrared camera, with
// worker bees walking over it and the queen, carrying a WhyCode marker on her thorax, walking
// and turning slowly inside her court. Court bees crawl over her back and hide the marker
// partly or fully, and give way when she walks; the glass fogs up and clears, carries smudges of wax, and parts of the comb
// are out of focus. Every frame comes with the marker's true pose and the fraction of its disc
// that no bee covers, computed from the same per-pixel opacities the bees are drawn with.
//
// Presets follow the paper's datasets: `occluded` (875 frames of a court crawling over the
// marker), `falsepos` (635 frames of a comb full of distractors, cut into shots like frames
// picked across a long recording, some without the queen or without her marker) and `clean`
// (few occlusions, little fog).
#pragma once

#include "whycomb/image_view.h"
#include "whycomb/marker_renderer.h"
#include "whycomb/synth_comb.h"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace whycomb::synth {

// ---- bees and what they hide ------------------------------------------------------------------

enum class BeeKind { Worker, Queen };

// A bee as drawn in one frame. Workers are about 13 mm long, the queen about 20 mm; both are
// dark in infrared, with lighter hair bands on the abdomen and semi-transparent wings.
struct Bee {
    BeeKind kind = BeeKind::Worker;
    double x = 0, y = 0;  // thorax centre, px (pixel-centre convention)
    double heading = 0;   // direction the head points, radians (image coordinates, y down)
    double px_per_mm = 8.0;
    double tone = 0;                  // grey offset of this individual
    double wing_spread = 0.2;         // angle of each wing away from the body axis, radians
    double blur_dx = 0, blur_dy = 0;  // displacement during the exposure, px (0 = sharp)
};

// The opacity of what is drawn over the marker, on the pixels around its disc.
class OcclusionMask {
public:
    OcclusionMask() = default;
    // A clear mask on the pixels that the marker's outer disc touches.
    explicit OcclusionMask(const MarkerPose& marker);
    int x0() const { return x0_; }
    int y0() const { return y0_; }
    int width() const { return w_; }
    int height() const { return h_; }
    bool contains(int x, int y) const { return x >= x0_ && y >= y0_ && x < x0_ + w_ && y < y0_ + h_; }
    float at(int x, int y) const { return alpha_[index(x, y)]; }
    // Composites opacity `a` over the pixel (x, y), which must be contained.
    void cover(int x, int y, float a);

private:
    std::size_t index(int x, int y) const { return static_cast<std::size_t>(y - y0_) * w_ + (x - x0_); }
    int x0_ = 0, y0_ = 0, w_ = 0, h_ = 0;
    std::vector<float> alpha_;
};

// Draws the bee over the canvas; with `over_marker`, also composites the bee's opacity into it.
void draw_bee(Canvas& canvas, const Bee& bee, OcclusionMask* over_marker = nullptr);
// Composites the bee's opacity into the mask without drawing: the same values draw_bee uses.
void add_occlusion(const Bee& bee, OcclusionMask& mask);
// Fraction of the marker's outer black disc (radius R, tilt included) left uncovered, 0..1:
// pixels are weighted by the part of them inside the disc, and pixels outside the image count
// as covered.
double visible_fraction(const MarkerPose& marker, const OcclusionMask& mask, int image_width,
                        int image_height);

// ---- sequences ----------------------------------------------------------------------------

enum class HivePreset { Occluded, FalsePos, Clean };
const char* to_string(HivePreset preset);
bool parse_preset(const std::string& name, HivePreset& out);

// What happens in a sequence. preset_config() fills it for each preset; every field can be
// changed to build a particular situation.
struct HiveScenario {
    CombParams comb;                    // distractors of the comb (scale and seed come from HiveConfig)
    double workers_per_100cm2 = 15;     // bees walking over the comb, outside the court
    double workers_above_queen = 0.25;  // fraction of them that walk over the queen, not under
    int court_min = 8, court_max = 12;  // court bees around the queen
    double court_gap_mm = 0;            // how far their heads stay from her body (0 = touching)
    // Court bees crawling over the queen's thorax: chance per frame that one starts while fewer
    // than `max_crawlers` are under way, how far their path passes beside the marker (mm), and
    // the chance and longest length (frames) of a stop on top of it.
    double crawl_rate = 0.05;
    int max_crawlers = 2;
    double crawl_miss_min_mm = 0, crawl_miss_max_mm = 3.5;
    double crawl_stop_chance = 0.6;
    int crawl_stop_max = 50;
    double queen_walking = 0.3;  // fraction of the time the queen walks rather than rests
    // A walking queen's court gives way, as in a hive: crawls under way finish without stopping
    // on her and new ones wait until she rests. true keeps them crawling over and standing on her
    // while she walks, a stress case in which she walks far with the marker hidden.
    bool court_rides_walking_queen = false;
    // Shots: with shot_frames > 0 the sequence is cut every ~shot_frames frames and the queen
    // is placed anew; a shot has no queen with chance `no_queen` and a queen without a marker
    // with chance `no_marker`.
    int shot_frames = 0;
    double no_queen = 0, no_marker = 0;
    // Optics of the infrared camera behind the glass.
    double fog_min = 0.05, fog_max = 0.3;  // haze over the whole image, 0..1, drifting slowly
    double fog_period = 300;               // frames
    double smudges_per_100cm2 = 3;         // wax on the glass
    double vignetting = 0.35;              // brightness lost at the corners, 0..1
    double blur_sigma = 0.8;               // defocus of the whole image, px
    int defocus_patches = 3;               // areas of the comb bulging out of focus
    double defocus_sigma = 1.8;            // their extra blur, px
    double noise_sigma = 2.5;              // sensor noise, grey levels
    bool motion_blur = false;              // smear moving bees over the exposure
};

// A sequence to render. The defaults are a generic busy scene; preset_config() gives the presets.
struct HiveConfig {
    int width = 1600, height = 1200;
    int frames = 875;
    std::uint32_t seed = 1;
    int bits = 2;  // the queen's marker: WhyCode with this many bits ...
    int id = 1;    // ... showing Necklace(bits).word(id)
    // Scale of the scene. 8 px/mm puts half a comb into 1600x1200; a larger image shows more
    // comb at the same scale, like the 4000x3000 cameras of the paper.
    double px_per_mm = 8.0;
    // Diameter of the marker's outer black disc, px; 0 = 2.75 mm at px_per_mm (22 px at 8 px/mm).
    double marker_px = 0;
    HiveScenario scenario;
};

// The frame count and scenario of a preset; the other fields keep their defaults.
HiveConfig preset_config(HivePreset preset);
// Empty when valid, else what is wrong (names the field).
std::string validate(const HiveConfig& config);

// Ground truth of one frame.
struct FrameTruth {
    int frame = 0;
    bool marker_present = false;  // false: the queen or her marker is not in the frame
    double x = 0, y = 0;          // marker centre, px (pixel-centre convention), even when hidden
    double visible = 0;           // fraction of the marker's disc not covered by bees, 0..1
    double angle = 0;             // marker orientation (its +x axis), radians, image coordinates
    double radius = 0;            // outer black radius R, px
    MarkerPose pose;              // the full pose, tilt included
};

class HiveSequence {
public:
    // Lays out and renders the static comb; throws std::invalid_argument when the config is
    // invalid.
    explicit HiveSequence(const HiveConfig& config);
    ~HiveSequence();
    HiveSequence(HiveSequence&&) noexcept;
    HiveSequence& operator=(HiveSequence&&) noexcept;

    const HiveConfig& config() const;
    int frames() const;
    // Renders frame 0..frames()-1 (else throws std::out_of_range). Frames are cheapest in
    // increasing order; any order gives the same pixels (the scene is replayed from the start
    // when going back).
    Image8 render(int frame, FrameTruth* truth = nullptr);
    // The truth of a frame without rendering it.
    FrameTruth truth(int frame);
    // The comb's cells and debris, for attributing false detections.
    const std::vector<Distractor>& distractors() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace whycomb::synth
