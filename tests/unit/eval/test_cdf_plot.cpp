// The CDF plot (Fig. 9) as a PNG.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "plot.h"

using namespace whycomb::io;

namespace {

// Pixels of a saturated colour: the curves (the frame, text and grid are grey).
int coloured_pixels(const cv::Mat& bgr) {
    int n = 0;
    for (int y = 0; y < bgr.rows; ++y)
        for (int x = 0; x < bgr.cols; ++x) {
            const cv::Vec3b p = bgr.at<cv::Vec3b>(y, x);
            const int hi = std::max({p[0], p[1], p[2]}), lo = std::min({p[0], p[1], p[2]});
            if (hi - lo > 80) ++n;
        }
    return n;
}

}  // namespace

TEST(EvalPlot, CdfPlotWritesAPngOfTheRequestedSize) {
    const std::vector<double> t{0, 0.1, 0.5, 1, 2, 5, 7, 10, 50, 100, 500};
    const std::vector<std::vector<double>> cdfs{{0, 0, 0.1, 0.3, 0.5, 0.8, 0.85, 0.9, 0.95, 0.97, 1.0},
                                                {0, 0.05, 0.4, 0.7, 0.9, 0.97, 0.99, 1, 1, 1, 1}};
    const cv::Mat img = render_cdf_plot(t, {"whycode", "whycomb"}, cdfs, 7.0, 800, 500);
    const std::string path =
        (std::filesystem::temp_directory_path() / ("whycomb_cdf_test_" + std::to_string(::getpid()) + ".png"))
            .string();
    write_png(path, img);
    const cv::Mat back = cv::imread(path, cv::IMREAD_COLOR);
    std::remove(path.c_str());
    ASSERT_FALSE(back.empty());
    EXPECT_EQ(back.cols, 800);
    EXPECT_EQ(back.rows, 500);
    EXPECT_GT(coloured_pixels(back), 1000);  // two curves and their legend swatches
}

TEST(EvalPlot, LinearAxesAndSmallSizesRender) {
    PlotAxes axes;
    axes.x_max = 10;
    axes.title = "t";
    const cv::Mat img = render_line_plot({{"a", {0, 5, 10}, {0, 0.5, 1}}}, axes, 240, 180);
    EXPECT_EQ(img.size(), cv::Size(240, 180));
    EXPECT_GT(coloured_pixels(img), 50);
}

TEST(EvalPlot, RejectsBadSizesAndAxes) {
    PlotAxes axes;
    EXPECT_THROW(render_line_plot({}, axes, 100, 100), std::invalid_argument);
    axes.log_x = true;  // x_min = 0 on a log axis
    EXPECT_THROW(render_line_plot({}, axes, 400, 300), std::invalid_argument);
    EXPECT_THROW(write_png("/nonexistent/dir/x.png", cv::Mat(10, 10, CV_8UC3)), std::runtime_error);
}
