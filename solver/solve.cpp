#include "solver/solve.hpp"

#include "solver/existence.hpp"

namespace uam {

const char* method_name(Method m) {
  switch (m) {
    case Method::kSam:
      return "sam";
    case Method::kUamRest:
      return "uam-rest";
    case Method::kUamMid:
      return "uam-mid";
  }
  return "sam";
}

int pose_count(Method m) { return m == Method::kUamMid ? 3 : 2; }

namespace {

// Clears rounding from the last row of a homogeneous matrix: it is exactly [0 .. 0, corner].
template <int D>
Hom<D> with_last_row(Hom<D> m, double corner) {
  m.row(D).setZero();
  m(D, D) = corner;
  return m;
}

}  // namespace

template <int D>
Result<Motion<D>> solve_sam(const Vertices<D>& p0, const Vertices<D>& p1) {
  const auto f0 = world_from_local<D>(p0, "pose 0");
  if (!f0) return f0.failure();
  const auto f1 = world_from_local<D>(p1, "pose 1");
  if (!f1) return f1.failure();
  const Hom<D> g1 = relative_motion<D>(*f0, *f1);
  const Spectrum s = homogeneous_spectrum<D>(g1);
  Spectrum linear = s;
  linear.size = D;
  if (auto fail = branch_cut_failure(linear, 0.0, "G1 = F0^-1 F1", "log")) return *fail;
  const Hom<D> l = with_last_row<D>(MatrixFunction<D + 1>(g1, s)(LogKernel()), 0.0);
  return Motion<D>::steady(*f0, l);
}

template <int D>
Result<Motion<D>> solve_uam_rest(const Vertices<D>& p0, const Vertices<D>& p1) {
  const auto f0 = world_from_local<D>(p0, "pose 0");
  if (!f0) return f0.failure();
  const auto f1 = world_from_local<D>(p1, "pose 1");
  if (!f1) return f1.failure();
  const Hom<D> g1 = relative_motion<D>(*f0, *f1);
  const Spectrum s = homogeneous_spectrum<D>(g1);
  Spectrum linear = s;
  linear.size = D;
  if (auto fail = branch_cut_failure(linear, -1.0, "G1 = F0^-1 F1", "arccosh")) return *fail;
  const Hom<D> k = with_last_row<D>(MatrixFunction<D + 1>(g1, s)(AcoshSquaredKernel()), 0.0);
  return Motion<D>::accelerated(*f0, k, Hom<D>::Zero());
}

template <int D>
Result<Motion<D>> solve_uam_mid(const Vertices<D>& p0, const Vertices<D>& pm,
                                const Vertices<D>& p1) {
  const auto f0 = world_from_local<D>(p0, "pose 0");
  if (!f0) return f0.failure();
  const auto fm = world_from_local<D>(pm, "pose 1 (the intermediate pose)");
  if (!fm) return fm.failure();
  const auto f1 = world_from_local<D>(p1, "pose 2");
  if (!f1) return f1.failure();
  // c = Fm^-1 (F0 + F1) / 2 = (Gm0 + Gm1) / 2 with Gmk = Fm^-1 Fk: both relative motions
  // difference their origins first (relative_motion).
  const Hom<D> c = 0.5 * (relative_motion<D>(*fm, *f0) + relative_motion<D>(*fm, *f1));
  const Hom<D> gm = relative_motion<D>(*f0, *fm);
  const Spectrum s = homogeneous_spectrum<D>(c);
  Spectrum linear = s;
  linear.size = D;
  if (auto fail = branch_cut_failure(linear, -1.0, "c = Fm^-1 (F0 + F1) / 2", "arccosh"))
    return *fail;
  const Hom<D> k = with_last_row<D>(4.0 * MatrixFunction<D + 1>(c, s)(AcoshSquaredKernel()), 0.0);
  // V = (Gm - c) S(1/2)^-1 with S(1/2) = sinh(theta) / (2 theta), theta = arccosh c.
  const Hom<D> s_half = MatrixFunction<D + 1>(k, homogeneous_spectrum<D>(k))(SinhcSqrtKernel(0.5));
  const Hom<D> v = with_last_row<D>((gm - c) * s_half.inverse(), 0.0);
  return Motion<D>::accelerated(*f0, k, v);
}

template <int D>
Result<Motion<D>> solve(Method m, const std::vector<Vertices<D>>& poses) {
  switch (m) {
    case Method::kSam:
      return solve_sam<D>(poses.at(0), poses.at(1));
    case Method::kUamRest:
      return solve_uam_rest<D>(poses.at(0), poses.at(1));
    case Method::kUamMid:
      return solve_uam_mid<D>(poses.at(0), poses.at(1), poses.at(2));
  }
  return Failure{Reason::kInvalidInput, "unknown method"};
}

#define UAM_INSTANTIATE(D)                                                              \
  template Result<Motion<D>> solve_sam<D>(const Vertices<D>&, const Vertices<D>&);      \
  template Result<Motion<D>> solve_uam_rest<D>(const Vertices<D>&, const Vertices<D>&); \
  template Result<Motion<D>> solve_uam_mid<D>(const Vertices<D>&, const Vertices<D>&,   \
                                              const Vertices<D>&);                      \
  template Result<Motion<D>> solve<D>(Method, const std::vector<Vertices<D>>&);
UAM_INSTANTIATE(2)
UAM_INSTANTIATE(3)
#undef UAM_INSTANTIATE

}  // namespace uam
