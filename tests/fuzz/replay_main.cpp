// Runs a fuzz target without libFuzzer, as a plain test: its seeds, every file given on the
// command line or found in a folder given there (the crashes fuzzing found, kept in
// regressions/TARGET/ with a README.md that says what each was), and a fixed series of random
// mutations of the seeds, so every build (and the sanitizer builds) exercises odd inputs the
// same way each time. `--write-seeds DIR` writes the seeds for libFuzzer to start from.
#include "fuzz_target.h"

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>

namespace {

constexpr int kMutationsPerSeed = 300;

// libFuzzer's basic moves: flip a bit, set a byte to an edge value, insert, erase, cut.
std::vector<std::uint8_t> mutate(std::vector<std::uint8_t> v, std::mt19937& rng) {
    const int moves = 1 + static_cast<int>(rng() % 4);
    for (int m = 0; m < moves; ++m) {
        const std::size_t at = v.empty() ? 0 : rng() % v.size();
        switch (rng() % 5) {
            case 0: if (!v.empty()) v[at] ^= static_cast<std::uint8_t>(1u << (rng() % 8)); break;
            case 1: {
                static const std::uint8_t edges[] = {0, 1, 0x7f, 0x80, 0xff, ',', '\n', '-', '.', 'e'};
                if (!v.empty()) v[at] = edges[rng() % sizeof(edges)];
                break;
            }
            case 2: v.insert(v.begin() + static_cast<std::ptrdiff_t>(at), static_cast<std::uint8_t>(rng())); break;
            case 3: if (!v.empty()) v.erase(v.begin() + static_cast<std::ptrdiff_t>(at)); break;
            default: v.resize(at); break;
        }
    }
    return v;
}

int write_seeds(const std::string& dir) {
    const auto seeds = whycomb::fuzz::seed_inputs();
    for (std::size_t i = 0; i < seeds.size(); ++i) {
        const std::string path = dir + "/seed-" + std::to_string(i);
        std::ofstream out(path, std::ios::binary);
        out.write(reinterpret_cast<const char*>(seeds[i].data()), static_cast<std::streamsize>(seeds[i].size()));
        if (!out) {
            std::fprintf(stderr, "cannot write %s\n", path.c_str());
            return 1;
        }
    }
    std::printf("%zu seeds written to %s\n", seeds.size(), dir.c_str());
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc == 3 && std::strcmp(argv[1], "--write-seeds") == 0) return write_seeds(argv[2]);
    std::size_t runs = 0;
    for (int i = 1; i < argc; ++i) {
        std::vector<std::filesystem::path> files;
        std::error_code ec;
        if (std::filesystem::is_directory(argv[i], ec)) {
            for (const auto& e : std::filesystem::directory_iterator(argv[i]))
                if (e.is_regular_file() && e.path().extension() != ".md") files.push_back(e.path());
        } else {
            files.emplace_back(argv[i]);
        }
        for (const auto& f : files) {
            std::ifstream in(f, std::ios::binary);
            if (!in) {
                std::fprintf(stderr, "cannot read %s\n", f.c_str());
                return 1;
            }
            const std::vector<std::uint8_t> v((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
            LLVMFuzzerTestOneInput(v.data(), v.size());
            ++runs;
        }
    }
    std::mt19937 rng(12345);
    LLVMFuzzerTestOneInput(nullptr, 0);
    for (const auto& seed : whycomb::fuzz::seed_inputs()) {
        LLVMFuzzerTestOneInput(seed.data(), seed.size());
        for (int k = 0; k < kMutationsPerSeed; ++k) {
            const auto v = mutate(seed, rng);
            LLVMFuzzerTestOneInput(v.data(), v.size());
        }
        runs += 1 + kMutationsPerSeed;
    }
    std::printf("%zu inputs ran without a fault\n", runs + 1);
    return 0;
}
