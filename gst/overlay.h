// The element's annotation (overlay=true): per followed marker its outer ellipse, a centre cross,
// an orientation tick, a label with ID, state and confidence, and a trail of recent positions,
// colour-coded by state (detected green, tracked amber, lost red).
//
// It draws into the mapped frame in its own format: luma (and chroma) planes for GRAY and YUV,
// the colour channels for RGB formats. Line width and text size grow with the resolution so the
// annotation stays readable on 12-Mpx frames. Drawing uses OpenCV on cv::Mat headers over the
// planes (with their strides); no pixel is copied.
#pragma once

#include <gst/video/video.h>

#include <cstdint>
#include <vector>

#include "whycomb/marker_geometry.h"
#include "whycomb/tracker.h"

namespace whycomb::gstreamer {

class Overlay {
public:
    // Chooses the planes and colours for the format and scales the strokes to the size.
    void configure(const GstVideoInfo& info);
    // Positions kept per marker for the trail, in frames (0 = no trail).
    void set_trail_length(unsigned frames);
    // Forgets the trails (tracker reset, new caps).
    void reset();
    // Records the frame's positions into the trails; called for every frame, drawn or not, so
    // turning the overlay on shows the recent trail at once.
    void record(const FrameResult& r);
    // Draws the result into a frame mapped for writing.
    void draw(GstVideoFrame& frame, const FrameResult& r, MarkerFamily family,
              std::uint64_t frame_number) const;

private:
    struct TrailPoint {
        double x = 0, y = 0;
        bool valid = false;  // false for frames where the marker was lost (a gap in the trail)
    };
    struct Trail {
        std::vector<TrailPoint> ring;  // capacity = trail length
        std::size_t head = 0, count = 0;
        void push(const TrailPoint& p);
        const TrailPoint& at(std::size_t i) const;  // 0 = oldest
    };

    GstVideoFormat format_ = GST_VIDEO_FORMAT_UNKNOWN;
    int width_ = 0, height_ = 0;
    int thickness_ = 1;
    double font_scale_ = 0.5;
    unsigned trail_length_ = 0;
    std::vector<Trail> trails_;  // by slot
};

}  // namespace whycomb::gstreamer
