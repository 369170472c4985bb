// The tracker's input from a mapped GstVideoFrame: a view of its luma.
//
// GRAY8, GRAY16_LE and the Y plane of NV12/I420 are viewed in place with their stride (zero
// copy). BGR, RGB, BGRx and RGBx are converted into a buffer that is allocated when the caps are
// set, never per frame.
#pragma once

#include <gst/video/video.h>

#include <cstdint>
#include <vector>

#include "whycomb/image_view.h"

namespace whycomb::gstreamer {

// The raw formats the element takes, as one caps format list (its pad templates).
#define WHYCOMB_VIDEO_FORMATS "{ GRAY8, GRAY16_LE, NV12, I420, BGR, BGRx, RGB, RGBx }"

bool is_supported_format(GstVideoFormat format);

class LumaSource {
public:
    // Picks the path for the negotiated format and sizes the conversion buffer. False for a
    // format the element does not take.
    bool configure(const GstVideoInfo& info);
    // A view of the frame's luma: the frame's own plane, or the converted buffer.
    ImageView view(const GstVideoFrame& frame);
    // True when the format needs a conversion (RGB formats).
    bool converts() const { return path_ >= Path::Bgr; }

private:
    enum class Path { Gray8, Gray16, YuvPlane0, Bgr, Rgb, Bgrx, Rgbx };
    Path path_ = Path::Gray8;
    int width_ = 0, height_ = 0;
    std::vector<std::uint8_t> luma_;
};

}  // namespace whycomb::gstreamer
