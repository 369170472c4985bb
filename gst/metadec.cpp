// whycombmetadec: the recorded result stream back into CSV rows. In: `meta/x-klv` from tsdemux,
// or the JSON lines of a text track from qtdemux (`utf8`) or matroskademux (`pango-markup`,
// which escapes the quotes). Out: the header and rows of the whycomb element's sidecar file
// (lib/io/track_csv.h), the same bytes for the same frames, timed like the records.
#include "metadec.h"

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <string>
#include <string_view>

#include "track_csv.h"
#include "whycomb/frame_record.h"

GST_DEBUG_CATEGORY_STATIC(whycombmetadec_debug);
#define GST_CAT_DEFAULT whycombmetadec_debug

namespace {

enum class Form { Klv, Json, MarkupJson };

struct DecoderState {
    Form form = Form::Klv;
    bool header_sent = false;
    guint64 unreadable = 0;  // records that could not be read (the first is posted as a warning)
    bool skipping_foreign = false;  // KLV packets with another key (other metadata in the stream) seen
    whycomb::FrameRecord record;
    std::ostringstream rows;
    std::string text;
};

// Undoes the escaping of a Pango-markup text track: &quot; &amp; &lt; &gt; &apos; &#N; &#xN;.
void unescape_markup(std::string_view in, std::string& out) {
    out.clear();
    for (std::size_t i = 0; i < in.size(); ++i) {
        if (in[i] != '&') {
            out += in[i];
            continue;
        }
        const std::size_t end = in.find(';', i);
        if (end == std::string_view::npos || end - i > 10) {
            out += in[i];
            continue;
        }
        const std::string_view name = in.substr(i + 1, end - i - 1);
        char c = 0;
        if (name == "quot") c = '"';
        else if (name == "amp") c = '&';
        else if (name == "lt") c = '<';
        else if (name == "gt") c = '>';
        else if (name == "apos") c = '\'';
        else if (name.size() > 1 && name[0] == '#') {
            const bool hex = name[1] == 'x' || name[1] == 'X';
            const std::string digits(name.substr(hex ? 2 : 1));
            char* stop = nullptr;
            const long code = std::strtol(digits.c_str(), &stop, hex ? 16 : 10);
            if (!digits.empty() && *stop == '\0' && code > 0 && code < 128) c = static_cast<char>(code);
        }
        if (c == 0) {
            out += in[i];  // not an entity we know: keep the text as it is
            continue;
        }
        out += c;
        i = end;
    }
}

}  // namespace

struct _GstWhycombMetaDec {
    GstElement parent;
    GstPad* sinkpad;
    GstPad* srcpad;
    DecoderState* state;
};

G_DEFINE_TYPE(GstWhycombMetaDec, gst_whycomb_meta_dec, GST_TYPE_ELEMENT)
GST_ELEMENT_REGISTER_DEFINE(whycombmetadec, "whycombmetadec", GST_RANK_NONE, GST_TYPE_WHYCOMB_META_DEC)

static GstStaticPadTemplate sink_template = GST_STATIC_PAD_TEMPLATE(
    "sink", GST_PAD_SINK, GST_PAD_ALWAYS,
    GST_STATIC_CAPS("meta/x-klv; text/x-raw, format=(string){ utf8, pango-markup }"));

static GstStaticPadTemplate src_template =
    GST_STATIC_PAD_TEMPLATE("src", GST_PAD_SRC, GST_PAD_ALWAYS, GST_STATIC_CAPS("text/csv"));

static void note_unreadable(GstWhycombMetaDec* self, GstClockTime pts, const std::string& why) {
    if (self->state->unreadable++ == 0)
        GST_ELEMENT_WARNING(self, STREAM, DECODE, ("whycombmetadec: a record could not be read: %s", why.c_str()),
                            ("record at %" GST_TIME_FORMAT "; later ones are counted and reported at the end",
                             GST_TIME_ARGS(pts)));
    GST_DEBUG_OBJECT(self, "unreadable record at %" GST_TIME_FORMAT ": %s", GST_TIME_ARGS(pts), why.c_str());
}

