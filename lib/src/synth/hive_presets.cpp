// The presets of the synthetic hive (the paper's datasets, Sec. IV-A) and the config checks.
#include "whycomb/marker_geometry.h"
#include "whycomb/necklace.h"
#include "whycomb/synth_hive.h"

#include <cmath>

namespace whycomb::synth {

const char* to_string(HivePreset preset) {
    switch (preset) {
        case HivePreset::Occluded:
            return "occluded";
        case HivePreset::FalsePos:
            return "falsepos";
        case HivePreset::Clean:
            return "clean";
    }
    return "?";
}

bool parse_preset(const std::string& name, HivePreset& out) {
    for (HivePreset p : {HivePreset::Occluded, HivePreset::FalsePos, HivePreset::Clean})
        if (name == to_string(p)) {
            out = p;
            return true;
        }
    return false;
}

HiveConfig preset_config(HivePreset preset) {
    HiveConfig c;
    HiveScenario& s = c.scenario;
    switch (preset) {
        case HivePreset::Occluded:
            // A court that has accepted the marker and crawls over it all the time.
            c.frames = 875;
            s.workers_per_100cm2 = 18;
            s.workers_above_queen = 0.3;
            s.court_min = 8;
            s.court_max = 12;
            s.crawl_rate = 0.06;
            s.max_crawlers = 2;
            s.crawl_miss_min_mm = 0;
            s.crawl_miss_max_mm = 3.0;
            s.crawl_stop_chance = 0.6;
            s.crawl_stop_max = 60;
            s.queen_walking = 0.25;
            s.fog_min = 0.1;
            s.fog_max = 0.35;
            break;
        case HivePreset::FalsePos:
            // Frames picked across a long recording: many larvae and debris, cuts between shots,
            // and shots without the queen or without her marker.
            c.frames = 635;
            s.comb.curled_larvae = 0.25;
            s.comb.ring_larvae = 0.12;
            s.comb.capped = 0.2;
            s.comb.empty_glint = 0.4;
            s.comb.dark_debris = 12;
            s.comb.bright_debris = 10;
            s.comb.bee_parts = 8;
            s.comb.wings = 5;
            s.workers_per_100cm2 = 8;
            s.workers_above_queen = 0.2;
            s.court_min = 6;
            s.court_max = 10;
            s.court_gap_mm = 1.0;
            s.crawl_rate = 0.015;
            s.max_crawlers = 1;
            s.crawl_miss_min_mm = 0.5;
            s.crawl_miss_max_mm = 4.0;
            s.crawl_stop_chance = 0.3;
            s.crawl_stop_max = 25;
            s.queen_walking = 0.35;
            s.shot_frames = 50;
            s.no_queen = 0.2;
            s.no_marker = 0.15;
            s.fog_min = 0.05;
            s.fog_max = 0.35;
            s.smudges_per_100cm2 = 4;
            s.blur_sigma = 0.9;
            s.noise_sigma = 3;
            break;
        case HivePreset::Clean:
            // A calm court that keeps its distance, a clear glass.
            c.frames = 500;
            s.workers_per_100cm2 = 10;
            s.workers_above_queen = 0.1;
            s.court_min = 6;
            s.court_max = 8;
            s.court_gap_mm = 1.5;
            s.crawl_rate = 0.004;
            s.max_crawlers = 1;
            s.crawl_miss_min_mm = 2.5;
            s.crawl_miss_max_mm = 4.5;
            s.crawl_stop_chance = 0.1;
            s.crawl_stop_max = 10;
            s.fog_min = 0.02;
            s.fog_max = 0.12;
            s.smudges_per_100cm2 = 1;
            s.blur_sigma = 0.6;
            s.defocus_patches = 1;
            s.noise_sigma = 2;
            break;
    }
    return c;
}

namespace {

bool fraction(double v) {
    return v >= 0 && v <= 1;
}

}  // namespace

std::string validate(const HiveConfig& c) {
    const HiveScenario& s = c.scenario;
    // NaN passes every `x < limit` test below, and an infinity some: refuse both first.
    for (double v : {c.px_per_mm, c.marker_px, s.workers_per_100cm2, s.workers_above_queen, s.court_gap_mm,
                     s.crawl_rate, s.crawl_miss_min_mm, s.crawl_miss_max_mm, s.crawl_stop_chance, s.queen_walking,
                     s.no_queen, s.no_marker, s.fog_min, s.fog_max, s.fog_period, s.smudges_per_100cm2,
                     s.vignetting, s.blur_sigma, s.defocus_sigma, s.noise_sigma})
        if (!std::isfinite(v)) return "scenario and scale settings must be finite numbers";
    if (c.width < 64 || c.width > 8192 || c.height < 64 || c.height > 8192)
        return "width and height must be 64..8192";
    if (c.frames < 1) return "frames must be at least 1";
    if (c.bits < geometry::kMinBits || c.bits > geometry::kMaxBits) return "bits must be 2..8";
    if (c.id < 1 || c.id > Necklace(c.bits).count())
        return "id must be 1.." + std::to_string(Necklace(c.bits).count()) + " for " +
               std::to_string(c.bits) + " bits";
    if (!(c.px_per_mm >= 2 && c.px_per_mm <= 50)) return "px_per_mm must be 2..50";
    if (!(c.marker_px == 0 || (c.marker_px >= 8 && c.marker_px <= 400)))
        return "marker_px must be 0 (automatic) or 8..400";
    if (!(s.workers_per_100cm2 >= 0 && s.workers_per_100cm2 <= 200))
        return "workers_per_100cm2 must be 0..200";
    if (s.court_min < 0 || s.court_max > 16 || s.court_min > s.court_max)
        return "court_min..court_max must lie in 0..16";
    if (!(s.court_gap_mm >= 0 && s.court_gap_mm <= 20)) return "court_gap_mm must be 0..20";
    if (s.max_crawlers < 0) return "max_crawlers must not be negative";
    if (!(s.crawl_miss_min_mm >= 0 && s.crawl_miss_min_mm <= s.crawl_miss_max_mm))
        return "crawl miss range is empty";
    if (s.shot_frames < 0) return "shot_frames must not be negative";
    for (double f : {s.workers_above_queen, s.crawl_rate, s.crawl_stop_chance, s.queen_walking, s.no_queen,
                     s.no_marker, s.fog_min, s.fog_max, s.vignetting})
        if (!fraction(f)) return "scenario fractions (chances, fog, vignetting) must be 0..1";
    if (s.fog_min > s.fog_max) return "fog_min must not exceed fog_max";
    if (!(s.fog_period > 0)) return "fog_period must be positive";
    if (s.blur_sigma < 0 || s.defocus_sigma < 0 || s.noise_sigma < 0 || s.smudges_per_100cm2 < 0 ||
        s.defocus_patches < 0)
        return "blur, defocus, noise and smudges must not be negative";
    return {};
}

}  // namespace whycomb::synth
