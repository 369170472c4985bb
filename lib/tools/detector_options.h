// Detector options shared by the subcommands that detect (detect, track, eval).
#pragma once

#include "args.h"

#include "whycomb/detector_params.h"

#include <set>
#include <string>

namespace whycomb::cli {

std::set<std::string> detector_option_names();
std::string detector_option_help();
// The detector settings from `base` and the options given; throws std::invalid_argument naming
// the option on bad values.
DetectorParams detector_params_from(const Args& args, const DetectorParams& base = {});

}  // namespace whycomb::cli

#include "whycomb/tracker.h"

namespace whycomb::cli {
// Tracker options (detector options included) shared by track and eval.
std::set<std::string> tracker_option_names();
TrackerParams tracker_params_from(const Args& args);
}  // namespace whycomb::cli
