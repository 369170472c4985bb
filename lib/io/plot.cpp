#include "plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace whycomb::io {

namespace {

constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
// Colour-blind-friendly qualitative palette (Tableau 10), BGR.
const cv::Scalar kPalette[] = {{180, 119, 31},  {14, 127, 255}, {44, 160, 44},   {40, 39, 214},
                               {189, 103, 148}, {75, 86, 140},  {194, 119, 227}, {127, 127, 127}};
const cv::Scalar kInk{30, 30, 30}, kMajorGrid{215, 215, 215}, kMinorGrid{238, 238, 238},
    kWhite{255, 255, 255};
constexpr int kShift = 4;  // sub-pixel bits for curve vertices: smooth, anti-aliased lines
constexpr double kSub = 1 << kShift;

// Text sizes and strokes scaled with the image, so small and large plots read alike.
struct Style {
    double tick_font, label_font, title_font;
    int text_thick, axis_thick, curve_thick, pad, tick_len;
    explicit Style(int width, int height) {
        const double s = std::min(width / 1000.0, height / 650.0);
        tick_font = std::max(0.35, 0.55 * s);
        label_font = std::max(0.4, 0.65 * s);
        title_font = std::max(0.45, 0.75 * s);
        text_thick = s > 1.4 ? 2 : 1;
        axis_thick = s > 1.4 ? 2 : 1;
        curve_thick = std::max(1, static_cast<int>(std::lround(2.5 * s)));
        pad = std::max(4, static_cast<int>(std::lround(10 * s)));
        tick_len = std::max(3, static_cast<int>(std::lround(7 * s)));
    }
};

cv::Size text_size(const std::string& text, double font, int thick) {
    int baseline = 0;
    cv::Size sz = cv::getTextSize(text, kFont, font, thick, &baseline);
    sz.height += baseline;
    return sz;
}

// Draws `text` with its box placed relative to `at`: h_align -1/0/+1 puts at the left edge,
// the centre or the right edge; v_align likewise for top, middle, bottom.
void put_text(cv::Mat& img, const std::string& text, cv::Point at, int h_align, int v_align, double font,
              int thick, const cv::Scalar& colour = kInk) {
    int baseline = 0;
    const cv::Size sz = cv::getTextSize(text, kFont, font, thick, &baseline);
    const int total = sz.height + baseline;
    const int left = at.x - (h_align + 1) * sz.width / 2;
    const int top = at.y - (v_align + 1) * total / 2;
    cv::putText(img, text, {left, top + sz.height}, kFont, font, colour, thick, cv::LINE_AA);
}

// putText cannot rotate: draw on a patch, turn it and darken the target with it.
void put_text_vertical(cv::Mat& img, const std::string& text, cv::Point centre, double font, int thick) {
    const cv::Size sz = text_size(text, font, thick);
    cv::Mat patch(sz.height + 2, sz.width + 2, img.type(), kWhite);
    put_text(patch, text, {1, 1}, -1, -1, font, thick);
    cv::Mat turned;
    cv::rotate(patch, turned, cv::ROTATE_90_COUNTERCLOCKWISE);
    cv::Rect where(centre.x - turned.cols / 2, centre.y - turned.rows / 2, turned.cols, turned.rows);
    where &= cv::Rect(0, 0, img.cols, img.rows);
    if (where.empty()) return;
    cv::Mat target = img(where);
    cv::min(target, turned(cv::Rect(0, 0, where.width, where.height)), target);
}

std::string number_label(double v, bool percent) {
    char buf[32];
    if (percent)
        std::snprintf(buf, sizeof buf, "%.0f%%", 100 * v);
    else
        std::snprintf(buf, sizeof buf, "%g", std::abs(v) < 1e-12 ? 0.0 : v);
    return buf;
}

// About `target` ticks at 1, 2 or 5 times a power of ten.
std::vector<double> linear_ticks(double lo, double hi, int target) {
    const double raw = (hi - lo) / target;
    const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
    const double norm = raw / magnitude;
    const double step = (norm < 1.5 ? 1 : norm < 3 ? 2 : norm < 7 ? 5 : 10) * magnitude;
    std::vector<double> ticks;
    for (double v = std::ceil(lo / step - 1e-9) * step; v <= hi + 1e-9 * step; v += step)
        ticks.push_back(std::abs(v) < 1e-12 * step ? 0.0 : v);
    return ticks;
}

// Maps data to pixels inside the plot area.
struct Mapping {
    cv::Rect area;
    PlotAxes axes;
    double t(double x) const { return axes.log_x ? std::log10(x) : x; }
    double px(double x) const {
        return area.x + (t(x) - t(axes.x_min)) / (t(axes.x_max) - t(axes.x_min)) * area.width;
    }
    double py(double y) const {
        return area.y + area.height - (y - axes.y_min) / (axes.y_max - axes.y_min) * area.height;
    }
    bool drawable(double x, double y) const {
        return std::isfinite(y) && std::isfinite(x) && (!axes.log_x || x > 0);
    }
};

void check(const PlotAxes& a, int width, int height) {
    if (width < 240 || height < 180)
        throw std::invalid_argument("plot: size " + std::to_string(width) + "x" + std::to_string(height) +
                                    " is below 240x180");
    if (!(a.x_max > a.x_min) || !(a.y_max > a.y_min)) throw std::invalid_argument("plot: empty axis range");
    if (a.log_x && !(a.x_min > 0)) throw std::invalid_argument("plot: a log x axis must start above 0");
}

void draw_x_ticks(cv::Mat& img, const Mapping& m, const Style& st) {
    const cv::Rect& r = m.area;
    const int bottom = r.y + r.height;
    auto tick = [&](double x, bool major) {
        const int x_px = static_cast<int>(std::lround(m.px(x)));
        cv::line(img, {x_px, r.y}, {x_px, bottom}, major ? kMajorGrid : kMinorGrid, 1);
        const int len = major ? st.tick_len : st.tick_len / 2;
        cv::line(img, {x_px, bottom}, {x_px, bottom + len}, kInk, st.axis_thick);
        if (major)
            put_text(img, number_label(x, false), {x_px, bottom + st.tick_len + st.pad / 2}, 0, -1,
                     st.tick_font, st.text_thick);
    };
    const PlotAxes& a = m.axes;
    if (!a.log_x) {
        for (double x : linear_ticks(a.x_min, a.x_max, 8)) tick(x, true);
        return;
    }
    for (int decade = static_cast<int>(std::floor(std::log10(a.x_min)));
         std::pow(10.0, decade) <= a.x_max * 1.000001; ++decade)
        for (int k = 1; k <= 9; ++k) {
            const double x = k * std::pow(10.0, decade);
            if (x >= a.x_min * 0.999999 && x <= a.x_max * 1.000001) tick(x, k == 1);
        }
}

void draw_y_ticks(cv::Mat& img, const Mapping& m, const Style& st) {
    const cv::Rect& r = m.area;
    for (double y : linear_ticks(m.axes.y_min, m.axes.y_max, 10)) {
        const int y_px = static_cast<int>(std::lround(m.py(y)));
        cv::line(img, {r.x, y_px}, {r.x + r.width, y_px}, kMajorGrid, 1);
        cv::line(img, {r.x - st.tick_len, y_px}, {r.x, y_px}, kInk, st.axis_thick);
        put_text(img, number_label(y, m.axes.y_percent), {r.x - st.tick_len - st.pad / 2, y_px}, 1, 0,
                 st.tick_font, st.text_thick);
    }
}

void draw_x_marks(cv::Mat& img, const Mapping& m, const Style& st) {
    const cv::Rect& r = m.area;
    const int dash = std::max(3, st.pad / 2);
    for (double x : m.axes.x_marks) {
        if (!m.drawable(x, 0) || x < m.axes.x_min || x > m.axes.x_max) continue;
        const int x_px = static_cast<int>(std::lround(m.px(x)));
        for (int y = r.y; y < r.y + r.height; y += 2 * dash)
            cv::line(img, {x_px, y}, {x_px, std::min(y + dash, r.y + r.height)}, {90, 90, 90}, st.axis_thick);
        std::string label = number_label(x, false);
        if (!m.axes.x_mark_unit.empty()) label += " " + m.axes.x_mark_unit;
        put_text(img, label, {x_px + st.pad / 2, r.y + st.pad / 2}, -1, -1, st.tick_font, st.text_thick,
                 {90, 90, 90});
    }
}

void draw_curves(cv::Mat& img, const std::vector<PlotSeries>& series, const Mapping& m, const Style& st) {
    // Draw into the plot area grown by the stroke, so curves on the border stay whole.
    const cv::Rect grown = (m.area + cv::Size(2 * st.curve_thick, 2 * st.curve_thick) -
                            cv::Point(st.curve_thick, st.curve_thick)) &
                           cv::Rect(0, 0, img.cols, img.rows);
    cv::Mat roi = img(grown);
    for (std::size_t k = 0; k < series.size(); ++k) {
        const PlotSeries& s = series[k];
        const cv::Scalar& colour = kPalette[k % std::size(kPalette)];
        std::vector<cv::Point> run;
        auto flush = [&] {
            if (run.size() >= 2) cv::polylines(roi, run, false, colour, st.curve_thick, cv::LINE_AA, kShift);
            run.clear();
        };
        const std::size_t n = std::min(s.x.size(), s.y.size());
        for (std::size_t i = 0; i < n; ++i) {
            if (!m.drawable(s.x[i], s.y[i])) {
                flush();
                continue;
            }
            run.emplace_back(static_cast<int>(std::lround((m.px(s.x[i]) - grown.x) * kSub)),
                             static_cast<int>(std::lround((m.py(s.y[i]) - grown.y) * kSub)));
        }
        flush();
    }
}

void draw_legend(cv::Mat& img, const std::vector<PlotSeries>& series, const Mapping& m, const Style& st) {
    if (series.empty()) return;
    const int swatch = 3 * st.pad;
    int text_w = 0, text_h = 0;
    for (const PlotSeries& s : series) {
        const cv::Size sz = text_size(s.label, st.label_font, st.text_thick);
        text_w = std::max(text_w, sz.width);
        text_h = std::max(text_h, sz.height);
    }
    const int row = text_h + st.pad / 2;
    const cv::Size box(st.pad + swatch + st.pad + text_w + st.pad,
                       st.pad / 2 + row * static_cast<int>(series.size()) + st.pad / 2);
    const cv::Point origin(m.area.x + m.area.width - box.width - st.pad,
                           m.area.y + m.area.height - box.height - st.pad);
    cv::rectangle(img, cv::Rect(origin, box), kWhite, cv::FILLED);
    cv::rectangle(img, cv::Rect(origin, box), {160, 160, 160}, 1);
    for (std::size_t k = 0; k < series.size(); ++k) {
        const int y = origin.y + st.pad / 2 + row * static_cast<int>(k) + row / 2;
        const int x = origin.x + st.pad;
        cv::line(img, {x, y}, {x + swatch, y}, kPalette[k % std::size(kPalette)], st.curve_thick,
                 cv::LINE_AA);
        put_text(img, series[k].label, {x + swatch + st.pad, y}, -1, 0, st.label_font, st.text_thick);
    }
}

}  // namespace

