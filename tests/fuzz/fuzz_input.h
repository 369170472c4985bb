// Reads a fuzzer's bytes as a stream of typed values. Past the end every value is zero, so any
// input, however short, decodes to some case and no harness needs a length check.
#pragma once
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>

namespace whycomb::fuzz {

class FuzzInput {
public:
    FuzzInput(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}

    template <class T>
    T take() {
        T v{};
        const std::size_t n = std::min(sizeof(T), size_ - pos_);
        if (n > 0) std::memcpy(&v, data_ + pos_, n);
        pos_ += n;
        return v;
    }

    // A double that is often a value a careless check lets through: NaN, an infinity, a huge or
    // negative number, zero; otherwise `typical` scaled by the next byte.
    double tricky_double(double typical) {
        switch (take<std::uint8_t>() % 8) {
            case 0: return std::numeric_limits<double>::quiet_NaN();
            case 1: return std::numeric_limits<double>::infinity();
            case 2: return -std::numeric_limits<double>::infinity();
            case 3: return 1e300;
            case 4: return -typical;
            case 5: return 0.0;
            default: return typical * (take<std::uint8_t>() / 64.0);
        }
    }

    const std::uint8_t* rest() const { return data_ + pos_; }
    std::size_t rest_size() const { return pos_ < size_ ? size_ - pos_ : 0; }

private:
    const std::uint8_t* data_;
    std::size_t size_;
    std::size_t pos_ = 0;
};

}  // namespace whycomb::fuzz
