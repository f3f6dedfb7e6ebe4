#include "reference/mpreal_matrix.hpp"

#include <algorithm>

namespace uam::reference::mp {

MatR to_real(const DynamicMatrix& m) {
  MatR r(m.rows(), m.cols());
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j) r(i, j) = Real(m(i, j));
  return r;
}

Eigen::VectorXd to_double(const VecR& m) {
  Eigen::VectorXd r(m.size());
  for (Eigen::Index i = 0; i < m.size(); ++i) r(i) = m(i).toDouble();
  return r;
}

DynamicMatrix to_double(const MatR& m) {
  DynamicMatrix r(m.rows(), m.cols());
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j) r(i, j) = m(i, j).toDouble();
  return r;
}

Real max_abs(const MatR& m) {
  Real w = 0;
  for (Eigen::Index i = 0; i < m.size(); ++i) w = std::max(w, Real(abs(m(i))));
  return w;
}

Real inf_norm(const VecR& r) {
  Real w = 0;
  for (Eigen::Index i = 0; i < r.size(); ++i) {
    if (isnan(r(i))) return r(i);
    w = std::max(w, Real(abs(r(i))));
  }
  return w;
}

MatR frame_of(const DynamicMatrix& p) {
  const Eigen::Index n = p.rows();
  MatR f = MatR::Identity(n + 1, n + 1);
  for (Eigen::Index k = 0; k < n; ++k)
    for (Eigen::Index i = 0; i < n; ++i) f(i, k) = Real(p(i, k + 1)) - Real(p(i, 0));
  for (Eigen::Index i = 0; i < n; ++i) f(i, n) = Real(p(i, 0));
  return f;
}

DynamicMatrix vertices_of(const MatR& f) {
  const Eigen::Index n = f.rows() - 1;
  MatR p(n, n + 1);
  p.col(0) = f.block(0, n, n, 1);
  for (Eigen::Index k = 1; k <= n; ++k) p.col(k) = p.col(0) + f.block(0, k - 1, n, 1);
  return to_double(p);
}

MatR exponential(const MatR& x) {
  const Real norm = x.cwiseAbs().colwise().sum().maxCoeff();
  int squarings = 0;
  if (norm > 0)
    squarings = std::max(0, static_cast<int>(mpfr::ceil(mpfr::log2(norm)).toLong()) + 8);
  const MatR y = x / mpfr::ldexp(Real(1), squarings);
  const Real eps = mpfr::ldexp(Real(1), -static_cast<int>(mpfr::mpreal::get_default_prec()));
  MatR sum = MatR::Identity(x.rows(), x.cols()), term = sum;
  for (int k = 1; term.cwiseAbs().colwise().sum().maxCoeff() > eps; ++k) {
    term = term * y / Real(k);
    sum += term;
  }
  for (int i = 0; i < squarings; ++i) sum = sum * sum;
  return sum;
}

}  // namespace uam::reference::mp
