// `uam figure`: the thesis's figures (3.4, 3.7, 3.8, 3.11, 3.14 - 3.17, 4.3/4.4, 6.2) and a 3D
// side-by-side, reproduced from configurations chosen here, each captioned with what it shows
// and the numbers measured on it. PNG and SVG (cairo), plus figures.json with the captions.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace uam {

struct FigureOptions {
  std::string out_dir = "results/figures";
  std::vector<std::string> only;  // empty: all
};

/// Names and one-line descriptions of the figures.
std::vector<std::pair<std::string, std::string>> figure_list();

/// 0 on success, 1 when a figure's motion does not exist, 2 on bad options or write failures.
int run_figures(const FigureOptions& options, std::ostream& out, std::ostream& err);

}  // namespace uam
