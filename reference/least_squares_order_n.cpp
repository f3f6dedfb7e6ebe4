// The Ceres fit of an order-n motion (least_squares.hpp, fit_order_n): the state
// (A, A', ..., A^(n-1)) evolves by its right product with the block companion
//   C = [[0, ..., 0, M], [I, 0, ..., 0], ..., [0, ..., I, 0]],
// so A(s) = [I, D_1, ..., D_{n-1}] exp(s C) [I; 0; ...; 0], the exponential by a Taylor series on
// s C / 2^j with |s C / 2^j|_1 <= 1/2, squared back j times. Dynamic sizes and one dynamic
// autodiff functor for every order and dimension: one instantiation to compile.
#include <ceres/ceres.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "reference/fit_support.hpp"
#include "reference/least_squares.hpp"

namespace uam::reference {

namespace {

// Taylor terms on |X|_1 <= 1/2: the tail after 2^-21 / 21! is below 1e-25.
constexpr int kTaylorTerms = 21;
// Ceres's derivative stride (the Jet width per evaluation pass).
constexpr int kStride = 4;
// Ceres iterations before a fit is given up: a cap on the cost of a fit that is not converging
// (`uam crosscheck`'s order-3 fits average 106 ms a case), not a convergence criterion (the
// misfit is).
constexpr int kMaxIterations = 60;

template <typename T>
using Mat = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>;

template <typename T>
Mat<T> exponential(const Mat<T>& x) {
  double norm = 0.0;
  for (Eigen::Index c = 0; c < x.cols(); ++c) {
    double col = 0.0;
    for (Eigen::Index r = 0; r < x.rows(); ++r) col += std::abs(value_of(x(r, c)));
    norm = std::max(norm, col);
  }
  int squarings = 0;
  while (norm > 0.5 && squarings < 1000) norm /= 2.0, ++squarings;
  const Mat<T> y = x / T(std::ldexp(1.0, squarings));
  Mat<T> sum = Mat<T>::Identity(x.rows(), x.cols()), term = sum;
  for (int k = 1; k <= kTaylorTerms; ++k) {
    term = (term * y) / T(static_cast<double>(k));
    sum += term;
  }
  for (int i = 0; i < squarings; ++i) sum = sum * sum;
  return sum;
}

// The poses relative to the first (G_i = F0^-1 F_i), their times, and the unknowns' layout.
struct OrderNProblem {
  int order = 0, size = 0, free = 0;  // size S = D + 1
  std::vector<Eigen::MatrixXd> g;
  std::vector<double> times;

  int unknowns() const { return (1 + free) * (size - 1) * size; }
  int residuals() const { return static_cast<int>(g.size() - 1) * (size - 1) * size; }

