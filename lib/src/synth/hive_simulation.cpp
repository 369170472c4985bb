#include "hive_simulation.h"

#include "synth_random.h"

#include <algorithm>
#include <cmath>

namespace whycomb::synth {
namespace {

// Queen body in her own frame (mm, thorax at the origin): the ellipse the court sits around.
constexpr double kQueenCentreU = -4.6, kQueenHalfLength = 9.6, kQueenHalfWidth = 2.7;
// A worker's head reaches this far ahead of its thorax, mm.
constexpr double kWorkerHeadReach = 4.1;
// Marker outer diameter when none is given: a 2.75 mm disc, glued on the thorax.
constexpr double kMarkerMm = 2.75;
// Mean length of a walk or of a rest, frames.
constexpr double kBoutFrames = 40;

double wrap_angle(double a) {
    return std::remainder(a, 2 * M_PI);
}

}  // namespace

HiveSimulation::HiveSimulation(const HiveConfig& config)
    : cfg_(config), mm_(config.px_per_mm), rng_(random_stream(config.seed, Stream::Motion)) {
    const HiveScenario& s = cfg_.scenario;
    // The cuts draw from their own stream: a shorter sequence is a prefix of a longer one.
    std::mt19937 cuts = random_stream(config.seed, Stream::Shots);
    for (int first = 0; first < cfg_.frames;) {
        Shot shot;
        shot.first = first;
        shot.queen = !chance(cuts, s.no_queen);
        shot.marker = shot.queen && !chance(cuts, s.no_marker);
        shots_.push_back(shot);
        if (s.shot_frames <= 0) break;
        first += std::max(1, static_cast<int>(std::lround(s.shot_frames * uniform(cuts, 0.5, 1.5))));
    }
    glue_angle_ = uniform(rng_, 0, 2 * M_PI);
    tilt_phase_ = uniform(rng_, 0, 2 * M_PI);

    const double area_100cm2 = cfg_.width * cfg_.height / (mm_ * mm_) / 1e4;
    for (int n = poisson(rng_, s.workers_per_100cm2 * area_100cm2); n > 0; --n) {
        Walker w;
        w.x = uniform(rng_, 0, cfg_.width);
        w.y = uniform(rng_, 0, cfg_.height);
        w.heading = uniform(rng_, 0, 2 * M_PI);
        w.walking = chance(rng_, 0.6);
        w.over_queen = chance(rng_, s.workers_above_queen);
        w.look = random_look(BeeKind::Worker);
        workers_.push_back(w);
    }
    queen_.look = random_look(BeeKind::Queen);
    start_shot(shots_.front());
}

Bee HiveSimulation::random_look(BeeKind kind) {
    Bee b;
    b.kind = kind;
    b.px_per_mm = mm_;
    b.tone = uniform(rng_, -12, 12);
    b.wing_spread = uniform(rng_, 0.1, 0.35);
    return b;
}

void HiveSimulation::start_shot(const Shot& shot) {
    // A new place on the comb; the court gathers anew around the queen.
    const double margin = std::min(25 * mm_, 0.3 * std::min(cfg_.width, cfg_.height));
    queen_.x = uniform(rng_, margin, cfg_.width - margin);
    queen_.y = uniform(rng_, margin, cfg_.height - margin);
    queen_.heading = uniform(rng_, 0, 2 * M_PI);
    queen_.speed = queen_.turn = 0;
    queen_.walking = false;
    court_.clear();
    if (shot.queen) place_court();
}

void HiveSimulation::place_court() {
    const HiveScenario& s = cfg_.scenario;
    const int n = s.court_max > 0 ? uniform_int(rng_, s.court_min, s.court_max) : 0;
    const double offset = uniform(rng_, 0, 2 * M_PI);
    for (int i = 0; i < n; ++i) {
        CourtBee c;
        c.phi = offset + 2 * M_PI * (i + uniform(rng_, -0.25, 0.25)) / n;
        c.reach = uniform(rng_, -0.5, 0.8);
        c.head_offset = gaussian(rng_, 0.15);
        c.look = random_look(BeeKind::Worker);
        court_.push_back(c);
    }
}

void HiveSimulation::step_walker(Walker& w, double mean_speed_mm, double walking, bool steer_inside) {
    // Alternating walks and rests; the chance to start walking sets the time spent walking.
    if (w.walking) {
        if (chance(rng_, 1 / kBoutFrames)) w.walking = false;
    } else if (walking > 0) {
        const double start = walking >= 1 ? 1 : walking / (1 - walking) / kBoutFrames;
        if (chance(rng_, start)) w.walking = true;
    }
    const double target = w.walking ? mean_speed_mm * mm_ * uniform(rng_, 0.6, 1.4) : 0;
    w.speed = std::max(0.0, w.speed + 0.15 * (target - w.speed));
    w.turn = 0.85 * w.turn + gaussian(rng_, w.walking ? 0.04 : 0.01);
    w.heading += w.turn;
    if (steer_inside) {
        // Turn back towards the middle near the edges so the court stays in the frame.
        const double margin = std::min(25 * mm_, 0.3 * std::min(cfg_.width, cfg_.height));
        if (w.x < margin || w.y < margin || w.x > cfg_.width - margin || w.y > cfg_.height - margin) {
            const double inward = std::atan2(0.5 * cfg_.height - w.y, 0.5 * cfg_.width - w.x);
            w.heading += 0.08 * wrap_angle(inward - w.heading);
        }
    }
    w.last_dx = w.speed * std::cos(w.heading);
    w.last_dy = w.speed * std::sin(w.heading);
    w.x += w.last_dx;
    w.y += w.last_dy;
    if (steer_inside) {
        const double keep = std::min(12 * mm_, 0.25 * std::min(cfg_.width, cfg_.height));
        w.x = std::clamp(w.x, keep, cfg_.width - keep);
        w.y = std::clamp(w.y, keep, cfg_.height - keep);
    } else {
        // Bees leaving the frame come back on the other side.
        const double out = 10 * mm_;
        if (w.x < -out) w.x += cfg_.width + 2 * out;
        if (w.x > cfg_.width + out) w.x -= cfg_.width + 2 * out;
        if (w.y < -out) w.y += cfg_.height + 2 * out;
        if (w.y > cfg_.height + out) w.y -= cfg_.height + 2 * out;
    }
}

void HiveSimulation::attending_pose(const CourtBee& c, double& u, double& v, double& heading) const {
    // Around the queen's body with the head touching it, facing the nearest part of her.
    const double gap = cfg_.scenario.court_gap_mm + c.reach;
    const double a = kQueenHalfLength + kWorkerHeadReach - 0.2 + gap;
    const double b = kQueenHalfWidth + kWorkerHeadReach - 0.3 + gap;
    u = kQueenCentreU + a * std::cos(c.phi);
    v = b * std::sin(c.phi);
    const double target_u =
        std::clamp(u, kQueenCentreU - 0.8 * kQueenHalfLength, kQueenCentreU + 0.8 * kQueenHalfLength);
    heading = std::atan2(-v, target_u - u) + c.head_offset;
}

void HiveSimulation::start_crawl(CourtBee& c) {
    const HiveScenario& s = cfg_.scenario;
    double h;
    attending_pose(c, c.p0u, c.p0v, h);
    c.phi_end = c.phi + M_PI + uniform(rng_, -0.5, 0.5);
    CourtBee end = c;
    end.phi = c.phi_end;
    end.reach = 0;
    end.head_offset = 0;
    attending_pose(end, c.p1u, c.p1v, h);
    // The path passes the marker (the queen's thorax, the origin) at a lateral `miss`.
    const double du = c.p1u - c.p0u, dv = c.p1v - c.p0v, len = std::hypot(du, dv);
    const double miss =
        uniform(rng_, s.crawl_miss_min_mm, s.crawl_miss_max_mm) * (chance(rng_, 0.5) ? 1 : -1);
    const double mu = -dv / len * miss, mv = du / len * miss;
    // Control point so that the curve goes through (mu, mv) at t = 1/2.
    c.qu = 2 * mu - 0.5 * (c.p0u + c.p1u);
    c.qv = 2 * mv - 0.5 * (c.p0v + c.p1v);
    const double path = std::hypot(c.qu - c.p0u, c.qv - c.p0v) + std::hypot(c.p1u - c.qu, c.p1v - c.qv);
    c.dt = uniform(rng_, 0.3, 0.8) / path;
    c.t = 0;
    c.stop_at = chance(rng_, s.crawl_stop_chance) ? 0.5 + uniform(rng_, -0.1, 0.1) : 2;
    c.stop_left = 0;
    c.crawling = true;
}

void HiveSimulation::step_court(CourtBee& c) {
    if (c.crawling) {
        if (queen_.walking && !cfg_.scenario.court_rides_walking_queen) {
            // She walks on: a bee standing on her moves on and does not stop again.
            c.stop_left = 0;
            c.stop_at = 2;
        }
        if (c.stop_left > 0) {
            --c.stop_left;
            return;
        }
        c.t += c.dt;
        if (c.t >= c.stop_at) {
            c.stop_at = 2;
            c.stop_left = uniform_int(rng_, 5, std::max(5, cfg_.scenario.crawl_stop_max));
        }
        if (c.t >= 1) {
            // Arrived on the other side facing away: keep that heading and turn back slowly.
            const double tu = c.p1u - c.qu, tv = c.p1v - c.qv;
            c.crawling = false;
            c.phi = c.phi_end;
            c.reach = 0;
            c.head_offset = 0;
            double u, v, facing;
            attending_pose(c, u, v, facing);
            c.head_offset = wrap_angle(std::atan2(tv, tu) - facing);
        }
        return;
    }
    // Attending: drift around the queen, keeping some room from the neighbours.
    for (const CourtBee& o : court_) {
        if (&o == &c || o.crawling) continue;
        const double d = wrap_angle(c.phi - o.phi);
        if (std::abs(d) < 0.45) c.phi += 0.02 * (0.45 - std::abs(d)) * (d >= 0 ? 1 : -1);
    }
    c.phi += gaussian(rng_, 0.004);
    c.reach = 0.95 * c.reach + gaussian(rng_, 0.12);
    c.head_offset = 0.9 * c.head_offset + gaussian(rng_, 0.03);
}

void HiveSimulation::advance() {
    ++frame_;
    for (Walker& w : workers_) step_walker(w, 1.0, 0.6, false);
    if (shot_ + 1 < shots_.size() && shots_[shot_ + 1].first == frame_) {
        start_shot(shots_[++shot_]);
        return;
    }
    const HiveScenario& s = cfg_.scenario;
    step_walker(queen_, 0.3, s.queen_walking, true);
    for (CourtBee& c : court_) step_court(c);
    const int crawling = static_cast<int>(
        std::count_if(court_.begin(), court_.end(), [](const CourtBee& c) { return c.crawling; }));
    const bool court_may_crawl = !queen_.walking || s.court_rides_walking_queen;
    if (!court_.empty() && court_may_crawl && crawling < s.max_crawlers && chance(rng_, s.crawl_rate)) {
        CourtBee& c =
            court_[static_cast<std::size_t>(uniform_int(rng_, 0, static_cast<int>(court_.size()) - 1))];
        if (!c.crawling) start_crawl(c);
    }
}

Bee HiveSimulation::court_bee(const CourtBee& c) const {
    double u, v, heading;
    if (c.crawling) {
        const double t = c.t, r = 1 - t;
        u = r * r * c.p0u + 2 * r * t * c.qu + t * t * c.p1u;
        v = r * r * c.p0v + 2 * r * t * c.qv + t * t * c.p1v;
        heading =
            std::atan2(r * (c.qv - c.p0v) + t * (c.p1v - c.qv), r * (c.qu - c.p0u) + t * (c.p1u - c.qu));
    } else {
        attending_pose(c, u, v, heading);
    }
    const double ch = std::cos(queen_.heading), sh = std::sin(queen_.heading);
    Bee b = c.look;
    b.x = queen_.x + mm_ * (ch * u - sh * v);
    b.y = queen_.y + mm_ * (sh * u + ch * v);
    b.heading = queen_.heading + heading;
    return b;
}

HiveScene HiveSimulation::scene() const {
    HiveScene sc;
    const Shot& shot = shots_[shot_];
    const double smear = cfg_.scenario.motion_blur ? 0.3 : 0;  // exposure / frame interval
    std::vector<Bee> walking_over;
    for (const Walker& w : workers_) {
        Bee b = w.look;
        b.x = w.x;
        b.y = w.y;
        b.heading = w.heading;
        b.blur_dx = smear * w.last_dx;
        b.blur_dy = smear * w.last_dy;
        (w.over_queen ? walking_over : sc.under).push_back(b);
    }
    sc.queen_present = shot.queen;
    if (shot.queen) {
        sc.queen = queen_.look;
        sc.queen.x = queen_.x;
        sc.queen.y = queen_.y;
        sc.queen.heading = queen_.heading;
        sc.queen.blur_dx = smear * queen_.last_dx;
        sc.queen.blur_dy = smear * queen_.last_dy;
        for (const CourtBee& c : court_) {
            Bee b = court_bee(c);
            b.blur_dx = sc.queen.blur_dx;  // the court moves with her
            b.blur_dy = sc.queen.blur_dy;
            sc.over.push_back(b);
        }
    }
    sc.over.insert(sc.over.end(), walking_over.begin(), walking_over.end());
    if (!shot.queen) return sc;
    sc.marker_present = shot.marker;
    MarkerPose& m = sc.marker;
    m.x = queen_.x;
    m.y = queen_.y;
    m.radius = 0.5 * (cfg_.marker_px > 0 ? cfg_.marker_px : kMarkerMm * mm_);
    m.angle = wrap_angle(queen_.heading + glue_angle_);
    // The thorax is domed: the marker leans a little as she moves.
    m.tilt = 0.12 + 0.1 * std::sin(2 * M_PI * frame_ / 237.0 + tilt_phase_);
    m.tilt_axis = queen_.heading + M_PI / 2 + 0.3 * std::sin(frame_ / 150.0 + tilt_phase_);
    return sc;
}

}  // namespace whycomb::synth
