#include "frames.h"

#include <cstring>
#include <string>

#include "whycomb/marker_renderer.h"
#include "whycomb/necklace.h"

namespace whycomb_test {

whycomb::Image8 marker_frame(int width, int height, const MarkerSpec& m) {
    whycomb::Canvas canvas(width, height, 128);
    whycomb::MarkerPose pose;
    pose.x = m.x;
    pose.y = m.y;
    pose.radius = m.radius;
    pose.angle = m.angle;
    whycomb::MarkerLook look;
    look.bits = m.bits;
    look.word = whycomb::Necklace(m.bits).word(m.id);
    whycomb::draw_marker(canvas, pose, look);
    return whycomb::to_image8(canvas);
}

whycomb::Image8 blank_frame(int width, int height) {
    return whycomb::Image8(width, height, 128);
}

GstBuffer* to_buffer(const whycomb::Image8& image, GstVideoFormat format) {
    GstVideoInfo info;
    gst_video_info_set_format(&info, format, static_cast<guint>(image.width),
                              static_cast<guint>(image.height));
    GstBuffer* buffer = gst_buffer_new_allocate(nullptr, GST_VIDEO_INFO_SIZE(&info), nullptr);
    GstVideoFrame frame;
    gst_video_frame_map(&frame, &info, buffer, GST_MAP_WRITE);
    const int w = image.width, h = image.height;
    auto row = [&](int plane, int y) {
        return static_cast<guint8*>(GST_VIDEO_FRAME_PLANE_DATA(&frame, plane)) +
               static_cast<std::ptrdiff_t>(y) * GST_VIDEO_FRAME_PLANE_STRIDE(&frame, plane);
    };
    switch (format) {
        case GST_VIDEO_FORMAT_GRAY8:
            for (int y = 0; y < h; ++y)
                std::memcpy(row(0, y), &image.pixels[static_cast<std::size_t>(y) * w], w);
            break;
        case GST_VIDEO_FORMAT_GRAY16_LE:
            for (int y = 0; y < h; ++y) {
                auto* r = reinterpret_cast<guint16*>(row(0, y));
                for (int x = 0; x < w; ++x) r[x] = static_cast<guint16>(image.at(x, y) * 257);
            }
            break;
        case GST_VIDEO_FORMAT_NV12:
        case GST_VIDEO_FORMAT_I420:
            for (int y = 0; y < h; ++y)
                std::memcpy(row(0, y), &image.pixels[static_cast<std::size_t>(y) * w], w);
            for (int p = 1; p < static_cast<int>(GST_VIDEO_FRAME_N_PLANES(&frame)); ++p)
                for (int y = 0; y < GST_VIDEO_FRAME_COMP_HEIGHT(&frame, p); ++y)
                    std::memset(row(p, y), 128,
                                static_cast<std::size_t>(GST_VIDEO_FRAME_PLANE_STRIDE(&frame, p)));
            break;
        default: {
            const int step = GST_VIDEO_FRAME_COMP_PSTRIDE(&frame, 0);
            for (int y = 0; y < h; ++y) {
                guint8* r = row(0, y);
                for (int x = 0; x < w; ++x) {
                    std::memset(r + x * step, image.at(x, y), 3);
                    if (step == 4) r[x * step + 3] = 255;
                }
            }
            break;
        }
    }
    gst_video_frame_unmap(&frame);
    return buffer;
}

std::string caps_for(GstVideoFormat format, int width, int height) {
    return std::string("video/x-raw,format=") + gst_video_format_to_string(format) +
           ",width=" + std::to_string(width) + ",height=" + std::to_string(height) + ",framerate=10/1";
}

}  // namespace whycomb_test
