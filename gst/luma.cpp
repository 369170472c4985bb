#include "luma.h"

namespace whycomb::gstreamer {

namespace {

// Y = 0.299 R + 0.587 G + 0.114 B, full range, in 14-bit fixed point: the weights OpenCV uses
// for IMREAD_GRAYSCALE and COLOR_BGR2GRAY, so the element sees the same grey levels as
// `whycomb track` on the same frames.
constexpr int kShift = 14;
constexpr int kR = 4899, kG = 9617, kB = 1868;

template <int Step, int R, int G, int B>
void to_luma(const GstVideoFrame& frame, std::uint8_t* out, int width, int height) {
    const auto* base = static_cast<const std::uint8_t*>(GST_VIDEO_FRAME_PLANE_DATA(&frame, 0));
    const std::ptrdiff_t stride = GST_VIDEO_FRAME_PLANE_STRIDE(&frame, 0);
    for (int y = 0; y < height; ++y) {
        const std::uint8_t* p = base + y * stride;
        std::uint8_t* o = out + static_cast<std::ptrdiff_t>(y) * width;
        for (int x = 0; x < width; ++x, p += Step)
            o[x] = static_cast<std::uint8_t>((p[R] * kR + p[G] * kG + p[B] * kB + (1 << (kShift - 1))) >>
                                             kShift);
    }
}

}  // namespace

bool is_supported_format(GstVideoFormat format) {
    switch (format) {
        case GST_VIDEO_FORMAT_GRAY8:
        case GST_VIDEO_FORMAT_GRAY16_LE:
        case GST_VIDEO_FORMAT_NV12:
        case GST_VIDEO_FORMAT_I420:
        case GST_VIDEO_FORMAT_BGR:
        case GST_VIDEO_FORMAT_RGB:
        case GST_VIDEO_FORMAT_BGRx:
        case GST_VIDEO_FORMAT_RGBx:
            return true;
        default:
            return false;
    }
}

bool LumaSource::configure(const GstVideoInfo& info) {
    switch (GST_VIDEO_INFO_FORMAT(&info)) {
        case GST_VIDEO_FORMAT_GRAY8:
            path_ = Path::Gray8;
            break;
        case GST_VIDEO_FORMAT_GRAY16_LE:
            path_ = Path::Gray16;
            break;
        case GST_VIDEO_FORMAT_NV12:
        case GST_VIDEO_FORMAT_I420:
            path_ = Path::YuvPlane0;
            break;
        case GST_VIDEO_FORMAT_BGR:
            path_ = Path::Bgr;
            break;
        case GST_VIDEO_FORMAT_RGB:
            path_ = Path::Rgb;
            break;
        case GST_VIDEO_FORMAT_BGRx:
            path_ = Path::Bgrx;
            break;
        case GST_VIDEO_FORMAT_RGBx:
            path_ = Path::Rgbx;
            break;
        default:
            return false;
    }
    width_ = GST_VIDEO_INFO_WIDTH(&info);
    height_ = GST_VIDEO_INFO_HEIGHT(&info);
    if (converts())
        luma_.resize(static_cast<std::size_t>(width_) * height_);
    else
        luma_ = {};
    return true;
}

ImageView LumaSource::view(const GstVideoFrame& frame) {
    const auto* plane0 = static_cast<const std::uint8_t*>(GST_VIDEO_FRAME_PLANE_DATA(&frame, 0));
    const std::ptrdiff_t stride0 = GST_VIDEO_FRAME_PLANE_STRIDE(&frame, 0);
    std::uint8_t* out = luma_.data();
    switch (path_) {
        case Path::Gray8:
        case Path::YuvPlane0:
            return ImageView(plane0, width_, height_, stride0);
        case Path::Gray16:
            // GRAY16_LE is the host's order on the little-endian machines we support.
            static_assert(G_BYTE_ORDER == G_LITTLE_ENDIAN, "GRAY16_LE is read in place");
            return ImageView(reinterpret_cast<const std::uint16_t*>(plane0), width_, height_, stride0);
        case Path::Bgr:
            to_luma<3, 2, 1, 0>(frame, out, width_, height_);
            break;
        case Path::Rgb:
            to_luma<3, 0, 1, 2>(frame, out, width_, height_);
            break;
        case Path::Bgrx:
            to_luma<4, 2, 1, 0>(frame, out, width_, height_);
            break;
        case Path::Rgbx:
            to_luma<4, 0, 1, 2>(frame, out, width_, height_);
            break;
    }
    return ImageView(out, width_, height_, width_);
}

}  // namespace whycomb::gstreamer
