// The entry point every fuzz target defines (libFuzzer's), and the seed inputs it starts from.
// A target is built twice: against libFuzzer (tests/fuzz.sh, -Dfuzzing=true) to search for
// crashes, and against replay_main.cpp as a plain test that replays its seeds, the crashes
// found before (regressions/) and a fixed series of mutations of them, in every build.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace whycomb::fuzz {
// Inputs that reach deep into the target (real markers, well-formed files), for the fuzzer to
// mutate from.
std::vector<std::vector<std::uint8_t>> seed_inputs();
}  // namespace whycomb::fuzz
