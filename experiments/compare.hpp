// `uam compare`: every motion (closed forms and comparison motions) side by side on the named
// configurations (analysis/named_configurations.hpp): the measures of analysis/measures.hpp
// as a table (stdout, compare.csv, compare.json) and a figure per configuration.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace uam {

struct CompareOptions {
  std::string out_dir = "results/compare";
  std::vector<std::string> configurations;  // empty: all
  int samples = 200;                        // measure samples per smooth piece
};

/// 0 on success, 2 on bad options or a write failure.
int run_compare(const CompareOptions& options, std::ostream& out, std::ostream& err);

/// Names of the configurations, with their dimension and description.
std::vector<std::string> compare_configuration_names();

}  // namespace uam
