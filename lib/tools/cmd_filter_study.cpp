// whycomb filter-study: the measurements behind the inner-segment filter's defaults
// (docs/method.md). True markers over the whole sweep of sizes, tilts, blur and noise, and
// comb images full of distractors, all run through the detector with the filter off; then the
// filter's verdicts on both.
#include "args.h"
#include "commands.h"
#include "progress.h"

#include "whycomb/circle_detector.h"
#include "whycomb/inner_filter.h"
#include "whycomb/marker_renderer.h"
#include "whycomb/necklace.h"
#include "whycomb/synth_comb.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>

namespace whycomb::cli {
namespace {

struct Sample {
    double diameter = 0;  // true (markers) or measured (distractors), px
    double d = 0, a = 0, code_confidence = 0;
    double profile = 0;   // min(core_bright, ring_dark)
    double spread = 0;    // code_residual, in radii
    double purity = 0;
    double b = 0;         // semi-minor axis, px
    double edge = 0;      // edge_rms
    std::string group;    // size bucket or distractor kind
};

const char* size_bucket(double diameter) {
    if (diameter < 16) return "12-16 px";
    if (diameter < 25) return "16-25 px";
    if (diameter < 50) return "25-50 px";
    if (diameter < 100) return "50-100 px";
    return "100-200 px";
}

double percentile(std::vector<double> v, double q) {
    if (v.empty()) return NAN;
    std::sort(v.begin(), v.end());
    const double pos = q * (v.size() - 1);
    const std::size_t i = static_cast<std::size_t>(pos);
    const double f = pos - i;
    return i + 1 < v.size() ? v[i] * (1 - f) + v[i + 1] * f : v[i];
}

// The study's detector: every test of the default detector except the filters under study.
DetectorParams unfiltered(int bits) {
    DetectorParams p;
    p.bits = bits;
    p.inner_filter = false;
    p.require_code = false;
    p.min_radius = 0;
    p.min_profile = 0;
    p.edge_rms_abs = 1e9;
    return p;
}

struct Verdicts {
    bool inner = false, radius = false, profile = false, code = false;
    bool any() const { return inner || radius || profile || code; }
};

Verdicts judge(const DetectorParams& defaults, const Sample& s) {
    const InnerRange r = effective_inner_range(defaults);
    Verdicts v;
    v.inner = s.d < r.min || s.d > r.max;
    v.radius = s.a < defaults.min_radius;
    v.profile = s.profile < defaults.min_profile || !(s.edge <= defaults.edge_rms_abs + defaults.edge_rms_px / s.a);
    v.code = defaults.require_code &&
             (s.code_confidence < defaults.min_code_confidence ||
              s.spread * s.a > defaults.code_residual_abs_px + defaults.code_residual_ratio * s.a ||
              s.purity < required_purity(defaults, s.b) ||
              (defaults.bits <= 3 && s.purity < defaults.weak_code_purity &&
               s.code_confidence < defaults.weak_code_confidence));
    return v;
}

enum class Field { D, Code, Profile, Spread, Purity };

void print_d_table(const char* title, const std::map<std::string, std::vector<Sample>>& groups, Field field = Field::D) {
    std::printf("\n%s\n\n| group | n | min | 0.1 %% | 1 %% | median | 99 %% | 99.9 %% | max |\n|---|---|---|---|---|---|---|---|---|\n",
                title);
    for (const auto& [name, samples] : groups) {
        std::vector<double> d;
        for (const Sample& s : samples)
            d.push_back(field == Field::D      ? s.d
                        : field == Field::Code ? s.code_confidence
                        : field == Field::Spread ? s.spread
                        : field == Field::Purity ? s.purity
                                                 : s.profile);
        std::printf("| %s | %zu | %.3f | %.3f | %.3f | %.3f | %.3f | %.3f | %.3f |\n", name.c_str(), d.size(),
                    percentile(d, 0), percentile(d, 0.001), percentile(d, 0.01), percentile(d, 0.5),
                    percentile(d, 0.99), percentile(d, 0.999), percentile(d, 1));
    }
}

}  // namespace

int cmd_filter_study(int argc, char** argv) {
    Args args(argc, argv, {"markers", "combs", "seed", "bits", "out", "width", "height"}, {"quiet"});
    if (args.help()) {
        std::printf(
            "usage: whycomb filter-study [--markers N] [--combs N] [--seed S] [--bits N] [--out DIR]\n\n"
            "Renders N true markers (diameter 12-200 px log-uniform, tilt 0-60 deg, blur sigma 0-1.5 px,\n"
            "noise sigma 0-6, on plain and comb backgrounds) and N comb images (default 1600x1200)\n"
            "without markers, detects with the inner-segment filter, the radius check and the code check\n"
            "off, and prints the distribution of the filter's d (paper Eq. 2) for both, and the default\n"
            "filter's keep and rejection rates, as markdown. --out DIR also writes the samples as CSV.\n");
        return 0;
    }
    const long n_markers = args.integer("markers", 3000);
    const long n_combs = args.integer("combs", 12);
    const int bits = args.int_value("bits", 2);
    const int width = args.int_value("width", 1600), height = args.int_value("height", 1200);
    std::mt19937 rng(static_cast<std::uint32_t>(args.integer("seed", 7, 0, 4294967295.0)));
    std::uniform_real_distribution<double> u(0, 1);
    const bool quiet = args.flag("quiet");
    const DetectorParams defaults = [&] {
        DetectorParams p;
        p.bits = bits;
        return p;
    }();

    // A comb to put under half of the markers.
    synth::CombParams cp;
    cp.seed = 99;
    const Canvas comb = synth::render_comb(900, 700, cp).canvas;

    std::vector<Sample> markers;
    long missed = 0;
    {
        DetectorParams p = unfiltered(bits);
        p.max_markers = 20;  // comb around the sticker has false detections of its own
        CircleDetector det(p);
        const Necklace necklace(bits);
        io::Progress progress("markers", n_markers, !quiet);
        for (long t = 0; t < n_markers; ++t) {
            const double diameter = std::exp(std::log(12.0) + u(rng) * (std::log(200.0) - std::log(12.0)));
            const int size = static_cast<int>(diameter * 1.6) + 24;
            Canvas c(size, size, static_cast<float>(90 + 110 * u(rng)));
            if (t % 2) {  // a piece of comb around the sticker
                const int ox = static_cast<int>(u(rng) * (comb.width - size)), oy = static_cast<int>(u(rng) * (comb.height - size));
                for (int y = 0; y < size && oy + y < comb.height; ++y)
                    for (int x = 0; x < size && ox + x < comb.width; ++x) c.at(x, y) = comb.at(ox + x, oy + y);
            }
            MarkerPose pose;
            pose.x = size / 2.0 + u(rng) - 0.5;
            pose.y = size / 2.0 + u(rng) - 0.5;
            pose.radius = diameter / 2;
            pose.angle = u(rng) * 2 * M_PI;
            pose.tilt = u(rng) * M_PI / 3;
            pose.tilt_axis = u(rng) * M_PI;
            MarkerLook look;
            look.bits = bits;
            look.word = necklace.word(1 + static_cast<int>(u(rng) * necklace.count()) % necklace.count());
            draw_marker(c, pose, look, diameter > 80 ? 2 : 4);
            gaussian_blur(c, 1.5 * u(rng));
            add_noise(c, 6 * u(rng), rng);
            const Image8 img = to_image8(c);
            const auto found = det.detect(img.view());
            const Detection* hit = nullptr;
            for (const Detection& d : found)
                if (std::hypot(d.x - pose.x, d.y - pose.y) < 0.25 * pose.radius) hit = &d;
            if (!hit) {
                ++missed;
            } else {
                markers.push_back({diameter, hit->inner_d, hit->outer.a, hit->id_confidence,
                                   std::min(hit->core_bright, hit->ring_dark), hit->code_residual,
                                   hit->code_purity, hit->outer.b, hit->edge_rms, size_bucket(diameter)});
            }
            progress.update(t + 1);
        }
    }

    std::vector<Sample> distractors;
    {
        DetectorParams p = unfiltered(bits);
        p.max_markers = 1000;
        CircleDetector det(p);
        io::Progress progress("combs", n_combs, !quiet);
        for (long k = 0; k < n_combs; ++k) {
            synth::CombParams params;
            params.seed = static_cast<std::uint32_t>(1000 + k);
            synth::Comb comb_k = synth::render_comb(width, height, params);
            gaussian_blur(comb_k.canvas, 0.5 + u(rng));
            add_noise(comb_k.canvas, 2 + 3 * u(rng), rng);
            const Image8 img = to_image8(comb_k.canvas);
            for (const Detection& d : det.detect(img.view())) {
                // Name the false detection after the nearest distractor.
                const synth::Distractor* near = nullptr;
                double best = 1e300;
                for (const auto& q : comb_k.distractors) {
                    const double dist = std::hypot(q.x - d.x, q.y - d.y);
                    if (dist < best) { best = dist; near = &q; }
                }
                const std::string kind = near && best < near->radius + 3 ? synth::to_string(near->kind) : "other";
                distractors.push_back({2 * d.outer.a, d.inner_d, d.outer.a, d.id_confidence,
                                       std::min(d.core_bright, d.ring_dark), d.code_residual, d.code_purity,
                                       d.outer.b, d.edge_rms, kind});
            }
            progress.update(k + 1);
        }
    }

    std::map<std::string, std::vector<Sample>> by_size, by_kind;
    for (const Sample& s : markers) by_size[s.group].push_back(s);
    for (const Sample& s : distractors) by_kind[s.group].push_back(s);

    const InnerRange range = effective_inner_range(defaults);
    std::printf("# Inner-segment filter study (whycomb filter-study --markers %ld --combs %ld --bits %d)\n", n_markers,
                n_combs, bits);
    std::printf("\nTrue markers rendered: %ld, found by the unfiltered detector: %zu (missed %ld).\n", n_markers,
                markers.size(), missed);
    std::printf("False detections of the unfiltered detector on %ld marker-free %dx%d comb images: %zu.\n", n_combs,
                width, height, distractors.size());
    print_d_table("d of true markers, by diameter:", by_size);
    print_d_table("d of false detections, by nearest distractor:", by_kind);
    print_d_table("radial structure min(core bright, ring dark) of true markers:", by_size, Field::Profile);
    print_d_table("radial structure of false detections:", by_kind, Field::Profile);
    print_d_table("code residual of true markers:", by_size, Field::Spread);
    print_d_table("code residual of false detections:", by_kind, Field::Spread);
    print_d_table("code purity of true markers:", by_size, Field::Purity);
    print_d_table("code purity of false detections:", by_kind, Field::Purity);
    print_d_table("code confidence of true markers, by diameter:", by_size, Field::Code);
    print_d_table("code confidence of false detections, by nearest distractor:", by_kind, Field::Code);

    long kept = 0, kept_inner = 0;
    for (const Sample& s : markers) {
        const Verdicts v = judge(defaults, s);
        kept += !v.any();
        kept_inner += !v.inner;
    }
    long rej_inner = 0, rej_inner_radius = 0, rej_profile = 0, rej_all = 0;
    long kept_profile = 0;
    for (const Sample& s : markers) {
        const Verdicts v = judge(defaults, s);
        kept_profile += !(v.inner || v.radius || v.profile);
    }
    for (const Sample& s : distractors) {
        const Verdicts v = judge(defaults, s);
        rej_inner += v.inner;
        rej_inner_radius += v.inner || v.radius;
        rej_profile += v.inner || v.radius || v.profile;
        rej_all += v.any();
    }
    auto pct = [](long a, std::size_t b) { return b ? 100.0 * a / b : 0.0; };
    std::printf("\nDefaults: d in [%.2f, %.2f], min radius %.1f px, radial structure >= %.2f, code required %s "
                "(confidence >= %.2f, residual <= %.1f px + %.2f R, purity >= 1 - %.1f px / b within [%.2f, 0.70]).\n\n",
                range.min, range.max, defaults.min_radius, defaults.min_profile, defaults.require_code ? "yes" : "no",
                defaults.min_code_confidence, defaults.code_residual_abs_px, defaults.code_residual_ratio,
                defaults.code_purity_px, defaults.min_code_purity);
    std::printf("| check | true markers kept | false detections rejected |\n|---|---|---|\n");
    std::printf("| inner-segment filter (d range) | %.2f %% | %.1f %% |\n", pct(kept_inner, markers.size()),
                pct(rej_inner, distractors.size()));
    std::printf("| + minimum radius | | %.1f %% |\n", pct(rej_inner_radius, distractors.size()));
    std::printf("| + radial structure and edge roundness | %.2f %% | %.1f %% |\n", pct(kept_profile, markers.size()),
                pct(rej_profile, distractors.size()));
    std::printf("| + code check (all defaults) | %.2f %% | %.2f %% |\n", pct(kept, markers.size()),
                pct(rej_all, distractors.size()));

    if (args.has("out")) {
        const std::string dir = args.str("out");
        std::filesystem::create_directories(dir);
        std::ofstream f(dir + "/filter_samples.csv");
        if (!f) throw std::runtime_error(dir + "/filter_samples.csv: cannot open for writing");
        f << "set,group,diameter,a,b,d,profile,code_confidence,code_residual,code_purity,edge_rms\n";
        auto row = [&](const char* set, const Sample& s) {
            f << set << ',' << s.group << ',' << s.diameter << ',' << s.a << ',' << s.b << ',' << s.d << ','
              << s.profile << ',' << s.code_confidence << ',' << s.spread << ',' << s.purity << ',' << s.edge << '\n';
        };
        for (const Sample& s : markers) row("marker", s);
        for (const Sample& s : distractors) row("distractor", s);
    }
    return 0;
}

}  // namespace whycomb::cli
