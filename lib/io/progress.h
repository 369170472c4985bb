// A progress bar on stderr for long jobs: redrawn in place on a terminal, a line every 10 %
// otherwise (logs stay readable).
#pragma once

#include <chrono>
#include <cstdio>
#include <string>
#include <unistd.h>

namespace whycomb::io {

class Progress {
public:
    Progress(std::string what, long total, bool enabled = true)
        : what_(std::move(what)), total_(total), enabled_(enabled), tty_(isatty(fileno(stderr))),
          start_(std::chrono::steady_clock::now()) {}
    ~Progress() { finish(); }

    void update(long done) {
        if (!enabled_ || finished_) return;
        done_ = done;
        const auto now = std::chrono::steady_clock::now();
        if (tty_) {
            if (now - last_draw_ < std::chrono::milliseconds(100) && done != total_) return;
            last_draw_ = now;
            draw('\r');
        } else if (total_ > 0) {
            const int decile = static_cast<int>(10 * done / total_);
            if (decile > last_decile_) {
                last_decile_ = decile;
                draw('\n');
            }
        }
    }
    void finish() {
        if (!enabled_ || finished_) return;
        finished_ = true;
        if (tty_) {
            draw('\r');
            std::fputc('\n', stderr);
        }
    }

private:
    void draw(char lead) {
        const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
        const double rate = secs > 0 ? done_ / secs : 0;
        if (total_ > 0) {
            const int width = 30;
            const int fill = static_cast<int>(width * done_ / total_);
            std::string bar(static_cast<std::size_t>(fill), '#');
            bar.resize(width, '.');
            if (lead == '\r')
                std::fprintf(stderr, "\r%s [%s] %ld/%ld %.1f/s", what_.c_str(), bar.c_str(), done_, total_, rate);
            else
                std::fprintf(stderr, "%s: %ld/%ld (%.1f/s)\n", what_.c_str(), done_, total_, rate);
        } else {
            std::fprintf(stderr, "%c%s: %ld (%.1f/s)%s", lead == '\r' ? '\r' : ' ', what_.c_str(), done_, rate,
                         lead == '\n' ? "\n" : "");
        }
        std::fflush(stderr);
    }

    std::string what_;
    long total_;
    long done_ = 0;
    bool enabled_, tty_;
    bool finished_ = false;
    int last_decile_ = 0;
    std::chrono::steady_clock::time_point start_, last_draw_{};
};

}  // namespace whycomb::io