static void add_rows(DecoderState& st) {
    const whycomb::FrameRecord& r = st.record;
    const double pts = r.pts_ns == whycomb::FrameRecord::kNoPts ? NAN : static_cast<double>(r.pts_ns) / GST_SECOND;
    whycomb::write_track_rows(st.rows, r.result, r.frame, pts);
}

// Decodes every record in the buffer into st.rows.
static void decode_buffer(GstWhycombMetaDec* self, const guint8* data, gsize size, GstClockTime pts) {
    DecoderState& st = *self->state;
    std::string error;
    if (st.form == Form::Klv) {
        // One packet per buffer from tsdemux, but packets may also come back to back.
        for (gsize at = 0; at < size;) {
            const gsize packet = whycomb::klv_packet_size(data + at, size - at);
            if (packet == 0) {
                note_unreadable(self, pts, "a KLV packet is cut short");
                return;
            }
            if (std::memcmp(data + at, whycomb::kRecordKlvKey.data(), whycomb::kRecordKlvKey.size()) != 0) {
                if (!st.skipping_foreign) GST_INFO_OBJECT(self, "skipping KLV packets with another key");
                st.skipping_foreign = true;
            } else if (whycomb::decode_klv(data + at, packet, st.record, error)) {
                add_rows(st);
            } else {
                note_unreadable(self, pts, error);
            }
            at += packet;
        }
        return;
    }
    std::string_view text(reinterpret_cast<const char*>(data), size);
    if (st.form == Form::MarkupJson) {
        unescape_markup(text, st.text);
        text = st.text;
    }
    while (!text.empty()) {
        const std::size_t nl = text.find('\n');
        const std::string_view line = text.substr(0, nl);
        text = nl == std::string_view::npos ? std::string_view() : text.substr(nl + 1);
        if (line.find_first_not_of(" \t\r") == std::string_view::npos) continue;
        if (whycomb::decode_json(line, st.record, error))
            add_rows(st);
        else
            note_unreadable(self, pts, error);
    }
}

static GstFlowReturn push_rows(GstWhycombMetaDec* self, GstClockTime pts, GstClockTime duration) {
    DecoderState& st = *self->state;
    std::string text;
    if (!st.header_sent) {
        text = std::string(whycomb::track_csv_header()) + "\n";
        st.header_sent = true;
    }
    text += st.rows.str();
    st.rows.str(std::string());
    if (text.empty()) return GST_FLOW_OK;
    GstBuffer* out = gst_buffer_new_memdup(text.data(), text.size());
    GST_BUFFER_PTS(out) = pts;
    GST_BUFFER_DURATION(out) = duration;
    return gst_pad_push(self->srcpad, out);
}

static GstFlowReturn sink_chain(GstPad*, GstObject* parent, GstBuffer* buffer) {
    auto* self = GST_WHYCOMB_META_DEC(parent);
    GstMapInfo map;
    if (!gst_buffer_map(buffer, &map, GST_MAP_READ)) {
        note_unreadable(self, GST_BUFFER_PTS(buffer), "the buffer could not be mapped");
        gst_buffer_unref(buffer);
        return GST_FLOW_OK;
    }
    decode_buffer(self, map.data, map.size, GST_BUFFER_PTS(buffer));
    gst_buffer_unmap(buffer, &map);
    const GstClockTime pts = GST_BUFFER_PTS(buffer), duration = GST_BUFFER_DURATION(buffer);
    gst_buffer_unref(buffer);
    return push_rows(self, pts, duration);
}

