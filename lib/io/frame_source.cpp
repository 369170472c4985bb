#include "frame_source.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

namespace fs = std::filesystem;

namespace whycomb::io {

cv::Mat read_gray(const std::string& path) {
    if (!fs::exists(path)) throw std::runtime_error(path + ": no such file");
    cv::Mat m = cv::imread(path, cv::IMREAD_UNCHANGED | cv::IMREAD_ANYDEPTH);
    if (m.empty()) throw std::runtime_error(path + ": cannot read as an image (PNG, JPEG or TIFF expected)");
    if (m.depth() != CV_8U && m.depth() != CV_16U) {
        cv::Mat c;
        m.convertTo(c, CV_8U);
        m = c;
    }
    if (m.channels() == 3) {
        cv::Mat g;
        cv::cvtColor(m, g, cv::COLOR_BGR2GRAY);
        return g;
    }
    if (m.channels() == 4) {
        cv::Mat g;
        cv::cvtColor(m, g, cv::COLOR_BGRA2GRAY);
        return g;
    }
    if (m.channels() == 2) {  // grey + alpha
        std::vector<cv::Mat> planes;
        cv::split(m, planes);
        return planes[0];
    }
    return m;
}

std::vector<std::string> list_images(const std::string& dir) {
    static const char* exts[] = {".png", ".jpg", ".jpeg", ".tif", ".tiff", ".pgm", ".bmp"};
    std::vector<std::string> files;
    for (const auto& e : fs::directory_iterator(dir)) {
        if (!e.is_regular_file()) continue;
        std::string ext = e.path().extension().string();
        std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
        if (std::find(std::begin(exts), std::end(exts), ext) != std::end(exts)) files.push_back(e.path().string());
    }
    std::sort(files.begin(), files.end());
    return files;
}

namespace {

class FileListSource : public FrameSource {
public:
    explicit FileListSource(std::vector<std::string> files, double fps = 0) : files_(std::move(files)), fps_(fps) {}
    bool next(cv::Mat& gray, double& pts) override {
        if (i_ >= files_.size()) return false;
        last_ = files_[i_];
        gray = read_gray(last_);
        pts = fps_ > 0 ? i_ / fps_ : static_cast<double>(i_);
        ++i_;
        return true;
    }
    long count() const override { return static_cast<long>(files_.size()); }
    std::string name_of_last() const override { return last_; }

private:
    std::vector<std::string> files_;
    double fps_;
    std::size_t i_ = 0;
    std::string last_;
};

class VideoSource : public FrameSource {
public:
    explicit VideoSource(const std::string& path) : path_(path), cap_(path) {
        if (!cap_.isOpened()) throw std::runtime_error(path + ": cannot open as a video");
        const double n = cap_.get(cv::CAP_PROP_FRAME_COUNT);
        count_ = n > 0 ? static_cast<long>(n) : -1;
    }
    bool next(cv::Mat& gray, double& pts) override {
        cv::Mat frame;
        if (!cap_.read(frame) || frame.empty()) return false;
        pts = cap_.get(cv::CAP_PROP_POS_MSEC) / 1000.0;
        if (frame.channels() == 3) cv::cvtColor(frame, gray, cv::COLOR_BGR2GRAY);
        else gray = frame;
        ++n_;
        return true;
    }
    long count() const override { return count_; }
    std::string name_of_last() const override { return path_ + "#" + std::to_string(n_ - 1); }

private:
    std::string path_;
    cv::VideoCapture cap_;
    long count_ = -1;
    long n_ = 0;
};

}  // namespace

std::unique_ptr<FrameSource> FrameSource::open(const std::string& input) {
    if (input.find('%') != std::string::npos) {
        std::vector<std::string> files;
        char buf[4096];
        for (int i = 0;; ++i) {
            std::snprintf(buf, sizeof buf, input.c_str(), i);
            if (!fs::exists(buf)) {
                if (i == 0) continue;  // patterns may start at 0 or 1
                break;
            }
            files.emplace_back(buf);
        }
        if (files.empty()) throw std::runtime_error(input + ": no file matches the pattern");
        return std::make_unique<FileListSource>(std::move(files));
    }
    if (fs::is_directory(input)) {
        auto files = list_images(input);
        if (files.empty()) throw std::runtime_error(input + ": directory holds no images");
        return std::make_unique<FileListSource>(std::move(files));
    }
    if (!fs::exists(input)) throw std::runtime_error(input + ": no such file or directory");
    return std::make_unique<VideoSource>(input);
}

}  // namespace whycomb::io
