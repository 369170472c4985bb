// marker_svg() and marker_sheet_svg(): the geometry read back from the SVG text is the reference
// generator's, at exactly the size asked, and paints the same code as marker_geometry.h.
#include "svg_parse.h"

#include "whycomb/marker_generator.h"
#include "whycomb/necklace.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

using namespace whycomb;
using test::attr;
using test::elements;
using test::number;
using test::numbers;

namespace {

template <class F>
std::string error_of(F f) {
    try {
        f();
    } catch (const std::invalid_argument& e) {
        return e.what();
    }
    return "";
}

struct Circle {
    double cx, cy, r;
    std::string fill;
};

std::vector<Circle> circles(const std::string& svg) {
    std::vector<Circle> out;
    for (const std::string& e : elements(svg, "circle"))
        out.push_back({number(attr(e, "cx")), number(attr(e, "cy")), number(attr(e, "r")), attr(e, "fill")});
    return out;
}

// The filled black path: the code wedges (the ticks and the cross are stroked, not filled).
std::string wedge_path(const std::string& svg) {
    for (const std::string& e : elements(svg, "path"))
        if (attr(e, "fill") == "#000") return attr(e, "d");
    return "";
}

struct Triangle {
    double x[3], y[3];
    bool contains(double px, double py) const {
        double s[3];
        for (int k = 0; k < 3; ++k) {
            const int n = (k + 1) % 3;
            s[k] = (x[n] - x[k]) * (py - y[k]) - (y[n] - y[k]) * (px - x[k]);
        }
        return (s[0] >= 0 && s[1] >= 0 && s[2] >= 0) || (s[0] <= 0 && s[1] <= 0 && s[2] <= 0);
    }
};

// "M x y L x y L x y Z" repeated.
std::vector<Triangle> triangles(const std::string& d) {
    const std::vector<double> v = numbers(d);
    std::vector<Triangle> out;
    for (std::size_t i = 0; i + 6 <= v.size(); i += 6)
        out.push_back({{v[i], v[i + 2], v[i + 4]}, {v[i + 1], v[i + 3], v[i + 5]}});
    EXPECT_EQ(v.size() % 6, 0u) << d;
    return out;
}

// The filled shapes of an SVG in document order: circles and the wedge triangles.
struct Layer {
    std::vector<Circle> circle;  // one, or none for a path
    std::vector<Triangle> triangles;
    double value = 1;  // 0 black, 1 white
};

std::vector<Layer> scene(const std::string& svg) {
    std::vector<Layer> out;
    for (std::size_t p = svg.find('<'); p != std::string::npos; p = svg.find('<', p + 1)) {
        const std::string e = svg.substr(p, svg.find('>', p) - p + 1);
        Layer l;
        l.value = attr(e, "fill") == "#000" ? 0 : 1;
        if (e.rfind("<circle ", 0) == 0)
            l.circle.push_back(
                {number(attr(e, "cx")), number(attr(e, "cy")), number(attr(e, "r")), attr(e, "fill")});
        else if (e.rfind("<path ", 0) == 0 && attr(e, "fill") == "#000")
            l.triangles = triangles(attr(e, "d"));
        else
            continue;
        out.push_back(l);
    }
    return out;
}

// The colour painted at (x, y), tile units, by the painter's model.
double paint(const std::vector<Layer>& layers, double x, double y) {
    double value = 1;  // the tile background
    for (const Layer& l : layers) {
        bool inside = false;
        for (const Circle& c : l.circle) inside |= std::hypot(x - c.cx, y - c.cy) <= c.r;
        for (const Triangle& t : l.triangles) inside |= t.contains(x, y);
        if (inside) value = l.value;
    }
    return value;
}

}  // namespace

TEST(MarkerSvg, PrintsTheBlackDiscAtExactlyTheAskedSizeInMm) {
    for (double size : {3.0, 20.0, 25.4, 122.0, 155.5555, 200.0}) {
        const std::string svg = marker_svg(MarkerFamily::WhyCode, 5, 3, size);
        const std::string root = elements(svg, "svg").at(0);
        ASSERT_EQ(attr(root, "viewBox"), "0 0 1800 1800");
        ASSERT_EQ(attr(root, "width").substr(attr(root, "width").size() - 2), "mm");
        const double width_mm = number(attr(root, "width")), height_mm = number(attr(root, "height"));
        EXPECT_EQ(width_mm, height_mm);
        const double mm_per_unit = width_mm / 1800;
        bool found = false;
        for (const Circle& c : circles(svg))
            if (c.fill == "#000") {
                EXPECT_NEAR(2 * c.r * mm_per_unit, size, 1e-5) << "size " << size;
                found = true;
            }
        EXPECT_TRUE(found);
    }
}

