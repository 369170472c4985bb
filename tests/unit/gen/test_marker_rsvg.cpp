// End to end through a real SVG rasteriser (rsvg-convert, Debian package librsvg2-bin, a declared
// test dependency: these tests fail without it). Our stickers and sheets print at their size in mm
// and decode as their IDs; so do files in the reference generator's format.
#include "marker_check.h"
#include "svg_parse.h"

#include "whycomb/circle_detector.h"
#include "whycomb/marker_generator.h"
#include "whycomb/necklace.h"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <unistd.h>

#include <bitset>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <locale>
#include <sstream>
#include <string>

using namespace whycomb;
namespace fs = std::filesystem;

namespace {

constexpr double kMmPerInch = 25.4;

// Writes SVG text to a scratch directory and rasterises it with rsvg-convert.
class Rasteriser {
public:
    Rasteriser() : dir_(fs::temp_directory_path() / ("whycomb-marker-rsvg-" + std::to_string(::getpid()))) {
        fs::create_directories(dir_);
    }
    ~Rasteriser() {
        std::error_code ec;
        fs::remove_all(dir_, ec);
    }
    Rasteriser(const Rasteriser&) = delete;
    Rasteriser& operator=(const Rasteriser&) = delete;

    static bool available() { return std::system("rsvg-convert --version > /dev/null 2>&1") == 0; }

    // `size_args`: rsvg-convert's size options, e.g. "-d 160 -p 160" or "-w 240 -h 240".
    cv::Mat gray(const std::string& svg, const std::string& size_args) {
        const std::string name = std::to_string(count_++);
        const fs::path in = dir_ / (name + ".svg"), out = dir_ / (name + ".png");
        std::ofstream(in) << svg;
        const std::string cmd =
            "rsvg-convert " + size_args + " -o '" + out.string() + "' '" + in.string() + "'";
        if (std::system(cmd.c_str()) != 0) return {};
        return cv::imread(out.string(), cv::IMREAD_GRAYSCALE);
    }

private:
    fs::path dir_;
    int count_ = 0;
};

ImageView view_of(const cv::Mat& m) {
    return ImageView(m.ptr<std::uint8_t>(), m.cols, m.rows, m.step);
}

#define REQUIRE_RSVG()                   \
    ASSERT_TRUE(Rasteriser::available()) \
        << "rsvg-convert not found: install librsvg2-bin (a declared test dependency)"

// A file as the reference generator (whycode_gen) writes it, from its description in
// shared/reference/whycode-method.md Sec. 6 and the lead's notes, written independently of
// marker_generator.cpp: white rect, paper circle r 899 with a thin stroke, black r 700, white
// r 420, ticks, ONE black path of triangles from the centre to radius 650 spanning the SVG
// angles -w(2i + 2 bit) .. -w(2i + 1) degrees (w = 360 / 2n, bit i of the bitset string, MSB
// first), white core r 240, the "↻ idx" text. File k.svg holds the k-th canonical word.
std::string reference_svg(int bits, int file_number) {
    const std::string s = std::bitset<32>(Necklace(bits).word(file_number)).to_string().substr(32 - bits);
    const double w = 360.0 / (2 * bits);
    std::ostringstream o;
    o.imbue(std::locale::classic());
    o << "<?xml version=\"1.0\" standalone=\"no\"?>\n"
         "<svg width=\"200mm\" height=\"200mm\" viewBox=\"0 0 1800 1800\" preserveAspectRatio=\"xMidYMid "
         "meet\" "
         "xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\">\n"
         "<rect x=\"0\" y=\"0\" width=\"1800\" height=\"1800\" style=\"fill:white\"/>\n"
         "<circle cx=\"900\" cy=\"900\" r=\"899\" style=\"fill:white;stroke:black;stroke-width:2\"/>\n"
         "<circle cx=\"900\" cy=\"900\" r=\"700\" style=\"fill:black\"/>\n"
         "<circle cx=\"900\" cy=\"900\" r=\"420\" style=\"fill:white\"/>\n"
         "<line x1=\"900\" y1=\"0\" x2=\"900\" y2=\"25\" style=\"stroke:black;stroke-width:2\"/>\n"
         "<line x1=\"900\" y1=\"1775\" x2=\"900\" y2=\"1800\" style=\"stroke:black;stroke-width:2\"/>\n"
         "<line x1=\"0\" y1=\"900\" x2=\"25\" y2=\"900\" style=\"stroke:black;stroke-width:2\"/>\n"
         "<line x1=\"1775\" y1=\"900\" x2=\"1800\" y2=\"900\" style=\"stroke:black;stroke-width:2\"/>\n"
         "<path d=\"";
    for (int i = 0; i < bits; ++i) {
        const int bit = s[static_cast<std::size_t>(i)] - '0';
        const double a1 = -w * (2 * i + 2 * bit) * M_PI / 180, a2 = -w * (2 * i + 1) * M_PI / 180;
        o << "M 900 900 L " << 900 + 650 * std::cos(a1) << " " << 900 + 650 * std::sin(a1) << " L "
          << 900 + 650 * std::cos(a2) << " " << 900 + 650 * std::sin(a2) << " Z ";
    }
    o << "\" style=\"fill:black\"/>\n"
         "<circle cx=\"900\" cy=\"900\" r=\"240\" style=\"fill:white\"/>\n"
         "<text x=\"1600\" y=\"100\" font-size=\"44\">\xE2\x86\xBB "
      << file_number << "</text>\n</svg>\n";
    return o.str();
}

// The reference's legacy WhyCon file (-l): black r 700, white r 287.
std::string reference_whycon_svg() {
    return "<?xml version=\"1.0\" standalone=\"no\"?>\n"
           "<svg width=\"200mm\" height=\"200mm\" viewBox=\"0 0 1800 1800\" "
           "xmlns=\"http://www.w3.org/2000/svg\">\n"
           "<rect x=\"0\" y=\"0\" width=\"1800\" height=\"1800\" style=\"fill:white\"/>\n"
           "<circle cx=\"900\" cy=\"900\" r=\"899\" style=\"fill:white;stroke:black;stroke-width:2\"/>\n"
           "<circle cx=\"900\" cy=\"900\" r=\"700\" style=\"fill:black\"/>\n"
           "<circle cx=\"900\" cy=\"900\" r=\"287\" style=\"fill:white\"/>\n</svg>\n";
}

}  // namespace

