#include "truth_csv.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <stdexcept>

namespace whycomb::io {

namespace {

std::vector<std::string> split_fields(const std::string& line) {
    std::vector<std::string> f(1);
    for (char c : line) {
        if (c == ',')
            f.emplace_back();
        else if (c != '\r' && c != '"')
            f.back() += c;
    }
    for (std::string& s : f) {  // trim blanks around a field
        const auto b = s.find_first_not_of(" \t");
        s = b == std::string::npos ? std::string() : s.substr(b, s.find_last_not_of(" \t") - b + 1);
    }
    return f;
}

bool blank_or_comment(const std::string& line) {
    const auto b = line.find_first_not_of(" \t\r");
    return b == std::string::npos || line[b] == '#';
}

class RowError {
public:
    RowError(const std::string& name, long line) : where_(name + ":" + std::to_string(line) + ": ") {}
    [[noreturn]] void fail(const std::string& what) const { throw std::runtime_error(where_ + what); }

private:
    std::string where_;
};

double number(const std::string& s, const char* column, const RowError& err) {
    char* end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    if (s.empty() || *end != '\0' || !std::isfinite(v))
        err.fail(std::string(column) + " is '" + s + "', not a number");
    return v;
}

}  // namespace

GroundTruth parse_truth_csv(std::istream& in, const std::string& name) {
    std::string line;
    long line_no = 0;
    bool have_header = false;
    while (!have_header && std::getline(in, line)) {
        ++line_no;
        have_header = !blank_or_comment(line);
    }
    if (!have_header) throw std::runtime_error(name + ": empty file, expected a header frame,x,y,visible");
    const std::vector<std::string> header = split_fields(line);
    int col_frame = -1, col_x = -1, col_y = -1, col_visible = -1;
    for (std::size_t i = 0; i < header.size(); ++i) {
        const int c = static_cast<int>(i);
        if (header[i] == "frame")
            col_frame = c;
        else if (header[i] == "x")
            col_x = c;
        else if (header[i] == "y")
            col_y = c;
        else if (header[i] == "visible")
            col_visible = c;
    }
    if (col_frame < 0 || col_x < 0 || col_y < 0 || col_visible < 0)
        RowError(name, line_no).fail("header '" + line + "' lacks one of the columns frame,x,y,visible");

    GroundTruth truth;
    while (std::getline(in, line)) {
        ++line_no;
        if (blank_or_comment(line)) continue;
        const RowError err(name, line_no);
        const std::vector<std::string> f = split_fields(line);
        if (f.size() < header.size())
            err.fail("row has " + std::to_string(f.size()) + " fields, the header names " +
                     std::to_string(header.size()));
        const double frame = number(f[static_cast<std::size_t>(col_frame)], "frame", err);
        if (frame != std::floor(frame) || frame < 0) err.fail("frame must be a non-negative integer");
        // Checked before the conversion, which is undefined beyond long's range.
        if (frame > 1e15) err.fail("frame " + f[static_cast<std::size_t>(col_frame)] + " is too large");
        const long n = static_cast<long>(frame);
        if (!truth.frames.empty() && n != truth.frames.back() + 1)
            err.fail("frame " + std::to_string(n) + " follows frame " + std::to_string(truth.frames.back()) +
                     "; the truth must list every frame once, in order");

        eval::TruthPoint p;
        const std::string& xs = f[static_cast<std::size_t>(col_x)];
        const std::string& ys = f[static_cast<std::size_t>(col_y)];
        const std::string& vs = f[static_cast<std::size_t>(col_visible)];
        if (xs.empty() != ys.empty()) err.fail("x and y must both be given or both be empty (marker absent)");
        p.present = !xs.empty();
        if (p.present) {
            p.x = number(xs, "x", err);
            p.y = number(ys, "y", err);
        }
        if (vs.empty()) {
            if (p.present)
                err.fail("visible is empty but the marker is present; give its visible fraction 0..1");
            p.visible = 0;
        } else {
            p.visible = number(vs, "visible", err);
            if (p.visible < 0 || p.visible > 1) err.fail("visible must be 0..1, got " + vs);
        }
        truth.frames.push_back(n);
        truth.points.push_back(p);
    }
    if (truth.frames.empty()) throw std::runtime_error(name + ": no frames after the header");
    return truth;
}

GroundTruth read_truth_csv(const std::string& path) {
    std::ifstream in(path);
    if (!in)
        throw std::runtime_error("ground truth " + path + ": cannot open (no such file or not readable)");
    return parse_truth_csv(in, path);
}

}  // namespace whycomb::io
