/* A plain C application reading the element's results with whycomb-meta.h (linked against
 * libgstwhycombmeta): a pad probe after whycomb gets a WhycombResult per buffer.
 *   c_reader [PIPELINE_SOURCE]   exits 0 when every buffer carried a result, numbered 0, 1, ... */
#include <gst/gst.h>
#include <stdio.h>
#include <whycomb-meta.h>

typedef struct {
    guint buffers;
    guint with_result;
    gboolean in_order;
} Tally;

static GstPadProbeReturn on_buffer(GstPad* pad, GstPadProbeInfo* info, gpointer data) {
    Tally* t = data;
    WhycombResult r;
    (void)pad;
    if (whycomb_buffer_get_result(GST_PAD_PROBE_INFO_BUFFER(info), &r)) {
        t->in_order = t->in_order && r.frame == t->buffers;
        t->with_result++;
        if (r.n_markers > 0 && r.markers[0].state != WHYCOMB_STATE_LOST)
            g_print("frame %" G_GUINT64_FORMAT ": marker %d %s at %.2f, %.2f\n", r.frame, r.markers[0].id,
                    whycomb_state_to_string(r.markers[0].state), r.markers[0].x, r.markers[0].y);
    }
    t->buffers++;
    return GST_PAD_PROBE_OK;
}

int main(int argc, char** argv) {
    const char* source =
        argc > 1 ? argv[1] : "videotestsrc num-buffers=20 ! video/x-raw,format=GRAY8,width=160,height=120";
    gchar* description;
    GstElement *pipeline, *sink;
    GstPad* pad;
    GstMessage* msg;
    GError* error = NULL;
    Tally t = {0, 0, TRUE};
    gboolean ok;

    gst_init(&argc, &argv);
    description = g_strdup_printf("%s ! whycomb ! fakesink name=sink", source);
    pipeline = gst_parse_launch(description, &error);
    g_free(description);
    if (pipeline == NULL) {
        fprintf(stderr, "c_reader: %s\n", error->message);
        return 1;
    }
    sink = gst_bin_get_by_name(GST_BIN(pipeline), "sink");
    pad = gst_element_get_static_pad(sink, "sink");
    gst_pad_add_probe(pad, GST_PAD_PROBE_TYPE_BUFFER, on_buffer, &t, NULL);
    gst_object_unref(pad);
    gst_object_unref(sink);

    gst_element_set_state(pipeline, GST_STATE_PLAYING);
    msg = gst_bus_timed_pop_filtered(GST_ELEMENT_BUS(pipeline), 30 * GST_SECOND,
                                     GST_MESSAGE_EOS | GST_MESSAGE_ERROR);
    ok = msg != NULL && GST_MESSAGE_TYPE(msg) == GST_MESSAGE_EOS;
    if (msg != NULL) gst_message_unref(msg);
    gst_element_set_state(pipeline, GST_STATE_NULL);
    gst_object_unref(pipeline);

    printf("%u buffers, %u with a WhycombResult, frame numbers %s\n", t.buffers, t.with_result,
           t.in_order ? "in order" : "out of order");
    ok = ok && t.buffers > 0 && t.with_result == t.buffers && t.in_order;
    printf("%s\n", ok ? "1 passed, 0 failed" : "0 passed, 1 failed");
    return ok ? 0 : 1;
}
