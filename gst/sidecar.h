// The sidecar CSV (the element's `location` property): the columns and number formats of
// `whycomb track`, written by the library's writer (lib/io/track_csv.h), one flush per frame so
// an interrupted pipeline leaves a complete file.
#pragma once

#include <fstream>
#include <string>

#include "result_format.h"

namespace whycomb::gstreamer {

class Sidecar {
public:
    // Creates (truncates) the file and writes the header. On failure returns false and puts
    // the system's reason in `error`.
    bool open(const std::string& path, std::string& error);
    bool is_open() const { return out_.is_open(); }
    const std::string& path() const { return path_; }

    // Writes the frame's rows (frame = the element's count, pts in seconds, nan when the
    // buffer has none) and flushes them to the kernel. False on a write error.
    bool write(const FrameResult& r, const FrameInfo& info, std::string& error);
    bool flush(std::string& error);
    void close();

private:
    std::ofstream out_;
    std::string path_;
};

}  // namespace whycomb::gstreamer
