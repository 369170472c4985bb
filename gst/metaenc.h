// whycombmetaenc: records the whycomb element's result as a timed metadata stream (KLV or
// JSON lines, lib/include/whycomb/frame_record.h) for a muxer; see docs/recording.md.
#pragma once

#include <gst/gst.h>

G_BEGIN_DECLS

#define GST_TYPE_WHYCOMB_META_ENC (gst_whycomb_meta_enc_get_type())
G_DECLARE_FINAL_TYPE(GstWhycombMetaEnc, gst_whycomb_meta_enc, GST, WHYCOMB_META_ENC, GstElement)

GST_ELEMENT_REGISTER_DECLARE(whycombmetaenc);

G_END_DECLS
