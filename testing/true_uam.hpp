// True UAMs in world coordinates, for tests that need no oracle: a random well-shaped first
// pose anywhere, a random K and V, and the frames F0 A(s) with [A A'](s) = [I V] exp(s W),
// W = [[0, K], [I, 0]], from Eigen's matrix exponential (never the solver's own evaluation).
#pragma once

#include <complex>
#include <unsupported/Eigen/MatrixFunctions>
#include <vector>

#include "solver/pose.hpp"
#include "testing/sampling.hpp"

namespace uam::testing {

template <int D>
struct TrueUam {
  Hom<D> f0, k, v;
  // A(s) from the (2D + 2)-square exponential.
  Hom<D> relative(double s) const {
    constexpr int n = D + 1;
    Eigen::Matrix<double, 2 * n, 2 * n> w = Eigen::Matrix<double, 2 * n, 2 * n>::Zero();
    w.template topRightCorner<n, n>() = k;
    w.template bottomLeftCorner<n, n>().setIdentity();
    Eigen::Matrix<double, n, 2 * n> start;
    start << Hom<D>::Identity(), v;
    return (start * (s * w).exp()).template leftCols<n>();
  }
  Hom<D> frame(double s) const { return f0 * relative(s); }
  std::vector<Vertices<D>> poses_at(const std::vector<double>& times) const {
    std::vector<Vertices<D>> out;
    for (double s : times) out.push_back(vertices_of<D>(frame(s)));
    return out;
  }
  std::vector<Vertices<D>> poses(double tau) const { return poses_at({0.0, tau, 1.0}); }
};

/// K and V entries N(0, 0.8^2) (in the local frame of the first pose), the first pose from the
/// sampler, moved 10 times further from the world origin.
template <int D>
TrueUam<D> sample_uam(sampling::ConfigurationSampler<D>& s) {
  TrueUam<D> u;
  auto f0 = world_from_local<D>(s.random_pose(), "pose 0");
  u.f0 = *f0;
  u.f0.template topRightCorner<D, 1>() *= 10.0;
  u.k.setZero();
  u.v.setZero();
  for (int r = 0; r < D; ++r)
    for (int c = 0; c <= D; ++c) {
      u.k(r, c) = 0.8 * s.normal();
      u.v(r, c) = 0.8 * s.normal();
    }
  return u;
}

/// A UAM whose local frame may turn past the principal strip: K's linear block is
/// P Lambda P^-1 for a random P (entries N(0, 1), so its eigen-directions are in general position
/// in the world as well), Lambda either a conjugate pair (a + i w)^2 or two (2D) or three (3D)
/// real eigenvalues, each -w^2 (a turn) or a^2 (a stretch), with a in [-1, 1] and w uniform in
/// (0, max_turn); the translation column and V (zero when from_rest) are N(0, 0.8^2). The
/// frames are those of sample_uam (Eigen's exponential, never the solver). uam-rest's principal
/// branch reaches turns w <= pi, uam-mid's w <= 2 pi (sqrt K = 2 arccosh c).
template <int D>
TrueUam<D> sample_turning_uam(sampling::ConfigurationSampler<D>& s, double max_turn,
                              bool from_rest) {
  TrueUam<D> u = sample_uam<D>(s);
  if (from_rest) u.v.setZero();
  Eigen::Matrix<double, D, D> p, lambda = Eigen::Matrix<double, D, D>::Zero();
  do {
    for (int r = 0; r < D; ++r)
      for (int c = 0; c < D; ++c) p(r, c) = s.normal();
  } while (std::abs(p.determinant()) < 0.2);
  int next = 0;
  if (s.uniform(0.0, 1.0) < 0.5) {  // a conjugate pair of roots a +- i w
    const std::complex<double> root(s.uniform(-1.0, 1.0), s.uniform(0.0, max_turn));
    const std::complex<double> kappa = root * root;
    lambda(0, 0) = lambda(1, 1) = kappa.real();
    lambda(0, 1) = -kappa.imag();
    lambda(1, 0) = kappa.imag();
    next = 2;
  }
  for (int i = next; i < D; ++i) {
    const double w = s.uniform(0.0, max_turn), a = s.uniform(-1.0, 1.0);
    lambda(i, i) = s.uniform(0.0, 1.0) < 0.75 ? -w * w : a * a;
  }
  u.k.template topLeftCorner<D, D>() = p * lambda * p.inverse();
  return u;
}

}  // namespace uam::testing
