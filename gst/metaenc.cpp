// whycombmetaenc: video buffers carrying WhycombMeta in, one record per frame out, timed like
// the frame, for a muxer: `meta/x-klv` (MPEG-TS) or a JSON line as `text/x-raw` (a text track
// in MP4 or Matroska). Downstream's caps pick the form. It reads no pixels.
#include "metaenc.h"

#include <gst/video/video.h>

#include <string>
#include <vector>

#include "whycomb-meta.h"
#include "whycomb/frame_record.h"

GST_DEBUG_CATEGORY_STATIC(whycombmetaenc_debug);
#define GST_CAT_DEFAULT whycombmetaenc_debug

namespace {

enum class Form { None, Klv, Json };

struct EncoderState {
    Form form = Form::None;
    bool warned_no_meta = false;
    whycomb::FrameRecord record;  // reused: no allocation per frame once the markers fit
    std::vector<std::uint8_t> klv;
    std::string json;
};

// The WhycombMeta reader's result as the library's record.
void to_record(const WhycombResult& r, GstClockTime pts, whycomb::FrameRecord& out) {
    out.frame = r.frame;
    out.pts_ns = GST_CLOCK_TIME_IS_VALID(pts) ? pts : whycomb::FrameRecord::kNoPts;
    out.width = r.width;
    out.height = r.height;
    if (!whycomb::parse_method(r.method, out.result.method)) out.result.method = whycomb::Method::WhyComb;
    out.result.markers.resize(r.n_markers);
    for (guint i = 0; i < r.n_markers; ++i) {
        const WhycombMarker& m = r.markers[i];
        whycomb::MarkerResult& o = out.result.markers[i];
        o.slot = m.slot;
        o.id = m.id;
        o.state = m.state == WHYCOMB_STATE_DETECTED  ? whycomb::TrackState::Detected
                  : m.state == WHYCOMB_STATE_TRACKED ? whycomb::TrackState::Tracked
                                                     : whycomb::TrackState::Lost;
        o.x = m.x;
        o.y = m.y;
        o.angle = m.angle;
        o.a = m.a;
        o.b = m.b;
        o.axis_angle = m.axis_angle;
        o.confidence = m.confidence;
    }
}

}  // namespace

struct _GstWhycombMetaEnc {
    GstElement parent;
    GstPad* sinkpad;
    GstPad* srcpad;
    EncoderState* state;
};

G_DEFINE_TYPE(GstWhycombMetaEnc, gst_whycomb_meta_enc, GST_TYPE_ELEMENT)
GST_ELEMENT_REGISTER_DEFINE(whycombmetaenc, "whycombmetaenc", GST_RANK_NONE, GST_TYPE_WHYCOMB_META_ENC)

static GstStaticPadTemplate sink_template =
    GST_STATIC_PAD_TEMPLATE("sink", GST_PAD_SINK, GST_PAD_ALWAYS, GST_STATIC_CAPS("video/x-raw(ANY)"));

static GstStaticPadTemplate src_template = GST_STATIC_PAD_TEMPLATE(
    "src", GST_PAD_SRC, GST_PAD_ALWAYS,
    GST_STATIC_CAPS("meta/x-klv, parsed=(boolean)true; text/x-raw, format=(string)utf8"));

// Picks the record form from what downstream accepts; KLV when it takes either.
static gboolean negotiate(GstWhycombMetaEnc* self) {
    GstCaps* templ = gst_pad_get_pad_template_caps(self->srcpad);
    GstCaps* peer = gst_pad_peer_query_caps(self->srcpad, templ);
    gst_caps_unref(templ);
    if (gst_caps_is_empty(peer)) {
        GST_ELEMENT_ERROR(self, CORE, NEGOTIATION,
                          ("whycombmetaenc: downstream accepts neither meta/x-klv (mpegtsmux) nor "
                           "text/x-raw,format=utf8 (a subtitle pad of mp4mux or matroskamux)"),
                          (nullptr));
        gst_caps_unref(peer);
        return FALSE;
    }
    GstCaps* caps = gst_caps_fixate(gst_caps_truncate(peer));
    self->state->form =
        gst_structure_has_name(gst_caps_get_structure(caps, 0), "meta/x-klv") ? Form::Klv : Form::Json;
    GST_INFO_OBJECT(self, "recording as %" GST_PTR_FORMAT, static_cast<gpointer>(caps));
    const gboolean ok = gst_pad_set_caps(self->srcpad, caps);
    gst_caps_unref(caps);
    return ok;
}

static gboolean sink_event(GstPad* pad, GstObject* parent, GstEvent* event) {
    auto* self = GST_WHYCOMB_META_ENC(parent);
    if (GST_EVENT_TYPE(event) == GST_EVENT_CAPS) {
        // The video caps stay here; the record stream has its own.
        gst_event_unref(event);
        return negotiate(self);
    }
    return gst_pad_event_default(pad, parent, event);
}

