// The paper's position buffer (Fig. 7): a followed marker's last reported positions, and the
// velocity they say it had.
#pragma once

#include <algorithm>
#include <cmath>

namespace whycomb {

class PositionBuffer {
public:
    static constexpr int kSize = 8;

    void clear() { count_ = 0; }
    void push(double x, double y) {
        head_ = (head_ + 1) % kSize;
        x_[head_] = x;
        y_[head_] = y;
        count_ = std::min(count_ + 1, kSize);
    }
    int size() const { return count_; }

    // Velocity in px per frame: the slope of a least-squares line through the buffer (0 with
    // fewer than two positions). A partly hidden marker's position jitters by a pixel or so;
    // the frame-to-frame velocity takes that for motion, and so does the mean velocity (first
    // to last position) when the jitter falls on the newest one, which the fit weighs as one
    // of eight (docs/evaluation.md, occluded seed 17).
    void velocity(double& vx, double& vy) const {
        const Fit f = fit();
        vx = f.vx;
        vy = f.vy;
    }

    // The standard error of that velocity's magnitude, px per frame, from the scatter of the
    // positions about the line (0 with fewer than three). A walk tracked by detections lies on
    // its line (a few hundredths of a pixel a frame); a kernel following a marker that a worker
    // covers jitters by pixels, and a slope within two of these errors says nothing of a walk.
    double velocity_error() const { return fit().error; }

    // The mean position (0, 0 when empty). Where a marker rests, the best estimate of its place:
    // the kernel's last match on a marker all but hidden strays by a pixel or two.
    void mean(double& x, double& y) const {
        x = y = 0;
        for (int k = 0; k < count_; ++k) {
            x += at_x(k);
            y += at_y(k);
        }
        if (count_ > 0) {
            x /= count_;
            y /= count_;
        }
    }

private:
    struct Fit {
        double vx = 0, vy = 0, error = 0;
    };
    Fit fit() const {
        Fit f;
        if (count_ < 2) return f;
        const double mid = 0.5 * (count_ - 1);
        double sx = 0, sy = 0, st = 0, mx = 0, my = 0;
        for (int k = 0; k < count_; ++k) {
            sx += (k - mid) * at_x(k);
            sy += (k - mid) * at_y(k);
            st += (k - mid) * (k - mid);
            mx += at_x(k);
            my += at_y(k);
        }
        f.vx = sx / st;
        f.vy = sy / st;
        if (count_ < 3) return f;
        mx /= count_;
        my /= count_;
        double rss = 0;
        for (int k = 0; k < count_; ++k) {
            const double rx = at_x(k) - mx - f.vx * (k - mid), ry = at_y(k) - my - f.vy * (k - mid);
            rss += rx * rx + ry * ry;
        }
        f.error = std::sqrt(rss / (count_ - 2) / st);
        return f;
    }
    int index(int k) const { return (head_ - (count_ - 1) + k + kSize) % kSize; }  // k = 0: oldest
    double at_x(int k) const { return x_[index(k)]; }
    double at_y(int k) const { return y_[index(k)]; }

    double x_[kSize] = {}, y_[kSize] = {};
    int head_ = 0, count_ = 0;
};

}  // namespace whycomb
