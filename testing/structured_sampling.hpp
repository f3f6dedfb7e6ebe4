// Structured motions in general position: linear maps with exact spectral structure (shears,
// Jordan blocks, repeated scalings, exact rotations, reflections, ...) built in world
// coordinates along random directions, applied to random first poses, with and without a
// translation, and optionally perturbed into nearly defective maps. Unlike sampling.hpp's
// regimes, nothing is built in the solver's own local frame: the first pose's frame conjugates
// the structure into a general, non-normal relative motion G1 = F0^-1 F1, the case a solver
// that works in that frame must survive.
#pragma once

#include <random>
#include <vector>

#include "solver/types.hpp"

namespace uam::sampling {

enum class StructuredMap {
  kShear,            // I + s d n^T, d, n orthonormal: a Jordan block at 1 (N^2 = 0)
  kJordan,           // 2D: a (I + s d n^T); 3D: a Jordan block of size 2 or 3 at a != 1
  kUniformScaling,   // a I
  kRepeatedScaling,  // 2D: diag(a, b) on a random frame; 3D: diag(a, a, b), a repeated entry
  kRotation,         // exact turns: Pythagorean angles, quarter turns
  kHalfTurn,         // a half turn (2D: -I; 3D: about a random axis): on the branch cuts
  kRotationScaling,  // a R
  kIdentity,         // I
  kTranslation,      // I, with a translation always
  kReflection,       // I - 2 n n^T: no SAM, no UAM from rest
};

const std::vector<StructuredMap>& all_structured_maps();
const char* structured_map_name(StructuredMap m);

/// One configuration: P1 = W1 P0 + t1 and Pm = Wm P0 + tm with W1, Wm of the same kind.
template <int D>
struct StructuredCase {
  StructuredMap map;
  Vertices<D> p0, pm, p1;
  Hom<D> w1;                  // the world affine map from P0 to P1 (perturbation included)
  bool unipotent = false;     // linear part of W1 is I + N, N^2 = 0, exactly (docs/math.md)
  double perturbation = 0.0;  // relative size of the random perturbation of W1 and Wm
};

template <int D>
class StructuredSampler {
 public:
  explicit StructuredSampler(unsigned seed) : rng_(seed) {}

  /// A configuration of the given kind. `dyadic`: vertices, shear amounts and scalings are
  /// multiples of 1/16 (the maps of exact kinds are then applied exactly on axis directions);
  /// else arbitrary doubles. `perturb`: W1 and Wm get a random relative perturbation of size
  /// 10^U(-15, -6), which makes a defective map nearly defective.
  /// The first pose has normalised volume at least `min_volume` (first_pose).
  StructuredCase<D> sample(StructuredMap map, bool dyadic, bool perturb, double min_volume = 0.05);

  /// A random first pose, vertices in [-3, 3], of normalised volume at least `min_volume`.
  Vertices<D> first_pose(bool dyadic, double min_volume);

 private:
  double uniform(double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng_); }
  int integer(int a, int b) { return std::uniform_int_distribution<int>(a, b)(rng_); }
  double dyadic_in(double a, double b) { return integer(int(a * 16), int(b * 16)) / 16.0; }
  /// An orthonormal frame of world directions: axes (permuted, signed), Pythagorean directions
  /// (exact rationals, then rounded) or a random rotation.
  Lin<D> directions(bool dyadic);
  Lin<D> map_of(StructuredMap map, bool dyadic);
  Eigen::Matrix<double, D, 1> translation(bool dyadic);

  std::mt19937_64 rng_;
};

}  // namespace uam::sampling
