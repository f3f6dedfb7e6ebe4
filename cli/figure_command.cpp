// uam figure: the thesis's figures from built-in configurations (experiments/figures.hpp).
#include <iostream>
#include <memory>

#include "cli/command.hpp"
#include "experiments/figures.hpp"

namespace uam::cli {

Command add_figure_command(CLI::App& app) {
  std::string figure_help = "figures to draw (default: all):";
  for (const auto& [name, title] : figure_list()) figure_help += "\n  " + name + ": " + title;
  auto* figure = app.add_subcommand(
      "figure",
      "Draw the thesis's figures (3.4, 3.7, 3.8, 3.11, 3.14-3.17, 4.3/4.4, 6.2) and a 3D "
      "side-by-side from built-in configurations, as PNG and SVG with measured captions "
      "(figures.json).");
  auto options = std::make_shared<FigureOptions>();
  figure->add_option("-o,--out", options->out_dir, "figures folder")->capture_default_str();
  figure->add_option("--only", options->only, figure_help);
  return {figure, [options](const std::string& command_line) {
            return into_results_folder(options->out_dir, command_line,
                                       [&] { return run_figures(*options, std::cout, std::cerr); });
          }};
}

}  // namespace uam::cli
