#include "experiments/animation_set.hpp"

#include <filesystem>
#include <ostream>
#include <uam/animate.hpp>

#include "analysis/named_configurations.hpp"
#include "io/output.hpp"
#include "uam_builtin_shapes.hpp"

namespace uam {
namespace {

constexpr int kFrames = 120;
constexpr double kFps = 30.0;

template <int D>
std::vector<Eigen::MatrixXd> dynamic_poses(const std::vector<Vertices<D>>& poses) {
  return {poses.begin(), poses.end()};
}

template <int D>
const std::vector<NamedConfiguration<D>>& configurations() {
  if constexpr (D == 2)
    return named_configurations_2d();
  else
    return named_configurations_3d();
}

// The named configuration (of the built-in list, which lives as long as the program).
template <int D>
const NamedConfiguration<D>& configuration(const std::string& name) {
  const auto& all = configurations<D>();
  for (const auto& c : all)
    if (c.name == name) return c;
  return all.front();
}

template <int D>
Result<animate::SampledAnimation> sampled(const std::string& method, const std::string& config,
                                          const shape::Shape& shape) {
  const auto poses = dynamic_poses<D>(poses_for_method<D>(method, configuration<D>(config)));
  const Result<SolvedMotion> motion = solve(Problem(method, poses));
  if (!motion) return motion.failure();
  return animate::sample_animation(*motion, shape::fitted_to_pose(shape, poses.front()), kFrames,
                                   kFps);
}

}  // namespace

int run_animation_set(const std::string& out_dir, std::ostream& log, std::ostream& err) {
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  const auto letter = shape::read_svg(builtin_shapes::kLetterS, "examples/shapes/letter-s.svg");
  const auto torus =
      shape::read_obj_text(std::string(builtin_shapes::kTorus), "examples/shapes/torus.obj");
  if (!letter || !torus) {
    err << "uam: a built-in shape does not read: "
        << (letter ? torus.failure().message : letter.failure().message) << "\n";
    return exit_code::kBadInput;
  }
  std::vector<animate::SampledAnimation> panels;
  const std::vector<std::string> methods = {"sam", "uam-mid", "bisam"};
  for (const std::string& method : methods) {
    auto a = sampled<2>(method, "turn-and-stretch", *letter);
    if (!a) {
      err << "uam: " << method << " on turn-and-stretch: " << a.failure().message << "\n";
      return exit_code::kBadInput;
    }
    panels.push_back(std::move(*a));
  }
  auto torus_motion = sampled<3>("uam-mid", "screw-3d", *torus);
  if (!torus_motion) {
    err << "uam: uam-mid on screw-3d: " << torus_motion.failure().message << "\n";
    return exit_code::kBadInput;
  }
  std::string error;
  const std::string side_by_side = out_dir + "/letter-s-sam-uam-mid-bisam.svg";
  const std::string letter_glb = out_dir + "/letter-s-uam-mid.glb";
  const std::string torus_glb = out_dir + "/torus-uam-mid-3d.glb";
  if (!animate::write_animation(panels, side_by_side, {}, &error) ||
      !animate::write_animation({panels[1]}, letter_glb, {}, &error) ||
      !animate::write_animation({*torus_motion}, torus_glb, {}, &error)) {
    err << "uam: " << error << "\n";
    return exit_code::kIoError;
  }
  log << side_by_side << ": the letter S carried by sam, uam-mid and bisam through the poses "
      << "of turn-and-stretch, " << kFrames << " frames at " << kFps
      << " fps (plays in a browser)\n"
      << letter_glb << ": the same under uam-mid, glTF 2.0\n"
      << torus_glb << ": a torus of " << torus->mesh.triangles.size()
      << " triangles carried by uam-mid through the tetrahedra of screw-3d, glTF 2.0\n";
  return exit_code::kOk;
}

}  // namespace uam
