#include "whycomb/marker_renderer.h"

#include <algorithm>
#include <cmath>

namespace whycomb {

void draw_marker(Canvas& canvas, const MarkerPose& pose, const MarkerLook& look, int supersample) {
    // Forward map: p = c + A m, A = T(tilt) * Rot(angle) * R. Rendering needs the inverse.
    const double ca = std::cos(pose.angle), sa = std::sin(pose.angle);
    const double ct = std::cos(pose.tilt_axis), st = std::sin(pose.tilt_axis);
    const double k = std::cos(pose.tilt);
    // Tilt: scale by k along direction (ct, st): T = I + (k - 1) t t^T.
    const double t00 = 1 + (k - 1) * ct * ct, t01 = (k - 1) * ct * st, t11 = 1 + (k - 1) * st * st;
    const double r = pose.radius;
    const double a00 = r * (t00 * ca + t01 * sa), a01 = r * (t00 * -sa + t01 * ca);
    const double a10 = r * (t01 * ca + t11 * sa), a11 = r * (t01 * -sa + t11 * ca);
    const double det = a00 * a11 - a01 * a10;
    if (!(std::abs(det) > 1e-12)) return;
    const double i00 = a11 / det, i01 = -a01 / det, i10 = -a10 / det, i11 = a00 / det;

    const double outer = look.paper_margin ? geometry::kPaperRadius : 1.0;
    const double reach = outer * r + 2;
    const int x0 = std::max(0, static_cast<int>(std::floor(pose.x - reach)));
    const int x1 = std::min(canvas.width - 1, static_cast<int>(std::ceil(pose.x + reach)));
    const int y0 = std::max(0, static_cast<int>(std::floor(pose.y - reach)));
    const int y1 = std::min(canvas.height - 1, static_cast<int>(std::ceil(pose.y + reach)));
    const int S = std::max(1, supersample);
    const double span = look.white - look.black;
    for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) {
            double acc = 0;
            int inside = 0;
            for (int j = 0; j < S; ++j)
                for (int i = 0; i < S; ++i) {
                    const double px = x - 0.5 + (i + 0.5) / S - pose.x;
                    const double py = y - 0.5 + (j + 0.5) / S - pose.y;
                    const double u = i00 * px + i01 * py, v = i10 * px + i11 * py;
                    if (u * u + v * v > outer * outer) continue;
                    ++inside;
                    acc += look.black + span * marker_reflectance(look.family, look.bits, look.word, u, v);
                }
            if (inside == 0) continue;
            float& c = canvas.at(x, y);
            const double cover = double(inside) / (S * S);
            c = static_cast<float>(c * (1 - cover) + acc / (S * S));
        }
}

void gaussian_blur(Canvas& canvas, double sigma) {
    if (!(sigma > 0) || canvas.v.empty()) return;
    const int rad = std::max(1, static_cast<int>(std::ceil(3 * sigma)));
    std::vector<double> k(static_cast<std::size_t>(2 * rad + 1));
    double sum = 0;
    for (int i = -rad; i <= rad; ++i) sum += k[static_cast<std::size_t>(i + rad)] = std::exp(-0.5 * i * i / (sigma * sigma));
    for (double& w : k) w /= sum;
    const int W = canvas.width, H = canvas.height;
    std::vector<float> tmp(canvas.v.size());
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
            double a = 0;
            for (int i = -rad; i <= rad; ++i) a += k[static_cast<std::size_t>(i + rad)] * canvas.at(std::clamp(x + i, 0, W - 1), y);
            tmp[static_cast<std::size_t>(y) * W + x] = static_cast<float>(a);
        }
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
            double a = 0;
            for (int i = -rad; i <= rad; ++i)
                a += k[static_cast<std::size_t>(i + rad)] * tmp[static_cast<std::size_t>(std::clamp(y + i, 0, H - 1)) * W + x];
            canvas.at(x, y) = static_cast<float>(a);
        }
}

void add_noise(Canvas& canvas, double sigma, std::mt19937& rng) {
    if (!(sigma > 0)) return;
    std::normal_distribution<float> n(0.f, static_cast<float>(sigma));
    for (float& f : canvas.v) f += n(rng);
}

Image8 to_image8(const Canvas& canvas) {
    Image8 img(canvas.width, canvas.height);
    for (std::size_t i = 0; i < canvas.v.size(); ++i)
        img.pixels[i] = static_cast<std::uint8_t>(std::clamp(std::lround(canvas.v[i]), 0L, 255L));
    return img;
}

}  // namespace whycomb
