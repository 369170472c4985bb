// whycombmetadec: reads a recorded result stream (KLV or JSON lines, as whycombmetaenc writes
// them) back into the CSV rows of the element's sidecar file; see docs/recording.md.
#pragma once

#include <gst/gst.h>

G_BEGIN_DECLS

#define GST_TYPE_WHYCOMB_META_DEC (gst_whycomb_meta_dec_get_type())
G_DECLARE_FINAL_TYPE(GstWhycombMetaDec, gst_whycomb_meta_dec, GST, WHYCOMB_META_DEC, GstElement)

GST_ELEMENT_REGISTER_DECLARE(whycombmetadec);

G_END_DECLS
