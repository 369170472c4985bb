// Seeded random streams of the synthetic renderer. Each part (comb, motion, optics, the noise of
// frame k) draws from its own generator, so any frame can be re-rendered on its own and a change
// to one part leaves the randomness of the others as it was.
#pragma once

#include <cstdint>
#include <random>

namespace whycomb::synth {

enum class Stream : std::uint32_t { Comb = 1, Shots, Motion, Optics, Noise };

inline std::mt19937 random_stream(std::uint32_t seed, Stream stream, std::uint32_t index = 0) {
    std::seed_seq seq{seed, static_cast<std::uint32_t>(stream), index};
    return std::mt19937(seq);
}

inline double uniform(std::mt19937& rng, double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng);
}
inline bool chance(std::mt19937& rng, double p) {
    return uniform(rng, 0, 1) < p;
}
inline double gaussian(std::mt19937& rng, double sigma) {
    return std::normal_distribution<double>(0, sigma)(rng);
}
// Count of events of the given mean (std::poisson_distribution needs a positive one).
inline int poisson(std::mt19937& rng, double mean) {
    return mean > 0 ? std::poisson_distribution<int>(mean)(rng) : 0;
}
inline int uniform_int(std::mt19937& rng, int lo, int hi) {  // inclusive
    return std::uniform_int_distribution<int>(lo, hi)(rng);
}

}  // namespace whycomb::synth
