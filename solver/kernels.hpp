// Scalar functions ("kernels") that the solver lifts to matrices, each with what its divided
// differences at clustered eigenvalues need: values, Taylor coefficients about a centre, and the
// radius within which that Taylor series can be trusted.
#pragma once

#include <array>
#include <cstddef>
#include <span>

#include "solver/thresholds.hpp"
#include "solver/types.hpp"

namespace uam {

/// A Taylor centre for a cluster of nodes and the radius within which its series is trusted
/// (the distance to the nearest singularity or branch cut of f or of the formulas that give its
/// coefficients).
struct TaylorCentre {
  cplx point;
  double radius;
};

/// Distance from z to the real ray (-inf, a]: the branch cut of log (a = 0), arccosh^2 (a = -1)
/// and the Mittag-Leffler inverses (a = lambda_c, mittag_leffler.hpp).
/// |z|, without hypot on the real line (the same value there).
inline double modulus(cplx z) { return z.imag() == 0.0 ? std::fabs(z.real()) : std::abs(z); }

inline double distance_to_ray(cplx z, double a) {
  return z.real() > a ? modulus(z - a) : std::abs(z.imag());
}

class Kernel {
 public:
  virtual ~Kernel() = default;
  /// f(z), principal branch, accurate for every z off the branch cut.
  virtual cplx value(cplx z) const = 0;
  /// Distance from z to the nearest singularity or cut of f (infinity for entire f, capped at
  /// the scale beyond which a single series needs too many terms).
  virtual double cluster_radius(cplx z) const = 0;
  /// Where to centre the Taylor series of a cluster with this mean and spread (max |z - mean|).
  virtual TaylorCentre centre(cplx mean, double spread) const = 0;
  /// Taylor coefficients out[k] = f^(k)(c) / k!, k = 0..order.
  virtual void taylor(cplx c, int order, cplx* out) const = 0;
  /// The same in units of length u: out[k] = f^(k)(c) u^k / k!, for centres so large or small
  /// that f^(k)(c) / k! itself leaves double range. By default from taylor(), one factor of u
  /// at a time (which cannot overflow, but keeps taylor()'s own underflow).
  virtual void taylor_in_units(cplx c, int order, double unit, cplx* out) const {
    taylor(c, order, out);
    for (int k = 1; k <= order; ++k)
      for (int i = 0; i < k; ++i) out[k] *= unit;
  }
  /// Whether `other` has this kernel's cluster_radius and centre at every point, so that one
  /// grouping of the nodes, one centre and one series order serve both (their coefficients
  /// differ). False unless a kernel knows it (the default).
  virtual bool same_clusters(const Kernel& other) const {
    (void)other;
    return false;
  }
  /// out[i] = kernels[i]->value(z), the same doubles, for kernels that each have the same
  /// clusters as this one (same_clusters); a kernel may share the work they have in common.
  virtual void values(std::span<const Kernel* const> kernels, cplx z, cplx* out) const {
    for (std::size_t i = 0; i < kernels.size(); ++i) out[i] = kernels[i]->value(z);
  }
};

/// log z, principal branch, cut (-inf, 0]. SAM: L = log G1 (docs/math.md).
class LogKernel final : public Kernel {
 public:
  cplx value(cplx z) const override;
  double cluster_radius(cplx z) const override;
  TaylorCentre centre(cplx mean, double spread) const override;
  void taylor(cplx c, int order, cplx* out) const override;
  void taylor_in_units(cplx c, int order, double unit, cplx* out) const override;
};

/// arccosh(z)^2, analytic at z = 1 (= 2 (z-1) - (z-1)^2 / 3 + ...), cut (-inf, -1].
/// UAM: K = arccosh(G1)^2 (case 1) and K = 4 arccosh(c)^2 (case 2) (docs/math.md).
class AcoshSquaredKernel final : public Kernel {
 public:
  cplx value(cplx z) const override;
  double cluster_radius(cplx z) const override;
  TaylorCentre centre(cplx mean, double spread) const override;
  void taylor(cplx c, int order, cplx* out) const override;
};

/// exp(t z), entire. SAM: A(t) = exp(t L).
class ExpKernel final : public Kernel {
 public:
  explicit ExpKernel(double t) : t_(t) {}
  cplx value(cplx z) const override;
  double cluster_radius(cplx z) const override;
  TaylorCentre centre(cplx mean, double spread) const override;
  void taylor(cplx c, int order, cplx* out) const override;

