// Writes a short PNG sequence of a WhyCode marker moving on a known path, with its truth, for the
// Python and gst-launch tests:  make_frames DIR [N]  ->  DIR/00000.png ... and DIR/truth.csv
// (frame,visible,x,y). Frames 12..15 hide the marker, to exercise the lost state.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <string>

#include "frames.h"

int main(int argc, char** argv) {
    if (argc < 2) {
        std::fprintf(stderr, "usage: %s DIR [N]\n", argv[0]);
        return 2;
    }
    const std::string dir = argv[1];
    const int n = argc > 2 ? std::atoi(argv[2]) : 30;
    constexpr int w = 320, h = 240;
    std::FILE* truth = std::fopen((dir + "/truth.csv").c_str(), "w");
    if (truth == nullptr) {
        std::perror(dir.c_str());
        return 1;
    }
    std::fprintf(truth, "frame,visible,x,y\n");
    for (int i = 0; i < n; ++i) {
        whycomb_test::MarkerSpec m;
        m.x = 160 + 70 * std::cos(0.09 * i) + 0.37;
        m.y = 120 + 50 * std::sin(0.09 * i) + 0.21;
        m.radius = 18;
        m.angle = 0.05 * i;
        const bool visible = i < 12 || i >= 16;
        const whycomb::Image8 img =
            visible ? whycomb_test::marker_frame(w, h, m) : whycomb_test::blank_frame(w, h);
        const cv::Mat mat(h, w, CV_8UC1, const_cast<std::uint8_t*>(img.pixels.data()));
        char name[32];
        std::snprintf(name, sizeof name, "/%05d.png", i);
        if (!cv::imwrite(dir + name, mat)) {
            std::fprintf(stderr, "cannot write %s%s\n", dir.c_str(), name);
            return 1;
        }
        std::fprintf(truth, "%d,%d,%.4f,%.4f\n", i, visible ? 1 : 0, m.x, m.y);
    }
    std::fclose(truth);
    return 0;
}