TEST(MarkerRsvg, OurStickersPrintAtTheirSizeInMmAndDecodeForEveryId) {
    REQUIRE_RSVG();
    Rasteriser raster;
    // 25.4 mm at 160 dpi: the black disc is exactly 160 px across.
    constexpr double kSizeMm = 25.4, kDpi = 160;
    const double px_per_mm = kDpi / kMmPerInch;
    test::Expected e;
    e.x = e.y = 0.5 * kSizeMm * 1800 / 1400 * px_per_mm - 0.5;  // tile centre, pixel-centre convention
    e.radius = 0.5 * kSizeMm * px_per_mm;
    std::vector<std::string> failures;
    double worst_angle = 0;
    int cases = 0;
    for (int bits = geometry::kMinBits; bits <= geometry::kMaxBits; ++bits) {
        DetectorParams p;
        p.bits = bits;
        CircleDetector detector(p);
        for (int id = 1; id <= Necklace(bits).count(); ++id, ++cases) {
            SvgOptions o;
            o.centre_cross = id == 2;  // the cross must not disturb the detector
            const cv::Mat img =
                raster.gray(marker_svg(MarkerFamily::WhyCode, bits, id, kSizeMm, o), "-d 160 -p 160");
            const std::string what = std::to_string(bits) + "-bit id " + std::to_string(id);
            ASSERT_FALSE(img.empty()) << what << ": rsvg-convert failed";
            e.id = id;
            const std::string f = test::check_marker(detector, view_of(img), e, what, &worst_angle);
            if (!f.empty()) failures.push_back(f);
        }
    }
    std::printf("[ info     ] worst angle error %.4f rad over %d stickers\n", worst_angle, cases);
    EXPECT_EQ(cases, 69);
    EXPECT_TRUE(failures.empty()) << failures.size() << " of " << cases << " stickers failed:\n"
                                  << test::join(failures);

    DetectorParams p;
    p.family = MarkerFamily::WhyCon;
    CircleDetector whycon(p);
    e.id = 0;
    const cv::Mat img = raster.gray(marker_svg(MarkerFamily::WhyCon, 0, 0, kSizeMm), "-d 160 -p 160");
    ASSERT_FALSE(img.empty());
    EXPECT_EQ(test::check_marker(whycon, view_of(img), e, "WhyCon"), "");
}

