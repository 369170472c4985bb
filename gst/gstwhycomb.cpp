/**
 * SECTION:element-whycomb
 * @title: whycomb
 *
 * Detects and tracks WhyCode/WhyCon markers (the tags glued on honeybee queens) in raw video and
 * attaches the result to every buffer: a #GstCustomMeta named "WhycombMeta" (read it from C with
 * whycomb-meta.h, from Python with `buf.get_custom_meta("WhycombMeta")`), and a
 * #GstVideoRegionOfInterestMeta of type "whycomb" per marker in view. Optionally it draws the
 * result into the video (`overlay`), posts a "whycomb" element message per frame
 * (`post-messages`) and writes a CSV sidecar (`location`).
 *
 * GRAY8, GRAY16_LE and the luma plane of NV12/I420 are read in place; RGB formats are converted
 * to luma. Without the overlay the element is passthrough and never copies or writes pixels.
 * All the tracking is done by the WhyComb library (whycomb::Tracker); this file adapts it.
 *
 * ## Example launch line
 * |[
 * gst-launch-1.0 -e aravissrc camera-name=127.0.0.1 ! video/x-raw,format=GRAY8 ! \
 *     whycomb overlay=true location=queen.csv ! videoconvert ! x264enc ! mp4mux ! \
 *     filesink location=queen.mp4
 * ]|
 */
#include "gstwhycomb.h"

#include <gst/video/video.h>

#include <atomic>
#include <exception>
#include <memory>
#include <stdexcept>
#include <string>

#include "luma.h"
#include "overlay.h"
#include "result_format.h"
#include "sidecar.h"
#include "whycomb-meta.h"
#include "whycomb/necklace.h"
#include "whycomb/tracker.h"

GST_DEBUG_CATEGORY_STATIC(gst_whycomb_debug);
#define GST_CAT_DEFAULT gst_whycomb_debug

using whycomb::FrameResult;
using whycomb::MarkerFamily;
using whycomb::Method;
using whycomb::TrackerParams;
namespace wg = whycomb::gstreamer;

namespace {

// Element-only defaults; the tracker's come from a default-constructed TrackerParams.
constexpr gboolean kDefaultOverlay = FALSE;
constexpr guint kDefaultOverlayTrail = 30;
constexpr guint kMaxOverlayTrail = 1000;
constexpr gboolean kDefaultPostMessages = FALSE;

const TrackerParams& library_defaults() {
    static const TrackerParams defaults{};
    return defaults;
}

// Everything the properties set; guarded by the object lock.
struct Settings {
    TrackerParams params = library_defaults();
    bool overlay = kDefaultOverlay;
    guint overlay_trail = kDefaultOverlayTrail;
    bool post_messages = kDefaultPostMessages;
    std::string location;
};

// GST_OBJECT_LOCK for a scope.
class ObjectLock {
public:
    explicit ObjectLock(gpointer object) : object_(GST_OBJECT(object)) { GST_OBJECT_LOCK(object_); }
    ~ObjectLock() { GST_OBJECT_UNLOCK(object_); }
    ObjectLock(const ObjectLock&) = delete;
    ObjectLock& operator=(const ObjectLock&) = delete;

private:
    GstObject* object_;
};

}  // namespace

// The element's C++ side: everything with a constructor lives here, the GObject stays plain C.
struct GstWhycombState {
    // Guarded by the object lock.
    Settings settings;
    bool params_changed = false;  // settings.params differ from what the tracker was given
    std::string refused_caps;     // the last unsupported caps we warned about

    // Requested from any thread (flush, segment, discontinuity), done by the streaming thread.
    std::atomic<bool> reset_pending{false};

    // Streaming thread only (start/stop run when it does not).
    std::unique_ptr<whycomb::Tracker> tracker;
    wg::LumaSource luma;
    wg::Overlay overlay;
    wg::Sidecar sidecar;
    GstVideoInfo info;
    bool have_info = false;
    guint64 frames = 0;
};

struct _GstWhycomb {
    GstVideoFilter parent;
    GstWhycombState* state;
};

enum {
    PROP_0,
    PROP_METHOD,
    PROP_FAMILY,
    PROP_BITS,
    PROP_TARGET_ID,
    PROP_MAX_MARKERS,
    PROP_MIN_RADIUS,
    PROP_INNER_RANGE_MIN,
    PROP_INNER_RANGE_MAX,
    PROP_SEARCH_WINDOW,
    PROP_LOST_AFTER,
    PROP_MIN_CORRELATION,
    PROP_MAX_SPEED,
    PROP_MIN_APPEARANCE,
    PROP_MIN_RIM,
    PROP_MIN_PRINT_SPAN,
    PROP_MAX_RADIUS,
    PROP_THRESHOLD_ATTEMPTS,
    PROP_THREADS,
    PROP_SEARCH_BANDS,  // the last of the tracker's parameters
    PROP_OVERLAY,
    PROP_OVERLAY_TRAIL,
    PROP_POST_MESSAGES,
    PROP_LOCATION,
};

GType gst_whycomb_method_get_type(void) {
    static GType type = 0;
    if (g_once_init_enter(&type)) {
        static const GEnumValue values[] = {
            {static_cast<gint>(Method::WhyCode),
             "Detector and inner filter only: a marker hidden in a frame is lost in it", "whycode"},
            {static_cast<gint>(Method::Convolution),
             "Convolution tracker only, initialised by the first detection (paper baseline; drifts under "
             "occlusion)",
             "convolution"},
            {static_cast<gint>(Method::WhyComb),
             "Detections re-initialise the convolution tracker; honest lost state (recommended)", "whycomb"},
            {0, nullptr, nullptr},
        };
        g_once_init_leave(&type, g_enum_register_static("GstWhycombMethod", values));
    }
    return type;
}