  // The motion's misfit at the poses after the first, top rows.
  template <typename T>
  void misfit(const T* x, T* residual) const {
    const int s = size;
    std::vector<Mat<T>> blocks(1 + free, Mat<T>::Zero(s, s));
    int i = 0;
    for (Mat<T>& b : blocks)
      for (int r = 0; r + 1 < s; ++r)
        for (int c = 0; c < s; ++c) b(r, c) = x[i++];
    Mat<T> c = Mat<T>::Zero(order * s, order * s);
    c.block(0, (order - 1) * s, s, s) = blocks.front();
    for (int k = 1; k < order; ++k)
      for (int j = 0; j < s; ++j) c(k * s + j, (k - 1) * s + j) = T(1.0);
    int out = 0;
    for (std::size_t p = 1; p < g.size(); ++p) {
      const Mat<T> e = exponential<T>(Mat<T>(T(times[p]) * c));
      Mat<T> a = e.block(0, 0, s, s);
      for (int k = 1; k <= free; ++k) a += blocks[k] * e.block(k * s, 0, s, s);
      for (int r = 0; r + 1 < s; ++r)
        for (int col = 0; col < s; ++col) residual[out++] = a(r, col) - T(g[p](r, col));
    }
  }
};

struct OrderNMisfit {
  const OrderNProblem* problem;
  template <typename T>
  bool operator()(T const* const* parameters, T* residuals) const {
    problem->misfit(parameters[0], residuals);
    return true;
  }
};

// The polynomial start of the header: a_k of sum_k a_k s^k through (s_i, G_i), entry by entry.
std::vector<Eigen::MatrixXd> polynomial_start(const OrderNProblem& p) {
  const int s = p.size;
  const Eigen::MatrixXd id = Eigen::MatrixXd::Identity(s, s);
  if (p.g.size() == 2) {
    double factorial = 1.0;
    for (int k = 2; k <= p.order; ++k) factorial *= k;
    return {factorial * (p.g[1] - id)};
  }
  const int degree = static_cast<int>(p.g.size()) - 1;
  Eigen::MatrixXd vandermonde(degree, degree);
  for (int i = 0; i < degree; ++i)
    for (int k = 0; k < degree; ++k) vandermonde(i, k) = std::pow(p.times[i + 1], k + 1);
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(vandermonde);
  std::vector<Eigen::MatrixXd> a(degree, Eigen::MatrixXd::Zero(s, s));
  for (int r = 0; r < s; ++r)
    for (int c = 0; c < s; ++c) {
      Eigen::VectorXd rhs(degree);
      for (int i = 0; i < degree; ++i) rhs(i) = p.g[i + 1](r, c) - id(r, c);
      const Eigen::VectorXd coefficients = lu.solve(rhs);
      for (int k = 0; k < degree; ++k) a[k](r, c) = coefficients(k);
    }
  std::vector<Eigen::MatrixXd> out;  // M, then D_1 .. D_{degree - 1}
  double factorial = 1.0;
  for (int k = 2; k <= p.order; ++k) factorial *= k;
  out.push_back(factorial * a[degree - 1]);
  factorial = 1.0;
  for (int k = 1; k < degree; ++k) {
    factorial *= k;
    out.push_back(factorial * a[k - 1]);
  }
  return out;
}

}  // namespace

template <int D>
Result<OrderNFit<D>> fit_order_n(int order, const std::vector<Vertices<D>>& poses,
                                 const std::vector<double>& times, const Hom<D>* start_m,
                                 const std::vector<Hom<D>>* start_initial) {
  if (auto f = check_order_n_sizes(order, poses.size(), times,
                                   start_initial ? start_initial->size() : poses.size() - 2))
    return *f;
  OrderNProblem p;
  p.order = order;
  p.size = D + 1;
  p.free = static_cast<int>(poses.size()) - 2;
  p.times = times;
  const Hom<D> f0_inv = frame_of<D>(poses.front()).inverse();
  for (const Vertices<D>& v : poses) p.g.push_back(f0_inv * frame_of<D>(v));
  std::vector<Eigen::MatrixXd> start = polynomial_start(p);
  if (start_m) start[0] = *start_m;
  if (start_initial)
    for (int k = 0; k < p.free; ++k) start[k + 1] = (*start_initial)[k];
  std::vector<double> x(p.unknowns());
  int i = 0;
  for (const Eigen::MatrixXd& b : start)
    for (int r = 0; r < D; ++r)
      for (int c = 0; c <= D; ++c) x[i++] = b(r, c);

  auto* cost = new ceres::DynamicAutoDiffCostFunction<OrderNMisfit, kStride>(new OrderNMisfit{&p});
  cost->AddParameterBlock(p.unknowns());
  cost->SetNumResiduals(p.residuals());
  ceres::Problem problem;
  problem.AddResidualBlock(cost, nullptr, x.data());
  ceres::Solver::Summary summary;
  ceres::Solve(fit_options(kMaxIterations), &problem, &summary);

  std::vector<double> residual(p.residuals());
  p.misfit(x.data(), residual.data());
  OrderNFit<D> fit;
  fit.misfit = 0.0;
  for (double r : residual)
    fit.misfit = std::isfinite(r) ? std::max(fit.misfit, std::abs(r)) : HUGE_VAL;
  fit.iterations = static_cast<int>(summary.iterations.size());
  i = 0;
  for (int k = 0; k <= p.free; ++k) {
    Hom<D> b = Hom<D>::Zero();
    for (int r = 0; r < D; ++r)
      for (int c = 0; c <= D; ++c) b(r, c) = x[i++];
    if (k == 0)
      fit.m = b;
    else
      fit.initial.push_back(b);
  }
  double size = 1.0;
  for (const Eigen::MatrixXd& g : p.g) size = std::max(size, g.cwiseAbs().maxCoeff());
  if (fit.misfit <= kFitConverged * size) return fit;
  return Failure{Reason::kIllConditioned, "misfit " + std::to_string(fit.misfit) + " after " +
                                              std::to_string(fit.iterations) +
                                              " iterations: " + summary.message};
}

template Result<OrderNFit<2>> fit_order_n<2>(int, const std::vector<Vertices<2>>&,
                                             const std::vector<double>&, const Hom<2>*,
                                             const std::vector<Hom<2>>*);
template Result<OrderNFit<3>> fit_order_n<3>(int, const std::vector<Vertices<3>>&,
                                             const std::vector<double>&, const Hom<3>*,
                                             const std::vector<Hom<3>>*);

}  // namespace uam::reference
