// `whycomb`: one binary, one subcommand per job.
#include "commands.h"

#include <cstdio>
#include <cstring>
#include <exception>

namespace {

struct Command {
    const char* name;
    int (*run)(int, char**);
    const char* summary;
};

const Command kCommands[] = {
    {"marker", whycomb::cli::cmd_marker, "write a printable marker (SVG at a size in mm, PNG at a size in px) or a sheet"},
    {"detect", whycomb::cli::cmd_detect, "detect markers in images and print CSV"},
    {"synth", whycomb::cli::cmd_synth, "render a synthetic observation-hive sequence with ground truth"},
    {"track", whycomb::cli::cmd_track, "track the queen's marker through a sequence and write CSV"},
    {"eval", whycomb::cli::cmd_eval, "evaluate methods against ground truth: tables, CDF plot, report"},
    {"filter-study", whycomb::cli::cmd_filter_study, "measure the inner-segment filter on rendered markers and distractors"},
};

void usage(FILE* f) {
    std::fprintf(f, "usage: whycomb <command> [options]   (whycomb <command> --help for details)\n\ncommands:\n");
    for (const Command& c : kCommands) std::fprintf(f, "  %-13s %s\n", c.name, c.summary);
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 2) {
        usage(stderr);
        return 2;
    }
    if (!std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h") || !std::strcmp(argv[1], "help")) {
        usage(stdout);
        return 0;
    }
    for (const Command& c : kCommands)
        if (!std::strcmp(argv[1], c.name)) {
            try {
                return c.run(argc - 1, argv + 1);
            } catch (const std::exception& e) {
                std::fprintf(stderr, "whycomb %s: %s\n", c.name, e.what());
                return 1;
            }
        }
    std::fprintf(stderr, "whycomb: unknown command '%s'\n\n", argv[1]);
    usage(stderr);
    return 2;
}
