// The JSON form of a FrameRecord, one line per frame:
//
//   {"frame":12,"pts":1.200000000,"width":1600,"height":1200,"method":"whycomb","markers":[
//    {"slot":0,"id":1,"state":"detected","x":230.37,"y":120.21,"angle":-0.0034,"a":18.05,
//     "b":17.9,"axis_angle":0.12,"confidence":1}]}
//
// Doubles are written as the shortest text that reads back to the same double (std::to_chars,
// which, unlike printf, ignores the locale); `pts` is seconds with nine decimals, exact in ns,
// or null. A lost marker has no x, y, angle, a, b, axis_angle.
#include "whycomb/frame_record.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <utility>

namespace whycomb {

namespace {

void put_double(std::string& out, double v) {
    if (!std::isfinite(v)) {  // JSON has no NaN or infinity
        out += "null";
        return;
    }
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    out.append(buf, r.ptr);
}

template <typename Int>
void put_int(std::string& out, Int v) {
    char buf[24];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    out.append(buf, r.ptr);
}

void put_key(std::string& out, const char* key) {
    out += '"';
    out += key;
    out += "\":";
}

// "key":value, (every field but an object's last is followed by a comma)
template <typename Int>
void put_int_field(std::string& out, const char* key, Int v) {
    put_key(out, key);
    put_int(out, v);
    out += ',';
}

void put_string_field(std::string& out, const char* key, const char* v) {
    put_key(out, key);
    out += '"';
    out += v;
    out += "\",";
}

// A parsed JSON value: just what a record needs (objects keep their key order).
struct Json {
    enum class Type { Null, Bool, Number, String, Array, Object } type = Type::Null;
    std::string text;  // a number's token, or a string's decoded text
    std::vector<Json> items;
    std::vector<std::string> keys;  // for objects: keys[i] names items[i]

    const Json* find(std::string_view key) const {
        for (std::size_t i = 0; i < keys.size(); ++i)
            if (keys[i] == key) return &items[i];
        return nullptr;
    }
};

class Parser {
public:
    explicit Parser(std::string_view s) : s_(s) {}

    bool document(Json& out, std::string& error) {
        if (!value(out, 0)) {
            error = why_.empty() ? "not valid JSON" : why_;
            return false;
        }
        space();
        if (i_ != s_.size()) {
            error = "text after the JSON record";
            return false;
        }
        return true;
    }

private:
    static constexpr int kMaxDepth = 8;  // a record nests 3 deep; bounds the recursion

    void space() {
        while (i_ < s_.size() && (s_[i_] == ' ' || s_[i_] == '\t' || s_[i_] == '\n' || s_[i_] == '\r')) ++i_;
    }
    bool eat(char c) {
        space();
        if (i_ < s_.size() && s_[i_] == c) {
            ++i_;
            return true;
        }
        return false;
    }
    bool literal(const char* word) {
        const std::size_t n = std::strlen(word);
        if (s_.substr(i_, n) != word) return false;
        i_ += n;
        return true;
    }

    bool value(Json& v, int depth) {
        if (depth > kMaxDepth) {
            why_ = "JSON nested too deep";
            return false;
        }
        space();
        if (i_ >= s_.size()) return false;
        const char c = s_[i_];
        if (c == '{') return object(v, depth);
        if (c == '[') return array(v, depth);
        if (c == '"') {
            v.type = Json::Type::String;
            return string(v.text);
        }
        if (c == 'n') {
            v.type = Json::Type::Null;
            return literal("null");
        }
        if (c == 't' || c == 'f') {
            v.type = Json::Type::Bool;
            return literal(c == 't' ? "true" : "false");
        }
        return number(v);
    }

    bool object(Json& v, int depth) {
        v.type = Json::Type::Object;
        ++i_;
        if (eat('}')) return true;
        do {
            space();
            std::string key;
            if (i_ >= s_.size() || s_[i_] != '"' || !string(key) || !eat(':')) return false;
            v.keys.push_back(std::move(key));
            v.items.emplace_back();
            if (!value(v.items.back(), depth + 1)) return false;
        } while (eat(','));
        return eat('}');
    }

    bool array(Json& v, int depth) {
        v.type = Json::Type::Array;
        ++i_;
        if (eat(']')) return true;
        do {
            v.items.emplace_back();
            if (!value(v.items.back(), depth + 1)) return false;
        } while (eat(','));
        return eat(']');
    }

