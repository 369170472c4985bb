// Non-owning views over caller-owned single-channel pixels.
//
// A view never copies: it points into a GStreamer frame plane, a cv::Mat or any raw buffer, with
// an explicit row stride in bytes (rows may be padded). Coordinates follow the pixel-centre
// convention used everywhere in WhyComb: the centre of pixel (0,0) is the point (0.0, 0.0), so
// pixel (i,j) covers [i-0.5, i+0.5) x [j-0.5, j+0.5).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace whycomb {

enum class PixelFormat { Gray8, Gray16 };

template <class Pixel>
struct ImageViewT {
    const Pixel* data = nullptr;
    int width = 0;
    int height = 0;
    std::ptrdiff_t stride_bytes = 0;  // distance between row starts, in bytes

    ImageViewT() = default;
    ImageViewT(const Pixel* d, int w, int h, std::ptrdiff_t stride)
        : data(d), width(w), height(h), stride_bytes(stride) {}

    bool empty() const { return data == nullptr || width <= 0 || height <= 0; }
    const Pixel* row(int y) const {
        return reinterpret_cast<const Pixel*>(reinterpret_cast<const std::uint8_t*>(data) +
                                              static_cast<std::ptrdiff_t>(y) * stride_bytes);
    }
    Pixel at(int x, int y) const { return row(y)[x]; }
};

using ImageView8 = ImageViewT<std::uint8_t>;
using ImageView16 = ImageViewT<std::uint16_t>;

// A type-erased view: what the library's entry points take, so one call serves 8- and 16-bit.
struct ImageView {
    PixelFormat format = PixelFormat::Gray8;
    const void* data = nullptr;
    int width = 0;
    int height = 0;
    std::ptrdiff_t stride_bytes = 0;

    ImageView() = default;
    ImageView(const std::uint8_t* d, int w, int h, std::ptrdiff_t stride)
        : format(PixelFormat::Gray8), data(d), width(w), height(h), stride_bytes(stride) {}
    ImageView(const std::uint16_t* d, int w, int h, std::ptrdiff_t stride)
        : format(PixelFormat::Gray16), data(d), width(w), height(h), stride_bytes(stride) {}
    ImageView(const ImageView8& v) : ImageView(v.data, v.width, v.height, v.stride_bytes) {}
    ImageView(const ImageView16& v) : ImageView(v.data, v.width, v.height, v.stride_bytes) {}

    bool empty() const { return data == nullptr || width <= 0 || height <= 0; }
    // Full-scale value of the format: thresholds and contrasts are expressed against it.
    int max_value() const { return format == PixelFormat::Gray8 ? 255 : 65535; }
    ImageView8 as8() const {
        return {static_cast<const std::uint8_t*>(data), width, height, stride_bytes};
    }
    ImageView16 as16() const {
        return {static_cast<const std::uint16_t*>(data), width, height, stride_bytes};
    }
};

// An owning 8-bit image for tools, tests and the renderer (the library's hot paths take views).
struct Image8 {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> pixels;  // row-major, stride == width

    Image8() = default;
    Image8(int w, int h, std::uint8_t fill = 0)
        : width(w), height(h), pixels(static_cast<std::size_t>(w) * h, fill) {}
    std::uint8_t& at(int x, int y) { return pixels[static_cast<std::size_t>(y) * width + x]; }
    std::uint8_t at(int x, int y) const { return pixels[static_cast<std::size_t>(y) * width + x]; }
    ImageView8 view() const { return {pixels.data(), width, height, width}; }
};

}  // namespace whycomb
