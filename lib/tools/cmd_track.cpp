// Placeholder until the subcommand lands.
#include "commands.h"

#include <cstdio>

int whycomb::cli::cmd_track(int, char**) {
    std::fprintf(stderr, "whycomb: command not built yet\n");
    return 1;
}