    bool string(std::string& out) {
        ++i_;  // the opening quote
        while (i_ < s_.size()) {
            const char c = s_[i_++];
            if (c == '"') return true;
            if (static_cast<unsigned char>(c) < 0x20) return false;
            if (c != '\\') {
                out += c;
                continue;
            }
            if (i_ >= s_.size()) return false;
            const char e = s_[i_++];
            switch (e) {
                case '"': case '\\': case '/': out += e; break;
                case 'b': out += '\b'; break;
                case 'f': out += '\f'; break;
                case 'n': out += '\n'; break;
                case 'r': out += '\r'; break;
                case 't': out += '\t'; break;
                case 'u': {
                    unsigned code = 0;
                    if (i_ + 4 > s_.size()) return false;
                    const auto r = std::from_chars(s_.data() + i_, s_.data() + i_ + 4, code, 16);
                    if (r.ptr != s_.data() + i_ + 4) return false;
                    i_ += 4;
                    // The names a record holds are ASCII; other code points are kept as UTF-8
                    // (surrogates as they come: no name we read can contain them).
                    if (code < 0x80) {
                        out += static_cast<char>(code);
                    } else if (code < 0x800) {
                        out += static_cast<char>(0xC0 | code >> 6);
                        out += static_cast<char>(0x80 | (code & 0x3F));
                    } else {
                        out += static_cast<char>(0xE0 | code >> 12);
                        out += static_cast<char>(0x80 | (code >> 6 & 0x3F));
                        out += static_cast<char>(0x80 | (code & 0x3F));
                    }
                    break;
                }
                default: return false;
            }
        }
        return false;
    }

    bool number(Json& v) {
        const std::size_t start = i_;
        if (i_ < s_.size() && s_[i_] == '-') ++i_;
        while (i_ < s_.size() && ((s_[i_] >= '0' && s_[i_] <= '9') || s_[i_] == '.' || s_[i_] == 'e' ||
                                  s_[i_] == 'E' || s_[i_] == '+' || s_[i_] == '-'))
            ++i_;
        if (i_ == start) return false;
        v.type = Json::Type::Number;
        v.text.assign(s_.substr(start, i_ - start));
        return true;
    }

