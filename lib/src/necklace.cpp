#include "whycomb/necklace.h"

#include <bitset>
#include <stdexcept>
#include <string>

namespace whycomb {

std::uint32_t Necklace::rotate_left(std::uint32_t word, int k, int bits) {
    const std::uint32_t mask = (1u << bits) - 1u;
    k %= bits;
    if (k == 0) return word & mask;
    return ((word << k) | (word >> (bits - k))) & mask;
}

Necklace::Necklace(int bits, int min_hamming) : bits_(bits) {
    if (bits < 2 || bits > 16)
        throw std::invalid_argument("necklace: bits must be 2..16, got " + std::to_string(bits));
    const std::uint32_t n_words = 1u << bits;
    table_.assign(n_words, Match{});
    for (std::uint32_t w = 0; w < n_words; ++w) {
        if (table_[w].id != 0) continue;  // a rotation of an accepted word
        bool periodic = false;
        for (int k = 1; k < bits && !periodic; ++k) periodic = rotate_left(w, k, bits) == w;
        if (periodic) continue;
        int min_distance = bits + 1;
        for (std::uint32_t c : canonical_)
            for (int k = 0; k < bits; ++k) {
                const int d = static_cast<int>(std::bitset<32>(rotate_left(w, k, bits) ^ c).count());
                if (d < min_distance) min_distance = d;
            }
        if (min_distance < min_hamming) continue;
        canonical_.push_back(w);
        const int id = static_cast<int>(canonical_.size());
        for (int k = 0; k < bits; ++k) {
            const std::uint32_t r = rotate_left(w, k, bits);
            if (table_[r].id == 0) table_[r] = Match{id, k};
        }
    }
}

Necklace::Match Necklace::lookup(std::uint32_t word) const {
    if (word >= table_.size()) return {};
    return table_[word];
}

}  // namespace whycomb
