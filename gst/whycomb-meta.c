/* The WhycombMeta custom meta: registration, transform (copy, rescale) and the C readers.
 * Field names are written in one place, gst/result_format.cpp; this file only reads them. */
#include "whycomb-meta.h"

#include <gst/video/video.h>
#include <math.h>
#include <string.h>

/* ---- registration and transform --------------------------------------------------------- */

static GstStructure* writable_meta_structure(GstBuffer* dest) {
    GstCustomMeta* meta = gst_buffer_get_custom_meta(dest, WHYCOMB_META_NAME);
    GstStructure* s;

    if (meta == NULL) meta = gst_buffer_add_custom_meta(dest, WHYCOMB_META_NAME);
    if (meta == NULL) return NULL;
    s = gst_custom_meta_get_structure(meta);
    gst_structure_remove_all_fields(s);
    return s;
}

static gboolean copy_field(GQuark field, const GValue* value, gpointer user_data) {
    gst_structure_id_set_value((GstStructure*)user_data, field, value);
    return TRUE;
}

/* Pixel-centre convention: the image edge -0.5 maps onto itself, so x' = (x + 0.5) s - 0.5. */
static void scale_point(GstStructure* s, gdouble sx, gdouble sy) {
    gdouble x, y, angle;

    if (gst_structure_get_double(s, "x", &x) && gst_structure_get_double(s, "y", &y))
        gst_structure_set(s, "x", G_TYPE_DOUBLE, (x + 0.5) * sx - 0.5, "y", G_TYPE_DOUBLE,
                          (y + 0.5) * sy - 0.5, NULL);
    if (gst_structure_get_double(s, "angle", &angle))
        gst_structure_set(s, "angle", G_TYPE_DOUBLE, atan2(sy * sin(angle), sx * cos(angle)), NULL);
}

/* The ellipse c + R(t) diag(a, b) u under diag(sx, sy): its shape matrix S R diag(a^2, b^2) R^T S
 * is decomposed again (an anisotropic scale turns the axes). */
static void scale_ellipse(GstStructure* s, gdouble sx, gdouble sy) {
    gdouble a, b, t, c, n, m00, m01, m11, half_tr, disc, l1, l2;

    if (!gst_structure_get_double(s, "a", &a) || !gst_structure_get_double(s, "b", &b) ||
        !gst_structure_get_double(s, "axis-angle", &t))
        return;
    c = cos(t);
    n = sin(t);
    m00 = sx * sx * (a * a * c * c + b * b * n * n);
    m01 = sx * sy * (a * a - b * b) * c * n;
    m11 = sy * sy * (a * a * n * n + b * b * c * c);
    half_tr = 0.5 * (m00 + m11);
    disc = sqrt(0.25 * (m00 - m11) * (m00 - m11) + m01 * m01);
    l1 = half_tr + disc;
    l2 = half_tr - disc;
    gst_structure_set(s, "a", G_TYPE_DOUBLE, sqrt(l1), "b", G_TYPE_DOUBLE, sqrt(l2 > 0 ? l2 : 0),
                      "axis-angle", G_TYPE_DOUBLE, 0.5 * atan2(2 * m01, m00 - m11), NULL);
}

static void scale_result(GstStructure* s, const GstVideoInfo* in, const GstVideoInfo* out) {
    const gdouble sx = (gdouble)GST_VIDEO_INFO_WIDTH(out) / GST_VIDEO_INFO_WIDTH(in);
    const gdouble sy = (gdouble)GST_VIDEO_INFO_HEIGHT(out) / GST_VIDEO_INFO_HEIGHT(in);
    const GValue* markers = gst_structure_get_value(s, "markers");

    scale_point(s, sx, sy);
    gst_structure_set(s, "width", G_TYPE_INT, GST_VIDEO_INFO_WIDTH(out), "height", G_TYPE_INT,
                      GST_VIDEO_INFO_HEIGHT(out), NULL);

    if (markers != NULL && GST_VALUE_HOLDS_ARRAY(markers)) {
        GValue scaled = G_VALUE_INIT;
        guint i, n = gst_value_array_get_size(markers);

        gst_value_array_init(&scaled, n);
        for (i = 0; i < n; i++) {
            const GValue* v = gst_value_array_get_value(markers, i);
            GValue mv = G_VALUE_INIT;
            GstStructure* m;

            if (!GST_VALUE_HOLDS_STRUCTURE(v)) continue;
            m = gst_structure_copy(gst_value_get_structure(v));
            scale_point(m, sx, sy);
            scale_ellipse(m, sx, sy);
            g_value_init(&mv, GST_TYPE_STRUCTURE);
            g_value_take_boxed(&mv, m);
            gst_value_array_append_and_take_value(&scaled, &mv);
        }
        gst_structure_take_value(s, "markers", &scaled);
    }
}

