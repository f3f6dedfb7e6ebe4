// Divided differences f[z_0, ..., z_k] of a kernel at (possibly repeated or clustered) nodes.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <new>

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
  DividedDifferences(const Kernel& f, const Spectrum& s);

  cplx of(unsigned subset);

 private:
  struct Cluster {
    TaylorCentre centre;
    int order = 0;  // highest Taylor coefficient computed
    // The series' unit of length u, a power of two: a[j] holds the coefficient times u^j and
    // offsets are taken in units of u, so that neither d^j nor f^(j)(c) / j! leaves double
    // range (u = 1 unless the radius's powers up to the series' order would).
    double unit = 1.0;
    bool real = false;  // the centre and every coefficient real
    UninitialisedArray<cplx, thresholds::kMaxTaylorOrder + 1> a;
  };

  void find_clusters();
  void cluster_within(unsigned members, double fraction);
  bool build_cluster(int root, unsigned members);
  cplx compute(unsigned subset);
  cplx from_series(const Cluster& c, unsigned subset, int k) const;

  const Kernel& f_;
  Spectrum s_;
  std::array<int, 4> label_{};
  std::array<int, 4> cluster_of_root_{};  // index into clusters_, -1 if none
  std::array<Cluster, 2> clusters_;       // at most two clusters of >= 2 among 4 nodes
  int cluster_count_ = 0;
  std::uint16_t known_ = 0;  // bit S: memo_[S] holds f[S]
  UninitialisedArray<cplx, 16> memo_;
};

/// The Newton coefficients d_k = f[z_0, ..., z_k], k = 0..size-1, for the nodes in their order.
std::array<cplx, 4> newton_coefficients(const Kernel& f, const Spectrum& s);

}  // namespace uam