    std::string_view s_;
    std::size_t i_ = 0;
    std::string why_;
};

bool fail(std::string& error, std::string why) {
    error = std::move(why);
    return false;
}

// Whole-token conversions: "12x" or "1.5" is no integer.
template <typename Int>
bool to_int(const Json* v, Int& out) {
    if (v == nullptr || v->type != Json::Type::Number) return false;
    const char* end = v->text.data() + v->text.size();
    const auto r = std::from_chars(v->text.data(), end, out);
    return r.ec == std::errc() && r.ptr == end;
}

bool to_double(const Json* v, double& out) {
    if (v != nullptr && v->type == Json::Type::Null) {
        out = NAN;  // what put_double wrote for a non-finite value
        return true;
    }
    if (v == nullptr || v->type != Json::Type::Number) return false;
    const char* end = v->text.data() + v->text.size();
    const auto r = std::from_chars(v->text.data(), end, out);
    return r.ec == std::errc() && r.ptr == end;
}

// Seconds with up to nine decimals, exactly, into ns.
bool to_ns(const Json* v, std::uint64_t& out) {
    if (v == nullptr || v->type != Json::Type::Number) return false;
    const std::string& t = v->text;
    const std::size_t dot = t.find('.');
    std::uint64_t seconds = 0, fraction = 0;
    const char* p = t.data();
    const auto r = std::from_chars(p, p + (dot == std::string::npos ? t.size() : dot), seconds);
    if (r.ec != std::errc() || r.ptr != p + (dot == std::string::npos ? t.size() : dot)) return false;
    if (dot != std::string::npos) {
        const std::size_t digits = t.size() - dot - 1;
        if (digits == 0 || digits > 9) return false;
        const auto f = std::from_chars(p + dot + 1, p + t.size(), fraction);
        if (f.ec != std::errc() || f.ptr != p + t.size()) return false;
        for (std::size_t i = digits; i < 9; ++i) fraction *= 10;
    }
    if (seconds > (FrameRecord::kNoPts - 1 - fraction) / 1000000000u) return false;
    out = seconds * 1000000000u + fraction;
    return true;
}

bool to_state(const Json* v, TrackState& out) {
    if (v == nullptr || v->type != Json::Type::String) return false;
    for (TrackState s : {TrackState::Lost, TrackState::Detected, TrackState::Tracked})
        if (v->text == to_string(s)) {
            out = s;
            return true;
        }
    return false;
}

bool read_marker(const Json& j, MarkerResult& m, std::string& error) {
    if (j.type != Json::Type::Object) return fail(error, "a marker is not a JSON object");
    if (!to_int(j.find("slot"), m.slot) || !to_int(j.find("id"), m.id) || !to_state(j.find("state"), m.state) ||
        !to_double(j.find("confidence"), m.confidence))
        return fail(error, "a marker lacks a valid slot, id, state or confidence");
    if (m.state != TrackState::Lost &&
        !(to_double(j.find("x"), m.x) && to_double(j.find("y"), m.y) && to_double(j.find("angle"), m.angle) &&
          to_double(j.find("a"), m.a) && to_double(j.find("b"), m.b) &&
          to_double(j.find("axis_angle"), m.axis_angle)))
        return fail(error, "a marker that is not lost lacks a valid x, y, angle, a, b or axis_angle");
    return true;
}

}  // namespace

void encode_json(const FrameRecord& r, std::string& out) {
    out.clear();
    out += '{';
    put_int_field(out, "frame", r.frame);
    put_key(out, "pts");
    if (r.pts_ns == FrameRecord::kNoPts) {
        out += "null,";
    } else {
        put_int(out, r.pts_ns / 1000000000u);
        char frac[16];  // integers print alike in every locale
        std::snprintf(frac, sizeof frac, ".%09llu,", static_cast<unsigned long long>(r.pts_ns % 1000000000u));
        out += frac;
    }
    put_int_field(out, "width", r.width);
    put_int_field(out, "height", r.height);
    put_string_field(out, "method", to_string(r.result.method));
    put_key(out, "markers");
    out += '[';
    for (std::size_t i = 0; i < r.result.markers.size(); ++i) {
        const MarkerResult& m = r.result.markers[i];
        if (i > 0) out += ',';
        out += '{';
        put_int_field(out, "slot", m.slot);
        put_int_field(out, "id", m.id);
        put_string_field(out, "state", to_string(m.state));
        if (m.state != TrackState::Lost) {
            const std::pair<const char*, double> fields[] = {{"x", m.x}, {"y", m.y}, {"angle", m.angle},
                                                             {"a", m.a}, {"b", m.b}, {"axis_angle", m.axis_angle}};
            for (const auto& [key, v] : fields) {
                put_key(out, key);
                put_double(out, v);
                out += ',';
            }
        }
        put_key(out, "confidence");  // the last field: no comma
        put_double(out, m.confidence);
        out += '}';
    }
    out += "]}\n";
}

bool decode_json(std::string_view text, FrameRecord& out, std::string& error) {
    out = FrameRecord{};
    Json doc;
    if (!Parser(text).document(doc, error)) return false;
    if (doc.type != Json::Type::Object) return fail(error, "the record is not a JSON object");
    if (!to_int(doc.find("frame"), out.frame)) return fail(error, "the record lacks a valid frame");
    const Json* pts = doc.find("pts");
    if (pts == nullptr || (pts->type != Json::Type::Null && !to_ns(pts, out.pts_ns)))
        return fail(error, "the record lacks a valid pts (seconds, at most 9 decimals, or null)");
    if (!to_int(doc.find("width"), out.width) || !to_int(doc.find("height"), out.height))
        return fail(error, "the record lacks a valid width or height");
    const Json* method = doc.find("method");
    if (method == nullptr || method->type != Json::Type::String || !parse_method(method->text, out.result.method))
        return fail(error, "the record lacks a known method");
    const Json* markers = doc.find("markers");
    if (markers == nullptr || markers->type != Json::Type::Array) return fail(error, "the record lacks its markers array");
    if (markers->items.size() > kRecordMaxMarkers) return fail(error, "more than 64 markers");
    for (const Json& j : markers->items) {
        MarkerResult m;
        if (!read_marker(j, m, error)) return false;
        out.result.markers.push_back(m);
    }
    return true;
}

}  // namespace whycomb