TEST(MarkerSvg, HasTheReferenceRadiiCentredOnTheTile) {
    const std::vector<Circle> code = circles(marker_svg(MarkerFamily::WhyCode, 6, 4, 20));
    ASSERT_EQ(code.size(), 4u);
    const double radii[] = {899, 700, 420, 240};
    const char* fills[] = {"#fff", "#000", "#fff", "#fff"};
    for (std::size_t i = 0; i < 4; ++i) {
        EXPECT_EQ(code[i].cx, 900);
        EXPECT_EQ(code[i].cy, 900);
        EXPECT_EQ(code[i].r, radii[i]);
        EXPECT_EQ(code[i].fill, fills[i]);
    }
    EXPECT_DOUBLE_EQ(code[0].r / code[1].r, geometry::kPaperRadius);
    EXPECT_DOUBLE_EQ(code[2].r / code[1].r, geometry::kTeethOuterRadius);
    EXPECT_DOUBLE_EQ(code[3].r / code[1].r, geometry::kCoreRadius);

    const std::string whycon_svg = marker_svg(MarkerFamily::WhyCon, 0, 0, 20);
    const std::vector<Circle> whycon = circles(whycon_svg);
    ASSERT_EQ(whycon.size(), 3u);
    EXPECT_EQ(whycon[1].r, 700);
    EXPECT_EQ(whycon[2].r, 287);
    EXPECT_EQ(whycon[2].fill, "#fff");
    EXPECT_DOUBLE_EQ(whycon[2].r / whycon[1].r, geometry::kWhyConInnerRadius);
    EXPECT_EQ(wedge_path(whycon_svg), "");
}

TEST(MarkerSvg, WedgesAreTheReferenceTrianglesOfEveryCode) {
    for (int bits = geometry::kMinBits; bits <= geometry::kMaxBits; ++bits) {
        const Necklace necklace(bits);
        const double w = M_PI / bits;
        for (int id = 1; id <= necklace.count(); ++id) {
            const std::vector<Triangle> ts =
                triangles(wedge_path(marker_svg(MarkerFamily::WhyCode, bits, id, 20)));
            ASSERT_EQ(static_cast<int>(ts.size()), bits) << bits << "-bit id " << id;
            for (int i = 0; i < bits; ++i) {
                const int bit = (necklace.word(id) >> (bits - 1 - i)) & 1u;
                const Triangle& t = ts[static_cast<std::size_t>(i)];
                EXPECT_EQ(t.x[0], 900);
                EXPECT_EQ(t.y[0], 900);
                // SVG angles -w(2i + 2 bit) and -w(2i + 1), radius 650.
                const double a[2] = {-w * (2 * i + 2 * bit), -w * (2 * i + 1)};
                for (int k = 0; k < 2; ++k) {
                    EXPECT_NEAR(t.x[k + 1], 900 + 650 * std::cos(a[k]), 1e-4);
                    EXPECT_NEAR(t.y[k + 1], 900 + 650 * std::sin(a[k]), 1e-4);
                }
            }
        }
    }
}

TEST(MarkerSvg, PaintsTheSameMarkerAsMarkerGeometry) {
    // Away from edges (1.5 units radially, 5% of a half-cell angularly) the SVG's painted colour
    // equals marker_reflectance() everywhere, for every code.
    const double edges[] = {240, 420, 700, 899};
    for (int bits = geometry::kMinBits; bits <= geometry::kMaxBits; ++bits) {
        const Necklace necklace(bits);
        const double w = M_PI / bits;
        for (int id = 1; id <= necklace.count(); ++id) {
            const std::vector<Layer> layers = scene(marker_svg(MarkerFamily::WhyCode, bits, id, 20));
            int mismatches = 0;
            for (double r = 5; r < 895; r += 10) {
                bool near_edge = false;
                for (double e : edges) near_edge |= std::abs(r - e) < 1.5;
                if (near_edge) continue;
                for (int j = 0; j < 2 * bits; ++j)
                    for (double f : {0.05, 0.3, 0.5, 0.7, 0.95}) {
                        const double psi = (j + f) * w;  // from +x towards -y
                        const double u = r / 700 * std::cos(psi), v = -r / 700 * std::sin(psi);
                        const double want =
                            marker_reflectance(MarkerFamily::WhyCode, bits, necklace.word(id), u, v);
                        mismatches += paint(layers, 900 + 700 * u, 900 + 700 * v) != want;
                    }
            }
            EXPECT_EQ(mismatches, 0) << bits << "-bit id " << id;
        }
    }
}

