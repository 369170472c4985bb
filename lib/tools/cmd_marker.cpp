// Placeholder until the marker subcommand lands; replaced by its owner.
#include "commands.h"

#include <cstdio>

int whycomb::cli::cmd_marker(int, char**) {
    std::fprintf(stderr, "whycomb marker: not built yet\n");
    return 1;
}
