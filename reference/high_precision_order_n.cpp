// The order-n motion at high precision (high_precision.hpp): Newton on the block-companion
// exponential, MPFR for the misfit, double for the Jacobian.
#include <algorithm>
#include <sstream>
#include <string>

#include "reference/fit_support.hpp"
#include "reference/high_precision.hpp"
#include "reference/matrix_functions.hpp"
#include "reference/mpreal_matrix.hpp"

namespace uam::reference {

using mp::MatR;
using mp::Real;
using mp::VecR;

struct HighPrecisionOrderN::State {
  int order = 0, bits = kDefaultPrecisionBits;
  MatR f0, m;                 // the first pose's frame and M, at the working precision
  std::vector<MatR> initial;  // D_1 .. D_{n-1}
  double residual = 0.0;
  int iterations = 0;
};

namespace {

// Newton stops after this many steps; from a start within 1e-8 it needs three or four.
constexpr int kMaxNewtonSteps = 40;
// Converged when the misfit is within 2^(24 - bits) of the relative motions' size, as in
// high_precision.cpp: 24 bits for the conditioning of exp and of the Jacobian solve.
constexpr int kResidualSlackBits = 24;

// The block companion matrix C of A^(n) = A M (header), for M of size S.
template <typename Mat>
Mat companion(const Mat& m, int order) {
  const Eigen::Index s = m.rows();
  Mat c = Mat::Zero(order * s, order * s);
  c.block(0, (order - 1) * s, s, s) = m;
  for (int k = 1; k < order; ++k) c.block(k * s, (k - 1) * s, s, s) = Mat::Identity(s, s);
  return c;
}

// A(s) = [I, D_1, ..., D_{n-1}] exp(s C) [I; 0; ...].
template <typename Mat, typename Exp>
Mat pose_at(const Mat& m, const std::vector<Mat>& initial, const Mat& scaled_c, const Exp& exp) {
  const Eigen::Index s = m.rows();
  const Mat e = exp(scaled_c);
  Mat a = e.block(0, 0, s, s);
  for (std::size_t k = 0; k < initial.size(); ++k) a += initial[k] * e.block((k + 1) * s, 0, s, s);
  return a;
}

// The unknowns: the top S - 1 rows of M and of the free D_k (the last rows are zero).
struct Layout {
  Eigen::Index size;  // S = D + 1
  int free;           // free initial derivatives