static gboolean sink_event(GstPad* pad, GstObject* parent, GstEvent* event) {
    auto* self = GST_WHYCOMB_META_DEC(parent);
    DecoderState& st = *self->state;
    switch (GST_EVENT_TYPE(event)) {
        case GST_EVENT_CAPS: {
            GstCaps* caps;
            gst_event_parse_caps(event, &caps);
            const GstStructure* s = gst_caps_get_structure(caps, 0);
            const gchar* format = gst_structure_get_string(s, "format");
            st.form = gst_structure_has_name(s, "meta/x-klv")          ? Form::Klv
                      : g_strcmp0(format, "pango-markup") == 0 ? Form::MarkupJson
                                                               : Form::Json;
            gst_event_unref(event);
            GstCaps* csv = gst_caps_new_empty_simple("text/csv");
            const gboolean ok = gst_pad_set_caps(self->srcpad, csv);
            gst_caps_unref(csv);
            return ok;
        }
        case GST_EVENT_EOS:
            // A stream without a single record still gives a CSV with its header.
            if (!st.header_sent && gst_pad_has_current_caps(self->srcpad))
                push_rows(self, GST_CLOCK_TIME_NONE, GST_CLOCK_TIME_NONE);
            if (st.unreadable > 1)
                GST_ELEMENT_WARNING(self, STREAM, DECODE,
                                    ("whycombmetadec: %" G_GUINT64_FORMAT " records could not be read", st.unreadable),
                                    (nullptr));
            break;
        default: break;
    }
    return gst_pad_event_default(pad, parent, event);
}

static GstStateChangeReturn change_state(GstElement* element, GstStateChange transition) {
    auto* self = GST_WHYCOMB_META_DEC(element);
    if (transition == GST_STATE_CHANGE_READY_TO_PAUSED) {
        DecoderState& st = *self->state;
        st.header_sent = false;
        st.unreadable = 0;
        st.skipping_foreign = false;
        st.rows.str(std::string());
    }
    return GST_ELEMENT_CLASS(gst_whycomb_meta_dec_parent_class)->change_state(element, transition);
}

static void gst_whycomb_meta_dec_finalize(GObject* object) {
    delete GST_WHYCOMB_META_DEC(object)->state;
    G_OBJECT_CLASS(gst_whycomb_meta_dec_parent_class)->finalize(object);
}

static void gst_whycomb_meta_dec_init(GstWhycombMetaDec* self) {
    self->state = new DecoderState;
    self->sinkpad = gst_pad_new_from_static_template(&sink_template, "sink");
    gst_pad_set_chain_function(self->sinkpad, GST_DEBUG_FUNCPTR(sink_chain));
    gst_pad_set_event_function(self->sinkpad, GST_DEBUG_FUNCPTR(sink_event));
    gst_element_add_pad(GST_ELEMENT(self), self->sinkpad);
    self->srcpad = gst_pad_new_from_static_template(&src_template, "src");
    gst_pad_use_fixed_caps(self->srcpad);
    gst_element_add_pad(GST_ELEMENT(self), self->srcpad);
}

static void gst_whycomb_meta_dec_class_init(GstWhycombMetaDecClass* klass) {
    GST_DEBUG_CATEGORY_INIT(whycombmetadec_debug, "whycombmetadec", 0, "whycomb result reader");
    G_OBJECT_CLASS(klass)->finalize = gst_whycomb_meta_dec_finalize;
    auto* element_class = GST_ELEMENT_CLASS(klass);
    element_class->change_state = GST_DEBUG_FUNCPTR(change_state);
    gst_element_class_add_static_pad_template(element_class, &sink_template);
    gst_element_class_add_static_pad_template(element_class, &src_template);
    gst_element_class_set_static_metadata(
        element_class, "WhyComb result reader", "Decoder/Metadata",
        "Reads the result stream whycombmetaenc recorded (KLV from tsdemux, JSON lines from a text "
        "track of qtdemux or matroskademux) back into the CSV rows of the whycomb element's sidecar file",
        "WhyComb");
}
