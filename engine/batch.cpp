// Batches of problems that differ in their poses (include/uam/engine.hpp), solved on all cores.
#include <cmath>
#include <limits>
#include <uam/engine.hpp>

#include "parallel/parallel_for.hpp"

namespace uam {
namespace {

// Problem i of the batch, its poses copied out of the points.
Problem problem_of(const PoseBatch& b, std::int64_t i) {
  Problem p{b.method, {}, b.key_times, b.solver};
  p.order = b.order;
  const int d = b.dimension;
  const std::int64_t per_pose = static_cast<std::int64_t>(d + 1) * d;
  const double* data = b.points + i * b.pose_count * per_pose;
  for (int k = 0; k < b.pose_count; ++k)
    p.poses.push_back(Eigen::Map<const Eigen::MatrixXd>(data + k * per_pose, d, d + 1));
  return p;
}

// The closed form of one problem through the fixed-size API, its vertices at `times` into out;
// the status (NaN-free output only where it is kBatchExists).
template <int D>
BatchStatus sample_fixed(Method method, const PoseBatch& b, std::int64_t i,
                         std::span<const double> times, double* out) {
  constexpr int kPer = D * (D + 1);
  std::vector<Vertices<D>> vs(static_cast<std::size_t>(b.pose_count));
  const double* data = b.points + i * b.pose_count * kPer;
  for (int k = 0; k < b.pose_count; ++k) {
    vs[static_cast<std::size_t>(k)] = Eigen::Map<const Vertices<D>>(data + k * kPer);
    if (!vs[static_cast<std::size_t>(k)].allFinite()) return batch_status(Reason::kInvalidInput);
  }
  const Result<Motion<D>> m = solve<D>(method, vs);
  if (!m) return batch_status(m.failure().reason);
  for (std::size_t j = 0; j < times.size(); ++j) {
    const Vertices<D> v = m->vertices(times[j]);
    if (!v.allFinite()) return batch_status(Reason::kInvalidInput);  // beyond double range
    Eigen::Map<Vertices<D>> target(out + j * kPer);
    target = v;
  }
  return kBatchExists;
}

// Any other problem through solve(Problem).
BatchStatus sample_general(const PoseBatch& b, std::int64_t i, std::span<const double> times,
                           double* out) {
  const Result<SolvedMotion> m = solve(problem_of(b, i));
  if (!m) return batch_status(m.failure().reason);
  const std::size_t per = static_cast<std::size_t>(b.dimension) * (b.dimension + 1);
  for (std::size_t j = 0; j < times.size(); ++j) {
    const double t = times[j];
    if (!(t >= m->t_min() && t <= m->t_max())) return batch_status(Reason::kInvalidInput);
    double* w = out + j * per;
    m->vertices(t, w);
    for (std::size_t k = 0; k < per; ++k)
      if (!std::isfinite(w[k])) return batch_status(m->undefined_at(t).reason);
  }
  return kBatchExists;
}

}  // namespace

std::vector<Result<SolvedMotion>> solve_each(const PoseBatch& batch, int threads) {
  std::vector<Result<SolvedMotion>> out(static_cast<std::size_t>(batch.count),
                                        Failure{Reason::kInvalidInput, "not solved"});
  parallel_for(batch.count, threads, [&](std::int64_t i, int) {
    out[static_cast<std::size_t>(i)] = solve(problem_of(batch, i));
  });
  return out;
}

std::vector<BatchStatus> sample_vertices_each(const PoseBatch& batch, std::span<const double> times,
                                              double* out, int threads) {
  std::vector<BatchStatus> status(static_cast<std::size_t>(batch.count));
  const std::optional<Method> method = parse_method(batch.method);
  const bool fixed = batch.solver == Solver::kClosedForm && method && batch.key_times.empty() &&
                     batch.pose_count == pose_count(*method) &&
                     (batch.dimension == 2 || batch.dimension == 3);
  const std::size_t block =
      times.size() * static_cast<std::size_t>(batch.dimension) * (batch.dimension + 1);
  parallel_for(batch.count, threads, [&](std::int64_t i, int) {
    double* w = out + static_cast<std::size_t>(i) * block;
    const BatchStatus s = !fixed                 ? sample_general(batch, i, times, w)
                          : batch.dimension == 2 ? sample_fixed<2>(*method, batch, i, times, w)
                                                 : sample_fixed<3>(*method, batch, i, times, w);
    status[static_cast<std::size_t>(i)] = s;
    if (s != kBatchExists) std::fill(w, w + block, std::numeric_limits<double>::quiet_NaN());
  });
  return status;
}

}  // namespace uam
