#include "sidecar.h"

#include <glib.h>

#include <cerrno>
#include <cmath>

#include "track_csv.h"

namespace whycomb::gstreamer {

namespace {
std::string reason() {
    return errno != 0 ? g_strerror(errno) : "I/O error";
}
}  // namespace

bool Sidecar::open(const std::string& path, std::string& error) {
    close();
    errno = 0;
    out_.open(path, std::ios::out | std::ios::trunc);
    if (!out_.is_open()) {
        error = reason();
        return false;
    }
    path_ = path;
    out_ << track_csv_header() << '\n';
    return flush(error);
}

bool Sidecar::write(const FrameResult& r, const FrameInfo& info, std::string& error) {
    if (!out_.is_open()) return true;
    // The tracker numbers frames from its last reset (flush, seek); the file numbers the
    // element's buffers, like the metadata.
    const double pts = GST_CLOCK_TIME_IS_VALID(info.pts) ? static_cast<double>(info.pts) / GST_SECOND : NAN;
    errno = 0;
    write_track_rows(out_, r, info.frame, pts);
    return flush(error);
}

bool Sidecar::flush(std::string& error) {
    if (!out_.is_open()) return true;
    out_.flush();
    if (!out_.good()) {
        error = reason();
        return false;
    }
    return true;
}

void Sidecar::close() {
    if (out_.is_open()) out_.close();
    out_.clear();
}

}  // namespace whycomb::gstreamer