GType gst_whycomb_family_get_type(void) {
    static GType type = 0;
    if (g_once_init_enter(&type)) {
        static const GEnumValue values[] = {
            {static_cast<gint>(MarkerFamily::WhyCode), "WhyCode: coded markers with ID and orientation",
             "whycode"},
            {static_cast<gint>(MarkerFamily::WhyCon), "WhyCon: legacy ring markers, no code", "whycon"},
            {0, nullptr, nullptr},
        };
        g_once_init_leave(&type, g_enum_register_static("GstWhycombFamily", values));
    }
    return type;
}

G_DEFINE_TYPE(GstWhycomb, gst_whycomb, GST_TYPE_VIDEO_FILTER)
GST_ELEMENT_REGISTER_DEFINE(whycomb, "whycomb", GST_RANK_NONE, GST_TYPE_WHYCOMB)

namespace {

GstWhycombState& state_of(gpointer self) {
    return *GST_WHYCOMB(self)->state;
}

void request_reset(GstWhycomb* self, const char* why) {
    GST_DEBUG_OBJECT(self, "tracker reset requested: %s", why);
    self->state->reset_pending = true;
}

// ---- properties -------------------------------------------------------------------------------

void gst_whycomb_set_property(GObject* object, guint prop_id, const GValue* value, GParamSpec* pspec) {
    GstWhycomb* self = GST_WHYCOMB(object);
    GstWhycombState& st = state_of(self);
    bool toggle_overlay = false;
    bool overlay = false;
    {
        ObjectLock lock(self);
        Settings& s = st.settings;
        TrackerParams& p = s.params;
        switch (prop_id) {
            case PROP_METHOD:
                p.method = static_cast<Method>(g_value_get_enum(value));
                break;
            case PROP_FAMILY:
                p.detector.family = static_cast<MarkerFamily>(g_value_get_enum(value));
                break;
            case PROP_BITS:
                p.detector.bits = g_value_get_int(value);
                break;
            case PROP_TARGET_ID:
                p.target_id = g_value_get_int(value);
                break;
            case PROP_MAX_MARKERS:
                p.max_markers = g_value_get_int(value);
                p.detector.max_markers = p.max_markers;
                break;
            case PROP_MIN_RADIUS:
                p.detector.min_radius = g_value_get_double(value);
                break;
            case PROP_INNER_RANGE_MIN:
                p.detector.inner_d_min = g_value_get_double(value);
                break;
            case PROP_INNER_RANGE_MAX:
                p.detector.inner_d_max = g_value_get_double(value);
                break;
            case PROP_SEARCH_WINDOW:
                p.search_window = g_value_get_double(value);
                break;
            case PROP_LOST_AFTER:
                p.lost_after = g_value_get_int(value);
                break;
            case PROP_MIN_CORRELATION:
                p.min_correlation = g_value_get_double(value);
                break;
            case PROP_MAX_SPEED:
                p.max_speed = g_value_get_double(value);
                break;
            case PROP_MIN_APPEARANCE:
                p.min_appearance = g_value_get_double(value);
                break;
            case PROP_MIN_RIM:
                p.min_rim_step = g_value_get_double(value);
                break;
            case PROP_MIN_PRINT_SPAN:
                p.min_print_span = g_value_get_double(value);
                break;
            case PROP_MAX_RADIUS:
                p.detector.max_radius = g_value_get_double(value);
                break;
            case PROP_THRESHOLD_ATTEMPTS:
                p.detector.threshold_attempts = g_value_get_int(value);
                break;
            case PROP_THREADS:
                p.detector.threads = g_value_get_int(value);
                break;
            case PROP_SEARCH_BANDS:
                p.search_bands = g_value_get_int(value);
                break;
            case PROP_OVERLAY:
                overlay = g_value_get_boolean(value);
                toggle_overlay = overlay != s.overlay;
                s.overlay = overlay;
                break;
            case PROP_OVERLAY_TRAIL:
                s.overlay_trail = g_value_get_uint(value);
                break;
            case PROP_POST_MESSAGES:
                s.post_messages = g_value_get_boolean(value);
                break;
            case PROP_LOCATION:
                // Like filesink: the file is opened at READY->PAUSED and kept until PAUSED->READY.
                if (GST_STATE(self) == GST_STATE_PAUSED || GST_STATE(self) == GST_STATE_PLAYING) {
                    GST_WARNING_OBJECT(self, "location can only be changed in the NULL or READY state");
                } else {
                    const gchar* path = g_value_get_string(value);
                    s.location = path != nullptr ? path : "";
                }
                break;
            default:
                G_OBJECT_WARN_INVALID_PROPERTY_ID(object, prop_id, pspec);
                return;
        }
        if (prop_id <= PROP_SEARCH_BANDS) st.params_changed = true;
    }
    if (toggle_overlay) {
        // Off: passthrough, frames mapped read-only. On: in place, frames mapped for writing.
        // Takes the object lock itself; the streaming thread picks the change up at the next buffer.
        gst_base_transform_set_passthrough(GST_BASE_TRANSFORM(self), !overlay);
        gst_base_transform_reconfigure_src(GST_BASE_TRANSFORM(self));
    }
}

void gst_whycomb_get_property(GObject* object, guint prop_id, GValue* value, GParamSpec* pspec) {
    GstWhycomb* self = GST_WHYCOMB(object);
    ObjectLock lock(self);
    const Settings& s = state_of(self).settings;
    const TrackerParams& p = s.params;
    switch (prop_id) {
        case PROP_METHOD:
            g_value_set_enum(value, static_cast<gint>(p.method));
            break;
        case PROP_FAMILY:
            g_value_set_enum(value, static_cast<gint>(p.detector.family));
            break;
        case PROP_BITS:
            g_value_set_int(value, p.detector.bits);
            break;
        case PROP_TARGET_ID:
            g_value_set_int(value, p.target_id);
            break;
        case PROP_MAX_MARKERS:
            g_value_set_int(value, p.max_markers);
            break;
        case PROP_MIN_RADIUS:
            g_value_set_double(value, p.detector.min_radius);
            break;
        case PROP_INNER_RANGE_MIN:
            g_value_set_double(value, p.detector.inner_d_min);
            break;
        case PROP_INNER_RANGE_MAX:
            g_value_set_double(value, p.detector.inner_d_max);
            break;
        case PROP_SEARCH_WINDOW:
            g_value_set_double(value, p.search_window);
            break;
        case PROP_LOST_AFTER:
            g_value_set_int(value, p.lost_after);
            break;
        case PROP_MIN_CORRELATION:
            g_value_set_double(value, p.min_correlation);
            break;
        case PROP_MAX_SPEED:
            g_value_set_double(value, p.max_speed);
            break;
        case PROP_MIN_APPEARANCE:
            g_value_set_double(value, p.min_appearance);
            break;
        case PROP_MIN_RIM:
            g_value_set_double(value, p.min_rim_step);
            break;
        case PROP_MIN_PRINT_SPAN:
            g_value_set_double(value, p.min_print_span);
            break;
        case PROP_MAX_RADIUS:
            g_value_set_double(value, p.detector.max_radius);
            break;
        case PROP_THRESHOLD_ATTEMPTS:
            g_value_set_int(value, p.detector.threshold_attempts);
            break;
        case PROP_THREADS:
            g_value_set_int(value, p.detector.threads);
            break;
        case PROP_SEARCH_BANDS:
            g_value_set_int(value, p.search_bands);
            break;
        case PROP_OVERLAY:
            g_value_set_boolean(value, s.overlay);
            break;
        case PROP_OVERLAY_TRAIL:
            g_value_set_uint(value, s.overlay_trail);
            break;
        case PROP_POST_MESSAGES:
            g_value_set_boolean(value, s.post_messages);
            break;
        case PROP_LOCATION:
            g_value_set_string(value, s.location.empty() ? nullptr : s.location.c_str());
            break;
        default:
            G_OBJECT_WARN_INVALID_PROPERTY_ID(object, prop_id, pspec);
            break;
    }
}

// ---- state changes ------------------------------------------------------------------------------

gboolean gst_whycomb_start(GstBaseTransform* trans) {
    GstWhycomb* self = GST_WHYCOMB(trans);
    GstWhycombState& st = state_of(self);
    Settings settings;
    {
        ObjectLock lock(self);
        settings = st.settings;
        st.params_changed = false;
    }
    try {
        st.tracker = std::make_unique<whycomb::Tracker>(settings.params);
    } catch (const std::exception& e) {
        GST_ELEMENT_ERROR(self, LIBRARY, SETTINGS, ("Invalid whycomb settings: %s.", e.what()),
                          ("whycomb::Tracker rejected the parameters given by the properties"));
        return FALSE;
    }
    if (!settings.location.empty()) {
        std::string error;
        if (!st.sidecar.open(settings.location, error)) {
            GST_ELEMENT_ERROR(self, RESOURCE, OPEN_WRITE,
                              ("Could not open file \"%s\" for writing.", settings.location.c_str()),
                              ("creating \"%s\" failed: %s", settings.location.c_str(), error.c_str()));
            st.tracker.reset();
            return FALSE;
        }
    }
    st.frames = 0;
    st.reset_pending = false;
    st.have_info = false;
    st.overlay.reset();
    GST_DEBUG_OBJECT(self, "started: method %s, sidecar %s", whycomb::to_string(settings.params.method),
                     settings.location.empty() ? "(none)" : settings.location.c_str());
    return TRUE;
}

gboolean gst_whycomb_stop(GstBaseTransform* trans) {
    GstWhycomb* self = GST_WHYCOMB(trans);
    GstWhycombState& st = state_of(self);
    st.sidecar.close();
    st.tracker.reset();
    GST_DEBUG_OBJECT(self, "stopped after %" G_GUINT64_FORMAT " frames", st.frames);
    return TRUE;
}

// ---- negotiation --------------------------------------------------------------------------------

// Says why caps are refused when the reason is ours (media type, memory or format), once per caps:
// the not-negotiated error that follows names neither the element nor the remedy.
void warn_unsupported(GstWhycomb* self, GstCaps* caps) {
    if (gst_caps_get_size(caps) != 1) return;
    const GstStructure* s = gst_caps_get_structure(caps, 0);
    const GstCapsFeatures* f = gst_caps_get_features(caps, 0);
    const gchar* format = gst_structure_get_string(s, "format");
    std::string what;
    if (!gst_structure_has_name(s, "video/x-raw"))
        what = std::string("media type ") + gst_structure_get_name(s);
    else if (f != nullptr && !gst_caps_features_is_equal(f, GST_CAPS_FEATURES_MEMORY_SYSTEM_MEMORY))
        what = "non-system memory";
    else if (format != nullptr && !wg::is_supported_format(gst_video_format_from_string(format)))
        what = std::string("format ") + format;
    else
        return;  // not our refusal (e.g. downstream cannot take these caps)
    {
        gchar* str = gst_caps_to_string(caps);
        const std::string text = str;
        g_free(str);
        ObjectLock lock(self);
        if (state_of(self).refused_caps == text) return;
        state_of(self).refused_caps = text;
    }
    GST_ELEMENT_WARNING(
        self, STREAM, FORMAT,
        ("whycomb cannot take %s: it takes raw video (video/x-raw) in GRAY8, GRAY16_LE, NV12, I420, "
         "BGR, BGRx, RGB or RGBx. Put videoconvert before whycomb (after aravissrc, a "
         "video/x-raw,format=GRAY8 capsfilter).",
         what.c_str()),
        ("refused caps %" GST_PTR_FORMAT, static_cast<void*>(caps)));
}

gboolean gst_whycomb_accept_caps(GstBaseTransform* trans, GstPadDirection direction, GstCaps* caps) {
    const gboolean ok =
        GST_BASE_TRANSFORM_CLASS(gst_whycomb_parent_class)->accept_caps(trans, direction, caps);
    if (!ok && direction == GST_PAD_SINK && gst_caps_is_fixed(caps))
        warn_unsupported(GST_WHYCOMB(trans), caps);
    return ok;
}

gboolean gst_whycomb_set_info(GstVideoFilter* filter, GstCaps* incaps, GstVideoInfo* in_info, GstCaps*,
                              GstVideoInfo*) {
    GstWhycomb* self = GST_WHYCOMB(filter);
    GstWhycombState& st = state_of(self);
    if (!st.luma.configure(*in_info)) {
        GST_ELEMENT_ERROR(self, CORE, NEGOTIATION, ("whycomb cannot process this video format."),
                          ("caps %" GST_PTR_FORMAT, static_cast<void*>(incaps)));
        return FALSE;
    }
    st.overlay.configure(*in_info);
    if (st.have_info && !gst_video_info_is_equal(&st.info, in_info)) {
        // New size or format mid-stream: start over (the tracker also resets on a size change).
        GST_DEBUG_OBJECT(self, "caps changed to %" GST_PTR_FORMAT ", re-initialising the tracker",
                         static_cast<void*>(incaps));
        if (st.tracker) st.tracker->reset();
        st.reset_pending = false;
    }
    st.info = *in_info;
    st.have_info = true;
    return TRUE;
}

// ---- events -------------------------------------------------------------------------------------

gboolean gst_whycomb_sink_event(GstBaseTransform* trans, GstEvent* event) {
    GstWhycomb* self = GST_WHYCOMB(trans);
    switch (GST_EVENT_TYPE(event)) {
        case GST_EVENT_FLUSH_STOP:
            request_reset(self, "flush");
            break;
        case GST_EVENT_SEGMENT:
            request_reset(self, "new segment");
            break;
        case GST_EVENT_EOS: {
            std::string error;
            if (!state_of(self).sidecar.flush(error))
                GST_ELEMENT_ERROR(self, RESOURCE, WRITE,
                                  ("Could not write to file \"%s\".", state_of(self).sidecar.path().c_str()),
                                  ("fflush: %s", error.c_str()));
            break;
        }
        default:
            break;
    }
    return GST_BASE_TRANSFORM_CLASS(gst_whycomb_parent_class)->sink_event(trans, event);
}

// ---- buffers ------------------------------------------------------------------------------------

// A buffer's stream and running time, or GST_CLOCK_TIME_NONE outside a TIME segment: an appsrc
// left at its default format sends BYTES segments, where the gst_segment_to_*() calls are
// criticals.
GstClockTime stream_time_of(const GstSegment* segment, GstClockTime pts) {
    return segment->format == GST_FORMAT_TIME ? gst_segment_to_stream_time(segment, GST_FORMAT_TIME, pts)
                                              : GST_CLOCK_TIME_NONE;
}
GstClockTime running_time_of(const GstSegment* segment, GstClockTime pts) {
    return segment->format == GST_FORMAT_TIME ? gst_segment_to_running_time(segment, GST_FORMAT_TIME, pts)
                                              : GST_CLOCK_TIME_NONE;
}

void gst_whycomb_before_transform(GstBaseTransform* trans, GstBuffer* buffer) {
    GstWhycomb* self = GST_WHYCOMB(trans);
    const GstClockTime stream_time = stream_time_of(&trans->segment, GST_BUFFER_PTS(buffer));
    if (GST_CLOCK_TIME_IS_VALID(stream_time)) gst_object_sync_values(GST_OBJECT(self), stream_time);
    if (GST_BUFFER_IS_DISCONT(buffer) && state_of(self).frames > 0) request_reset(self, "discontinuity");
}

// In passthrough the output buffer is the input, which may be shared (after a tee, or held by the
// source): a shallow copy, sharing the memory, makes it writable for the metas without copying a
// pixel. With the overlay on, the default in-place path applies.
GstFlowReturn gst_whycomb_prepare_output_buffer(GstBaseTransform* trans, GstBuffer* inbuf,
                                                GstBuffer** outbuf) {
    if (gst_base_transform_is_passthrough(trans)) {
        *outbuf = gst_buffer_is_writable(inbuf) ? inbuf : gst_buffer_copy(inbuf);
        return GST_FLOW_OK;
    }
    return GST_BASE_TRANSFORM_CLASS(gst_whycomb_parent_class)->prepare_output_buffer(trans, inbuf, outbuf);
}

gboolean remove_whycomb_roi(GstBuffer*, GstMeta** meta, gpointer) {
    if ((*meta)->info->api == GST_VIDEO_REGION_OF_INTEREST_META_API_TYPE &&
        reinterpret_cast<GstVideoRegionOfInterestMeta*>(*meta)->roi_type ==
            g_quark_from_static_string(WHYCOMB_ROI_TYPE))
        *meta = nullptr;
    return TRUE;
}

void attach_metas(GstWhycomb* self, GstBuffer* buffer, const FrameResult& r, const wg::FrameInfo& info) {
    if (!gst_buffer_is_writable(buffer)) {
        GST_WARNING_OBJECT(self, "buffer not writable, no metadata attached");
        return;
    }
    // A buffer that already went through a whycomb element carries its result: replace it.
    GstCustomMeta* meta = gst_buffer_get_custom_meta(buffer, WHYCOMB_META_NAME);
    if (meta == nullptr) meta = gst_buffer_add_custom_meta(buffer, WHYCOMB_META_NAME);
    GstStructure* s = gst_custom_meta_get_structure(meta);
    gst_structure_remove_all_fields(s);
    wg::append_result_fields(s, r, info);

    gst_buffer_foreach_meta(buffer, remove_whycomb_roi, nullptr);
    for (const whycomb::MarkerResult& m : r.markers) {
        wg::RoiBox box;
        if (m.state == whycomb::TrackState::Lost || !wg::roi_box(m, info.width, info.height, box)) continue;
        GstVideoRegionOfInterestMeta* roi = gst_buffer_add_video_region_of_interest_meta(
            buffer, WHYCOMB_ROI_TYPE, box.x, box.y, box.w, box.h);
        roi->id = m.slot;
        gst_video_region_of_interest_meta_add_param(roi, wg::new_roi_params(m));
    }
}

void post_result_message(GstWhycomb* self, GstBuffer* buffer, const FrameResult& r,
                         const wg::FrameInfo& info) {
    const GstSegment* segment = &GST_BASE_TRANSFORM(self)->segment;
    const GstClockTime pts = GST_BUFFER_PTS(buffer);
    GstStructure* s =
        gst_structure_new(WHYCOMB_MESSAGE_NAME, "timestamp", G_TYPE_UINT64, pts, "stream-time", G_TYPE_UINT64,
                          stream_time_of(segment, pts), "running-time", G_TYPE_UINT64,
                          running_time_of(segment, pts),
                          "duration", G_TYPE_UINT64, GST_BUFFER_DURATION(buffer), nullptr);
    wg::append_result_fields(s, r, info);
    gst_element_post_message(GST_ELEMENT(self), gst_message_new_element(GST_OBJECT(self), s));
}

// What the streaming thread takes from the settings for one frame.
struct FrameSettings {
    bool overlay = false;
    guint overlay_trail = 0;
    bool post_messages = false;
    bool params_changed = false;
    TrackerParams params;
};

FrameSettings take_settings(GstWhycomb* self) {
    FrameSettings f;
    ObjectLock lock(self);
    GstWhycombState& st = state_of(self);
    f.overlay = st.settings.overlay;
    f.overlay_trail = st.settings.overlay_trail;
    f.post_messages = st.settings.post_messages;
    if (st.params_changed) {
        f.params_changed = true;
        f.params = st.settings.params;
        st.params_changed = false;
    }
    return f;
}

GstFlowReturn gst_whycomb_transform_frame_ip(GstVideoFilter* filter, GstVideoFrame* frame) {
    GstWhycomb* self = GST_WHYCOMB(filter);
    GstWhycombState& st = state_of(self);
    if (!st.tracker) return GST_FLOW_FLUSHING;

    const FrameSettings fs = take_settings(self);
    if (fs.params_changed) {
        try {
            st.tracker->set_params(fs.params);
            GST_DEBUG_OBJECT(self, "new tracker parameters applied");
        } catch (const std::invalid_argument& e) {
            GST_ELEMENT_WARNING(self, LIBRARY, SETTINGS,
                                ("Invalid whycomb settings (%s); the previous ones stay in use.", e.what()),
                                ("whycomb::Tracker::set_params refused the new parameters"));
        }
    }
    if (st.reset_pending.exchange(false)) {
        st.tracker->reset();
        st.overlay.reset();
    }
    st.overlay.set_trail_length(fs.overlay_trail);

    const FrameResult* result = nullptr;
    try {
        result = &st.tracker->process(st.luma.view(*frame));
    } catch (const std::exception& e) {
        GST_ELEMENT_ERROR(self, STREAM, FAILED, ("The whycomb tracker failed on a frame."), ("%s", e.what()));
        return GST_FLOW_ERROR;
    }
    GstBuffer* buffer = frame->buffer;
    const wg::FrameInfo info{st.frames++, GST_VIDEO_FRAME_WIDTH(frame), GST_VIDEO_FRAME_HEIGHT(frame),
                             GST_BUFFER_PTS(buffer)};
    GST_TRACE_OBJECT(self, "frame %" G_GUINT64_FORMAT ": %zu markers", info.frame, result->markers.size());

    attach_metas(self, buffer, *result, info);

    st.overlay.record(*result);
    // Draw only into a frame mapped for writing: `overlay` may have been switched on after this
    // buffer was mapped read-only in passthrough.
    if (fs.overlay && (frame->map[0].flags & GST_MAP_WRITE) != 0)
        st.overlay.draw(*frame, *result, st.tracker->params().detector.family, info.frame);

    std::string error;
    if (!st.sidecar.write(*result, info, error)) {
        GST_ELEMENT_ERROR(self, RESOURCE, WRITE,
                          ("Could not write to file \"%s\".", st.sidecar.path().c_str()),
                          ("%s", error.c_str()));
        return GST_FLOW_ERROR;
    }
    if (fs.post_messages) post_result_message(self, buffer, *result, info);
    return GST_FLOW_OK;
}

// ---- GObject ------------------------------------------------------------------------------------

void gst_whycomb_finalize(GObject* object) {
    GstWhycomb* self = GST_WHYCOMB(object);
    delete self->state;
    self->state = nullptr;
    G_OBJECT_CLASS(gst_whycomb_parent_class)->finalize(object);
}

constexpr GParamFlags kRw = static_cast<GParamFlags>(G_PARAM_READWRITE | G_PARAM_STATIC_STRINGS);
constexpr GParamFlags kLive =
    static_cast<GParamFlags>(kRw | GST_PARAM_MUTABLE_PLAYING | GST_PARAM_CONTROLLABLE);
constexpr GParamFlags kLiveNotControllable = static_cast<GParamFlags>(kRw | GST_PARAM_MUTABLE_PLAYING);
constexpr GParamFlags kReady = static_cast<GParamFlags>(kRw | GST_PARAM_MUTABLE_READY);

void install_properties(GObjectClass* gobject_class) {
    const TrackerParams& d = library_defaults();
    const int max_ids = whycomb::Necklace(whycomb::geometry::kMaxBits).count();

    g_object_class_install_property(
        gobject_class, PROP_METHOD,
        g_param_spec_enum(
            "method", "Method",
            "Tracking method. whycode: detector and inner filter only (a marker hidden in a frame "
            "is lost in that frame); convolution: convolution tracker only, initialised by the first "
            "detection (paper baseline, drifts under occlusion); whycomb: detections re-initialise "
            "the convolution tracker and a hidden marker is honestly reported lost. Changing it "
            "resets the tracks",
            GST_TYPE_WHYCOMB_METHOD, static_cast<gint>(d.method), kLiveNotControllable));
    g_object_class_install_property(
        gobject_class, PROP_FAMILY,
        g_param_spec_enum(
            "family", "Marker family",
            "Marker family: whycode (coded, gives ID and orientation) or whycon (legacy rings, no "
            "code). Markers of the other family are not detected. Changing it resets the tracks",
            GST_TYPE_WHYCOMB_FAMILY, static_cast<gint>(d.detector.family), kLiveNotControllable));
    g_object_class_install_property(
        gobject_class, PROP_BITS,
        g_param_spec_int(
            "bits", "Code bits",
            "WhyCode code bits. More bits give more IDs (1, 2, 3, 6, 9, 18, 30 IDs for 2..8 bits) "
            "but need larger markers to decode. Changing it resets the tracks",
            whycomb::geometry::kMinBits, whycomb::geometry::kMaxBits, d.detector.bits, kLiveNotControllable));
    g_object_class_install_property(
        gobject_class, PROP_TARGET_ID,
        g_param_spec_int(
            "target-id", "Target ID",
            "Follow only the marker with this ID (1..number of IDs of the code length); 0 follows "
            "any marker. Changing it resets the tracks",
            0, max_ids, d.target_id, kLiveNotControllable));
    g_object_class_install_property(
        gobject_class, PROP_MAX_MARKERS,
        g_param_spec_int(
            "max-markers", "Maximum markers",
            "Markers followed at once (slots in the result). The detector's search stops once this "
            "many are found; each slot costs a local search per frame. Changing it resets the tracks",
            1, WHYCOMB_RESULT_MAX_MARKERS, d.max_markers, kLiveNotControllable));
    g_object_class_install_property(
        gobject_class, PROP_MIN_RADIUS,
        g_param_spec_double(
            "min-radius", "Minimum radius",
            "Markers whose outer semi-major axis (the radius, unchanged by tilt) is below this are "
            "rejected, in px (paper: 10). Lower keeps smaller markers; higher rejects more small "
            "debris",
            0, whycomb::kMaxRadiusPx, d.detector.min_radius, kLive));
    g_object_class_install_property(
        gobject_class, PROP_INNER_RANGE_MIN,
        g_param_spec_double(
            "inner-range-min", "Inner filter minimum",
            "Inner-segment filter (paper Sec. III-B): lowest accepted d, the squared canonical "
            "radius of the centre segment's outermost pixel (about 0.36 on an ideal WhyCode marker, "
            "0.17 on WhyCon). Lower accepts more blur but also more comb cells and curled larvae. "
            "0 = the family's measured default",
            0, 1, d.detector.inner_d_min, kLive));
    g_object_class_install_property(
        gobject_class, PROP_INNER_RANGE_MAX,
        g_param_spec_double(
            "inner-range-max", "Inner filter maximum",
            "Inner-segment filter: highest accepted d (see inner-range-min). Higher accepts more "
            "tilted and blurred markers but also oversized bright centres. 0 = the family's "
            "measured default; must not be below inner-range-min",
            0, 1, d.detector.inner_d_max, kLive));
    g_object_class_install_property(
        gobject_class, PROP_SEARCH_WINDOW,
        g_param_spec_double(
            "search-window", "Search window",
            "Convolution search window half-size, in marker radii around the predicted position. "
            "Larger follows faster motion but costs more per frame and may jump onto a similar "
            "structure",
            0.5, 20, d.search_window, kLive));
    g_object_class_install_property(
        gobject_class, PROP_LOST_AFTER,
        g_param_spec_int(
            "lost-after", "Lost after",
            "Frames a marker may stay tracked without any detection (or, under the fusion, a plain "
            "view of its print by the kernel) before it is declared lost. Bounds the drift of a "
            "fully hidden marker; 0 = lost as soon as neither sees it",
            0, G_MAXINT, d.lost_after, kLive));
    g_object_class_install_property(
        gobject_class, PROP_MIN_CORRELATION,
        g_param_spec_double(
            "min-correlation", "Minimum match score",
            "Lowest match score for the tracker kernel to hold a marker (0..1). For method=whycomb "
            "it is the fraction of the marker's outer edge and sticker rim still seen; for "
            "method=convolution the correlation coefficient, which the paper's baseline never "
            "rejects. Higher declares lost sooner under occlusion; lower drifts onto the comb",
            0, 1, d.min_correlation, kLive));
    g_object_class_install_property(
        gobject_class, PROP_MAX_SPEED,
        g_param_spec_double(
            "max-speed", "Maximum speed",
            "Fastest plausible motion of a hidden marker, in marker radii per frame. Bounds the "
            "tracker's window and where a lost marker may be re-acquired, so look-alikes elsewhere "
            "on the comb are not taken for it. 0 = anywhere at once",
            0, 100, d.max_speed, kLive));
    g_object_class_install_property(
        gobject_class, PROP_MIN_APPEARANCE,
        g_param_spec_double(
            "min-appearance", "Minimum appearance",
            "Correlation with the ideal print of the read code (-1..1) that a detection needs to "
            "start a track or to move one beyond the motion gate (after a loss or a cut)",
            -1, 1, d.min_appearance, kLive));
    g_object_class_install_property(
        gobject_class, PROP_MIN_RIM,
        g_param_spec_double(
            "min-rim", "Minimum sticker rim",
            "Step from the sticker's paper to the darker thorax around it, in units of the print's "
            "contrast, that a detection needs to start or move a track: comb cells that pass every "
            "other test have none. 0 for markers printed on a larger white sheet",
            0, 2, d.min_rim_step, kLive));
    g_object_class_install_property(
        gobject_class, PROP_MIN_PRINT_SPAN,
        g_param_spec_double(
            "min-print-span", "Minimum print span",
            "Share of the grey range around a detection (1.5-4 radii) that its white-black "
            "difference must span to start or move a track: a capped comb cell that reads like a "
            "print spans a fraction of it. 0 turns the test off",
            0, 1, d.min_print_span, kLive));
    g_object_class_install_property(
        gobject_class, PROP_MAX_RADIUS,
        g_param_spec_double(
            "max-radius", "Maximum radius",
            "Largest marker radius considered, in px; 0 = no limit. In a hive, about 1.5 times the "
            "marker's radius rejects comb cells (twice the marker) before any other test (a "
            "lost marker's search still splits a ring from a worker touching it, held to this "
            "size); without it the tracker tells cells by the comb lattice around them",
            0, whycomb::kMaxRadiusPx, d.detector.max_radius, kLive));
    g_object_class_install_property(
        gobject_class, PROP_THRESHOLD_ATTEMPTS,
        g_param_spec_int(
            "threshold-attempts", "Threshold attempts",
            "Thresholds tried in one frame before giving up (the reference tries one per frame). More "
            "recovers faster from lighting changes; each try of a full-frame search costs one pass "
            "over the image",
            1, 32, d.detector.threshold_attempts, kLive));
    g_object_class_install_property(
        gobject_class, PROP_THREADS,
        g_param_spec_int(
            "threads", "Threads",
            "Threads a full-frame search runs its threshold passes on; 0 = one per core, at most "
            "threshold-attempts. The result is the same for any number; it only changes how long "
            "a frame without the marker takes. Each thread beyond the first keeps a label image "
            "of one byte per pixel",
            0, 64, d.detector.threads, kLive));
    g_object_class_install_property(
        gobject_class, PROP_SEARCH_BANDS,
        g_param_spec_int(
            "search-bands", "Search bands",
            "A full-frame search (marker lost, or missed where expected) reads one of this many "
            "overlapping bands of rows per frame, in turn, instead of the whole frame: such a frame "
            "costs about 2/(search-bands+1) of a full search, so a live high-resolution camera "
            "loses less of its frame rate while the queen is out of view, and she is found within "
            "search-bands frames of coming back (4 suits 4000x3000). A marker more than "
            "height/(search-bands+1) px across may be missed. 1 = the whole frame every frame",
            1, whycomb::kMaxSearchBands, d.search_bands, kLive));
    g_object_class_install_property(
        gobject_class, PROP_OVERLAY,
        g_param_spec_boolean(
            "overlay", "Overlay",
            "Draw the result into the video: ellipse, centre, orientation tick, ID/state/confidence "
            "label and trail, coloured by state (detected green, tracked amber, lost red). Off, "
            "the element is passthrough and never copies or writes pixels; on, it draws in place, "
            "which copies the frame when the buffer is shared (e.g. after a tee)",
            kDefaultOverlay, kLiveNotControllable));
    g_object_class_install_property(
        gobject_class, PROP_OVERLAY_TRAIL,
        g_param_spec_uint("overlay-trail", "Overlay trail",
                          "Length of the drawn trail of recent positions, in frames (0 = no trail)", 0,
                          kMaxOverlayTrail, kDefaultOverlayTrail, kLiveNotControllable));
    g_object_class_install_property(
        gobject_class, PROP_POST_MESSAGES,
        g_param_spec_boolean(
            "post-messages", "Post messages",
            "Post a \"whycomb\" element message on the bus for every frame, with timestamp, "
            "stream-time, running-time, duration (ns) and the result fields of WhycombMeta. Off by "
            "default: an application that never reads its bus would accumulate them",
            kDefaultPostMessages, kLiveNotControllable));
    g_object_class_install_property(
        gobject_class, PROP_LOCATION,
        g_param_spec_string(
            "location", "Sidecar CSV",
            "CSV file written as frames pass, flushed per frame: "
            "frame,pts,id,state,x,y,angle,radius,confidence (pts in s, x/y/radius in px, angle in "
            "rad; x, y, angle, radius empty when lost). NULL = no file. Set in the NULL or READY state",
            nullptr, kReady));
}

}  // namespace

