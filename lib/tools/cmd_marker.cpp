// whycomb marker: printable markers (one SVG sticker at a size in mm, a PNG at a size in px or
// at mm and dpi, or an SVG sheet of several stickers).
#include "args.h"
#include "commands.h"

#include "whycomb/marker_generator.h"
#include "whycomb/necklace.h"

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace whycomb::cli {
namespace {

constexpr double kDefaultDpi = 600;
constexpr double kMmPerInch = 25.4;

void print_help(std::FILE* f) {
    std::string counts;
    for (int b = geometry::kMinBits; b <= geometry::kMaxBits; ++b)
        counts += " " + std::to_string(b) + ":" + std::to_string(Necklace(b).count());
    std::fprintf(f,
                 "usage: whycomb marker --bits N --id K --size-mm D -o FILE.svg\n"
                 "       whycomb marker --bits N --id K (--size-px P | --size-mm D [--dpi R]) -o FILE.png\n"
                 "       whycomb marker --family whycon (--size-mm D | --size-px P) -o FILE.svg|FILE.png\n"
                 "       whycomb marker --sheet --bits N [--ids 1,2,5-7] --size-mm D -o SHEET.svg\n\n"
                 "Writes a printable marker in the reference generator's layout: the black disc, the code\n"
                 "(WhyCode) and a white paper margin to 1.284x its radius with a thin cutting circle. Every\n"
                 "size is the OUTER BLACK DIAMETER; the sticker is 1800/1400 of it across.\n\n"
                 "  --family F         whycode (default) or whycon (legacy, no ID: no --bits/--id)\n"
                 "  --bits N           WhyCode code bits, 2..8. IDs per bit count:%s\n"
                 "  --id K             the ID to write, 1..N for that bit count\n"
                 "  --hamming H        minimum Hamming distance of the ID table (default 1); must match\n"
                 "                     the tracker's, since it renumbers the IDs\n"
                 "  --size-mm D        black diameter in mm. SVG: printed exactly at 100 %% scale. PNG: the\n"
                 "                     pixel size is D at --dpi (rounded to whole pixels)\n"
                 "  --size-px P        black diameter in pixels (PNG only: SVG is sized in mm)\n"
                 "  --dpi R            PNG resolution for --size-mm, default %g; stored in the PNG (pHYs)\n"
                 "                     so that viewers print it at the right size (with --size-px: stored\n"
                 "                     only). The PNG is the whole sticker tile, 1800/1400 of the black\n"
                 "                     diameter, black 0 on white 255, anti-aliased, without cutting circle\n"
                 "  --cross            draw a thin centre cross (SVG)\n"
                 "  --no-label         leave out the \"5-bit id 3\" corner text (SVG; it scales with the\n"
                 "                     marker, legible from about 40 mm; sheets label below each sticker)\n"
                 "  -o, --output FILE  .svg or .png, by extension\n\n"
                 "sheet (SVG only):\n"
                 "  --sheet            several stickers on one page, each labelled, with a header and a\n"
                 "                     scale bar to check that the printer did not rescale\n"
                 "  --ids LIST         IDs to place, e.g. 1,2,5-7 (default: every ID of --bits)\n"
                 "  --copies C         copies of each sticker (default 1)\n"
                 "  --page P           a4 (default), a3, a5, letter, or WxH in mm (e.g. 297x210)\n"
                 "  --margin-mm M      free border of the page, default 10\n"
                 "  --gap-mm G         space between stickers, default 2\n"
                 "  --scale-bar-mm L   length of the scale bar, default 50 (0 = none)\n\n"
                 "Print SVGs at 100 %% (\"actual size\", no fit-to-page). Example:\n"
                 "  whycomb marker --bits 5 --id 3 --size-mm 20 -o queen3.svg\n",
                 counts.c_str(), kDefaultDpi);
}

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
    return s;
}

bool ends_with(const std::string& s, const std::string& tail) {
    return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

int parse_int(const std::string& s, const std::string& what) {
    std::size_t used = 0;
    int v = 0;
    try {
        v = std::stoi(s, &used);
    } catch (const std::exception&) {
        used = 0;
    }
    if (used == 0 || used != s.size()) throw std::invalid_argument(what);
    return v;
}

// "1,2,5-7" -> 1 2 5 6 7.
std::vector<int> parse_ids(const std::string& list) {
    const std::string bad = "--ids: '" + list + "' is not an ID list (e.g. 1,2,5-7)";
    std::vector<int> ids;
    std::size_t start = 0;
    while (start <= list.size()) {
        const std::size_t comma = std::min(list.find(',', start), list.size());
        const std::string item = list.substr(start, comma - start);
        const std::size_t dash = item.find('-', 1);
        if (dash == std::string::npos) {
            ids.push_back(parse_int(item, bad));
        } else {
            const int a = parse_int(item.substr(0, dash), bad), b = parse_int(item.substr(dash + 1), bad);
            if (b < a || b - a > 1000) throw std::invalid_argument(bad);
            for (int k = a; k <= b; ++k) ids.push_back(k);
        }
        start = comma + 1;
    }
    return ids;
}

void parse_page(const std::string& name, double& w, double& h) {
    struct Page {
        const char* name;
        double w, h;
    };
    static const Page kPages[] = {
        {"a3", 297, 420}, {"a4", 210, 297}, {"a5", 148, 210}, {"letter", 215.9, 279.4}};
    const std::string p = lower(name);
    for (const Page& page : kPages)
        if (p == page.name) {
            w = page.w;
            h = page.h;
            return;
        }
    const std::size_t x = p.find('x');
    try {
        std::size_t u1 = 0, u2 = 0;
        if (x != std::string::npos) {
            w = std::stod(p.substr(0, x), &u1);
            h = std::stod(p.substr(x + 1), &u2);
            if (u1 == x && u2 == p.size() - x - 1 && w > 0 && h > 0) return;
        }
    } catch (const std::exception&) {
    }
    throw std::invalid_argument("--page: '" + name + "' is not a page (a3, a4, a5, letter, or WxH in mm)");
}

void write_file(const std::string& path, const void* data, std::size_t size) {
    std::ofstream f(path, std::ios::binary);
    f.write(static_cast<const char*>(data), static_cast<std::streamsize>(size));
    if (!f) throw std::runtime_error("cannot write '" + path + "'");
}

std::uint32_t crc32(const std::uint8_t* p, std::size_t n) {
    std::uint32_t c = 0xffffffffu;
    for (std::size_t i = 0; i < n; ++i) {
        c ^= p[i];
        for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xedb88320u & (0u - (c & 1u)));
    }
    return c ^ 0xffffffffu;
}

void put_be32(std::vector<std::uint8_t>& v, std::uint32_t x) {
    for (int s = 24; s >= 0; s -= 8) v.push_back(static_cast<std::uint8_t>(x >> s));
}

// A PNG with its physical resolution: OpenCV writes no pHYs chunk, so one is inserted after
// IHDR (signature 8 bytes + IHDR 25 bytes), in pixels per metre.
void write_png(const std::string& path, const Image8& img, double dpi) {
    cv::Mat mat(img.height, img.width, CV_8UC1, const_cast<std::uint8_t*>(img.pixels.data()));
    std::vector<std::uint8_t> png;
    if (!cv::imencode(".png", mat, png)) throw std::runtime_error("cannot encode the PNG for '" + path + "'");
    constexpr std::size_t kAfterIhdr = 8 + 25;
    if (dpi > 0 && png.size() > kAfterIhdr && std::string(png.begin() + 12, png.begin() + 16) == "IHDR") {
        const auto ppm = static_cast<std::uint32_t>(std::lround(dpi / kMmPerInch * 1000));
        std::vector<std::uint8_t> chunk;
        put_be32(chunk, 9);
        for (char c : std::string("pHYs")) chunk.push_back(static_cast<std::uint8_t>(c));
        put_be32(chunk, ppm);
        put_be32(chunk, ppm);
        chunk.push_back(1);  // unit: metre
        put_be32(chunk, crc32(chunk.data() + 4, chunk.size() - 4));
        png.insert(png.begin() + kAfterIhdr, chunk.begin(), chunk.end());
    }
    write_file(path, png.data(), png.size());
}

// An integer option that must fit an int (the library checks the allowed range itself).
int int_option(const Args& args, const std::string& name, int def) {
    return static_cast<int>(args.integer(name, def, -1000000, 1000000));
}

void reject(const Args& args, const char* option, const std::string& why) {
    if (args.has(option)) throw std::invalid_argument(std::string("--") + option + " " + why);
}

// What every form of the command names: which marker, which ID table, which file.
struct Marker {
    MarkerFamily family = MarkerFamily::WhyCode;
    int bits = 0, id = 0, hamming = 1;
    std::string out;
    std::string what() const {
        return family == MarkerFamily::WhyCode ? std::to_string(bits) + "-bit id " + std::to_string(id)
                                               : "WhyCon";
    }
};

double dpi_of(const Args& args) {
    const double dpi = args.num("dpi", kDefaultDpi);
    if (!(dpi > 0) || dpi > 20000) throw std::invalid_argument("--dpi must be in (0, 20000]");
    return dpi;
}

void write_sheet(const Args& args, const Marker& m) {
    reject(args, "size-px", "does not apply to sheets: they are sized in mm (--size-mm)");
    reject(args, "id", "names one marker: give the sheet's IDs with --ids");
    reject(args, "dpi", "applies to PNG output only");
    SheetOptions opt;
    opt.min_hamming = m.hamming;
    if (args.has("page")) parse_page(args.str("page"), opt.page_width_mm, opt.page_height_mm);
    opt.margin_mm = args.num("margin-mm", opt.margin_mm);
    opt.gap_mm = args.num("gap-mm", opt.gap_mm);
    opt.scale_bar_mm = args.num("scale-bar-mm", opt.scale_bar_mm);
    opt.copies = int_option(args, "copies", opt.copies);
    opt.centre_cross = args.flag("cross");
    const std::vector<int> ids = args.has("ids") ? parse_ids(args.str("ids")) : std::vector<int>{};
    const double size_mm = args.num("size-mm", 0);
    const std::string text = marker_sheet_svg(m.family, m.bits, ids, size_mm, opt);
    write_file(m.out, text.data(), text.size());
    const std::string kind = m.family == MarkerFamily::WhyCode ? std::to_string(m.bits) + "-bit" : "WhyCon";
    std::fprintf(stderr, "wrote %s: sheet of %s markers, black diameter %g mm\n", m.out.c_str(), kind.c_str(),
                 size_mm);
}

void write_svg(const Args& args, const Marker& m) {
    reject(args, "size-px", "does not apply to SVG, which is sized in mm: use --size-mm (or write a .png)");
    reject(args, "dpi", "applies to PNG output only");
    SvgOptions opt;
    opt.min_hamming = m.hamming;
    opt.label = !args.flag("no-label");
    opt.centre_cross = args.flag("cross");
    const double size_mm = args.num("size-mm", 0);
    const std::string text = marker_svg(m.family, m.bits, m.id, size_mm, opt);
    write_file(m.out, text.data(), text.size());
    std::fprintf(stderr, "wrote %s: %s, black diameter %g mm (sticker %.2f mm)\n", m.out.c_str(),
                 m.what().c_str(), size_mm, size_mm * 1800.0 / 1400.0);
}

// --size-px as given, or --size-mm at --dpi rounded to whole pixels.
void write_png_marker(const Args& args, const Marker& m) {
    reject(args, "cross", "is drawn in SVG output only");
    double dpi = 0;  // 0: no physical size known, no pHYs
    double size_px = 0;
    if (args.has("size-mm")) {
        const double size_mm = args.num("size-mm", 0);
        if (!(size_mm > 0)) throw std::invalid_argument("--size-mm must be positive");
        dpi = dpi_of(args);
        size_px = std::round(size_mm / kMmPerInch * dpi);
    } else {
        size_px = static_cast<double>(args.integer("size-px", 0));
        if (args.has("dpi")) dpi = dpi_of(args);
    }
    if (!(size_px >= 1 && size_px <= 20000)) {
        std::ostringstream msg;
        msg << "the black diameter must be 1..20000 px, got " << size_px << " px";
        if (args.has("size-mm")) msg << " (" << args.str("size-mm") << " mm at " << dpi << " dpi)";
        throw std::invalid_argument(msg.str());
    }
    const int px = static_cast<int>(size_px);
    const Image8 img = marker_image(m.family, m.bits, m.id, px, m.hamming);
    write_png(m.out, img, dpi);
    if (dpi > 0)
        std::fprintf(stderr, "wrote %s: %s, black diameter %d px = %.3f mm at %g dpi, image %dx%d px\n",
                     m.out.c_str(), m.what().c_str(), px, px * kMmPerInch / dpi, dpi, img.width, img.height);
    else
        std::fprintf(stderr, "wrote %s: %s, black diameter %d px, image %dx%d px\n", m.out.c_str(),
                     m.what().c_str(), px, img.width, img.height);
}

}  // namespace

