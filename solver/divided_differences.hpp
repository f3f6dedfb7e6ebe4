// Divided differences f[z_0, ..., z_k] of a kernel at (possibly repeated or clustered) nodes.
#pragma once

#include <array>

#include "solver/kernels.hpp"
#include "solver/spectrum.hpp"

namespace uam {

/// The Newton coefficients d_k = f[z_0, ..., z_k], k = 0..size-1, for the nodes in their order.
///
/// Nodes closer than thresholds::kClusterFraction of the kernel's convergence radius form a
/// cluster; within a cluster, f[z_0..z_k] = sum_{m >= k} a_m h_{m-k}(z_0 - c, ..., z_k - c),
/// with a_m the Taylor coefficients of f about the centre c and h_j the complete homogeneous
/// symmetric polynomials (exact for repeated nodes, no cancellation for close ones). Sets that
/// span clusters use f[S] = (f[S \ {a}] - f[S \ {b}]) / (b - a) for a, b in different clusters.
/// Cost: at most 16 subsets of at most 4 nodes; Taylor coefficients only for clusters.
std::array<cplx, 4> newton_coefficients(const Kernel& f, const Spectrum& s);

}  // namespace uam
