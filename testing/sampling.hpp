// Reproducible random configurations across the eigen-regimes of the solver, for the tests
// and the stress driver.
#pragma once

#include <algorithm>
#include <random>
#include <string>
#include <vector>

#include "solver/pose.hpp"
#include "solver/types.hpp"

namespace uam::sampling {

/// The regimes sampled: each stresses one branch of the closed form.
enum class Regime {
  kGeneric,          // random linear part, random translation
  kNearIdentity,     // I + 1e-8 N: all eigenvalues clustered at the homogeneous 1
  kRotation,         // rigid turns from 1e-6 rad up to pi - 1e-6
  kNearHalfTurn,     // turns within 1e-3 .. 1e-7 of a half turn (eigenvalues near -1)
  kUniformScaling,   // s I: repeated eigenvalues
  kShear,            // s (I + a e_i e_j^T): Jordan blocks
  kTranslation,      // pure translations: linear part I
  kRotationScaling,  // similarities
  kScaleExtremes,    // generic motions of poses of size 1e-6 or 1e6, offset 1e5
};

const std::vector<Regime>& all_regimes();
const char* regime_name(Regime r);

/// Three poses P0, Pm, P1 (Pm is meant for t = 1/2) in dimension D.
template <int D>
struct Configuration {
  Regime regime;
  Vertices<D> p0, pm, p1;
};

template <int D>
class ConfigurationSampler {
 public:
  explicit ConfigurationSampler(unsigned seed) : rng_(seed) {}

  /// One configuration of the given regime. G1 = F0^-1 F1 and Gm = F0^-1 Fm are built in the
  /// local frame of P0 so that the regime's spectrum is exact; P0 is a random well-shaped pose.
  Configuration<D> sample(Regime r);

  /// A random well-shaped pose (normalised volume >= 0.3), coordinates in [-1, 1].
  Vertices<D> random_pose();
  /// A random rotation by `angle` (about a random axis in 3D).
  Lin<D> rotation(double angle);
  /// A random linear map with entries I + spread N(0, 1).
  Lin<D> perturbed_identity(double spread);
  double uniform(double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng_); }
  double normal() { return std::normal_distribution<double>(0.0, 1.0)(rng_); }
  std::mt19937_64& rng() { return rng_; }

 private:
  std::mt19937_64 rng_;
};

/// The homogeneous matrix [[linear, translation], [0, 1]].
template <int D>
Hom<D> affine(const Lin<D>& linear, const Eigen::Matrix<double, D, 1>& translation) {
  Hom<D> h = Hom<D>::Identity();
  h.template topLeftCorner<D, D>() = linear;
  h.template topRightCorner<D, 1>() = translation;
  return h;
}

/// The scale of a configuration (golden/README.md): errors are measured relative to it.
template <int D>
double scale_of(const std::vector<Vertices<D>>& poses) {
  return configuration_scale<D>(poses);
}

/// The vertices of `p` mapped by the world affinity `w` (cf. moved(), which applies G in the
/// local frame of a pose).
template <int D>
Vertices<D> transformed(const Hom<D>& w, const Vertices<D>& p) {
  return ((w.template topLeftCorner<D, D>() * p).colwise() + w.template topRightCorner<D, 1>())
      .eval();
}

/// Vertices of the pose F0 G, for the frame F0 of `p0` and a relative motion G.
template <int D>
Vertices<D> moved(const Vertices<D>& p0, const Hom<D>& g);

}  // namespace uam::sampling
