// Test frames for the element tests: a rendered WhyCode marker on a plain background, packed
// into a GstBuffer of any of the element's formats.
#pragma once

#include <gst/video/video.h>

#include <string>

#include "whycomb/image_view.h"

namespace whycomb_test {

struct MarkerSpec {
    double x = 97.3, y = 80.6;  // centre, px (pixel-centre convention)
    double radius = 20;
    double angle = 0.7;
    int id = 1;
    int bits = 2;
};

// The marker over a uniform background (grey 128).
whycomb::Image8 marker_frame(int width, int height, const MarkerSpec& m);
whycomb::Image8 blank_frame(int width, int height);

// A buffer of `format` holding the grey image: Y = grey for GRAY8 and (full range) for the
// YUV luma plane with neutral chroma, R = G = B = grey for RGB formats, grey * 257 for
// GRAY16_LE. Rows are laid out with GStreamer's default strides (padded to 4 bytes).
GstBuffer* to_buffer(const whycomb::Image8& image, GstVideoFormat format);

// The caps string for such buffers, at 10 fps.
std::string caps_for(GstVideoFormat format, int width, int height);

}  // namespace whycomb_test