TEST(MarkerSvg, LabelCrossAndCuttingGuideAreOptions) {
    const std::string plain = marker_svg(MarkerFamily::WhyCode, 5, 3, 20);
    ASSERT_EQ(test::texts(plain).size(), 1u);
    EXPECT_EQ(test::texts(plain)[0], "5-bit id 3");
    EXPECT_NE(elements(plain, "circle")[0].find("stroke=\"#000\""), std::string::npos);  // cutting circle
    // 0.1 mm guide on a 20 mm marker = 0.1 * 1400 / 20 units.
    EXPECT_NEAR(number(attr(elements(plain, "circle")[0], "stroke-width")), 7, 1e-9);
    EXPECT_EQ(elements(plain, "path").size(), 2u);  // ticks + wedges

    SvgOptions o;
    o.label = false;
    o.cutting_guide = false;
    o.centre_cross = true;
    const std::string other = marker_svg(MarkerFamily::WhyCode, 5, 3, 20, o);
    EXPECT_TRUE(test::texts(other).empty());
    EXPECT_EQ(elements(other, "circle")[0].find("stroke"), std::string::npos);
    ASSERT_EQ(elements(other, "path").size(), 2u);  // wedges + cross
    EXPECT_EQ(attr(elements(other, "path")[1], "d"), "M780 900H1020M900 780V1020");
    EXPECT_EQ(wedge_path(other), wedge_path(plain));
}

TEST(MarkerSvg, RejectsBadArgumentsSayingWhatIsAllowed) {
    EXPECT_EQ(error_of([] { marker_svg(MarkerFamily::WhyCode, 3, 4, 20); }),
              "id 4 is out of range: 3 bits give IDs 1..2");
    EXPECT_EQ(error_of([] { marker_svg(MarkerFamily::WhyCode, 8, 31, 20); }),
              "id 31 is out of range: 8 bits give IDs 1..30");
    EXPECT_EQ(error_of([] { marker_svg(MarkerFamily::WhyCode, 9, 1, 20); }), "bits must be 2..8, got 9");
    EXPECT_EQ(error_of([] { marker_svg(MarkerFamily::WhyCode, 5, 1, 0); }),
              "size must be a positive number of mm, got 0");
    EXPECT_EQ(error_of([] { marker_svg(MarkerFamily::WhyCode, 5, 1, -2.5); }),
              "size must be a positive number of mm, got -2.5");
    EXPECT_NE(
        error_of([] { marker_svg(MarkerFamily::WhyCode, 5, 1, std::numeric_limits<double>::quiet_NaN()); }),
        "");
    EXPECT_NE(
        error_of([] { marker_svg(MarkerFamily::WhyCode, 5, 1, std::numeric_limits<double>::infinity()); }),
        "");
    EXPECT_EQ(error_of([] { marker_svg(MarkerFamily::WhyCon, 0, 0, 20); }), "");
}

