#include "whycomb/marker_generator.h"

#include "whycomb/marker_renderer.h"
#include "whycomb/necklace.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iomanip>
#include <locale>
#include <sstream>
#include <stdexcept>

namespace whycomb {
namespace {

// The reference generator's units (whycode_gen): an 1800-unit tile, black radius 700.
constexpr double kTile = 1800;
constexpr double kCentre = 900;
constexpr double kPaperR = 899;
constexpr double kBlackR = 700;
constexpr double kTeethR = 420;
constexpr double kWedgeR = 650;  // wedge triangles reach past the teeth, into the black ring
constexpr double kCoreR = 240;
constexpr double kWhyConR = 287;
constexpr double kLabelFont = 44;
// 25-unit ticks at the tile's edge midpoints, and a centre cross of +-120 units (inside the core).
constexpr const char* kTicks = "M900 0V25M900 1775V1800M0 900H25M1775 900H1800";
constexpr const char* kCross = "M780 900H1020M900 780V1020";
constexpr int kMaxImagePx = 20000;

// The tile is this many times the black diameter.
constexpr double kTilePerDiameter = kTile / (2 * kBlackR);

// Numbers for SVG: fixed point in the C locale whatever the host set, trailing zeros dropped.
std::string num(double v, int decimals = 4) {
    std::ostringstream s;
    s.imbue(std::locale::classic());
    s << std::fixed << std::setprecision(decimals) << v;
    std::string t = s.str();
    if (t.find('.') != std::string::npos) {
        t.erase(t.find_last_not_of('0') + 1);
        if (t.back() == '.') t.pop_back();
    }
    return t == "-0" ? "0" : t;
}

void check_size_mm(double size_mm) {
    if (!(size_mm > 0) || !std::isfinite(size_mm))
        throw std::invalid_argument("size must be a positive number of mm, got " + num(size_mm));
}

std::uint32_t word_of(MarkerFamily family, int bits, int id, int min_hamming) {
    check_marker_id(family, bits, id, min_hamming);
    return family == MarkerFamily::WhyCode ? Necklace(bits, min_hamming).word(id) : 0u;
}

// What surrounds the marker itself, in tile units.
struct StickerStyle {
    bool guide = true;
    bool cross = false;
    double stroke = 2;  // guide and cross width
    std::string label;  // empty = none
};

std::string circle(double r, const char* fill, const std::string& extra = "") {
    return "<circle cx=\"" + num(kCentre) + "\" cy=\"" + num(kCentre) + "\" r=\"" + num(r) + "\" fill=\"" +
           fill + "\"" + extra + "/>\n";
}

// The code wedges of Sec. 6 of the reference notes: bit i (MSB first) is a triangle from the
// centre spanning the SVG angles -w(2i + 2 bit) .. -w(2i + 1), w = 360/(2n) degrees. Negative
// SVG angles turn from +x towards -y, as marker_geometry.h counts the cells. One path, so that
// neighbouring wedges leave no anti-aliasing seam.
std::string wedge_path(int bits, std::uint32_t word) {
    const double w = M_PI / bits;
    std::string d;
    for (int i = 0; i < bits; ++i) {
        const int bit = static_cast<int>((word >> (bits - 1 - i)) & 1u);
        const double a1 = -w * (2 * i + 2 * bit), a2 = -w * (2 * i + 1);
        d += "M" + num(kCentre) + " " + num(kCentre) + "L" + num(kCentre + kWedgeR * std::cos(a1)) + " " +
             num(kCentre + kWedgeR * std::sin(a1)) + "L" + num(kCentre + kWedgeR * std::cos(a2)) + " " +
             num(kCentre + kWedgeR * std::sin(a2)) + "Z";
    }
    return "<path d=\"" + d + "\" fill=\"#000\"/>\n";
}

// The sticker in tile units, (0,0)-(1800,1800), without the tile background.
std::string sticker_body(MarkerFamily family, int bits, std::uint32_t word, const StickerStyle& style) {
    const std::string stroke = num(style.stroke);
    std::string o;
    o += circle(kPaperR, "#fff", style.guide ? " stroke=\"#000\" stroke-width=\"" + stroke + "\"" : "");
    if (style.guide)
        o += std::string("<path d=\"") + kTicks + "\" fill=\"none\" stroke=\"#000\" stroke-width=\"" +
             stroke + "\"/>\n";
    o += circle(kBlackR, "#000");
    if (family == MarkerFamily::WhyCode) {
        o += circle(kTeethR, "#fff");
        o += wedge_path(bits, word);
        o += circle(kCoreR, "#fff");
    } else {
        o += circle(kWhyConR, "#fff");
    }
    if (style.cross) {
        // Capped so that on tiny markers a 0.1 mm line does not swallow the core.
        const std::string cw = num(std::min(style.stroke, 16.0));
        o += std::string("<path d=\"") + kCross + "\" fill=\"none\" stroke=\"#000\" stroke-width=\"" + cw +
             "\"/>\n";
    }
    if (!style.label.empty())
        o += "<text x=\"1790\" y=\"70\" font-family=\"sans-serif\" font-size=\"" + num(kLabelFont) +
             "\" text-anchor=\"end\" fill=\"#000\">" + style.label + "</text>\n";
    return o;
}

// Guide stroke in tile units for a marker of size_mm: the requested mm, kept inside the margin.
double guide_stroke_units(double guide_width_mm, double size_mm) {
    if (!(guide_width_mm > 0) || !std::isfinite(guide_width_mm))
        throw std::invalid_argument("guide width must be a positive number of mm, got " +
                                    num(guide_width_mm));
    return std::min(guide_width_mm * 2 * kBlackR / size_mm, 40.0);
}

std::string family_title(MarkerFamily family, int bits) {
    return family == MarkerFamily::WhyCode ? "WhyCode " + std::to_string(bits) + "-bit" : "WhyCon";
}

std::string id_list(const std::vector<int>& ids, int count) {
    bool all = static_cast<int>(ids.size()) == count;
    for (std::size_t i = 0; all && i < ids.size(); ++i) all = ids[i] == static_cast<int>(i) + 1;
    if (all) return count == 1 ? "ID 1" : "IDs 1-" + std::to_string(count);
    std::string s = ids.size() == 1 ? "ID " : "IDs ";
    for (std::size_t i = 0; i < ids.size(); ++i) s += (i ? ", " : "") + std::to_string(ids[i]);
    return s;
}

// Text width estimate for a sans-serif font (no font metrics here): keeps lines on the page.
double fit_font(double wanted, double width, std::size_t chars) {
    return std::min(wanted, width / (0.55 * static_cast<double>(std::max<std::size_t>(chars, 1))));
}

std::string text(double x, double y, double font, const char* anchor, const std::string& s) {
    return "<text x=\"" + num(x) + "\" y=\"" + num(y) + "\" font-family=\"sans-serif\" font-size=\"" +
           num(font, 3) + "\" text-anchor=\"" + anchor + "\" fill=\"#000\">" + s + "</text>\n";
}

// Alternating 10 mm (or 1 mm) black and white blocks in a thin frame, numbered below.
std::string scale_bar(double x, double y, double length_mm, double stroke_mm) {
    constexpr double kHeight = 2, kFont = 2.5;
    const double step = length_mm >= 10 ? 10 : 1;
    std::string o = "<g>\n";
    o += "<rect x=\"" + num(x) + "\" y=\"" + num(y) + "\" width=\"" + num(length_mm, 6) + "\" height=\"" +
         num(kHeight) + "\" fill=\"#fff\" stroke=\"#000\" stroke-width=\"" + num(stroke_mm) + "\"/>\n";
    int k = 0;
    for (double a = 0; a < length_mm - 1e-9; a += step, ++k) {
        const double b = std::min(a + step, length_mm);
        if (k % 2 == 0)
            o += "<rect x=\"" + num(x + a, 6) + "\" y=\"" + num(y) + "\" width=\"" + num(b - a, 6) +
                 "\" height=\"" + num(kHeight) + "\" fill=\"#000\"/>\n";
        if (k == 0 || step == 10) o += text(x + a, y + kHeight + kFont + 0.5, kFont, "middle", num(a, 3));
    }
    o += text(x + length_mm, y + kHeight + kFont + 0.5, kFont, "middle", num(length_mm, 3) + " mm");
    return o + "</g>\n";
}

// Where a sheet's stickers go, mm: a header, rows of stickers each with its label underneath,
// the scale bar at the bottom; the used columns are centred.
struct SheetLayout {
    static constexpr double kHeaderH = 11, kFooterH = 9;
    double width = 0;  // printable width
    double tile = 0, label_font = 0, cell_h = 0, gap = 0, x0 = 0, top = 0;
    int cols = 0;