int cmd_marker(int argc, char** argv) {
    Args args(argc, argv,
              {"family", "bits", "id", "hamming", "size-mm", "size-px", "dpi", "output", "ids", "copies",
               "page", "margin-mm", "gap-mm", "scale-bar-mm"},
              {"sheet", "cross", "no-label"});
    if (args.help()) {
        print_help(stdout);
        return 0;
    }
    if (!args.positional().empty())
        throw std::invalid_argument("unexpected argument '" + args.positional().front() + "' (see --help)");
    Marker m;
    if (!args.has("output"))
        throw std::invalid_argument("give the output file with -o FILE.svg or -o FILE.png");
    m.out = args.str("output");
    const bool svg = ends_with(lower(m.out), ".svg"), png = ends_with(lower(m.out), ".png");
    if (!svg && !png) throw std::invalid_argument("the output must end in .svg or .png, got '" + m.out + "'");
    if (!parse_family(args.str("family", "whycode"), m.family))
        throw std::invalid_argument("--family must be whycode or whycon, got '" + args.str("family") + "'");
    const bool sheet = args.flag("sheet");
    m.hamming = int_option(args, "hamming", 1);
    if (m.family == MarkerFamily::WhyCode) {
        if (!args.has("bits")) throw std::invalid_argument("--bits is required for WhyCode markers (2..8)");
        m.bits = int_option(args, "bits", 0);
        if (!sheet) {
            if (!args.has("id")) throw std::invalid_argument("--id is required (or --sheet for several IDs)");
            m.id = int_option(args, "id", 0);
        }
        check_marker_id(m.family, m.bits, sheet ? 1 : m.id, m.hamming);
    } else {
        for (const char* o : {"bits", "id", "ids", "hamming"})
            reject(args, o, "has no meaning for --family whycon");
    }
    if (args.has("size-mm") == args.has("size-px"))
        throw std::invalid_argument("give exactly one of --size-mm (black diameter in mm) and --size-px");

    if (sheet) {
        if (!svg) throw std::invalid_argument("--sheet writes SVG only (a page at an exact size in mm)");
        write_sheet(args, m);
        return 0;
    }
    for (const char* o : {"ids", "copies", "page", "margin-mm", "gap-mm", "scale-bar-mm"})
        reject(args, o, "applies to --sheet only");
    if (svg)
        write_svg(args, m);
    else
        write_png_marker(args, m);
    return 0;
}

}  // namespace whycomb::cli
