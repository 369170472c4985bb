// Line plots as images with OpenCV drawing: axes with ticks and tick labels, grid, axis labels,
// title, legend, one coloured curve per series. Used for the error CDF of `whycomb eval`
// (paper Fig. 9).
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace whycomb::io {

struct PlotSeries {
    std::string label;      // legend entry
    std::vector<double> x;  // samples, in increasing x; NaN y (or x <= 0 on a log axis) breaks the curve
    std::vector<double> y;
};

struct PlotAxes {
    std::string title, x_label, y_label;
    double x_min = 0, x_max = 1;
    double y_min = 0, y_max = 1;
    bool log_x = false;           // decades on x; needs 0 < x_min < x_max
    bool y_percent = false;       // y tick labels as percentages of 1
    std::vector<double> x_marks;  // dashed vertical reference lines, labelled with their value
    std::string x_mark_unit;      // appended to those labels, e.g. "px"
};

// Renders a width x height BGR image. Throws std::invalid_argument on a size below 240 x 180, an
// empty axis range, or a log axis that does not start above 0.
cv::Mat render_line_plot(const std::vector<PlotSeries>& series, const PlotAxes& axes, int width, int height);

// The error CDF of Fig. 9: one curve per method over the thresholds (px; log axis over the decades
// of the positive thresholds, at least 0.1..100 px), a dashed line at the precision threshold. `cdfs[k]` is
// sampled at `thresholds`.
cv::Mat render_cdf_plot(const std::vector<double>& thresholds, const std::vector<std::string>& names,
                        const std::vector<std::vector<double>>& cdfs, double threshold_px, int width = 1000,
                        int height = 650);

// Writes an image as PNG; throws std::runtime_error naming the file when it cannot.
void write_png(const std::string& path, const cv::Mat& image);

}  // namespace whycomb::io