static void gst_whycomb_class_init(GstWhycombClass* klass) {
    GObjectClass* gobject_class = G_OBJECT_CLASS(klass);
    GstElementClass* element_class = GST_ELEMENT_CLASS(klass);
    GstBaseTransformClass* trans_class = GST_BASE_TRANSFORM_CLASS(klass);
    GstVideoFilterClass* filter_class = GST_VIDEO_FILTER_CLASS(klass);

    GST_DEBUG_CATEGORY_INIT(gst_whycomb_debug, "whycomb", 0, "WhyComb marker tracker");

    gobject_class->set_property = gst_whycomb_set_property;
    gobject_class->get_property = gst_whycomb_get_property;
    gobject_class->finalize = gst_whycomb_finalize;
    install_properties(gobject_class);

    gst_element_class_set_static_metadata(
        element_class, "WhyComb marker tracker", "Filter/Analyzer/Video",
        "Detects and tracks WhyCode/WhyCon markers (honeybee queens). Every buffer gets a WhycombMeta custom "
        "meta "
        "(frame, method, per marker slot, id, state detected|tracked|lost, sub-pixel x, y, angle, semi-axes, "
        "confidence; rescaled by videoscale) and a region-of-interest meta of type \"whycomb\" per marker in "
        "view. Options: overlay drawing, per-frame bus messages, CSV sidecar. Reads GRAY and the luma plane "
        "of "
        "NV12/I420 in place; without overlay it is passthrough and copies no pixel",
        "WhyComb developers");

    GstCaps* caps = gst_caps_from_string(GST_VIDEO_CAPS_MAKE(WHYCOMB_VIDEO_FORMATS));
    gst_element_class_add_pad_template(element_class,
                                       gst_pad_template_new("sink", GST_PAD_SINK, GST_PAD_ALWAYS, caps));
    gst_element_class_add_pad_template(element_class,
                                       gst_pad_template_new("src", GST_PAD_SRC, GST_PAD_ALWAYS, caps));
    gst_caps_unref(caps);

    trans_class->start = gst_whycomb_start;
    trans_class->stop = gst_whycomb_stop;
    trans_class->accept_caps = gst_whycomb_accept_caps;
    trans_class->sink_event = gst_whycomb_sink_event;
    trans_class->before_transform = gst_whycomb_before_transform;
    trans_class->prepare_output_buffer = gst_whycomb_prepare_output_buffer;
    trans_class->transform_ip_on_passthrough = TRUE;
    filter_class->set_info = gst_whycomb_set_info;
    filter_class->transform_frame_ip = gst_whycomb_transform_frame_ip;

    // The meta is registered here, so any process that creates a whycomb element can read it.
    whycomb_meta_get_info();
    gst_type_mark_as_plugin_api(GST_TYPE_WHYCOMB_METHOD, static_cast<GstPluginAPIFlags>(0));
    gst_type_mark_as_plugin_api(GST_TYPE_WHYCOMB_FAMILY, static_cast<GstPluginAPIFlags>(0));
}

static void gst_whycomb_init(GstWhycomb* self) {
    self->state = new GstWhycombState();
    gst_video_info_init(&self->state->info);
    gst_base_transform_set_in_place(GST_BASE_TRANSFORM(self), TRUE);
    gst_base_transform_set_passthrough(GST_BASE_TRANSFORM(self), !kDefaultOverlay);
    // Every frame is analysed: QoS would drop late frames (with the overlay on) before the
    // tracker sees them, leaving holes in the track and the sidecar. qos=true turns it back on.
    gst_base_transform_set_qos_enabled(GST_BASE_TRANSFORM(self), FALSE);
}
