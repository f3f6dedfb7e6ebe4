// `uam animate`'s .glb of a large mesh (docs/animate.md): a torus of 10^4 triangles carried by a
// 3D uam-mid, sampled at 120 frames and written as glTF, from the solved motion to the file:
//   animate-glb/10000/120   sample_animation + write_animation (.glb) (target: under 1 s)
#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <uam/animate.hpp>
#include <uam/engine.hpp>

#include "bench/inputs.hpp"

namespace uam::bench {
namespace {

// A torus of nu x nv quads split into 2 nu nv triangles about the first pose's centroid.
shape::Shape torus(int nu, int nv, const Eigen::Vector3d& centre, double radius) {
  shape::Shape s;
  s.dimension = 3;
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      const double u = 2 * std::numbers::pi * i / nu, v = 2 * std::numbers::pi * j / nv;
      s.mesh.vertices.push_back(centre +
                                radius * Eigen::Vector3d((1 + 0.3 * std::cos(v)) * std::cos(u),
                                                         (1 + 0.3 * std::cos(v)) * std::sin(u),
                                                         0.3 * std::sin(v)));
    }
  const auto at = [&](int i, int j) {
    return static_cast<std::uint32_t>(((i + nu) % nu) * nv + (j + nv) % nv);
  };
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      s.mesh.triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      s.mesh.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
  return s;
}

void BM_AnimateGlb(benchmark::State& state) {
  const int triangles = static_cast<int>(state.range(0));
  const int frames = static_cast<int>(state.range(1));
  const auto poses = pose_set<3>(Method::kUamMid, sampling::Regime::kGeneric).front();
  const Result<SolvedMotion> motion = solve(Problem("uam-mid", {poses[0], poses[1], poses[2]}));
  if (!motion) {
    state.SkipWithError("no uam-mid through the benchmark's poses");
    return;
  }
  const Eigen::Vector3d centre = poses[0].rowwise().mean();
  const shape::Shape mesh = torus(100, triangles / 200, centre, 0.5);
  const std::string file =
      (std::filesystem::temp_directory_path() / "uam-bench-animate.glb").string();
  std::string error;
  for (auto _ : state) {
    const auto sampled = animate::sample_animation(*motion, mesh, frames, 30.0);
    if (!sampled || !animate::write_animation({*sampled}, file, {}, &error)) {
      state.SkipWithError(error.c_str());
      break;
    }
  }
  state.counters["triangles"] = static_cast<double>(mesh.mesh.triangles.size());
  state.counters["bytes"] = static_cast<double>(std::filesystem::file_size(file));
  std::filesystem::remove(file);
}
BENCHMARK(BM_AnimateGlb)->Name("animate-glb")->Args({10000, 120})->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace uam::bench
