#include "detector_options.h"

#include "whycomb/circle_detector.h"

namespace whycomb::cli {

std::set<std::string> detector_option_names() {
    return {"bits", "family", "max-markers", "min-radius", "max-radius", "inner-range-min", "inner-range-max",
            "threshold-attempts", "hamming", "threads"};
}

std::string detector_option_help() {
    return "  --family whycode|whycon   marker family (default whycode)\n"
           "  --bits N              WhyCode code bits, 2..8 (default 2)\n"
           "  --hamming N           minimum Hamming distance of the ID table (default 1)\n"
           "  --max-markers N       markers per image/frame\n"
           "  --min-radius PX       smallest accepted marker radius, px (default 5)\n"
           "  --max-radius PX       largest marker radius considered, px (default: no limit)\n"
           "  --inner-range-min D   inner-segment filter, lower bound of d (default per family)\n"
           "  --inner-range-max D   inner-segment filter, upper bound of d (default per family)\n"
           "  --threshold-attempts N  thresholds tried per image when nothing is found (default 4;\n"
           "                        6 when tracking)\n"
           "  --threads N           threads of a full-frame search, 0..64 (default 0: one per core);\n"
           "                        the result is the same for any number\n"
           "  --no-filter           disable the inner-segment filter\n";
}

DetectorParams detector_params_from(const Args& a, const DetectorParams& base) {
    DetectorParams p = base;
    if (a.has("family") && !parse_family(a.str("family"), p.family))
        throw std::invalid_argument("option --family: expected whycode or whycon, got '" + a.str("family") + "'");
    p.bits = a.int_value("bits", p.bits);
    p.min_hamming = a.int_value("hamming", p.min_hamming);
    p.max_markers = a.int_value("max-markers", p.max_markers);
    p.min_radius = a.num("min-radius", p.min_radius);
    p.max_radius = a.num("max-radius", p.max_radius);
    p.inner_d_min = a.num("inner-range-min", p.inner_d_min);
    p.inner_d_max = a.num("inner-range-max", p.inner_d_max);
    p.threshold_attempts = a.int_value("threshold-attempts", p.threshold_attempts);
    p.threads = a.int_value("threads", p.threads);
    if (a.flag("no-filter")) p.inner_filter = false;
    const std::string err = validate(p);
    if (!err.empty()) throw std::invalid_argument(err);
    return p;
}

std::set<std::string> tracker_option_names() {
    auto names = detector_option_names();
    for (const char* n : {"method", "target-id", "markers", "search-window", "min-correlation", "lost-after", "max-speed", "rescan-interval", "search-bands", "min-appearance", "min-rim", "min-print-span"})
        names.insert(n);
    return names;
}

TrackerParams tracker_params_from(const Args& args) {
    TrackerParams p;
    p.detector = detector_params_from(args, p.detector);
    if (args.has("method") && !parse_method(args.str("method"), p.method))
        throw std::invalid_argument("option --method: expected whycode, convolution or whycomb, got '" +
                                    args.str("method") + "'");
    p.target_id = args.int_value("target-id", p.target_id);
    p.max_markers = args.int_value("markers", p.max_markers);
    p.search_window = args.num("search-window", p.search_window);
    p.min_correlation = args.num("min-correlation", p.min_correlation);
    p.lost_after = args.int_value("lost-after", p.lost_after);
    p.max_speed = args.num("max-speed", p.max_speed);
    p.rescan_interval = args.int_value("rescan-interval", p.rescan_interval);
    p.search_bands = args.int_value("search-bands", p.search_bands);
    p.min_appearance = args.num("min-appearance", p.min_appearance);
    p.min_rim_step = args.num("min-rim", p.min_rim_step);
    p.min_print_span = args.num("min-print-span", p.min_print_span);
    const std::string err = validate(p);
    if (!err.empty()) throw std::invalid_argument(err);
    return p;
}

}  // namespace whycomb::cli
