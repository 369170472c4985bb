// A synthetic sequence: the static comb rendered once, the moving scene composited per frame,
// then the optics.
#include "hive_simulation.h"
#include "ir_optics.h"
#include "whycomb/necklace.h"
#include "whycomb/synth_hive.h"

#include <stdexcept>

namespace whycomb::synth {

struct HiveSequence::Impl {
    HiveConfig config;
    MarkerLook look;
    Comb comb;
    InfraredOptics optics;
    HiveSimulation sim;
    Canvas canvas;

    explicit Impl(const HiveConfig& c) : config(c), sim(c) {
        look.bits = c.bits;
        look.word = Necklace(c.bits).word(c.id);
        CombParams comb_params = c.scenario.comb;
        comb_params.px_per_mm = c.px_per_mm;
        comb_params.seed = c.seed;
        comb = render_comb(c.width, c.height, comb_params);
        optics = InfraredOptics(c.width, c.height, c.px_per_mm, c.scenario, c.seed);
    }

    // The scene of `frame`, replaying from the start when it lies behind.
    HiveScene scene_at(int frame) {
        if (frame < 0 || frame >= config.frames)
            throw std::out_of_range("frame " + std::to_string(frame) + " is outside 0.." +
                                    std::to_string(config.frames - 1));
        if (frame < sim.frame()) sim = HiveSimulation(config);
        while (sim.frame() < frame) sim.advance();
        return sim.scene();
    }

    FrameTruth truth_of(int frame, const HiveScene& scene, const OcclusionMask& mask) const {
        FrameTruth t;
        t.frame = frame;
        t.marker_present = scene.marker_present;
        if (!scene.marker_present) return t;
        t.pose = scene.marker;
        t.x = scene.marker.x;
        t.y = scene.marker.y;
        t.angle = scene.marker.angle;
        t.radius = scene.marker.radius;
        t.visible = visible_fraction(scene.marker, mask, config.width, config.height);
        return t;
    }
};

HiveSequence::HiveSequence(const HiveConfig& config) {
    const std::string err = validate(config);
    if (!err.empty()) throw std::invalid_argument(err);
    impl_ = std::make_unique<Impl>(config);
}

HiveSequence::~HiveSequence() = default;
HiveSequence::HiveSequence(HiveSequence&&) noexcept = default;
HiveSequence& HiveSequence::operator=(HiveSequence&&) noexcept = default;

const HiveConfig& HiveSequence::config() const {
    return impl_->config;
}
int HiveSequence::frames() const {
    return impl_->config.frames;
}
const std::vector<Distractor>& HiveSequence::distractors() const {
    return impl_->comb.distractors;
}

Image8 HiveSequence::render(int frame, FrameTruth* truth) {
    Impl& m = *impl_;
    const HiveScene scene = m.scene_at(frame);
    m.canvas.width = m.comb.canvas.width;
    m.canvas.height = m.comb.canvas.height;
    m.canvas.v = m.comb.canvas.v;  // reuses the buffer after the first frame
    for (const Bee& b : scene.under) draw_bee(m.canvas, b);
    OcclusionMask mask;
    if (scene.queen_present) draw_bee(m.canvas, scene.queen);
    if (scene.marker_present) {
        draw_marker(m.canvas, scene.marker, m.look);
        mask = OcclusionMask(scene.marker);
    }
    for (const Bee& b : scene.over) draw_bee(m.canvas, b, scene.marker_present ? &mask : nullptr);
    if (truth) *truth = m.truth_of(frame, scene, mask);
    m.optics.apply(m.canvas, frame);
    return to_image8(m.canvas);
}

FrameTruth HiveSequence::truth(int frame) {
    Impl& m = *impl_;
    const HiveScene scene = m.scene_at(frame);
    OcclusionMask mask;
    if (scene.marker_present) {
        mask = OcclusionMask(scene.marker);
        for (const Bee& b : scene.over) add_occlusion(b, mask);
    }
    return m.truth_of(frame, scene, mask);
}

}  // namespace whycomb::synth
