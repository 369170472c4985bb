// The printed marker families, as fractions of the outer black radius R.
//
// WhyCode (the reference generator's layout, R = 700 units): black disc R; white disc to 0.6 R cut
// by black Manchester-coded half-cells between 0.343 R and 0.6 R; white core 0.343 R; a white paper
// margin to 1.284 R. Legacy WhyCon: black disc R, white disc 0.41 R, no code.
//
// Code layout (WhyCode): n bits make 2n half-cells of angular width pi/n. Measured from the
// marker's own +x axis and turning towards its -y axis (counter-clockwise as printed, with y down),
// bit i (MSB first) owns the cell [2i, 2i+2) half-cells; a 0 bit is black then white, a 1 bit white
// then black. A marker's `angle` is the image direction of that +x axis.
#pragma once

#include <cstdint>
#include <string>

namespace whycomb {

enum class MarkerFamily { WhyCode, WhyCon };

inline const char* to_string(MarkerFamily f) { return f == MarkerFamily::WhyCode ? "whycode" : "whycon"; }
bool parse_family(const std::string& s, MarkerFamily& out);

namespace geometry {
constexpr double kCoreRadius = 240.0 / 700.0;        // white core of WhyCode
constexpr double kTeethOuterRadius = 420.0 / 700.0;  // outer edge of the code annulus (0.6 R)
constexpr double kWhyConInnerRadius = 287.0 / 700.0; // white disc of legacy WhyCon (0.41 R)
constexpr double kPaperRadius = 899.0 / 700.0;       // white margin of the printed sticker
constexpr int kMinBits = 2;
constexpr int kMaxBits = 8;
}  // namespace geometry

// Fraction of the outer disc's area that is white (the inner segment), for the area-ratio test.
double inner_area_fraction(MarkerFamily family);
// Radius of the white inner segment's outermost points, in units of R (0.6 or 0.41).
double inner_outer_radius(MarkerFamily family);

// Intensity of the ideal printed marker at (u, v) in marker units (R = 1, u along the marker's
// +x axis, v along its +y axis, y down as in images): 0 black, 1 white (paper outside the disc).
// `word` holds the code bits MSB first; ignored for WhyCon.
double marker_reflectance(MarkerFamily family, int bits, std::uint32_t word, double u, double v);

}  // namespace whycomb
