// A small command-line parser shared by the subcommands: `--name value`, `--name=value`,
// `--flag`, and positional arguments; unknown options and bad numbers are errors that name
// the option.
#pragma once

#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace whycomb::cli {

class Args {
public:
    // `with_value` lists options that take a value, `flags` those that do not.
    Args(int argc, char** argv, const std::set<std::string>& with_value, const std::set<std::string>& flags) {
        for (int i = 1; i < argc; ++i) {
            std::string a = argv[i];
            if (a == "-h") a = "--help";
            if (a.size() > 2 && a.compare(0, 2, "--") == 0) {
                std::string name = a.substr(2), value;
                const auto eq = name.find('=');
                const bool has_eq = eq != std::string::npos;
                if (has_eq) {
                    value = name.substr(eq + 1);
                    name = name.substr(0, eq);
                }
                if (name == "help") { help_ = true; continue; }
                if (flags.count(name)) {
                    if (has_eq) throw std::invalid_argument("option --" + name + " takes no value");
                    values_[name] = "1";
                } else if (with_value.count(name)) {
                    if (!has_eq) {
                        if (i + 1 >= argc) throw std::invalid_argument("option --" + name + " needs a value");
                        value = argv[++i];
                    }
                    values_[name] = value;
                } else {
                    throw std::invalid_argument("unknown option --" + name);
                }
            } else if (a == "-o" && with_value.count("output")) {
                if (i + 1 >= argc) throw std::invalid_argument("option -o needs a value");
                values_["output"] = argv[++i];
            } else {
                positional_.push_back(a);
            }
        }
    }

    bool help() const { return help_; }
    bool has(const std::string& n) const { return values_.count(n) != 0; }
    std::string str(const std::string& n, const std::string& def = "") const {
        auto it = values_.find(n);
        return it == values_.end() ? def : it->second;
    }
    double num(const std::string& n, double def) const {
        auto it = values_.find(n);
        if (it == values_.end()) return def;
        try {
            std::size_t used = 0;
            const double v = std::stod(it->second, &used);
            if (used != it->second.size()) throw std::invalid_argument("");
            return v;
        } catch (const std::exception&) {
            throw std::invalid_argument("option --" + n + ": '" + it->second + "' is not a number");
        }
    }
    // A whole number within `lo`..`hi` (checked before any cast: a double beyond the target
    // type, or NaN, would be undefined behaviour to convert).
    long integer(const std::string& n, long def, double lo = -9.0e15, double hi = 9.0e15) const {
        const double v = num(n, static_cast<double>(def));
        if (!(v >= lo && v <= hi))
            throw std::invalid_argument("option --" + n + ": " + values_.at(n) + " is out of range");
        if (v != std::floor(v)) throw std::invalid_argument("option --" + n + ": expected an integer");
        return static_cast<long>(v);
    }
    // The same for an int setting: the library checks its allowed range, this only that it fits.
    int int_value(const std::string& n, int def) const {
        return static_cast<int>(integer(n, def, std::numeric_limits<int>::min(), std::numeric_limits<int>::max()));
    }
    bool flag(const std::string& n) const { return has(n); }
    const std::vector<std::string>& positional() const { return positional_; }

private:
    bool help_ = false;
    std::map<std::string, std::string> values_;
    std::vector<std::string> positional_;
};

}  // namespace whycomb::cli
