#include "overlay.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace whycomb::gstreamer {

namespace {

struct Rgb {
    double r, g, b;
};
constexpr Rgb kShadow{0, 0, 0};
constexpr Rgb kDetected{40, 220, 60};
constexpr Rgb kTracked{255, 190, 0};
constexpr Rgb kLost{235, 50, 40};
constexpr Rgb kTrail{0, 200, 255};

const Rgb& state_colour(TrackState s) {
    switch (s) {
        case TrackState::Detected:
            return kDetected;
        case TrackState::Tracked:
            return kTracked;
        case TrackState::Lost:
            break;
    }
    return kLost;
}

// How one plane of the frame takes a colour.
enum class Channels { GrayFull, Gray16, LumaLimited, ChromaUV, ChromaU, ChromaV, Bgr, Rgb3, Bgrx, Rgbx };

// BT.601: full range for GRAY (what cameras deliver), limited range for the YUV formats.
double luma_full(const Rgb& c) {
    return 0.299 * c.r + 0.587 * c.g + 0.114 * c.b;
}
double luma_limited(const Rgb& c) {
    return 16 + (65.481 * c.r + 128.553 * c.g + 24.966 * c.b) / 255;
}
double chroma_u(const Rgb& c) {
    return 128 + (-37.797 * c.r - 74.203 * c.g + 112.0 * c.b) / 255;
}
double chroma_v(const Rgb& c) {
    return 128 + (112.0 * c.r - 93.786 * c.g - 18.214 * c.b) / 255;
}

cv::Scalar to_scalar(Channels ch, const Rgb& c) {
    switch (ch) {
        case Channels::GrayFull:
            return cv::Scalar(luma_full(c));
        case Channels::Gray16:
            return cv::Scalar(luma_full(c) * 257);
        case Channels::LumaLimited:
            return cv::Scalar(luma_limited(c));
        case Channels::ChromaUV:
            return cv::Scalar(chroma_u(c), chroma_v(c));
        case Channels::ChromaU:
            return cv::Scalar(chroma_u(c));
        case Channels::ChromaV:
            return cv::Scalar(chroma_v(c));
        case Channels::Bgr:
            return cv::Scalar(c.b, c.g, c.r);
        case Channels::Rgb3:
            return cv::Scalar(c.r, c.g, c.b);
        case Channels::Bgrx:
            return cv::Scalar(c.b, c.g, c.r, 255);
        case Channels::Rgbx:
            return cv::Scalar(c.r, c.g, c.b, 255);
    }
    return cv::Scalar();
}

// One plane to draw on: a cv::Mat header over the mapped plane, at `scale` of the frame's
// resolution (0.5 for subsampled chroma).
struct Layer {
    cv::Mat mat;
    double scale = 1;
    Channels channels = Channels::GrayFull;
};

constexpr int kShift = 4;  // fractional bits of the sub-pixel coordinates given to OpenCV
constexpr double kOne = 1 << kShift;

class Painter {
public:
    Painter(Layer& layer, int thickness)
        : l_(layer), t_(std::max(1, static_cast<int>(thickness * layer.scale + 0.5))) {}

    // Frame coordinates (pixel-centre convention) to this plane's fixed-point coordinates.
    cv::Point pt(double x, double y) const {
        return {static_cast<int>(std::lround(((x + 0.5) * l_.scale - 0.5) * kOne)),
                static_cast<int>(std::lround(((y + 0.5) * l_.scale - 0.5) * kOne))};
    }
    int len(double v) const { return static_cast<int>(std::lround(v * l_.scale * kOne)); }