  Eigen::Index count() const { return (1 + free) * (size - 1) * size; }
  template <typename Mat>
  void unpack(const Eigen::Matrix<typename Mat::Scalar, Eigen::Dynamic, 1>& x, Mat* m,
              std::vector<Mat>* d) const {
    std::vector<Mat> all(1 + free, Mat::Zero(size, size));
    Eigen::Index i = 0;
    for (Mat& b : all)
      for (Eigen::Index r = 0; r + 1 < size; ++r)
        for (Eigen::Index c = 0; c < size; ++c) b(r, c) = x(i++);
    *m = all.front();
    d->assign(all.begin() + 1, all.end());
  }
  template <typename Mat>
  Eigen::Matrix<typename Mat::Scalar, Eigen::Dynamic, 1> pack(const Mat& m,
                                                              const std::vector<Mat>& d) const {
    Eigen::Matrix<typename Mat::Scalar, Eigen::Dynamic, 1> x(count());
    Eigen::Index i = 0;
    for (int k = 0; k <= free; ++k) {
      const Mat& b = k == 0 ? m : d[k - 1];
      for (Eigen::Index r = 0; r + 1 < size; ++r)
        for (Eigen::Index c = 0; c < size; ++c) x(i++) = b(r, c);
    }
    return x;
  }
};

// The misfit A(s_i) - G_i, i >= 1, top rows, for either scalar type.
template <typename Mat, typename Exp>
Eigen::Matrix<typename Mat::Scalar, Eigen::Dynamic, 1> misfit(
    const Layout& u, int order, const Eigen::Matrix<typename Mat::Scalar, Eigen::Dynamic, 1>& x,
    const std::vector<Mat>& g, const std::vector<double>& times, const Exp& exp) {
  using Scalar = typename Mat::Scalar;
  Mat m;
  std::vector<Mat> d;
  u.unpack(x, &m, &d);
  const Mat c = companion(m, order);
  Eigen::Matrix<Scalar, Eigen::Dynamic, 1> r(u.count());
  Eigen::Index i = 0;
  for (std::size_t p = 1; p < g.size(); ++p) {
    const Mat diff = pose_at(m, d, Mat(Scalar(times[p]) * c), exp) - g[p];
    for (Eigen::Index row = 0; row + 1 < u.size; ++row)
      for (Eigen::Index col = 0; col < u.size; ++col) r(i++) = diff(row, col);
  }
  return r;
}

const auto kMpExp = [](const MatR& x) { return mp::exponential(x); };
const auto kDoubleExp = [](const DynamicMatrix& x) { return matrix_exp(x); };

// Central differences with step 1e-6 (1 + |x_j|) on the double misfit.
DynamicMatrix jacobian(const Layout& u, int order, const Eigen::VectorXd& x,
                       const std::vector<DynamicMatrix>& g, const std::vector<double>& times) {
  DynamicMatrix j(x.size(), x.size());
  for (Eigen::Index c = 0; c < x.size(); ++c) {
    const double h = 1e-6 * (1.0 + std::abs(x(c)));
    Eigen::VectorXd xp = x, xm = x;
    xp(c) += h;
    xm(c) -= h;
    j.col(c) =
        (misfit(u, order, xp, g, times, kDoubleExp) - misfit(u, order, xm, g, times, kDoubleExp)) /
        (2.0 * h);
  }
  return j;
}

}  // namespace

Result<HighPrecisionOrderN> high_precision_order_n(
    int order, const std::vector<DynamicMatrix>& poses, const std::vector<double>& times,
    const DynamicMatrix& start_m, const std::vector<DynamicMatrix>& start_initial, int bits) {
  if (auto f = check_order_n_sizes(order, poses.size(), times, start_initial.size())) return *f;
  const mp::PrecisionScope scope(bits);
  auto s = std::make_shared<HighPrecisionOrderN::State>();
  s->order = order;
  s->bits = bits;
  s->f0 = mp::frame_of(poses.front());
  const MatR f0_inv = s->f0.inverse();
  std::vector<MatR> g;
  std::vector<DynamicMatrix> g_double;
  Real target = 0;
  for (const DynamicMatrix& p : poses) {
    g.push_back(f0_inv * mp::frame_of(p));
    g_double.push_back(mp::to_double(g.back()));
    target = std::max(target, mp::max_abs(g.back()));
  }
  const Layout u{s->f0.rows(), static_cast<int>(poses.size()) - 2};
  std::vector<MatR> d0;
  for (const DynamicMatrix& d : start_initial) d0.push_back(mp::to_real(d));
  VecR x = u.pack(mp::to_real(start_m), d0);
  const Real tolerance = mpfr::ldexp(Real(1), kResidualSlackBits - bits) * (1 + target);
  // Newton with the Jacobian in double (its corrections are tiny, so solving for them in double
  // loses nothing), taken anew at every step; stops where the misfit stops shrinking.
  VecR r = misfit(u, order, x, g, times, kMpExp);
  Real now = mp::inf_norm(r);
  while (isfinite(now) && now > tolerance && s->iterations < kMaxNewtonSteps) {
    const Eigen::PartialPivLU<DynamicMatrix> lu(
        jacobian(u, order, mp::to_double(x), g_double, times));
    const Eigen::VectorXd dx = lu.solve(mp::to_double(r));
    if (!dx.allFinite()) break;
    VecR next = x;
    for (Eigen::Index j = 0; j < x.size(); ++j) next(j) -= Real(dx(j));
    const VecR r_next = misfit(u, order, next, g, times, kMpExp);
    ++s->iterations;
    const Real after = mp::inf_norm(r_next);
    if (!(after < now)) break;
    x = next, r = r_next, now = after;
  }
  s->residual = (now / (1 + target)).toDouble();
  if (!(now <= tolerance)) {
    std::ostringstream message;
    message.precision(3);
    message << "Newton's method did not reach the working precision of " << bits
            << " bits: residual " << s->residual << " after " << s->iterations << " steps";
    return Failure{Reason::kIllConditioned, message.str()};
  }
  u.unpack(x, &s->m, &s->initial);
  s->initial.resize(order - 1, MatR::Zero(u.size, u.size));
  return HighPrecisionOrderN(std::move(s));
}

DynamicMatrix HighPrecisionOrderN::vertices(double t) const {
  const mp::PrecisionScope scope(state_->bits);
  const State& s = *state_;
  const MatR a = pose_at(s.m, s.initial, MatR(Real(t) * companion(s.m, s.order)), kMpExp);
  return mp::vertices_of(MatR(s.f0 * a));
}

DynamicMatrix HighPrecisionOrderN::local_derivative() const {
  const mp::PrecisionScope scope(state_->bits);
  return mp::to_double(state_->m);
}

std::vector<DynamicMatrix> HighPrecisionOrderN::initial_derivatives() const {
  const mp::PrecisionScope scope(state_->bits);
  std::vector<DynamicMatrix> out;
  for (const MatR& d : state_->initial) out.push_back(mp::to_double(d));
  return out;
}

double HighPrecisionOrderN::residual() const { return state_->residual; }
int HighPrecisionOrderN::newton_iterations() const { return state_->iterations; }

}  // namespace uam::reference
