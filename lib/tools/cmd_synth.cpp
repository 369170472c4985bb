// Placeholder until the synth subcommand lands; replaced by its owner.
#include "commands.h"

#include <cstdio>

int whycomb::cli::cmd_synth(int, char**) {
    std::fprintf(stderr, "whycomb synth: not built yet\n");
    return 1;
}
