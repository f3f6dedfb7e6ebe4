#include "reference/ode.hpp"

#include <algorithm>
#include <boost/numeric/odeint.hpp>
#include <numeric>

namespace uam::reference {

namespace {

namespace odeint = boost::numeric::odeint;
using State = std::vector<double>;

// (A, A')' = (A', A K), A and A' stored row-major one after the other.
template <int D>
struct MatrixSystem {
  Hom<D> k;
  void operator()(const State& x, State& dxdt, double) const {
    constexpr int n = D + 1;
    const Eigen::Map<const Eigen::Matrix<double, n, n, Eigen::RowMajor>> a(x.data());
    const Eigen::Map<const Eigen::Matrix<double, n, n, Eigen::RowMajor>> da(x.data() + n * n);
    Eigen::Map<Eigen::Matrix<double, n, n, Eigen::RowMajor>> out_a(dxdt.data());
    Eigen::Map<Eigen::Matrix<double, n, n, Eigen::RowMajor>> out_da(dxdt.data() + n * n);
    out_a = da;
    out_da = a * k;
  }
};

// (A, A', .., A^(n-1))' = (A', .., A^(n-1), A M), each block row-major, one after the other.
template <int D>
struct OrderNSystem {
  Hom<D> m;
  int n;
  void operator()(const State& x, State& dxdt, double) const {
    constexpr int s = D + 1;
    using Block = Eigen::Matrix<double, s, s, Eigen::RowMajor>;
    std::copy(x.begin() + s * s, x.end(), dxdt.begin());
    Eigen::Map<Block>(dxdt.data() + (n - 1) * s * s) = Eigen::Map<const Block>(x.data()) * m;
  }
};

// Z' = B Z for one row: z = (r^T, r'^T), B = [[0, I], [K^T, 0]].
template <int D>
struct RowSystem {
  Eigen::Matrix<double, 2 * (D + 1), 2 * (D + 1)> b;
  void operator()(const State& x, State& dxdt, double) const {
    const Eigen::Map<const Eigen::Matrix<double, 2 * (D + 1), 1>> z(x.data());
    Eigen::Map<Eigen::Matrix<double, 2 * (D + 1), 1>> out(dxdt.data());
    out = b * z;
  }
};

// Integrates `system` from x0 at t = 0 to each time of `times`, storing the state at each.
template <class System>
std::vector<State> states_at(const System& system, const State& x0,
                             const std::vector<double>& times, const OdeOptions& options) {
  std::vector<State> out(times.size());
  // Forward over the non-negative times, backward over the negative ones, each in order.
  for (int direction : {+1, -1}) {
    std::vector<std::size_t> order;
    for (std::size_t i = 0; i < times.size(); ++i)
      if ((direction > 0) == (times[i] >= 0.0)) order.push_back(i);
    if (order.empty()) continue;
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return direction * times[a] < direction * times[b];
    });
    std::vector<double> grid = {0.0};
    for (std::size_t i : order) grid.push_back(times[i]);
    State x = x0;
    std::size_t next = 0;
    auto stepper = odeint::make_controlled(options.absolute_tolerance, options.relative_tolerance,
                                           odeint::runge_kutta_fehlberg78<State>());
    odeint::integrate_times(stepper, system, x, grid.begin(), grid.end(), direction * 1e-3,
                            [&](const State& s, double) {
                              if (next > 0) out[order[next - 1]] = s;
                              ++next;
                            });
  }
  return out;
}

}  // namespace

template <int D>
std::vector<Hom<D>> integrate_motion(const Hom<D>& k, const Hom<D>& v,
                                     const std::vector<double>& times, const OdeOptions& options) {
  constexpr int n = D + 1;
  std::vector<Hom<D>> poses(times.size());
  if (options.form == OdeForm::kMatrix) {
    State x0(2 * n * n);
    Eigen::Map<Eigen::Matrix<double, n, n, Eigen::RowMajor>>(x0.data()) = Hom<D>::Identity();
    Eigen::Map<Eigen::Matrix<double, n, n, Eigen::RowMajor>>(x0.data() + n * n) = v;
    const auto states = states_at(MatrixSystem<D>{k}, x0, times, options);
    for (std::size_t i = 0; i < times.size(); ++i)
      poses[i] = Eigen::Map<const Eigen::Matrix<double, n, n, Eigen::RowMajor>>(states[i].data());
    return poses;
  }
  RowSystem<D> system;
  system.b.setZero();
  system.b.template topRightCorner<n, n>().setIdentity();
  system.b.template bottomLeftCorner<n, n>() = k.transpose();
  for (int row = 0; row < n; ++row) {
    State x0(2 * n, 0.0);
    x0[row] = 1.0;  // row `row` of A(0) = I
    for (int j = 0; j < n; ++j) x0[n + j] = v(row, j);
    const auto states = states_at(system, x0, times, options);
    for (std::size_t i = 0; i < times.size(); ++i)
      for (int j = 0; j < n; ++j) poses[i](row, j) = states[i][j];
  }
  return poses;
}

template <int D>
std::vector<Hom<D>> integrate_order_n(const Hom<D>& m, int n, const std::vector<double>& times,
                                      const OdeOptions& options,
                                      const std::vector<Hom<D>>& initial) {
  constexpr int s = D + 1;
  using Block = Eigen::Matrix<double, s, s, Eigen::RowMajor>;
  State x0(static_cast<std::size_t>(n * s * s), 0.0);
  Eigen::Map<Block>(x0.data()) = Hom<D>::Identity();
  for (std::size_t k = 1; k < static_cast<std::size_t>(n) && k <= initial.size(); ++k)
    Eigen::Map<Block>(x0.data() + k * s * s) = initial[k - 1];
  const auto states = states_at(OrderNSystem<D>{m, n}, x0, times, options);
  std::vector<Hom<D>> poses(times.size());
  for (std::size_t i = 0; i < times.size(); ++i)
    poses[i] = Eigen::Map<const Block>(states[i].data());
  return poses;
}

template std::vector<Hom<2>> integrate_order_n<2>(const Hom<2>&, int, const std::vector<double>&,
                                                  const OdeOptions&, const std::vector<Hom<2>>&);
template std::vector<Hom<3>> integrate_order_n<3>(const Hom<3>&, int, const std::vector<double>&,
                                                  const OdeOptions&, const std::vector<Hom<3>>&);
template std::vector<Hom<2>> integrate_motion<2>(const Hom<2>&, const Hom<2>&,
                                                 const std::vector<double>&, const OdeOptions&);
template std::vector<Hom<3>> integrate_motion<3>(const Hom<3>&, const Hom<3>&,
                                                 const std::vector<double>&, const OdeOptions&);

}  // namespace uam::reference
