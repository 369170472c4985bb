// Fuzz target: the tracker and the detector on arbitrary frames and settings.
//
// What a camera or a file can hand the element: any size down to 1x1, 8 or 16 bits, padded
// rows, any pixels; and what a caller can set: every setting validate() accepts, including
// the NaNs and infinities a property or a command line may parse to, and search hints with
// any numbers in them. None of it may crash, read out of bounds, hang or overflow.
#include "fuzz_input.h"
#include "fuzz_target.h"

#include "whycomb/circle_detector.h"
#include "whycomb/marker_renderer.h"
#include "whycomb/necklace.h"
#include "whycomb/tracker.h"

#include <algorithm>
#include <cstring>
#include <random>

namespace {

using whycomb::fuzz::FuzzInput;

// Layout of an input (fuzz_input.h reads it; short inputs read zeros).
struct Header {
    std::uint16_t width, height;  // 1 + value % kMaxSide
    std::uint8_t flags;           // Flag bits
    std::uint8_t frames;          // 1 + low bits % kMaxFrames; bit 7: reset after the first frame
    std::uint8_t attempts;        // threshold attempts, 1 + value % 8; search bands, 1 + value / 8 % 4
    std::uint8_t bits;            // code bits, 2 + value % 3
    std::uint8_t tricky;          // which settings take a tricky value (Tricky bits)
};
enum Flag : std::uint8_t {
    kGray16 = 1, kPadded = 2, kMethodShift = 2, kMethodMask = 3 << 2, kThreeMarkers = 16,
    kTargetId = 32, kTwoThreads = 64, kDetectorToo = 128,
};
constexpr int kMaxSide = 160;
constexpr int kMaxFrames = 4;

// The pixels of a `w` x `rows` picture in rows of `stride` values, row-major from the input's
// bytes, repeated when they run out; the padding between rows holds a fixed pattern.
template <class Pixel>
std::vector<Pixel> fill_pixels(const std::uint8_t* bytes, std::size_t n, int w, std::size_t rows, std::size_t stride) {
    std::vector<Pixel> px(stride * rows, Pixel(0xAB));
    const std::size_t values = n / sizeof(Pixel);
    for (std::size_t y = 0; y < rows; ++y)
        for (int x = 0; x < w; ++x) {
            Pixel& v = px[y * stride + x];
            if (values == 0) v = Pixel(128);
            else std::memcpy(&v, bytes + ((y * w + x) % values) * sizeof(Pixel), sizeof(Pixel));
        }
    return px;
}

void run(const Header& h, FuzzInput& in) {
    const int w = 1 + h.width % kMaxSide, hgt = 1 + h.height % kMaxSide;
    const int frames = 1 + (h.frames & 127) % kMaxFrames;
    const bool gray16 = h.flags & kGray16;
    const std::size_t bpp = gray16 ? 2 : 1;

    whycomb::TrackerParams p;
    const int method = (h.flags & kMethodMask) >> kMethodShift;
    p.method = method == 0 ? whycomb::Method::WhyCode
             : method == 1 ? whycomb::Method::Convolution
                           : whycomb::Method::WhyComb;
    p.max_markers = h.flags & kThreeMarkers ? 3 : 1;
    p.target_id = h.flags & kTargetId ? 1 : 0;
    p.detector.threads = h.flags & kTwoThreads ? 2 : 1;
    p.detector.threshold_attempts = 1 + h.attempts % 8;
    p.search_bands = 1 + h.attempts / 8 % 4;
    p.detector.bits = 2 + h.bits % 3;
    if (h.tricky & 1) p.detector.min_radius = in.tricky_double(5);
    if (h.tricky & 2) p.detector.max_radius = in.tricky_double(40);
    if (h.tricky & 4) p.search_window = in.tricky_double(2);
    if (h.tricky & 8) p.max_speed = in.tricky_double(0.5);
    if (h.tricky & 16) p.min_correlation = in.tricky_double(0.2);
    if (h.tricky & 32) p.detector.concentricity_abs_px = in.tricky_double(1.5);
    if (h.tricky & 64) p.detector.area_ratio_tolerance = in.tricky_double(0.5);
    if (h.tricky & 128) p.detector.local_window_radii = in.tricky_double(3);
    whycomb::SearchHint hint;
    hint.x = in.tricky_double(w / 2.0);
    hint.y = in.tricky_double(hgt / 2.0);
    hint.radius = in.tricky_double(10);
    hint.threshold = in.take<std::int32_t>();
    if (!whycomb::validate(p).empty()) return;  // refused settings never reach a tracker

    // Frame k is a view that starts k rows further down one buffer: the content moves a pixel a
    // frame, and a tracked marker is followed rather than found anew.
    const std::size_t stride = w + (h.flags & kPadded ? 5 : 0);  // in pixels
    const std::size_t rows = static_cast<std::size_t>(hgt) + frames - 1;
    std::vector<std::uint8_t> px8;
    std::vector<std::uint16_t> px16;
    if (gray16) px16 = fill_pixels<std::uint16_t>(in.rest(), in.rest_size(), w, rows, stride);
    else px8 = fill_pixels<std::uint8_t>(in.rest(), in.rest_size(), w, rows, stride);
    auto view_at = [&](int k) {
        return gray16 ? whycomb::ImageView(px16.data() + k * stride, w, hgt, stride * bpp)
                      : whycomb::ImageView(px8.data() + k * stride, w, hgt, stride * bpp);
    };

    whycomb::Tracker tracker(p);
    for (int k = 0; k < frames; ++k) {
        const whycomb::FrameResult& r = tracker.process(view_at(k));
        if (r.markers.size() > static_cast<std::size_t>(p.max_markers)) __builtin_trap();
        if (k == 0 && (h.frames & 128)) tracker.reset();
    }
    if (h.flags & kDetectorToo) {
        whycomb::CircleDetector det(p.detector);
        std::vector<whycomb::Detection> out;
        det.detect(view_at(0), {hint}, out, true);
        det.detect(view_at(frames - 1), {hint}, out, false, 1, false, hint.threshold);
        whycomb::Detection d;
        det.detect_near(view_at(0), hint, d);
    }
}

std::vector<std::uint8_t> encode(const Header& h, const whycomb::Image8& img, bool gray16) {
    std::vector<std::uint8_t> out(sizeof(Header));
    std::memcpy(out.data(), &h, sizeof(Header));
    // Untricky settings read nothing; the hint's four values read one selector byte each
    // (5: zero) and the threshold four bytes.
    for (int i = 0; i < 3; ++i) out.push_back(5);
    for (int i = 0; i < 4; ++i) out.push_back(0);
    for (std::uint8_t v : img.pixels) {
        if (gray16) {
            const std::uint16_t v16 = static_cast<std::uint16_t>(v * 257);
            out.push_back(v16 & 0xff);
            out.push_back(v16 >> 8);
        } else {
            out.push_back(v);
        }
    }
    return out;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    FuzzInput in(data, size);
    const Header h = in.take<Header>();
    run(h, in);
    return 0;
}

namespace whycomb::fuzz {

std::vector<std::vector<std::uint8_t>> seed_inputs() {
    // A marker on grey paper, slightly blurred and noisy, in each format and method.
    struct Case { int w, h, bits; std::uint8_t flags; double radius; };
    const Case cases[] = {
        {96, 80, 2, 2 << kMethodShift, 14},
        {96, 80, 2, (2 << kMethodShift) | kGray16 | kPadded, 12},
        {64, 64, 3, (1 << kMethodShift) | kTwoThreads, 11},
        {120, 90, 2, kDetectorToo | kThreeMarkers, 16},
        {48, 40, 4, (2 << kMethodShift) | kTargetId, 9},
    };
    std::vector<std::vector<std::uint8_t>> seeds;
    std::mt19937 rng(7);
    for (const Case& c : cases) {
        Canvas canvas(c.w, c.h + 3, 120);
        MarkerPose pose;
        pose.x = c.w * 0.45;
        pose.y = c.h * 0.5;
        pose.radius = c.radius;
        pose.angle = 0.7;
        MarkerLook look;
        look.bits = c.bits;
        look.word = Necklace(c.bits).word(1);
        draw_marker(canvas, pose, look);
        gaussian_blur(canvas, 0.7);
        add_noise(canvas, 3, rng);
        Header h{};
        h.width = static_cast<std::uint16_t>(c.w - 1);
        h.height = static_cast<std::uint16_t>(c.h - 1);
        h.flags = c.flags;
        h.frames = 2;  // three frames
        h.attempts = 5;
        h.bits = static_cast<std::uint8_t>(c.bits - 2);
        seeds.push_back(encode(h, to_image8(canvas), c.flags & kGray16));
    }
    return seeds;
}

}  // namespace whycomb::fuzz
