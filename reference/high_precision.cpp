#include "reference/high_precision.hpp"

#include <algorithm>
#include <sstream>
#include <string>

#include "reference/matrix_functions.hpp"
#include "reference/mpreal_matrix.hpp"

namespace uam::reference {

using mp::exponential;
using mp::frame_of;
using mp::inf_norm;
using mp::MatR;
using mp::max_abs;
using mp::PrecisionScope;
using mp::Real;
using mp::to_double;
using mp::to_real;
using mp::VecR;
using mp::vertices_of;

struct HighPrecisionMotion::State {
  Method method = Method::kSam;
  int bits = kDefaultPrecisionBits;
  MatR f0;  // frame of the first pose, formed at the working precision
  MatR k;   // K (uam) or L (sam)
  MatR v;   // V (uam-mid; zero for uam-rest)
  double residual = 0.0;
  int iterations = 0;
};

namespace {

// Simplified Newton stops after this many steps: it gains ~30 bits a step on well-conditioned
// configurations (under 10 steps at 256 bits), fewer on ill-conditioned ones.
constexpr int kMaxNewtonSteps = 40;
// Converged when the misfit is within 2^(24 - bits) of the relative motion's size: 24 bits for
// the conditioning of exp and of the Jacobian solve, still ~2^-232 at 256 bits.
constexpr int kResidualSlackBits = 24;

// exp(t [[0, K], [I, 0]]) = [[C(t), K S(t)], [S(t), C(t)]] (thesis eq. 3.24).
MatR chebyshev_blocks(const MatR& k, const Real& t) {
  const Eigen::Index n = k.rows();
  MatR b = MatR::Zero(2 * n, 2 * n);
  b.topRightCorner(n, n) = t * k;
  for (Eigen::Index i = 0; i < n; ++i) b(n + i, i) = t;
  return exponential(b);
}

MatR pose_from_blocks(const MatR& e, const MatR& v) {
  const Eigen::Index n = v.rows();
  return e.topLeftCorner(n, n) + v * e.bottomLeftCorner(n, n);
}

// The unknowns are the top n rows of L or K (and of V for uam-mid): the last row of a
// homogeneous velocity or acceleration is zero.
struct Unknowns {
  Method method;
  Eigen::Index size;  // n + 1

