// Accuracy table of docs/method.md: the acceptance scenario (tests/unit/acceptance_scene.h) by
// marker size and code length. Usage: detector_accuracy [images per row] [width height]
#include "acceptance_scene.h"

#include <cstdio>
#include <cstdlib>

int main(int argc, char** argv) {
    const int n = argc > 1 ? std::atoi(argv[1]) : 300;
    const int w = argc > 3 ? std::atoi(argv[2]) : 640, h = argc > 3 ? std::atoi(argv[3]) : 480;
    std::printf("| bits | diameter | images | found | IDs right | median error | RMS error | false detections per image |\n");
    std::printf("|---|---|---|---|---|---|---|---|\n");
    const double sizes[][2] = {{14, 20}, {20, 30}, {30, 45}, {45, 60}, {14, 60}};
    for (int bits : {2, 4, 6})
        for (const auto& s : sizes) {
            const auto r = whycomb::test::run_acceptance(n, bits, w, h, s[0], s[1], 7 + bits);
            double se = 0;
            for (double e : r.errors) se += e * e;
            std::printf("| %d | %.0f-%.0f px | %d | %.1f %% | %.1f %% | %.3f px | %.3f px | %.3f |\n", bits, s[0], s[1],
                        r.images, 100.0 * r.found / r.images, r.found ? 100.0 * r.ids_right / r.found : 0.0,
                        r.median_error(), r.errors.empty() ? 0.0 : std::sqrt(se / r.errors.size()),
                        double(r.false_detections) / r.images);
        }
    return 0;
}
