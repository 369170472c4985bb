// Every number a user can set is refused when it is not a number (NaN, an infinity), with the
// setting's name: NaN passes comparisons like `x < 0` unnoticed, so each field is tried here.
#include "whycomb/synth_hive.h"
#include "whycomb/tracker.h"
#include <gtest/gtest.h>
#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

using namespace whycomb;

namespace {

const double kNotFinite[] = {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                             -std::numeric_limits<double>::infinity()};

}  // namespace

TEST(SettingsValidation, EveryDetectorNumberMustBeFinite) {
    const std::vector<std::pair<const char*, double DetectorParams::*>> fields = {
        {"max_radius", &DetectorParams::max_radius},
        {"area_ratio_tolerance", &DetectorParams::area_ratio_tolerance},
        {"concentricity_abs_px", &DetectorParams::concentricity_abs_px},
        {"concentricity_ratio", &DetectorParams::concentricity_ratio},
        {"circularity_tolerance", &DetectorParams::circularity_tolerance},
        {"inner_d_min", &DetectorParams::inner_d_min},
        {"inner_d_max", &DetectorParams::inner_d_max},
        {"min_radius", &DetectorParams::min_radius},
        {"min_profile", &DetectorParams::min_profile},
        {"edge_rms_abs", &DetectorParams::edge_rms_abs},
        {"edge_rms_px", &DetectorParams::edge_rms_px},
        {"min_code_confidence", &DetectorParams::min_code_confidence},
        {"code_residual_abs_px", &DetectorParams::code_residual_abs_px},
        {"code_residual_ratio", &DetectorParams::code_residual_ratio},
        {"min_code_purity", &DetectorParams::min_code_purity},
        {"code_purity_px", &DetectorParams::code_purity_px},
        {"weak_code_purity", &DetectorParams::weak_code_purity},
        {"weak_code_confidence", &DetectorParams::weak_code_confidence},
        {"covered_min_print", &DetectorParams::covered_min_print},
        {"covered_min_rim", &DetectorParams::covered_min_rim},
        {"covered_min_code_confidence", &DetectorParams::covered_min_code_confidence},
        {"covered_min_code_purity", &DetectorParams::covered_min_code_purity},
        {"local_window_radii", &DetectorParams::local_window_radii},
    };
    ASSERT_EQ(validate(DetectorParams{}), "");
    for (const auto& [name, field] : fields)
        for (double v : kNotFinite) {
            DetectorParams p;
            p.*field = v;
            const std::string e = validate(p);
            EXPECT_NE(e.find(name), std::string::npos) << name << " = " << v << ": '" << e << "'";
            EXPECT_THROW(CircleDetector{p}, std::invalid_argument) << name << " = " << v;
        }
}

TEST(SettingsValidation, EveryTrackerNumberMustBeFinite) {
    const std::vector<std::pair<const char*, double TrackerParams::*>> fields = {
        {"search_window", &TrackerParams::search_window}, {"min_correlation", &TrackerParams::min_correlation},
        {"max_speed", &TrackerParams::max_speed},         {"min_appearance", &TrackerParams::min_appearance},
        {"min_rim_step", &TrackerParams::min_rim_step},   {"min_print_span", &TrackerParams::min_print_span},
    };
    ASSERT_EQ(validate(TrackerParams{}), "");
    for (const auto& [name, field] : fields)
        for (double v : kNotFinite) {
            TrackerParams p;
            p.*field = v;
            const std::string e = validate(p);
            EXPECT_NE(e.find(name), std::string::npos) << name << " = " << v << ": '" << e << "'";
            EXPECT_THROW(Tracker{p}, std::invalid_argument) << name << " = " << v;
        }
    // The detector's settings inside the tracker's are checked too.
    TrackerParams p;
    p.detector.min_radius = kNotFinite[0];
    EXPECT_NE(validate(p).find("min_radius"), std::string::npos);
}

TEST(SettingsValidation, EverySynthNumberMustBeFinite) {
    using S = synth::HiveScenario;
    const std::vector<double S::*> fields = {
        &S::workers_per_100cm2, &S::workers_above_queen, &S::court_gap_mm, &S::crawl_rate, &S::crawl_miss_min_mm,
        &S::crawl_miss_max_mm, &S::crawl_stop_chance, &S::queen_walking, &S::no_queen, &S::no_marker,
        &S::fog_min, &S::fog_max, &S::fog_period, &S::smudges_per_100cm2, &S::vignetting, &S::blur_sigma,
        &S::defocus_sigma, &S::noise_sigma,
    };
    ASSERT_EQ(synth::validate(synth::HiveConfig{}), "");
    for (std::size_t k = 0; k < fields.size(); ++k)
        for (double v : kNotFinite) {
            synth::HiveConfig c;
            c.scenario.*fields[k] = v;
            EXPECT_NE(synth::validate(c), "") << "scenario field " << k << " = " << v;
        }
    for (double v : kNotFinite) {
        synth::HiveConfig c;
        c.px_per_mm = v;
        EXPECT_NE(synth::validate(c), "");
        c = synth::HiveConfig{};
        c.marker_px = v;
        EXPECT_NE(synth::validate(c), "");
    }
}
