// The linear blocks of every UAM through three poses at key times, from a nonlinear eigenvalue
// problem (docs/math.md, "Key times: the spectrum").
//
// The linear block L of A (L'' = L Kl) with L(0) = I, L(tau) = M1, L(1) = M2, where
// Kl = P diag(lambda) P^-1, obeys column by column, with sigma_t(lambda) = sinh(t mu) / mu
// (mu^2 = lambda, entire in lambda) and the initial velocity eliminated:
//   T(lambda) p = 0,   T(lambda) = sigma_1(lambda) M1 - sigma_tau(lambda) M2 -
//   sigma_{1-tau}(lambda) I
// (sigma_tau cosh(mu) - sigma_1 cosh(tau mu) = -sigma_{1-tau}). Conversely every D roots of
// det T whose null vectors are independent, closed under conjugation, and with sinh(mu) != 0
// (so that the velocity is determined) give a real Kl whose UAM meets M1 and M2. So the roots
// of one scalar entire function within a region list every UAM whose K has its eigenvalues
// there; no continuation from a known motion is involved.
#pragma once

#include <Eigen/Core>
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "solver/types.hpp"

namespace uam {

template <int D>
using Linear = Eigen::Matrix<double, D, D>;

/// A root lambda of det T with Im lambda >= 0 and its null vector (real for a real lambda).
template <int D>
struct KeyTimeRoot {
  cplx lambda;
  Eigen::Matrix<cplx, D, 1> p;
};

template <int D>
struct KeyTimeSpectrum {
  std::vector<KeyTimeRoot<D>> roots;
  /// The region searched: mu = sqrt(lambda) with 0 <= Re mu <= max_stretch, |Im mu| <= max_turn.
  double max_stretch = 0.0, max_turn = 0.0;
  /// Roots dropped because sinh(mu) ~ 0 there (the velocity would not be determined).
  int undetermined = 0;
  /// The roots in the region with multiplicity, by the argument principle (-1: not counted, a
  /// root on its boundary), those found (a complex lambda and its conjugate count two), and the
  /// grid refinements it took: the list is complete where found == count.
  int count = -1, found = 0, refinements = 0;
};

/// The roots of det T in the region (Newton's method in lambda from a grid in mu, merged),
/// counted by the argument principle and searched on finer grids until all are found.
template <int D>
KeyTimeSpectrum<D> key_time_spectrum(const Linear<D>& m1, const Linear<D>& m2, double tau,
                                     double max_turn);

/// A real Kl = P diag(lambda) P^-1 and the condition |P|_F |P^-1|_F of its basis (unit columns).
template <int D>
struct KeyTimeBlock {
  Linear<D> k;
  double condition;
  Eigen::Matrix<cplx, D, D> basis, basis_inverse;  // P, P^-1
  Eigen::Matrix<cplx, D, 1> eigenvalues;           // lambda
};

/// A choice of roots of `s` that makes a real Kl: D real roots, or (in 2D) one complex root, or
/// (in 3D) a real root and a complex one; a complex root fills two columns, with its conjugate,
/// and the unused slots are -1.
template <int D>
using KeyTimeRootChoice = std::array<int, D>;

/// Every such choice, real roots before pairs, in increasing indices.
template <int D>
std::vector<KeyTimeRootChoice<D>> key_time_root_choices(const KeyTimeSpectrum<D>& s);

/// The real Kl of one choice, or nothing where its basis P is singular or of condition above
/// max_condition.
template <int D>
std::optional<KeyTimeBlock<D>> key_time_linear_block(const KeyTimeSpectrum<D>& s,
                                                     const KeyTimeRootChoice<D>& choice,
                                                     double max_condition);

/// Every real Kl from D roots of `s` (key_time_root_choices) whose basis P has condition at most
/// max_condition; `skipped` counts the choices refused for their condition.
template <int D>
std::vector<KeyTimeBlock<D>> key_time_linear_blocks(const KeyTimeSpectrum<D>& s,
                                                    double max_condition, int* skipped);

}  // namespace uam
