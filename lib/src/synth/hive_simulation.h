// What moves in the hive: worker bees walking over the comb, the queen walking and resting, and
// her court, some of whose bees crawl over her back. Advances one frame at a time from the seed.
#pragma once

#include "whycomb/marker_renderer.h"
#include "whycomb/synth_hive.h"

#include <random>
#include <vector>

namespace whycomb::synth {

// Everything drawn in one frame, bottom to top: `under`, the queen, her marker, `over`.
struct HiveScene {
    bool queen_present = false;
    bool marker_present = false;
    Bee queen;
    MarkerPose marker;
    std::vector<Bee> under;
    std::vector<Bee> over;
};

class HiveSimulation {
public:
    explicit HiveSimulation(const HiveConfig& config);
    int frame() const { return frame_; }
    void advance();
    HiveScene scene() const;

private:
    // A bee walking with smooth random motion: speed and turn rate drift, with rests.
    struct Walker {
        double x = 0, y = 0, heading = 0, speed = 0, turn = 0;
        double last_dx = 0, last_dy = 0;  // displacement in the last frame, px
        bool walking = false;
        bool over_queen = false;
        Bee look;
    };
    // A court bee, placed in the queen's body frame (mm) so it follows her.
    struct CourtBee {
        double phi = 0;          // angle around the queen, radians in her frame
        double reach = 0;        // extra distance from her body, mm
        double head_offset = 0;  // heading away from facing her, radians
        bool crawling = false;
        double p0u = 0, p0v = 0, qu = 0, qv = 0, p1u = 0, p1v = 0;  // crawl path (quadratic Bezier)
        double t = 0, dt = 0, stop_at = 2;
        int stop_left = 0;
        double phi_end = 0;
        Bee look;
    };
    struct Shot {
        int first = 0;
        bool queen = true, marker = true;
    };

    Bee random_look(BeeKind kind);
    void start_shot(const Shot& shot);
    void place_court();
    void step_walker(Walker& w, double mean_speed, double walking, bool steer_inside);
    void step_court(CourtBee& c);
    void start_crawl(CourtBee& c);
    void attending_pose(const CourtBee& c, double& u, double& v, double& heading) const;
    Bee court_bee(const CourtBee& c) const;

    HiveConfig cfg_;
    double mm_ = 8;  // px per mm
    std::mt19937 rng_;
    int frame_ = 0;
    std::vector<Shot> shots_;
    std::size_t shot_ = 0;
    Walker queen_;
    double glue_angle_ = 0;  // marker +x axis relative to the queen's heading
    double tilt_phase_ = 0;
    std::vector<Walker> workers_;
    std::vector<CourtBee> court_;
};

}  // namespace whycomb::synth