TEST(MarkerRsvg, ReferenceGeneratorFilesDecodeAsTheirFileNumber) {
    REQUIRE_RSVG();
    Rasteriser raster;
    // The 1800-unit tile at 240 px: black radius 700 * 240 / 1800 px.
    test::Expected e;
    e.x = e.y = 119.5;
    e.radius = 700.0 * 240 / 1800;
    std::vector<std::string> failures;
    double worst_angle = 0;
    int cases = 0;
    for (int bits = 3; bits <= 6; ++bits) {
        DetectorParams p;
        p.bits = bits;
        CircleDetector detector(p);
        for (int k = 1; k <= Necklace(bits).count(); ++k, ++cases) {
            const cv::Mat img = raster.gray(reference_svg(bits, k), "-w 240 -h 240");
            const std::string what = std::to_string(bits) + "-bit " + std::to_string(k) + ".svg";
            ASSERT_FALSE(img.empty()) << what << ": rsvg-convert failed";
            e.id = k;
            const std::string f = test::check_marker(detector, view_of(img), e, what, &worst_angle);
            if (!f.empty()) failures.push_back(f);
        }
    }
    std::printf("[ info     ] worst angle error %.4f rad over %d reference files\n", worst_angle, cases);
    EXPECT_EQ(cases, 2 + 3 + 6 + 9);
    EXPECT_TRUE(failures.empty()) << failures.size() << " of " << cases << " reference files failed:\n"
                                  << test::join(failures);

    DetectorParams p;
    p.family = MarkerFamily::WhyCon;
    CircleDetector whycon(p);
    e.id = 0;
    const cv::Mat img = raster.gray(reference_whycon_svg(), "-w 240 -h 240");
    ASSERT_FALSE(img.empty());
    EXPECT_EQ(test::check_marker(whycon, view_of(img), e, "reference WhyCon"), "");
}

TEST(MarkerRsvg, SheetStickersDecodeWhereTheSheetPlacesThem) {
    REQUIRE_RSVG();
    Rasteriser raster;
    constexpr double kSizeMm = 15, kDpi = 100;
    const double px_per_mm = kDpi / kMmPerInch, tile = kSizeMm * 1800 / 1400;
    const std::string svg = marker_sheet_svg(MarkerFamily::WhyCode, 5, {}, kSizeMm);
    const cv::Mat img = raster.gray(svg, "-d 100 -p 100");
    ASSERT_FALSE(img.empty());
    EXPECT_NEAR(img.cols, 210 * px_per_mm, 1.0);  // the page prints at A4
    EXPECT_NEAR(img.rows, 297 * px_per_mm, 1.0);

    // Where the sheet put each sticker: translate(x y) of the groups, IDs 1..6 in order.
    std::vector<test::Expected> want;
    for (const std::string& g : test::elements(svg, "g")) {
        const std::vector<double> v = test::numbers(test::attr(g, "transform"));
        if (v.size() != 3) continue;
        test::Expected e;
        e.id = static_cast<int>(want.size()) + 1;
        e.x = (v[0] + 0.5 * tile) * px_per_mm - 0.5;
        e.y = (v[1] + 0.5 * tile) * px_per_mm - 0.5;
        e.radius = 0.5 * kSizeMm * px_per_mm;
        want.push_back(e);
    }
    ASSERT_EQ(want.size(), 6u);

    DetectorParams p;
    p.bits = 5;
    p.max_markers = 16;
    CircleDetector detector(p);
    const std::vector<Detection> found = detector.detect(view_of(img));
    EXPECT_EQ(found.size(), want.size());
    for (const test::Expected& e : want) {
        int matches = 0;
        for (const Detection& d : found) {
            if (std::hypot(d.x - e.x, d.y - e.y) > 1.0) continue;
            ++matches;
            EXPECT_EQ(d.id, e.id);
            EXPECT_NEAR(std::remainder(d.angle, 2 * M_PI), 0, test::kAngleTol) << "id " << e.id;
            EXPECT_NEAR(d.radius(), e.radius, test::kRadiusTol) << "id " << e.id;
        }
        EXPECT_EQ(matches, 1) << "id " << e.id << " at (" << e.x << ", " << e.y << ")";
    }
}
