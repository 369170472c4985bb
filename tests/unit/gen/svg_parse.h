// Just enough SVG reading for the generator tests: elements by tag, attributes, the numbers in a
// path or a transform. Our generator writes one element per line with double-quoted attributes.
#pragma once

#include <cctype>
#include <cstdlib>
#include <string>
#include <vector>

namespace whycomb::test {

// The opening tags `<tag ...>` (attributes included), in document order.
inline std::vector<std::string> elements(const std::string& svg, const std::string& tag) {
    std::vector<std::string> out;
    const std::string open = "<" + tag + " ";
    for (std::size_t p = svg.find(open); p != std::string::npos; p = svg.find(open, p + 1))
        out.push_back(svg.substr(p, svg.find('>', p) - p + 1));
    return out;
}

// The value of attribute `name` ("" when absent).
inline std::string attr(const std::string& element, const std::string& name) {
    const std::string key = " " + name + "=\"";
    const std::size_t p = element.find(key);
    if (p == std::string::npos) return "";
    const std::size_t b = p + key.size();
    return element.substr(b, element.find('"', b) - b);
}

// Every number in `s`, in order (SVG path data, transforms, "12.5mm", viewBox).
inline std::vector<double> numbers(const std::string& s) {
    std::vector<double> out;
    const char* p = s.c_str();
    while (*p) {
        if (std::isdigit(static_cast<unsigned char>(*p)) || ((*p == '-' || *p == '.') && p[1] != '\0')) {
            char* end = nullptr;
            const double v = std::strtod(p, &end);
            if (end != p) {
                out.push_back(v);
                p = end;
                continue;
            }
        }
        ++p;
    }
    return out;
}

inline double number(const std::string& s) {
    const std::vector<double> v = numbers(s);
    return v.empty() ? -1e300 : v.front();
}

// The text content of each `<text ...>...</text>`.
inline std::vector<std::string> texts(const std::string& svg) {
    std::vector<std::string> out;
    for (std::size_t p = svg.find("<text "); p != std::string::npos; p = svg.find("<text ", p + 1)) {
        const std::size_t b = svg.find('>', p) + 1;
        out.push_back(svg.substr(b, svg.find("</text>", b) - b));
    }
    return out;
}

}  // namespace whycomb::test