cv::Mat render_line_plot(const std::vector<PlotSeries>& series, const PlotAxes& axes, int width, int height) {
    check(axes, width, height);
    const Style st(width, height);
    cv::Mat img(height, width, CV_8UC3, kWhite);

    // Margins from the text they hold: y tick labels and label on the left, x ones below, title above.
    int y_tick_w = 0;
    for (double y : linear_ticks(axes.y_min, axes.y_max, 10))
        y_tick_w =
            std::max(y_tick_w, text_size(number_label(y, axes.y_percent), st.tick_font, st.text_thick).width);
    const int tick_h = text_size("0", st.tick_font, st.text_thick).height;
    const int label_h = text_size("Xy", st.label_font, st.text_thick).height;
    const int title_h = axes.title.empty() ? 0 : text_size(axes.title, st.title_font, st.text_thick).height;
    const int left = st.pad + label_h + st.pad + y_tick_w + st.pad / 2 + st.tick_len;
    const int bottom = st.tick_len + st.pad / 2 + tick_h + st.pad + label_h + st.pad;
    const int top = st.pad + title_h + st.pad;
    const int right = 3 * st.pad;
    const Mapping m{cv::Rect(left, top, width - left - right, height - top - bottom), axes};

    draw_y_ticks(img, m, st);
    draw_x_ticks(img, m, st);
    draw_x_marks(img, m, st);
    draw_curves(img, series, m, st);
    cv::rectangle(img, m.area, kInk, st.axis_thick);
    draw_legend(img, series, m, st);

    if (!axes.title.empty())
        put_text(img, axes.title, {width / 2, st.pad}, 0, -1, st.title_font, st.text_thick);
    if (!axes.x_label.empty())
        put_text(img, axes.x_label, {m.area.x + m.area.width / 2, height - st.pad}, 0, 1, st.label_font,
                 st.text_thick);
    if (!axes.y_label.empty())
        put_text_vertical(img, axes.y_label, {st.pad + label_h / 2, m.area.y + m.area.height / 2},
                          st.label_font, st.text_thick);
    return img;
}

