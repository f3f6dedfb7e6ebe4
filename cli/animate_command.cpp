// uam animate: a shape carried by the motion of one `uam eval` line, written as an animation
// (docs/animate.md): .svg (plays in a browser), .gif and .mp4 (ffmpeg), .png (one frame),
// .glb (glTF 2.0).
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <uam/animate.hpp>
#include <uam/eval.hpp>
#include <uam/shape.hpp>

#include "cli/command.hpp"
#include "experiments/animation_set.hpp"
#include "io/output.hpp"

namespace uam::cli {
namespace {

struct AnimateOptions {
  std::string case_file;
  std::string shape_file;
  std::string out;
  int frames = 120;
  double fps = 30.0;
  bool fit = false;
  std::string builtin;
  int frame = 0;
  std::optional<double> from, to;
};

// The first line of `file` ('-': standard input) that is not blank, or nothing.
std::optional<std::string> first_line(const std::string& file, std::string* error) {
  std::ifstream opened;
  if (file != "-") {
    opened.open(file);
    if (!opened) {
      *error = file + ": cannot be opened";
      return std::nullopt;
    }
  }
  std::istream& in = file == "-" ? std::cin : opened;
  for (std::string line; std::getline(in, line);)
    if (line.find_first_not_of(" \t\r") != std::string::npos) return line;
  *error = (file == "-" ? std::string("standard input") : file) + ": no `uam eval` line in it";
  return std::nullopt;
}

int run_animate(const AnimateOptions& o) {
  if (!o.builtin.empty()) {
    if (!o.case_file.empty() || !o.shape_file.empty() || !o.out.empty()) {
      std::cerr << "uam animate: --builtin takes no --case, --shape or --out\n";
      return exit_code::kBadInput;
    }
    return run_animation_set(o.builtin, std::cout, std::cerr);
  }
  if (o.case_file.empty() || o.shape_file.empty() || o.out.empty()) {
    std::cerr << "uam animate: --case, --shape and --out are required (or --builtin DIR); "
                 "see uam animate --help\n";
    return exit_code::kBadInput;
  }
  const std::optional<animate::Format> format = animate::format_of(o.out);
  if (!format) {
    std::cerr << "uam animate: --out " << o.out
              << ": the extension names the format, one of .svg, .gif, .mp4, .png (2D) and .glb\n";
    return exit_code::kBadInput;
  }
  const std::string extension = std::filesystem::path(o.out).extension().string();
  if (o.frame >= o.frames) {
    std::cerr << "uam animate: --frame " << o.frame << " is past the last of " << o.frames
              << " frames\n";
    return exit_code::kBadInput;
  }
  std::string error;
  const auto line = first_line(o.case_file, &error);
  if (!line) {
    std::cerr << "uam animate: " << error << "\n";
    return exit_code::kBadInput;
  }
  // The frames' times are the animation's: a line may leave out its "times".
  std::string text = *line;
  const nlohmann::json parsed = nlohmann::json::parse(text, nullptr, false);
  if (parsed.is_object() && !parsed.contains("times")) {
    nlohmann::json with_times = parsed;
    with_times["times"] = nlohmann::json::array({0.0});
    text = with_times.dump();
  }
  std::string id;
  const auto request = read_eval_request(text, &id, &error);
  if (!request) {
    std::cerr << "uam animate: " << o.case_file << ": invalid-input: " << error << "\n";
    return exit_code::kBadInput;
  }
  const auto shape = shape::read_shape(o.shape_file);
  if (!shape) {
    std::cerr << "uam animate: " << shape.failure().message << "\n";
    return exit_code::kBadInput;
  }
  const Result<SolvedMotion> motion = solve(request->problem);
  if (!motion) {
    std::cerr << "uam animate: no " << request->problem.method
              << " motion through these poses: " << reason_name(motion.failure().reason) << ": "
              << motion.failure().message << "\n";
    return exit_code::kCheckFailed;
  }
  const shape::Shape placed =
      o.fit ? shape::fitted_to_pose(*shape, request->problem.poses.front()) : *shape;
  std::optional<std::array<double, 2>> range;
  if (o.from || o.to) {
    const std::vector<double>& keys = request->problem.key_times;
    range = {o.from.value_or(keys.empty() ? 0.0 : keys.front()),
             o.to.value_or(keys.empty() ? 1.0 : keys.back())};
  }
  const auto sampled = animate::sample_animation(*motion, placed, o.frames, o.fps, range);
  if (!sampled) {
    std::cerr << "uam animate: " << sampled.failure().message << "\n";
    return exit_code::kBadInput;
  }
  if (!animate::draws_3d(*format) && sampled->dimension != 2) {
    std::cerr << "uam animate: " << extension << " draws a 2D shape; a 3D one goes to .glb\n";
    return exit_code::kBadInput;
  }
  animate::WriteOptions write;
  write.progress = &std::cerr;
  write.png_frame = static_cast<std::size_t>(o.frame);
  if (!animate::write_animation({*sampled}, o.out, write, &error)) {
    std::cerr << "uam animate: " << error << "\n";
    return exit_code::kIoError;
  }
  std::cout << "uam animate: wrote " << o.out << " (" << request->problem.method << ", " << o.frames
            << " frames at " << o.fps << " fps, t = " << sampled->times.front() << " to "
            << sampled->times.back() << ")\n";
  return exit_code::kOk;
}

}  // namespace

Command add_animate_command(CLI::App& app) {
  auto* animate = app.add_subcommand(
      "animate",
      "Carry a shape (SVG paths in 2D, an OBJ or PLY mesh in 3D, given at the first pose) by the "
      "motion of one `uam eval` line, and write the animation the output's extension names: "
      ".svg (plays in a browser), .gif or .mp4 (ffmpeg), .png (one frame), or .glb (glTF 2.0).");
  auto o = std::make_shared<AnimateOptions>();
  animate->add_option("--case", o->case_file,
                      "a file whose first line is a `uam eval` line ('-': stdin)");
  animate->add_option("--shape", o->shape_file, "the shape: .svg (2D), .obj or .ply (3D)");
  animate->add_option("-o,--out", o->out, "the animation: .svg, .gif, .mp4, .png or .glb");
  animate->add_option("--builtin", o->builtin,
                      "instead, write the built-in animations of `uam experiments` (the letter S "
                      "under sam, uam-mid and bisam; a torus under a 3D uam-mid) into this folder");
  animate->add_option("--frames", o->frames, "frames, at uniform times from --from to --to")
      ->check(CLI::Range(animate::kMinFrames, animate::kMaxFrames))
      ->capture_default_str();
  animate->add_option("--fps", o->fps, "frames per second")
      ->check(CLI::Range(1.0, 240.0))
      ->capture_default_str();
  animate
      ->add_option("--frame", o->frame, "with a .png output: the frame drawn (0 to --frames - 1)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  animate->add_option("--from", o->from,
                      "the time of the first frame (default: the first key time; 0 without)");
  animate->add_option("--to", o->to,
                      "the time of the last frame (default: the last key time; 1 without)");
  animate->add_flag("--fit", o->fit,
                    "scale and move the shape into the first pose's bounding box (else it is "
                    "taken in world coordinates as it is)");
  return {animate, [o](const std::string&) { return run_animate(*o); }};
}

}  // namespace uam::cli