  Eigen::Index count() const { return (method == Method::kUamMid ? 2 : 1) * (size - 1) * size; }
  VecR pack(const MatR& k, const MatR& v) const {
    VecR x(count());
    Eigen::Index i = 0;
    for (Eigen::Index r = 0; r + 1 < size; ++r)
      for (Eigen::Index c = 0; c < size; ++c) {
        x(i++) = k(r, c);
        if (method == Method::kUamMid) x(i++) = v(r, c);
      }
    return x;
  }
  void unpack(const VecR& x, MatR* k, MatR* v) const {
    *k = MatR::Zero(size, size);
    *v = MatR::Zero(size, size);
    Eigen::Index i = 0;
    for (Eigen::Index r = 0; r + 1 < size; ++r)
      for (Eigen::Index c = 0; c < size; ++c) {
        (*k)(r, c) = x(i++);
        if (method == Method::kUamMid) (*v)(r, c) = x(i++);
      }
  }
};

// The defining equations' misfit: exp(L) - G1 (sam), C(1) - G1 (uam-rest), or
// A(1/2) - Gm and A(1) - G1 (uam-mid), top n rows.
VecR misfit(const Unknowns& u, const VecR& x, const MatR& gm, const MatR& g1) {
  MatR k, v;
  u.unpack(x, &k, &v);
  std::vector<MatR> diffs;
  if (u.method == Method::kSam) {
    diffs.push_back(exponential(k) - g1);
  } else if (u.method == Method::kUamRest) {
    diffs.push_back(pose_from_blocks(chebyshev_blocks(k, Real(1)), v) - g1);
  } else {
    const MatR half = chebyshev_blocks(k, Real(0.5));
    diffs.push_back(pose_from_blocks(half, v) - gm);
    diffs.push_back(pose_from_blocks(half * half, v) - g1);
  }
  VecR r(u.count());
  Eigen::Index i = 0;
  for (const MatR& d : diffs)
    for (Eigen::Index row = 0; row + 1 < u.size; ++row)
      for (Eigen::Index c = 0; c < u.size; ++c) r(i++) = d(row, c);
  return r;
}

// The misfit in double precision (Eigen's exp), for the Jacobian only.
Eigen::VectorXd double_misfit(const Unknowns& u, const Eigen::VectorXd& x, const DynamicMatrix& gm,
                              const DynamicMatrix& g1) {
  const Eigen::Index n = u.size;
  DynamicMatrix k = DynamicMatrix::Zero(n, n), v = DynamicMatrix::Zero(n, n);
  Eigen::Index i = 0;
  for (Eigen::Index r = 0; r + 1 < n; ++r)
    for (Eigen::Index c = 0; c < n; ++c) {
      k(r, c) = x(i++);
      if (u.method == Method::kUamMid) v(r, c) = x(i++);
    }
  auto pose = [&](double t) {
    DynamicMatrix b = DynamicMatrix::Zero(2 * n, 2 * n);
    b.topRightCorner(n, n) = t * k;
    b.bottomLeftCorner(n, n) = t * DynamicMatrix::Identity(n, n);
    const DynamicMatrix e = matrix_exp(b);
    return DynamicMatrix(e.topLeftCorner(n, n) + v * e.bottomLeftCorner(n, n));
  };
  std::vector<DynamicMatrix> diffs;
  if (u.method == Method::kSam) diffs.push_back(matrix_exp(k) - g1);
  if (u.method == Method::kUamRest) diffs.push_back(pose(1.0) - g1);
  if (u.method == Method::kUamMid) {
    diffs.push_back(pose(0.5) - gm);
    diffs.push_back(pose(1.0) - g1);
  }
  Eigen::VectorXd r(u.count());
  i = 0;
  for (const DynamicMatrix& d : diffs)
    for (Eigen::Index row = 0; row + 1 < n; ++row)
      for (Eigen::Index c = 0; c < n; ++c) r(i++) = d(row, c);
  return r;
}

// Central differences with step 1e-5 (1 + |x_j|): truncation ~1e-10, rounding ~1e-11.
DynamicMatrix double_jacobian(const Unknowns& u, const Eigen::VectorXd& x, const DynamicMatrix& gm,
                              const DynamicMatrix& g1) {
  DynamicMatrix j(x.size(), x.size());
  for (Eigen::Index c = 0; c < x.size(); ++c) {
    const double h = 1e-5 * (1.0 + std::abs(x(c)));
    Eigen::VectorXd xp = x, xm = x;
    xp(c) += h;
    xm(c) -= h;
    j.col(c) = (double_misfit(u, xp, gm, g1) - double_misfit(u, xm, gm, g1)) / (2.0 * h);
  }
  return j;
}

// Newton's method on the misfit from *x. The Jacobian is taken in double precision and kept
// while each step shrinks the misfit by kRefreshContraction or better (its relative error
// ~1e-10 from central differences makes a kept Jacobian contract by ~1e-10 times the
// conditioning per step, so a 1e-12 start needs about four steps at 128 bits); otherwise it
// is taken anew at the current point. The corrections are tiny, so solving for them in double
// loses nothing: only the misfit needs the working precision. False when the misfit stops
// shrinking (the start is outside the basin) or does not reach the tolerance.
bool refine(const Unknowns& u, VecR* x, const MatR& gm, const MatR& g1, const Real& tolerance,
            int* steps) {
  constexpr double kRefreshContraction = 1e-3;
  const DynamicMatrix gm_d = to_double(gm), g1_d = to_double(g1);
  Eigen::PartialPivLU<DynamicMatrix> jacobian(double_jacobian(u, to_double(*x), gm_d, g1_d));
  VecR r = misfit(u, *x, gm, g1);
  Real previous = inf_norm(r);
  while (isfinite(previous) && previous > tolerance && *steps < kMaxNewtonSteps) {
    const Eigen::VectorXd dx = jacobian.solve(to_double(r));
    if (!dx.allFinite()) return false;
    for (Eigen::Index j = 0; j < x->size(); ++j) (*x)(j) -= Real(dx(j));
    r = misfit(u, *x, gm, g1);
    ++*steps;
    const Real now = inf_norm(r);
    if (!(now < previous)) return false;
    if (now > kRefreshContraction * previous)
      jacobian.compute(double_jacobian(u, to_double(*x), gm_d, g1_d));
    previous = now;
  }
  return previous <= tolerance;
}

}  // namespace

Result<HighPrecisionMotion> high_precision_solve(Method method,
                                                 const std::vector<DynamicMatrix>& poses,
                                                 int bits) {
  const auto start = matfun_start(method, poses);
  if (!start) return start.failure();
  const PrecisionScope scope(bits);
  auto s = std::make_shared<HighPrecisionMotion::State>();
  s->method = method;
  s->bits = bits;
  s->f0 = frame_of(poses[0]);
  const MatR f0_inv = s->f0.inverse();
  const MatR g1 = f0_inv * frame_of(poses.back());
  const MatR gm = method == Method::kUamMid ? MatR(f0_inv * frame_of(poses[1])) : g1;

  const Unknowns u{method, s->f0.rows()};
  const Real target = std::max(max_abs(g1), max_abs(gm));
  const Real tolerance = Real(mpfr::ldexp(Real(1), kResidualSlackBits - bits)) * (1 + target);
  // Start from the double-precision reference; where its square roots of X - I fail or lose
  // the basin (near the identity, Jordan blocks, pure translations), from the Taylor
  // heuristic, exact to second order in G - I.
  VecR x;
  bool converged = false;
  if (start->theta.allFinite() && start->velocity.allFinite()) {
    const DynamicMatrix k0 =
        method == Method::kSam ? DynamicMatrix(start->theta.real()) : start->local_acceleration();
    const DynamicMatrix v0 =
        method == Method::kUamMid ? start->velocity : DynamicMatrix::Zero(u.size, u.size);
    x = u.pack(to_real(k0), to_real(v0));
    converged = refine(u, &x, gm, g1, tolerance, &s->iterations);
  }
  if (!converged) {
    const MatR id = MatR::Identity(u.size, u.size);
    const MatR w = g1 - id;
    MatR k0 = method == Method::kSam ? MatR(w - w * w / 2) : MatR(2 * w - w * w / 3);
    MatR v0 = MatR::Zero(u.size, u.size);
    if (method == Method::kUamMid) {  // the parabola through I, Gm, G1 at t = 0, 1/2, 1
      k0 = 4 * (id - 2 * gm + g1);
      v0 = 4 * gm - 3 * id - g1;
    }
    x = u.pack(k0, v0);
    converged = refine(u, &x, gm, g1, tolerance, &s->iterations);
  }
  const VecR r = misfit(u, x, gm, g1);
  s->residual = (inf_norm(r) / (1 + target)).toDouble();
  if (!converged) {
    std::ostringstream message;
    message.precision(3);
    message << "Newton's method did not reach the working precision of " << bits
            << " bits: residual " << s->residual << " after " << s->iterations << " steps";
    return Failure{Reason::kIllConditioned, message.str()};
  }
  MatR k, v;
  u.unpack(x, &k, &v);
  s->k = k;
  s->v = v;
  return HighPrecisionMotion(std::move(s));
}

DynamicMatrix HighPrecisionMotion::vertices(double t) const {
  const PrecisionScope scope(state_->bits);
  const State& s = *state_;
  const MatR a = s.method == Method::kSam ? exponential(Real(t) * s.k)
                                          : pose_from_blocks(chebyshev_blocks(s.k, Real(t)), s.v);
  return vertices_of(MatR(s.f0 * a));
}

DynamicMatrix HighPrecisionMotion::local_acceleration() const {
  const PrecisionScope scope(state_->bits);
  return to_double(state_->method == Method::kSam ? MatR(state_->k * state_->k) : state_->k);
}

DynamicMatrix HighPrecisionMotion::initial_velocity() const {
  const PrecisionScope scope(state_->bits);
  return to_double(state_->method == Method::kSam ? state_->k : state_->v);
}

double HighPrecisionMotion::residual() const { return state_->residual; }
int HighPrecisionMotion::newton_iterations() const { return state_->iterations; }

}  // namespace uam::reference
