// Solves the UAM through three triangles and prints its vertices at a few times; includes only
// the public header.
#include <cstdio>
#include <uam/uam.hpp>

int main() {
  uam::Vertices<2> p0, pm, p1;
  p0 << 0, 1, 0,  //
      0, 0, 1;
  pm << 1, 2.2, 0.9,  //
      0.5, 0.8, 1.7;
  p1 << 2, 2.5, 1.2,  //
      2, 3.1, 2.6;
  const uam::Result<uam::Motion<2>> motion = uam::solve_uam_mid<2>(p0, pm, p1);
  if (!motion) {
    std::fprintf(stderr, "no motion (%s): %s\n", uam::reason_name(motion.failure().reason),
                 motion.failure().message.c_str());
    return 1;
  }
  const int n = 5;
  const std::vector<uam::Vertices<2>> at = motion->uniform_vertices(n);
  for (int i = 0; i < n; ++i) {
    std::printf("t = %.2f:", static_cast<double>(i) / (n - 1));
    for (int v = 0; v < 3; ++v) std::printf("  (%.6f, %.6f)", at[i](0, v), at[i](1, v));
    std::printf("\n");
  }
  // The motion meets its middle pose at t = 1/2.
  const double miss = (motion->vertices(0.5) - pm).cwiseAbs().maxCoeff();
  std::printf("largest miss of Pm at t = 1/2: %.3g\n", miss);
  return miss < 1e-12 ? 0 : 1;
}
