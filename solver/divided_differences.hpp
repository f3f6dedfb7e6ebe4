// Divided differences f[z_0, ..., z_k] of a kernel at (possibly repeated or clustered) nodes.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <new>
#include <optional>
#include <span>

#include "solver/kernels.hpp"
#include "solver/spectrum.hpp"
#include "solver/thresholds.hpp"

namespace uam {

/// N objects of an implicit-lifetime type T (std::complex<double>) in storage that is not
/// initialised, for buffers of which only a prefix is written and read: a std::array<cplx, N>
/// would zero all of it at every construction (2 KB per DividedDifferences).
template <class T, std::size_t N>
struct UninitialisedArray {
  alignas(T) std::byte bytes[sizeof(T) * N];
  T* data() { return std::launder(reinterpret_cast<T*>(bytes)); }
  const T* data() const { return std::launder(reinterpret_cast<const T*>(bytes)); }
  T& operator[](std::size_t i) { return data()[i]; }
  const T& operator[](std::size_t i) const { return data()[i]; }
};

/// The Taylor series of a kernel about the centre of a cluster of nodes, to the order that the
/// cluster's divided differences need.
struct TaylorCluster {
  TaylorCentre centre;
  int order = 0;  // highest Taylor coefficient computed
  // The series' unit of length u, a power of two: a[j] holds the coefficient times u^j and
  // offsets are taken in units of u, so that neither d^j nor f^(j)(c) / j! leaves double
  // range (u = 1 unless the radius's powers up to the series' order would).
  double unit = 1.0;
  bool real = false;  // the centre and every coefficient real
  UninitialisedArray<cplx, thresholds::kMaxTaylorOrder + 1> a;
};

/// Divided differences f[z_i : i in S] for subsets S of the nodes (bit i of `subset`: node i).
///
/// Nodes closer than thresholds::kClusterFraction of the kernel's convergence radius form a
/// cluster; within a cluster, f[z_0..z_k] = sum_{m >= k} a_m h_{m-k}(z_0 - c, ..., z_k - c),
/// with a_m the Taylor coefficients of f about the centre c and h_j the complete homogeneous
/// symmetric polynomials (exact for repeated nodes, no cancellation for close ones). Sets that
/// span clusters use f[S] = (f[S \ {a}] - f[S \ {b}]) / (b - a) for a, b in different clusters.
/// Cost: at most 16 subsets of at most 4 nodes; Taylor coefficients only for clusters.
class DividedDifferences {
 public:
  /// The most kernels one instance carries.
  static constexpr int kMaxKernels = 4;

  DividedDifferences(const Kernel& f, const Spectrum& s);
  /// The differences of several kernels (at most kMaxKernels), each of which must have the same
  /// clusters as kernels[0] (Kernel::same_clusters; the caller checks it, as HomogeneousFunction
  /// does): one grouping, one centre and one set of offsets per cluster, and for each kernel the
  /// same doubles as its own DividedDifferences gives.
  DividedDifferences(std::span<const Kernel* const> kernels, const Spectrum& s);

  /// f[S] of kernel `kernel` (its index among the kernels given).
  cplx of(unsigned subset, int kernel = 0) { return values(subset)[kernel]; }

 private:
  using Cluster = TaylorCluster;

  void find_clusters();
  void cluster_within(unsigned members, double fraction);
  bool build_cluster(int root, unsigned members);
  // f[S] of every kernel, memoised.
  const cplx* values(unsigned subset);
  void compute(unsigned subset, cplx* out);

  Spectrum s_;
  std::array<const Kernel*, kMaxKernels> f_{};
  int kernels_ = 1;
  std::array<int, 4> label_{};
  std::array<int, 4> cluster_of_root_{};  // index into clusters_, -1 if none
  std::array<Cluster, 2> clusters_;       // at most two clusters of >= 2 among 4 nodes
  int cluster_count_ = 0;
  // Per cluster: each kernel's coefficients (kernel 0's in the cluster itself) and whether
  // they and the centre are real.
  std::array<std::array<UninitialisedArray<cplx, thresholds::kMaxTaylorOrder + 1>, kMaxKernels - 1>,
             2>
      more_coefficients_;
  std::array<std::array<const cplx*, kMaxKernels>, 2> coefficients_{};
  std::array<std::array<bool, kMaxKernels>, 2> real_{};
  std::uint16_t known_ = 0;  // bit S: memo_[S kMaxKernels + i] holds f_i[S]
  UninitialisedArray<cplx, 16 * kMaxKernels> memo_;
};

/// The highest Taylor coefficient that the divided differences of `count` nodes need, all within
/// `ratio` of the series' convergence radius from its centre (0 < ratio <= kMaxSeriesRatio, or
/// 0 for nodes at the centre): the terms until ratio^j < eps / 8, capped at kMaxTaylorOrder.
int cluster_series_order(int count, double ratio);

/// The divided differences that f of a homogeneous matrix needs (matrix_function.hpp), for
/// nodes z_0..z_(n-2) of its linear block and the corner c = z_(n-1).
struct HomogeneousDifferences {
  std::array<double, 3> leading;      // f[z_0..z_k], k = 0..n-2
  std::array<double, 3> with_corner;  // f[z_0..z_k, c], k = 0..n-2
  double corner;                      // f[c]
};

/// Those differences where every two nodes are closer than thresholds::kClusterFraction of
/// f's radius at both, so that DividedDifferences would take them all as one cluster, and the
/// nodes, the centre and the series are real: the shear regime (a generator whose eigenvalues
/// and corner are equal to rounding), or any real spectrum at small enough t. The h_j are
/// built once along the nested subsets, node by node in the order DividedDifferences adds
/// them, so each difference is the same double it gives, without its search for clusters and
/// its memo. nullopt elsewhere (DividedDifferences decides).
std::optional<HomogeneousDifferences> one_real_cluster(const Kernel& f, const Spectrum& s);

/// The same for several kernels with the same clusters (Kernel::same_clusters), out[i] for
/// kernels[i], each the same doubles as one_real_cluster(*kernels[i], s) gives; the offsets'
/// h_j are built once. False where any of them would decline or the kernels' clusters differ
/// (then out is unspecified).
bool one_real_cluster(std::span<const Kernel* const> kernels, const Spectrum& s,
                      HomogeneousDifferences* out);

/// The Newton coefficients d_k = f[z_0, ..., z_k], k = 0..size-1, for the nodes in their order.
std::array<cplx, 4> newton_coefficients(const Kernel& f, const Spectrum& s);

}  // namespace uam
