#include "analysis/existence_criteria.hpp"

#include <array>
#include <cmath>

#include "solver/thresholds.hpp"

namespace uam {

const char* cell_class_name(CellClass c) {
  switch (c) {
    case CellClass::kExists:
      return "exists";
    case CellClass::kNoRealSolution:
      return "no-real-solution";
    case CellClass::kDegenerate:
      return "degenerate";
    case CellClass::kNearBranchPoint:
      return "near-branch-point";
    case CellClass::kOtherBranch:
      return "another-branch";
  }
  return "exists";
}

std::array<std::complex<double>, 2> eigenvalues_2x2(const Eigen::Matrix2d& m) {
  const double half_trace = 0.5 * (m(0, 0) + m(1, 1));
  // (a - d)^2 / 4 + b c: the discriminant without cancelling tr^2 / 4 against det.
  const double disc = 0.25 * (m(0, 0) - m(1, 1)) * (m(0, 0) - m(1, 1)) + m(0, 1) * m(1, 0);
  if (disc >= 0) {
    const double r = std::sqrt(disc);
    return {std::complex<double>(half_trace + r), std::complex<double>(half_trace - r)};
  }
  const double i = std::sqrt(-disc);
  return {std::complex<double>(half_trace, i), std::complex<double>(half_trace, -i)};
}

namespace {

Eigen::Matrix2d edges(const Vertices<2>& p) {
  Eigen::Matrix2d e;
  e.col(0) = p.col(1) - p.col(0);
  e.col(1) = p.col(2) - p.col(0);
  return e;
}

// The normalised area |det E| / (|e1| |e2|) below which the solver calls a pose degenerate
// (solver/thresholds.hpp kDegeneratePose, the definition of a degenerate pose in the README).
bool degenerate(const Vertices<2>& p) {
  const Eigen::Matrix2d e = edges(p);
  return !(std::abs(e.determinant()) >=
           thresholds::kDegeneratePose * e.col(0).norm() * e.col(1).norm());
}

// The class of "no real eigenvalue of m in (-inf, cut]" with branch point `cut`.
Criterion off_cut(const Eigen::Matrix2d& m, double cut) {
  const auto ev = eigenvalues_2x2(m);
  Criterion c{CellClass::kExists, HUGE_VAL, true};
  for (const auto& l : ev) {
    c.branch_distance = std::min(c.branch_distance, std::abs(l - cut));
    if (l.imag() == 0.0 && l.real() <= cut) c.cls = CellClass::kNoRealSolution;
  }
  return c;
}

// For the UAMs, where the principal criterion fails: another branch exists iff m = lambda I (the
// repeated eigenvalue has two eigenvectors), to the rounding of the frames (kDerogatoryRounding,
// as solve_all tells a derogatory matrix).
Criterion with_other_branches(const Eigen::Matrix2d& m, Criterion c) {
  if (c.cls != CellClass::kNoRealSolution) return c;
  const double half_trace = 0.5 * m.trace();
  const Eigen::Matrix2d off = m - half_trace * Eigen::Matrix2d::Identity();
  if (off.cwiseAbs().maxCoeff() <= thresholds::kDerogatoryRounding * m.cwiseAbs().maxCoeff())
    c.cls = CellClass::kOtherBranch;
  return c;
}

}  // namespace

Criterion analytic_existence(const std::string& method, const std::vector<Vertices<2>>& poses) {
  for (const auto& p : poses)
    if (degenerate(p)) return Criterion{CellClass::kDegenerate, HUGE_VAL, true};
  const Eigen::Matrix2d e0 = edges(poses.front()), e1 = edges(poses.back());
  if (method == "sam") return off_cut(e0.inverse() * e1, 0.0);
  if (method == "uam-rest") {
    const Eigen::Matrix2d g = e0.inverse() * e1;
    return with_other_branches(g, off_cut(g, -1.0));
  }
  const Eigen::Matrix2d em = edges(poses[1]);
  if (method == "uam-mid") {
    const Eigen::Matrix2d c = em.inverse() * (e0 + e1) / 2;
    return with_other_branches(c, off_cut(c, -1.0));
  }
  // bisam: both SAMs between consecutive poses must exist.
  Criterion a = off_cut(e0.inverse() * em, 0.0), b = off_cut(em.inverse() * e1, 0.0);
  Criterion c{a.cls == CellClass::kExists ? b.cls : a.cls,
              std::min(a.branch_distance, b.branch_distance), false};
  return c;
}

}  // namespace uam