cv::Mat render_cdf_plot(const std::vector<double>& thresholds, const std::vector<std::string>& names,
                        const std::vector<std::vector<double>>& cdfs, double threshold_px, int width,
                        int height) {
    if (names.size() != cdfs.size())
        throw std::invalid_argument("render_cdf_plot: one name per curve needed");
    std::vector<PlotSeries> series;
    double x_min = 0.1, x_max = 100;  // at least 0.1 .. 100 px; wider to hold every threshold
    for (double t : thresholds) {
        if (t > 0) x_min = std::min(x_min, t);
        x_max = std::max(x_max, t);
    }
    for (std::size_t k = 0; k < cdfs.size(); ++k) {
        if (cdfs[k].size() != thresholds.size())
            throw std::invalid_argument("render_cdf_plot: curve " + names[k] +
                                        " is not sampled at the thresholds");
        series.push_back({names[k], thresholds, cdfs[k]});
    }
    PlotAxes axes;
    axes.title = "Cumulative distribution of the localisation error";
    axes.x_label = "error threshold [px] (log scale)";
    axes.y_label = "frames with error <= threshold";
    axes.log_x = true;
    axes.x_min = std::pow(10.0, std::floor(std::log10(x_min) + 1e-9));
    axes.x_max = std::pow(10.0, std::ceil(std::log10(x_max) - 1e-9));
    axes.y_percent = true;
    if (std::isfinite(threshold_px) && threshold_px > 0) axes.x_marks = {threshold_px};
    axes.x_mark_unit = "px";
    return render_line_plot(series, axes, width, height);
}

void write_png(const std::string& path, const cv::Mat& image) {
    bool ok = false;
    try {
        ok = cv::imwrite(path, image);
    } catch (const cv::Exception& e) {
        throw std::runtime_error(path + ": cannot write PNG: " + e.what());
    }
    if (!ok)
        throw std::runtime_error(path + ": cannot write PNG (check the directory exists and is writable)");
}

}  // namespace whycomb::io
