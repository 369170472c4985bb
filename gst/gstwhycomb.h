// The whycomb element: a GstVideoFilter that adapts GStreamer to whycomb::Tracker.
#pragma once

#include <gst/video/gstvideofilter.h>

G_BEGIN_DECLS

#define GST_TYPE_WHYCOMB (gst_whycomb_get_type())
G_DECLARE_FINAL_TYPE(GstWhycomb, gst_whycomb, GST, WHYCOMB, GstVideoFilter)

// The `method` property's values (whycomb::Method).
#define GST_TYPE_WHYCOMB_METHOD (gst_whycomb_method_get_type())
GType gst_whycomb_method_get_type(void);

// The `family` property's values (whycomb::MarkerFamily).
#define GST_TYPE_WHYCOMB_FAMILY (gst_whycomb_family_get_type())
GType gst_whycomb_family_get_type(void);

GST_ELEMENT_REGISTER_DECLARE(whycomb);

G_END_DECLS