    // Every stroke is drawn twice, a dark wide one under the coloured one, so it reads on any
    // background, including plain grey frames where the colours all map to mid greys.
    void line(double x0, double y0, double x1, double y1, const Rgb& c) {
        for (int pass = 0; pass < 2; ++pass)
            cv::line(l_.mat, pt(x0, y0), pt(x1, y1), colour(pass, c), width(pass), cv::LINE_AA, kShift);
    }
    void ellipse(double x, double y, double a, double b, double axis_angle, const Rgb& c) {
        const cv::Size axes(std::max(1, len(a)), std::max(1, len(b)));
        for (int pass = 0; pass < 2; ++pass)
            cv::ellipse(l_.mat, pt(x, y), axes, axis_angle * 180.0 / M_PI, 0, 360, colour(pass, c),
                        width(pass), cv::LINE_AA, kShift);
    }
    void text(const char* s, double x, double y, double font_scale, const Rgb& c) {
        const cv::Point p(static_cast<int>(std::lround(x * l_.scale)),
                          static_cast<int>(std::lround(y * l_.scale)));
        const double fs = font_scale * l_.scale;
        for (int pass = 0; pass < 2; ++pass)
            cv::putText(l_.mat, s, p, cv::FONT_HERSHEY_SIMPLEX, fs, colour(pass, c), width(pass),
                        cv::LINE_AA);
    }

private:
    cv::Scalar colour(int pass, const Rgb& c) const {
        return to_scalar(l_.channels, pass == 0 ? kShadow : c);
    }
    int width(int pass) const { return pass == 0 ? t_ + 2 : t_; }
    Layer& l_;
    int t_;
};

cv::Mat plane(GstVideoFrame& f, int i, int w, int h, int type) {
    return cv::Mat(h, w, type, GST_VIDEO_FRAME_PLANE_DATA(&f, i),
                   static_cast<std::size_t>(GST_VIDEO_FRAME_PLANE_STRIDE(&f, i)));
}

int layers_of(GstVideoFrame& f, Layer (&out)[3]) {
    const int w = GST_VIDEO_FRAME_WIDTH(&f), h = GST_VIDEO_FRAME_HEIGHT(&f);
    const int cw = GST_VIDEO_FRAME_COMP_WIDTH(&f, 1), ch = GST_VIDEO_FRAME_COMP_HEIGHT(&f, 1);
    switch (GST_VIDEO_FRAME_FORMAT(&f)) {
        case GST_VIDEO_FORMAT_GRAY8:
            out[0] = {plane(f, 0, w, h, CV_8UC1), 1, Channels::GrayFull};
            return 1;
        case GST_VIDEO_FORMAT_GRAY16_LE:
            out[0] = {plane(f, 0, w, h, CV_16UC1), 1, Channels::Gray16};
            return 1;
        case GST_VIDEO_FORMAT_NV12:
            out[0] = {plane(f, 0, w, h, CV_8UC1), 1, Channels::LumaLimited};
            out[1] = {plane(f, 1, cw, ch, CV_8UC2), 0.5, Channels::ChromaUV};
            return 2;
        case GST_VIDEO_FORMAT_I420:
            out[0] = {plane(f, 0, w, h, CV_8UC1), 1, Channels::LumaLimited};
            out[1] = {plane(f, 1, cw, ch, CV_8UC1), 0.5, Channels::ChromaU};
            out[2] = {plane(f, 2, cw, ch, CV_8UC1), 0.5, Channels::ChromaV};
            return 3;
        case GST_VIDEO_FORMAT_BGR:
            out[0] = {plane(f, 0, w, h, CV_8UC3), 1, Channels::Bgr};
            return 1;
        case GST_VIDEO_FORMAT_RGB:
            out[0] = {plane(f, 0, w, h, CV_8UC3), 1, Channels::Rgb3};
            return 1;
        case GST_VIDEO_FORMAT_BGRx:
            out[0] = {plane(f, 0, w, h, CV_8UC4), 1, Channels::Bgrx};
            return 1;
        case GST_VIDEO_FORMAT_RGBx:
            out[0] = {plane(f, 0, w, h, CV_8UC4), 1, Channels::Rgbx};
            return 1;
        default:
            return 0;
    }
}

}  // namespace

void Overlay::Trail::push(const TrailPoint& p) {
    if (ring.empty()) return;
    ring[head] = p;
    head = (head + 1) % ring.size();
    count = std::min(count + 1, ring.size());
}

const Overlay::TrailPoint& Overlay::Trail::at(std::size_t i) const {
    return ring[(head + ring.size() - count + i) % ring.size()];
}

void Overlay::configure(const GstVideoInfo& info) {
    format_ = GST_VIDEO_INFO_FORMAT(&info);
    width_ = GST_VIDEO_INFO_WIDTH(&info);
    height_ = GST_VIDEO_INFO_HEIGHT(&info);
    // 1 px lines up to 720x480, 6 px on a 4000x3000 frame; text about 2.5 % of the short side.
    const int short_side = std::min(width_, height_);
    thickness_ = std::max(1, static_cast<int>(std::lround(short_side / 480.0)));
    font_scale_ = std::max(0.35, short_side / 1000.0);
    reset();
}

