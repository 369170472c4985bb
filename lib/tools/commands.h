// The subcommands of the `whycomb` tool; each parses its own arguments and returns the exit code.
#pragma once

namespace whycomb::cli {

int cmd_marker(int argc, char** argv);   // printable markers (SVG, PNG, sheets)
int cmd_detect(int argc, char** argv);   // detections in still images, as CSV
int cmd_synth(int argc, char** argv);    // synthetic hive sequences with ground truth
int cmd_track(int argc, char** argv);    // per-frame tracking of a sequence, as CSV
int cmd_eval(int argc, char** argv);     // evaluation against ground truth, report and plots
int cmd_filter_study(int argc, char** argv);  // the inner-filter measurements of docs/method.md

}  // namespace whycomb::cli
