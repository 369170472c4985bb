/* whycomb-meta.h: reading the whycomb element's per-frame result from C.
 *
 * The whycomb element attaches one GstCustomMeta named "WhycombMeta" to every buffer it passes.
 * Its GstStructure holds the frame's result (field list in docs/element.md):
 *
 *   WhycombMeta, frame=(guint64)12, method=(string)whycomb, width=(int)640, height=(int)480,
 *     state=(string)detected, id=(int)1, x=(double)97.3, y=(double)80.6, angle=(double)0.7,
 *     confidence=(double)0.98,
 *     markers=(GstValueArray)< marker, slot=(int)0, id=(int)1, state=(string)detected, x=..., y=...,
 *                               angle=..., a=..., b=..., axis-angle=..., confidence=... >
 *
 * x, y, angle, a, b and axis-angle are absent when a marker is lost. The same fields (plus
 * timestamp, stream-time, running-time and duration) are in the "whycomb" bus element messages
 * when the element's post-messages property is on.
 *
 * This header and libgstwhycombmeta.so (pkg-config: gstwhycombmeta) spare C applications the
 * structure parsing:
 *
 *   WhycombResult r;
 *   if (whycomb_buffer_get_result (buffer, &r) && r.n_markers > 0 &&
 *       r.markers[0].state != WHYCOMB_STATE_LOST)
 *     g_print ("queen at %.2f, %.2f\n", r.markers[0].x, r.markers[0].y);
 *
 * The library also owns the meta's registration and its transform (copy, and rescaling of the
 * coordinates when videoscale resizes the frame); the plugin links it too.
 */
#ifndef WHYCOMB_META_H
#define WHYCOMB_META_H

#include <gst/gst.h>

G_BEGIN_DECLS

/* Names of the things the element produces. */
#define WHYCOMB_META_NAME "WhycombMeta"   /* the GstCustomMeta on every buffer */
#define WHYCOMB_MESSAGE_NAME "whycomb"    /* structure name of the bus element messages */
#define WHYCOMB_ROI_TYPE "whycomb"        /* roi_type of the GstVideoRegionOfInterestMeta */
#define WHYCOMB_ROI_PARAMS_NAME "whycomb" /* its params structure (sub-pixel values) */
#define WHYCOMB_MARKER_STRUCTURE_NAME "marker"

/* Most markers the element follows at once (its max-markers property). */
#define WHYCOMB_RESULT_MAX_MARKERS 64

typedef enum {
    WHYCOMB_STATE_LOST = 0,     /* no trustworthy position in this frame */
    WHYCOMB_STATE_DETECTED = 1, /* the detector found and accepted the marker in this frame */
    WHYCOMB_STATE_TRACKED = 2,  /* the convolution tracker followed it from the last position */
} WhycombState;

typedef struct {
    gint slot; /* 0..max-markers-1, stable while the marker is followed */
    gint id;   /* code ID, 0 when not read (yet) */
    WhycombState state;
    gdouble x, y;       /* centre, px, pixel-centre convention (pixel (0,0) covers [-0.5,0.5)^2);
                         * NAN when lost */
    gdouble angle;      /* orientation, radians, image coordinates (y down); NAN when lost */
    gdouble a, b;       /* outer semi-axes, px; NAN when lost */
    gdouble axis_angle; /* major-axis direction, radians; NAN when lost */
    gdouble confidence; /* 0..1: detection quality, or the correlation when tracked; 0 when lost */
} WhycombMarker;

typedef struct {
    guint64 frame;      /* buffers the element has processed since it started, from 0 */
    gchar method[16];   /* "whycode", "convolution" or "whycomb" */
    gint width, height; /* frame size the coordinates refer to */
    guint n_markers;    /* markers followed (entries used in `markers`); 0 before the first detection */
    WhycombMarker markers[WHYCOMB_RESULT_MAX_MARKERS];
} WhycombResult;

/* Registers the "WhycombMeta" custom meta (idempotent, thread-safe) and returns its info. The
 * element calls it in class_init; applications need not. */
const GstMetaInfo* whycomb_meta_get_info(void);

/* The result structure of the buffer's WhycombMeta, or NULL when it has none. Owned by the
 * meta: valid while the buffer is, read-only unless the buffer is writable. */
const GstStructure* whycomb_buffer_get_structure(GstBuffer* buffer);

/* Fills `out` from a result structure: a WhycombMeta's, or a "whycomb" bus message's. Returns
 * FALSE (and leaves `out` zeroed) when the structure is not a whycomb result. */
gboolean whycomb_structure_get_result(const GstStructure* structure, WhycombResult* out);

/* whycomb_structure_get_result() on the buffer's WhycombMeta; FALSE when it has none. */
gboolean whycomb_buffer_get_result(GstBuffer* buffer, WhycombResult* out);

/* "detected", "tracked", "lost" and back. */
const gchar* whycomb_state_to_string(WhycombState state);
gboolean whycomb_state_from_string(const gchar* name, WhycombState* out);

G_END_DECLS

#endif /* WHYCOMB_META_H */
