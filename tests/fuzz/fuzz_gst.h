// What the GStreamer fuzz targets share: GStreamer initialised once per process, with GLib
// criticals made fatal so that a broken contract (a NULL where an object belongs, a time asked
// of a segment in another format) is reported as a crash.
#pragma once

#include <gst/gst.h>

namespace whycomb::fuzz {

inline void init_gstreamer_once() {
    static const bool initialised = [] {
        gst_init(nullptr, nullptr);
        g_log_set_always_fatal(static_cast<GLogLevelFlags>(G_LOG_FATAL_MASK | G_LOG_LEVEL_CRITICAL));
        return true;
    }();
    (void)initialised;
}

}  // namespace whycomb::fuzz