TEST(MarkerSheet, LaysOutEveryIdAtTheExactSizeInsideTheMargins) {
    const double size = 20, tile = size * 1800 / 1400;
    const std::string svg = marker_sheet_svg(MarkerFamily::WhyCode, 5, {}, size);
    const std::string root = elements(svg, "svg").at(0);
    EXPECT_EQ(attr(root, "width"), "210mm");
    EXPECT_EQ(attr(root, "height"), "297mm");
    EXPECT_EQ(attr(root, "viewBox"), "0 0 210 297");
    const std::vector<std::string> groups = elements(svg, "g");
    std::vector<std::array<double, 2>> corners;
    for (const std::string& g : groups) {
        const std::string t = attr(g, "transform");
        if (t.empty()) continue;                   // the scale bar
        const std::vector<double> v = numbers(t);  // translate(x y) scale(s)
        ASSERT_EQ(v.size(), 3u) << t;
        EXPECT_NEAR(v[2] * 1400, size, 1e-6);
        EXPECT_GE(v[0], 10 - 1e-9);
        EXPECT_LE(v[0] + tile, 200 + 1e-9);
        EXPECT_GE(v[1], 10 - 1e-9);
        EXPECT_LE(v[1] + tile, 287 + 1e-9);
        corners.push_back({v[0], v[1]});
    }
    ASSERT_EQ(corners.size(), 6u);
    for (std::size_t i = 0; i < corners.size(); ++i)
        for (std::size_t j = 0; j < i; ++j)
            EXPECT_TRUE(std::abs(corners[i][0] - corners[j][0]) >= tile + 2 - 1e-5 ||
                        std::abs(corners[i][1] - corners[j][1]) >= tile + 2 - 1e-5);
    // Each ID's own wedges are on the sheet, and its label.
    for (int id = 1; id <= 6; ++id) {
        EXPECT_NE(svg.find(wedge_path(marker_svg(MarkerFamily::WhyCode, 5, id, size))), std::string::npos);
        EXPECT_NE(std::find(test::texts(svg).begin(), test::texts(svg).end(), "id " + std::to_string(id)),
                  test::texts(svg).end());
    }
    // The scale bar: a 50 mm frame with black blocks 0-10, 20-30, 40-50.
    double frame = 0, black = 0;
    for (const std::string& r : elements(svg, "rect")) {
        const double width = number(attr(r, "width"));
        if (!attr(r, "stroke").empty())
            frame = width;
        else if (attr(r, "fill") == "#000")
            black += width;
    }
    EXPECT_NEAR(frame, 50, 1e-9);
    EXPECT_NEAR(black, 30, 1e-9);
    EXPECT_NE(svg.find(">50 mm</text>"), std::string::npos);
}

TEST(MarkerSheet, TakesIdListsCopiesPagesAndWhyCon) {
    SheetOptions o;
    o.copies = 3;
    o.page_width_mm = 100;
    o.page_height_mm = 150;
    o.scale_bar_mm = 30;
    const std::string svg = marker_sheet_svg(MarkerFamily::WhyCode, 5, {2, 5}, 10, o);
    EXPECT_EQ(attr(elements(svg, "svg")[0], "viewBox"), "0 0 100 150");
    int twos = 0, fives = 0;
    for (const std::string& t : test::texts(svg)) {
        twos += t == "id 2";
        fives += t == "id 5";
    }
    EXPECT_EQ(twos, 3);
    EXPECT_EQ(fives, 3);

    SheetOptions w;
    w.copies = 4;
    const std::string whycon = marker_sheet_svg(MarkerFamily::WhyCon, 0, {}, 30, w);
    EXPECT_EQ(elements(whycon, "g").size(), 4u);  // the stickers (the scale bar is a plain <g>)
    EXPECT_EQ(whycon.find("id "), std::string::npos);
}

TEST(MarkerSheet, RejectsWhatDoesNotFitSayingHowManyWould) {
    EXPECT_EQ(error_of([] { marker_sheet_svg(MarkerFamily::WhyCode, 8, {}, 40); }),
              "the page holds 12 stickers of 40 mm (3 x 4), 30 were asked: use a smaller size, fewer IDs or "
              "copies, or a larger page");
    EXPECT_EQ(
        error_of([] { marker_sheet_svg(MarkerFamily::WhyCode, 5, {}, 200); }),
        "a 200 mm marker (257.1 mm with its margin) does not fit on a 210 x 297 mm page with 10 mm margins");
    EXPECT_EQ(error_of([] {
                  marker_sheet_svg(MarkerFamily::WhyCode, 5, {1, 7}, 20);
              }),
              "id 7 is out of range: 5 bits give IDs 1..6");
    EXPECT_EQ(error_of([] { marker_sheet_svg(MarkerFamily::WhyCon, 0, {1}, 20); }),
              "WhyCon markers carry no ID: give copies, not ids");
    SheetOptions o;
    o.scale_bar_mm = 250;
    EXPECT_EQ(error_of([&] { marker_sheet_svg(MarkerFamily::WhyCode, 5, {}, 20, o); }),
              "scale bar must be 0..190 mm (the printable width), got 250");
    o = SheetOptions{};
    o.copies = 0;
    EXPECT_EQ(error_of([&] { marker_sheet_svg(MarkerFamily::WhyCode, 5, {}, 20, o); }),
              "copies must be at least 1, got 0");
}
