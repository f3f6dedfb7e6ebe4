// `uam`: the one command of the project. Each subcommand's options live in its own
// cli/*_command.cpp; this registers them, parses and dispatches. Subcommands:
//   eval  JSON Lines in, one answer per line out (include/uam/eval.hpp)
//   crosscheck  the closed form against every independent reference (experiments/crosscheck.hpp)
//   map   existence maps over slices of configuration space, and Monte-Carlo existence
//         frequencies (experiments/existence_map.hpp)
//   experiments  the default experiment set (experiments/default_set.hpp)
//   check  the property suite, or --stress (experiments/property_suite.hpp, stress.hpp)
//   compare, figure  every motion side by side; the thesis's figures
//   demo  the default experiment: built-in configurations through every method, written as
//         CSV / JSON with PNG and SVG figures (experiments/demo.hpp)
#pragma once

namespace uam {

/// Parses the command line and runs the command; returns its exit status (output.hpp
/// exit_code). With `parse_only`, returns after parsing: 0 for a valid command line, 2 for a bad
/// one (the command_line fuzzer's entry).
int run_command_line(int argc, const char* const* argv, bool parse_only = false);

}  // namespace uam
