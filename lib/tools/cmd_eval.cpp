// Placeholder until the eval subcommand lands; replaced by its owner.
#include "commands.h"

#include <cstdio>

int whycomb::cli::cmd_eval(int, char**) {
    std::fprintf(stderr, "whycomb eval: not built yet\n");
    return 1;
}
