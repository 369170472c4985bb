// Sequences of frames from disk for the command-line tools: a directory of images (sorted by
// name), a printf-style pattern (frames/%05d.png) or a video file.
#pragma once

#include "whycomb/image_view.h"

#include <opencv2/core.hpp>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace whycomb::io {

// A zero-copy view of a single-channel 8- or 16-bit cv::Mat (as read_gray() and next() give).
inline ImageView view_of(const cv::Mat& gray) {
    return gray.depth() == CV_16U ? ImageView(gray.ptr<std::uint16_t>(), gray.cols, gray.rows, gray.step)
                                  : ImageView(gray.ptr<std::uint8_t>(), gray.cols, gray.rows, gray.step);
}

// Reads one image as single-channel 8- or 16-bit (colour is converted to luma). Throws
// std::runtime_error naming the file when it cannot be read.
cv::Mat read_gray(const std::string& path);

class FrameSource {
public:
    // Throws std::runtime_error with the input's name when it cannot be opened.
    static std::unique_ptr<FrameSource> open(const std::string& input);
    virtual ~FrameSource() = default;
    // Next frame as 8- or 16-bit single channel; false at the end.
    virtual bool next(cv::Mat& gray, double& pts_seconds) = 0;
    // Frames in the input if known, else -1 (for progress bars).
    virtual long count() const = 0;
    virtual std::string name_of_last() const = 0;
};

// Files of a directory with image extensions, sorted by name.
std::vector<std::string> list_images(const std::string& dir);

}  // namespace whycomb::io
