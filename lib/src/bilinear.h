// Bilinear sampling of an image at a sub-pixel point (pixel-centre convention), shared by the
// samplers of the code reader and the appearance test. Internal to the library.
#pragma once

#include "whycomb/image_view.h"

namespace whycomb::detail {

// False (out untouched) when (x, y) lies outside the image or is not a number.
template <class Pixel>
bool bilinear(const ImageViewT<Pixel>& img, double x, double y, double& out) {
    if (!(x >= 0 && y >= 0 && x <= img.width - 1 && y <= img.height - 1)) return false;
    const int x0 = static_cast<int>(x), y0 = static_cast<int>(y);
    const int x1 = x0 + 1 < img.width ? x0 + 1 : x0, y1 = y0 + 1 < img.height ? y0 + 1 : y0;
    const double fx = x - x0, fy = y - y0;
    const Pixel* r0 = img.row(y0);
    const Pixel* r1 = img.row(y1);
    out = (r0[x0] * (1 - fx) + r0[x1] * fx) * (1 - fy) + (r1[x0] * (1 - fx) + r1[x1] * fx) * fy;
    return true;
}

}  // namespace whycomb::detail