 private:
  double t_;
};

/// cosh(t sqrt u) = sum (t^2 u)^k / (2k)!, entire in u. UAM: C(t) = cosh(t sqrt K) (docs/math.md).
class CoshSqrtKernel final : public Kernel {
 public:
  explicit CoshSqrtKernel(double t) : t_(t) {}
  cplx value(cplx u) const override;
  double cluster_radius(cplx u) const override;
  TaylorCentre centre(cplx mean, double spread) const override;
  void taylor(cplx c, int order, cplx* out) const override;

 private:
  double t_;
};

/// sinh(t sqrt u) / sqrt u = sum t^(2k+1) u^k / (2k+1)!, entire in u.
/// UAM: S(t) = sinh(t sqrt K) / sqrt K (docs/math.md).
class SinhcSqrtKernel final : public Kernel {
 public:
  explicit SinhcSqrtKernel(double t) : t_(t) {}
  cplx value(cplx u) const override;
  double cluster_radius(cplx u) const override;
  TaylorCentre centre(cplx mean, double spread) const override;
  void taylor(cplx c, int order, cplx* out) const override;

 private:
  double t_;
};

/// sinh(a sqrt u) / sinh(b sqrt u) (derivative = false) or
/// sqrt u cosh(a sqrt u) / sinh(b sqrt u) (derivative = true, its d/da), b > 0: even in sqrt u,
/// so analytic in u except for poles at u = -(pi k / b)^2, k >= 1 (for b = 1/2 the eigenvalue
/// -1 of c, excluded by existence). UAM through a midpoint: U_2t-1(c) = sinh(t sqrt K) /
/// sinh(sqrt K / 2), its t-derivative the velocity (motion.hpp).
class SinhRatioKernel final : public Kernel {
 public:
  SinhRatioKernel(double a, double b, bool derivative) : a_(a), b_(b), derivative_(derivative) {}
  cplx value(cplx u) const override;
  double cluster_radius(cplx u) const override;
  TaylorCentre centre(cplx mean, double spread) const override;
  void taylor(cplx c, int order, cplx* out) const override;
  /// Both depend on b and max(|a|, b) alone: R(t) and R(t - 1/2) (and their derivatives) for
  /// t in [0, 1] share their clusters.
  bool same_clusters(const Kernel& other) const override;
  /// Away from 0, sqrt u, 1 - e^(-2 b sqrt u) and 1 / sinh(b sqrt u) once for all of them.
  void values(std::span<const Kernel* const> kernels, cplx u, cplx* out) const override;

 private:
  // value() near 0 (x = |u| max(a^2, b^2) < kRatioSeriesReach): the series about 0.
  cplx series_value(cplx u, double x) const;
  // value() elsewhere, given w = sqrt u (Re w >= 0), 1 - e^(-2 b w) and, once known, 1 /
  // sinh(b w) (computed here the first time a kernel needs it); T = double on the positive
  // real line (the same form in real arithmetic), else cplx.
  template <class T>
  T direct_value(T w, T denominator, T& inv_sinh, bool& inv_sinh_known) const;
  // value() on the negative real line, u = -s^2 (w = i s): sin(a s) / sin(b s), or
  // s cos(a s) / sin(b s), given 1 / sin(b s).
  double oscillating_value(double s, double inv_sin) const;

  // The coefficients about 0, y_0..y_order, computed once per kernel up to the largest order
  // asked for (value() and the divided differences of one evaluation ask for the same ones).
  const double* series_at_zero(int order) const;

  double a_, b_;
  bool derivative_;
  mutable int zero_order_ = -1;
  mutable std::array<double, thresholds::kMaxTaylorOrder + 1> zero_series_;
};

}  // namespace uam