    // Throws when `need` stickers do not fit, saying how many would.
    SheetLayout(double size_mm, long long need, const SheetOptions& opt) {
        const double W = opt.page_width_mm, H = opt.page_height_mm, m = opt.margin_mm;
        gap = opt.gap_mm;
        if (!(W > 0) || !(H > 0) || !std::isfinite(W) || !std::isfinite(H))
            throw std::invalid_argument("page size must be positive, got " + num(W) + " x " + num(H) + " mm");
        if (!(m >= 0) || !(gap >= 0) || !std::isfinite(m) || !std::isfinite(gap))
            throw std::invalid_argument("margin and gap must be 0 mm or more");
        width = W - 2 * m;
        if (!(opt.scale_bar_mm >= 0) || opt.scale_bar_mm > width)
            throw std::invalid_argument("scale bar must be 0.." + num(std::max(width, 0.0)) +
                                        " mm (the printable width), got " + num(opt.scale_bar_mm));
        tile = size_mm * kTilePerDiameter;
        label_font = std::clamp(0.22 * tile, 1.2, 3.0);
        cell_h = tile + 1.4 * label_font;
        top = m + kHeaderH;
        const double height = H - m - kFooterH - top;
        cols = width >= tile ? static_cast<int>((width + gap) / (tile + gap)) : 0;
        const int rows = height >= cell_h ? static_cast<int>((height + gap) / (cell_h + gap)) : 0;
        if (cols * rows == 0)
            throw std::invalid_argument("a " + num(size_mm) + " mm marker (" + num(tile, 1) +
                                        " mm with its margin) does not fit on a " + num(W) + " x " + num(H) +
                                        " mm page with " + num(m) + " mm margins");
        if (need > static_cast<long long>(cols) * rows)
            throw std::invalid_argument(
                "the page holds " + std::to_string(cols * rows) + " stickers of " + num(size_mm) + " mm (" +
                std::to_string(cols) + " x " + std::to_string(rows) + "), " + std::to_string(need) +
                " were asked: use a smaller size, fewer IDs or copies, or a larger page");
        const long long used = std::min<long long>(cols, need);
        x0 = m + 0.5 * (width - (used * tile + (used - 1) * gap));
    }
    // Top-left corner of sticker k's tile.
    double x(int k) const { return x0 + (k % cols) * (tile + gap); }
    double y(int k) const { return top + (k / cols) * (cell_h + gap); }
};

std::string sheet_title(MarkerFamily family, int bits, const std::vector<int>& ids, int count,
                        int min_hamming, double size_mm) {
    std::string t = family_title(family, bits) + " markers, ";
    if (family == MarkerFamily::WhyCode) {
        t += id_list(ids, count);
        if (min_hamming > 1) t += " (min Hamming " + std::to_string(min_hamming) + ")";
        t += ", ";
    }
    return t + "black diameter " + num(size_mm, 3) + " mm";
}

const char* kSvgHead = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";

}  // namespace

void check_marker_id(MarkerFamily family, int bits, int id, int min_hamming) {
    if (family != MarkerFamily::WhyCode) return;
    if (bits < geometry::kMinBits || bits > geometry::kMaxBits)
        throw std::invalid_argument("bits must be " + std::to_string(geometry::kMinBits) + ".." +
                                    std::to_string(geometry::kMaxBits) + ", got " + std::to_string(bits));
    if (min_hamming < 1 || min_hamming > bits)
        throw std::invalid_argument("minimum Hamming distance must be 1.." + std::to_string(bits) + " for " +
                                    std::to_string(bits) + " bits, got " + std::to_string(min_hamming));
    const int count = Necklace(bits, min_hamming).count();
    if (id < 1 || id > count) {
        std::string table = std::to_string(bits) + " bits";
        if (min_hamming > 1) table += " at minimum Hamming distance " + std::to_string(min_hamming);
        const std::string allowed = count == 1 ? "only ID 1" : "IDs 1.." + std::to_string(count);
        throw std::invalid_argument("id " + std::to_string(id) + " is out of range: " + table + " give " +
                                    allowed);
    }
}

std::string marker_svg(MarkerFamily family, int bits, int id, double size_mm, const SvgOptions& options) {
    check_size_mm(size_mm);
    const std::uint32_t word = word_of(family, bits, id, options.min_hamming);
    StickerStyle style;
    style.guide = options.cutting_guide;
    style.cross = options.centre_cross;
    style.stroke = guide_stroke_units(options.guide_width_mm, size_mm);
    if (options.label)
        style.label = family == MarkerFamily::WhyCode ? std::to_string(bits) + "-bit id " + std::to_string(id)
                                                      : "WhyCon";
    const std::string side = num(size_mm * kTilePerDiameter, 6);
    std::string o = kSvgHead;
    o += "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" + side + "mm\" height=\"" +
         side + "mm\" viewBox=\"0 0 1800 1800\" preserveAspectRatio=\"xMidYMid meet\">\n";
    o += "<title>" + family_title(family, bits) +
         (family == MarkerFamily::WhyCode ? " id " + std::to_string(id) : "") + ", black diameter " +
         num(size_mm, 6) + " mm</title>\n";
    o += "<rect width=\"1800\" height=\"1800\" fill=\"#fff\"/>\n";
    o += sticker_body(family, bits, word, style);
    return o + "</svg>\n";
}

std::string marker_sheet_svg(MarkerFamily family, int bits, const std::vector<int>& ids_in, double size_mm,
                             const SheetOptions& opt) {
    check_size_mm(size_mm);
    std::vector<int> ids = ids_in;
    int count = 1;
    if (family == MarkerFamily::WhyCode) {
        check_marker_id(family, bits, 1, opt.min_hamming);
        count = Necklace(bits, opt.min_hamming).count();
        if (ids.empty())
            for (int k = 1; k <= count; ++k) ids.push_back(k);
        for (int id : ids) check_marker_id(family, bits, id, opt.min_hamming);
    } else {
        if (!ids.empty()) throw std::invalid_argument("WhyCon markers carry no ID: give copies, not ids");
        ids.push_back(0);
    }
    if (opt.copies < 1)
        throw std::invalid_argument("copies must be at least 1, got " + std::to_string(opt.copies));
    const SheetLayout layout(size_mm, static_cast<long long>(ids.size()) * opt.copies, opt);

    StickerStyle style;
    style.cross = opt.centre_cross;
    style.stroke = guide_stroke_units(opt.guide_width_mm, size_mm);
    const std::string scale = num(size_mm / (2 * kBlackR), 10);
    const Necklace necklace(family == MarkerFamily::WhyCode ? bits : geometry::kMinBits, opt.min_hamming);
    const double W = opt.page_width_mm, H = opt.page_height_mm, m = opt.margin_mm;
    const std::string title = sheet_title(family, bits, ids, count, opt.min_hamming, size_mm);
    const std::string note = opt.scale_bar_mm > 0
                                 ? "Print at 100 % (no fit-to-page): the bar below must measure " +
                                       num(opt.scale_bar_mm, 3) + " mm. Cut along the thin circles."
                                 : "Print at 100 % (no fit-to-page). Cut along the thin circles.";

    std::string o = kSvgHead;
    o += "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" + num(W, 6) + "mm\" height=\"" +
         num(H, 6) + "mm\" viewBox=\"0 0 " + num(W, 6) + " " + num(H, 6) + "\">\n";
    o += "<title>" + title + "</title>\n";
    o += "<rect width=\"" + num(W, 6) + "\" height=\"" + num(H, 6) + "\" fill=\"#fff\"/>\n";
    o += text(m, m + 4, fit_font(4, layout.width, title.size()), "start", title);
    o += text(m, m + 8.5, fit_font(2.8, layout.width, note.size()), "start", note);
    int k = 0;
    for (int id : ids)
        for (int c = 0; c < opt.copies; ++c, ++k) {
            const double x = layout.x(k), y = layout.y(k);
            const std::uint32_t word = family == MarkerFamily::WhyCode ? necklace.word(id) : 0u;
            o += "<g transform=\"translate(" + num(x, 6) + " " + num(y, 6) + ") scale(" + scale + ")\">\n";
            o += sticker_body(family, bits, word, style);
            o += "</g>\n";
            if (family == MarkerFamily::WhyCode)
                o += text(x + 0.5 * layout.tile, y + layout.tile + 1.1 * layout.label_font, layout.label_font,
                          "middle", "id " + std::to_string(id));
        }
    if (opt.scale_bar_mm > 0) o += scale_bar(m, H - m - SheetLayout::kFooterH + 3, opt.scale_bar_mm, 0.1);
    return o + "</svg>\n";
}

Image8 marker_image(MarkerFamily family, int bits, int id, int size_px, int min_hamming) {
    const std::uint32_t word = word_of(family, bits, id, min_hamming);
    if (size_px < 1 || size_px > kMaxImagePx)
        throw std::invalid_argument("size must be 1.." + std::to_string(kMaxImagePx) + " px, got " +
                                    std::to_string(size_px));
    const int side = std::max(1, static_cast<int>(std::lround(size_px * kTilePerDiameter)));
    Canvas canvas(side, side, 255.f);
    MarkerPose pose;
    pose.x = pose.y = 0.5 * (side - 1);
    pose.radius = 0.5 * size_px;
    MarkerLook look;
    look.family = family;
    look.bits = family == MarkerFamily::WhyCode ? bits : geometry::kMinBits;
    look.word = word;
    look.black = 0;
    look.white = 255;
    // 16 samples a pixel: edges to 1/32 px, and a 600 dpi sheet-sized marker still takes seconds.
    draw_marker(canvas, pose, look, 4);
    return to_image8(canvas);
}

}  // namespace whycomb