void Overlay::set_trail_length(unsigned frames) {
    if (frames == trail_length_) return;
    trail_length_ = frames;
    trails_.clear();
}

void Overlay::reset() {
    for (Trail& t : trails_) {
        t.head = 0;
        t.count = 0;
    }
}

void Overlay::record(const FrameResult& r) {
    if (trail_length_ == 0) return;
    for (const MarkerResult& m : r.markers) {
        if (m.slot < 0) continue;
        const auto slot = static_cast<std::size_t>(m.slot);
        if (slot >= trails_.size()) trails_.resize(slot + 1);
        Trail& t = trails_[slot];
        if (t.ring.size() != trail_length_) t.ring.assign(trail_length_, TrailPoint{});
        t.push({m.x, m.y, m.state != TrackState::Lost});
    }
}

void Overlay::draw(GstVideoFrame& frame, const FrameResult& r, MarkerFamily family,
                   std::uint64_t frame_number) const {
    Layer layers[3];
    const int n = layers_of(frame, layers);
    char label[96];
    for (int li = 0; li < n; ++li) {
        Painter p(layers[li], thickness_);

        // Trails first, so the current marker is drawn over them.
        for (const MarkerResult& m : r.markers) {
            if (m.slot < 0 || static_cast<std::size_t>(m.slot) >= trails_.size()) continue;
            const Trail& t = trails_[static_cast<std::size_t>(m.slot)];
            for (std::size_t i = 1; i < t.count; ++i) {
                const TrailPoint &a = t.at(i - 1), &b = t.at(i);
                if (a.valid && b.valid) p.line(a.x, a.y, b.x, b.y, kTrail);
            }
        }

        for (const MarkerResult& m : r.markers) {
            const Rgb& c = state_colour(m.state);
            const double radius = std::max(m.a, 3.0 * thickness_);
            if (m.state == TrackState::Lost) {
                // A cross at the last known position: where the marker was, not where it is.
                const double d = 0.5 * radius;
                p.line(m.x - d, m.y - d, m.x + d, m.y + d, c);
                p.line(m.x - d, m.y + d, m.x + d, m.y - d, c);
            } else {
                p.ellipse(m.x, m.y, m.a, m.b, m.axis_angle, c);
                const double d = std::max(0.35 * radius, 3.0 * thickness_);
                p.line(m.x - d, m.y, m.x + d, m.y, c);
                p.line(m.x, m.y - d, m.x, m.y + d, c);
                if (family == MarkerFamily::WhyCode)
                    p.line(m.x + radius * std::cos(m.angle), m.y + radius * std::sin(m.angle),
                           m.x + 1.6 * radius * std::cos(m.angle), m.y + 1.6 * radius * std::sin(m.angle), c);
            }
            if (m.id > 0)
                std::snprintf(label, sizeof label, "#%d %s %.2f", m.id, to_string(m.state), m.confidence);
            else
                std::snprintf(label, sizeof label, "%s %.2f", to_string(m.state), m.confidence);
            int baseline = 0;
            const cv::Size size =
                cv::getTextSize(label, cv::FONT_HERSHEY_SIMPLEX, font_scale_, thickness_, &baseline);
            const double tx =
                std::clamp(m.x + 0.8 * radius, 0.0, std::max(0.0, static_cast<double>(width_ - size.width)));
            const double ty = std::clamp(m.y - 0.9 * radius, static_cast<double>(size.height + 2),
                                         static_cast<double>(height_ - 1 - baseline));
            p.text(label, tx, ty, font_scale_, c);
        }

        // Status line: the frame number and the first marker's state.
        const TrackState first = r.markers.empty() ? TrackState::Lost : r.markers.front().state;
        std::snprintf(label, sizeof label, "frame %llu  %s  %s",
                      static_cast<unsigned long long>(frame_number), to_string(r.method),
                      r.markers.empty() ? "no marker" : to_string(first));
        p.text(label, 10.0 * font_scale_ + 4, 40.0 * font_scale_ + 4, font_scale_, state_colour(first));
    }
}

}  // namespace whycomb::gstreamer
