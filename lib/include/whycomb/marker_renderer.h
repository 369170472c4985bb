// Renders printed markers into images with exact ground truth, for tests and synthetic data.
//
// The marker is placed by an affine map from marker units (R = 1) to pixels: rotation `angle`,
// then a tilt that shortens the axis at `tilt_axis` by cos(tilt), centred at (x, y) in the
// pixel-centre convention (image_view.h). Each pixel is the average of a supersampled grid, so
// edges are anti-aliased like a real optic, and the true centre is exactly (x, y).
#pragma once

#include "whycomb/image_view.h"
#include "whycomb/marker_geometry.h"

#include <cstdint>
#include <random>
#include <vector>

namespace whycomb {

struct MarkerPose {
    double x = 0, y = 0;     // centre, px
    double radius = 10;      // outer black radius R, px
    double angle = 0;        // marker +x axis direction in the image, radians
    double tilt = 0;         // radians; 0 = frontal
    double tilt_axis = 0;    // image direction that is foreshortened, radians
};

struct MarkerLook {
    MarkerFamily family = MarkerFamily::WhyCode;
    int bits = 2;
    std::uint32_t word = 1;  // code word (Necklace::word(id)); ignored for WhyCon
    double black = 25;       // printed black level, grey value
    double white = 225;      // paper white level, grey value
    bool paper_margin = true;// draw the white sticker margin to 1.284 R
};

// A float canvas the synthetic images are composed on before blur, noise and quantisation.
struct Canvas {
    int width = 0, height = 0;
    std::vector<float> v;
    Canvas() = default;
    Canvas(int w, int h, float fill = 0) : width(w), height(h), v(static_cast<std::size_t>(w) * h, fill) {}
    float& at(int x, int y) { return v[static_cast<std::size_t>(y) * width + x]; }
    float at(int x, int y) const { return v[static_cast<std::size_t>(y) * width + x]; }
};

// Draws the marker over the canvas (pixels outside the sticker keep their value).
// `supersample` samples per pixel side.
void draw_marker(Canvas& canvas, const MarkerPose& pose, const MarkerLook& look, int supersample = 6);

// Gaussian blur with standard deviation sigma px (no-op for sigma <= 0).
void gaussian_blur(Canvas& canvas, double sigma);
// Adds zero-mean Gaussian noise of standard deviation sigma grey levels.
void add_noise(Canvas& canvas, double sigma, std::mt19937& rng);
// Rounds and clamps to 8 bits.
Image8 to_image8(const Canvas& canvas);

}  // namespace whycomb