static gboolean sink_query(GstPad* pad, GstObject* parent, GstQuery* query) {
    if (GST_QUERY_TYPE(query) == GST_QUERY_ALLOCATION) {
        // Pixels are never read: any layout will do, so a tee upstream keeps GstVideoMeta
        // (and with it zero-copy strides) for its other branches.
        gst_query_add_allocation_meta(query, GST_VIDEO_META_API_TYPE, nullptr);
        return TRUE;
    }
    return gst_pad_query_default(pad, parent, query);
}

static GstFlowReturn sink_chain(GstPad*, GstObject* parent, GstBuffer* buffer) {
    auto* self = GST_WHYCOMB_META_ENC(parent);
    EncoderState& st = *self->state;
    const GstClockTime pts = GST_BUFFER_PTS(buffer), duration = GST_BUFFER_DURATION(buffer);

    WhycombResult result;
    if (!whycomb_buffer_get_result(buffer, &result)) {
        if (!st.warned_no_meta)
            GST_ELEMENT_WARNING(self, STREAM, FORMAT,
                                ("whycombmetaenc: a frame without WhycombMeta; put it after a whycomb element"),
                                ("frame at %" GST_TIME_FORMAT " has no result to record", GST_TIME_ARGS(pts)));
        st.warned_no_meta = true;
        gst_buffer_unref(buffer);
        // Tell the muxer that no record covers this time, so it does not wait for one.
        if (GST_CLOCK_TIME_IS_VALID(pts)) gst_pad_push_event(self->srcpad, gst_event_new_gap(pts, duration));
        return GST_FLOW_OK;
    }
    if (st.form == Form::None && !negotiate(self)) {
        gst_buffer_unref(buffer);
        return GST_FLOW_NOT_NEGOTIATED;
    }

    to_record(result, pts, st.record);
    GstBuffer* out;
    if (st.form == Form::Klv) {
        whycomb::encode_klv(st.record, st.klv);
        out = gst_buffer_new_memdup(st.klv.data(), st.klv.size());
    } else {
        whycomb::encode_json(st.record, st.json);
        out = gst_buffer_new_memdup(st.json.data(), st.json.size());
    }
    GST_BUFFER_PTS(out) = pts;
    GST_BUFFER_DTS(out) = pts;
    GST_BUFFER_DURATION(out) = duration;
    if (GST_BUFFER_IS_DISCONT(buffer)) GST_BUFFER_FLAG_SET(out, GST_BUFFER_FLAG_DISCONT);
    gst_buffer_unref(buffer);
    return gst_pad_push(self->srcpad, out);
}

static GstStateChangeReturn change_state(GstElement* element, GstStateChange transition) {
    auto* self = GST_WHYCOMB_META_ENC(element);
    if (transition == GST_STATE_CHANGE_READY_TO_PAUSED) {
        self->state->form = Form::None;
        self->state->warned_no_meta = false;
    }
    return GST_ELEMENT_CLASS(gst_whycomb_meta_enc_parent_class)->change_state(element, transition);
}

static void gst_whycomb_meta_enc_finalize(GObject* object) {
    delete GST_WHYCOMB_META_ENC(object)->state;
    G_OBJECT_CLASS(gst_whycomb_meta_enc_parent_class)->finalize(object);
}

static void gst_whycomb_meta_enc_init(GstWhycombMetaEnc* self) {
    self->state = new EncoderState;
    self->sinkpad = gst_pad_new_from_static_template(&sink_template, "sink");
    gst_pad_set_chain_function(self->sinkpad, GST_DEBUG_FUNCPTR(sink_chain));
    gst_pad_set_event_function(self->sinkpad, GST_DEBUG_FUNCPTR(sink_event));
    gst_pad_set_query_function(self->sinkpad, GST_DEBUG_FUNCPTR(sink_query));
    gst_element_add_pad(GST_ELEMENT(self), self->sinkpad);
    self->srcpad = gst_pad_new_from_static_template(&src_template, "src");
    gst_pad_use_fixed_caps(self->srcpad);
    gst_element_add_pad(GST_ELEMENT(self), self->srcpad);
}

static void gst_whycomb_meta_enc_class_init(GstWhycombMetaEncClass* klass) {
    GST_DEBUG_CATEGORY_INIT(whycombmetaenc_debug, "whycombmetaenc", 0, "whycomb result recorder");
    whycomb_meta_get_info();
    G_OBJECT_CLASS(klass)->finalize = gst_whycomb_meta_enc_finalize;
    auto* element_class = GST_ELEMENT_CLASS(klass);
    element_class->change_state = GST_DEBUG_FUNCPTR(change_state);
    gst_element_class_add_static_pad_template(element_class, &sink_template);
    gst_element_class_add_static_pad_template(element_class, &src_template);
    gst_element_class_set_static_metadata(
        element_class, "WhyComb result recorder", "Encoder/Metadata",
        "Turns the WhycombMeta of each video frame into a timed metadata stream for a muxer: "
        "KLV (meta/x-klv, for mpegtsmux) or one JSON line per frame (text/x-raw, for a subtitle "
        "pad of mp4mux or matroskamux); downstream's caps choose",
        "WhyComb");
}