static gboolean whycomb_meta_transform(GstBuffer* dest, GstCustomMeta* meta, GstBuffer* buffer, GQuark type,
                                       gpointer data, gpointer user_data) {
    const GstStructure* from = gst_custom_meta_get_structure(meta);
    GstStructure* to;

    (void)buffer;
    (void)user_data;

    if (GST_META_TRANSFORM_IS_COPY(type)) {
        /* A region copy keeps the whole result: the coordinates still refer to the full frame. */
        to = writable_meta_structure(dest);
        if (to == NULL) return FALSE;
        gst_structure_foreach(from, copy_field, to);
        return TRUE;
    }
    if (GST_VIDEO_META_TRANSFORM_IS_SCALE(type)) {
        const GstVideoMetaTransform* t = (const GstVideoMetaTransform*)data;

        if (GST_VIDEO_INFO_WIDTH(t->in_info) <= 0 || GST_VIDEO_INFO_HEIGHT(t->in_info) <= 0) return FALSE;
        to = writable_meta_structure(dest);
        if (to == NULL) return FALSE;
        gst_structure_foreach(from, copy_field, to);
        scale_result(to, t->in_info, t->out_info);
        return TRUE;
    }
    /* Crops, flips and other transforms would invalidate the coordinates: drop the meta. */
    return FALSE;
}

const GstMetaInfo* whycomb_meta_get_info(void) {
    static const GstMetaInfo* info = NULL;

    if (g_once_init_enter(&info)) {
        /* "video", "orientation" and "size": videoconvert and encoders keep the meta, videoscale
         * calls the scale transform, elements that crop drop it. */
        const gchar* tags[] = {GST_META_TAG_VIDEO_STR, GST_META_TAG_VIDEO_ORIENTATION_STR,
                               GST_META_TAG_VIDEO_SIZE_STR, NULL};
        const GstMetaInfo* registered = gst_meta_get_info(WHYCOMB_META_NAME);

        if (registered == NULL)
            registered =
                gst_meta_register_custom(WHYCOMB_META_NAME, tags, whycomb_meta_transform, NULL, NULL);
        g_once_init_leave(&info, registered);
    }
    return info;
}

/* ---- readers ----------------------------------------------------------------------------- */

const GstStructure* whycomb_buffer_get_structure(GstBuffer* buffer) {
    GstCustomMeta* meta;

    g_return_val_if_fail(GST_IS_BUFFER(buffer), NULL);
    meta = gst_buffer_get_custom_meta(buffer, WHYCOMB_META_NAME);
    return meta != NULL ? gst_custom_meta_get_structure(meta) : NULL;
}

const gchar* whycomb_state_to_string(WhycombState state) {
    switch (state) {
        case WHYCOMB_STATE_DETECTED:
            return "detected";
        case WHYCOMB_STATE_TRACKED:
            return "tracked";
        case WHYCOMB_STATE_LOST:
        default:
            return "lost";
    }
}

gboolean whycomb_state_from_string(const gchar* name, WhycombState* out) {
    if (g_strcmp0(name, "detected") == 0)
        *out = WHYCOMB_STATE_DETECTED;
    else if (g_strcmp0(name, "tracked") == 0)
        *out = WHYCOMB_STATE_TRACKED;
    else if (g_strcmp0(name, "lost") == 0)
        *out = WHYCOMB_STATE_LOST;
    else
        return FALSE;
    return TRUE;
}

static gdouble get_double_or_nan(const GstStructure* s, const gchar* field) {
    gdouble v;
    return gst_structure_get_double(s, field, &v) ? v : NAN;
}

static void read_marker(const GstStructure* s, WhycombMarker* m) {
    if (!gst_structure_get_int(s, "slot", &m->slot)) m->slot = 0;
    if (!gst_structure_get_int(s, "id", &m->id)) m->id = 0;
    if (!whycomb_state_from_string(gst_structure_get_string(s, "state"), &m->state))
        m->state = WHYCOMB_STATE_LOST;
    m->x = get_double_or_nan(s, "x");
    m->y = get_double_or_nan(s, "y");
    m->angle = get_double_or_nan(s, "angle");
    m->a = get_double_or_nan(s, "a");
    m->b = get_double_or_nan(s, "b");
    m->axis_angle = get_double_or_nan(s, "axis-angle");
    if (!gst_structure_get_double(s, "confidence", &m->confidence)) m->confidence = 0;
}

gboolean whycomb_structure_get_result(const GstStructure* structure, WhycombResult* out) {
    const GValue* markers;
    const gchar* method;

    g_return_val_if_fail(out != NULL, FALSE);
    memset(out, 0, sizeof(*out));
    if (structure == NULL || !gst_structure_get_uint64(structure, "frame", &out->frame)) return FALSE;
    markers = gst_structure_get_value(structure, "markers");
    if (markers == NULL || !GST_VALUE_HOLDS_ARRAY(markers)) return FALSE;

    method = gst_structure_get_string(structure, "method");
    g_strlcpy(out->method, method != NULL ? method : "", sizeof(out->method));
    gst_structure_get_int(structure, "width", &out->width);
    gst_structure_get_int(structure, "height", &out->height);

    for (guint i = 0; i < gst_value_array_get_size(markers) && out->n_markers < WHYCOMB_RESULT_MAX_MARKERS;
         i++) {
        const GValue* v = gst_value_array_get_value(markers, i);

        if (GST_VALUE_HOLDS_STRUCTURE(v))
            read_marker(gst_value_get_structure(v), &out->markers[out->n_markers++]);
    }
    return TRUE;
}

gboolean whycomb_buffer_get_result(GstBuffer* buffer, WhycombResult* out) {
    g_return_val_if_fail(out != NULL, FALSE);
    return whycomb_structure_get_result(whycomb_buffer_get_structure(buffer), out);
}
