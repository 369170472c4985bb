// WhyCode ID table: n-bit words read around the marker, identified up to rotation.
//
// Words are visited in increasing order; a word is accepted as a new ID when it is aperiodic
// (no rotation equals itself) and every rotation of it is at least `min_hamming` bits away from
// every accepted word. IDs are numbered 1..N in that order, as the reference generator numbers
// its files; 0 means "no code read". With min_hamming = 1 the IDs are the binary Lyndon words:
// 1, 2, 3, 6, 9, 18, 30 IDs for 2..8 bits.
#pragma once

#include <cstdint>
#include <vector>

namespace whycomb {

class Necklace {
public:
    explicit Necklace(int bits, int min_hamming = 1);

    int bits() const { return bits_; }
    int count() const { return static_cast<int>(canonical_.size()); }
    // Canonical word of ID k (1..count()), MSB = bit of cell 0.
    std::uint32_t word(int id) const { return canonical_.at(static_cast<std::size_t>(id - 1)); }

    struct Match {
        int id = 0;        // 1..count(), 0 when the word is not a rotation of an ID
        int rotation = 0;  // read word == canonical word rotated left by `rotation` cells
    };
    Match lookup(std::uint32_t word) const;

    static std::uint32_t rotate_left(std::uint32_t word, int k, int bits);

private:
    int bits_;
    std::vector<std::uint32_t> canonical_;
    std::vector<Match> table_;  // indexed by word
};

}  // namespace whycomb
