#include "solver/uam_spline.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

#include "solver/banded_solve.hpp"
#include "solver/cosh_sinh_series.hpp"
#include "solver/key_times.hpp"
#include "solver/pose.hpp"
#include "solver/solve.hpp"
#include "solver/thresholds.hpp"

namespace uam {

namespace {

// Piece i in its normalised time s = (t - t_i) / h: A(s) = C(s) + W S(s) with K^ = h^2 K and
// W = (G - C(1)) S(1)^-1 from its poses (A(1) = G = F_i^-1 F_i+1), so that its local velocities
// in real time are V = W / h at t_i and V_end = G^-1 (K^ S(1) + W C(1)) / h at t_i+1
// (A' = K S + V C, motion.hpp). With the derivatives of both in the unit directions E_j of K
// (real time), from the Frechet derivatives of C and S in h^2 E_j:
//   dW = -(dC + W dS) S(1)^-1,   d(A'(1)) = h^2 E S(1) + K^ dS + dW C(1) + W dC.
template <int D>
struct PieceVelocities {
  Hom<D> start, end;
  std::vector<Hom<D>> d_start, d_end;
  bool ok = false;
};

template <int D>
PieceVelocities<D> piece_velocities(const Hom<D>& k, double h, const Hom<D>& g,
                                    const Hom<D>& g_inverse) {
  constexpr int m = kUnknowns(D);
  const Hom<D> k_hat = h * h * k;
  const CoshSinhc<D> cs = cosh_sinhc_derivatives<D>(k_hat, 1.0, h * h);
  const Eigen::FullPivLU<Hom<D>> lu(cs.s);
  PieceVelocities<D> p;
  if (!lu.isInvertible()) return p;
  const Hom<D> s_inverse = lu.inverse();
  const Hom<D> w = with_last_row<D>((g - cs.c) * s_inverse, 0.0);
  p.start = w / h;
  p.end = with_last_row<D>(g_inverse * (k_hat * cs.s + w * cs.c) / h, 0.0);
  p.d_start.resize(m);
  p.d_end.resize(m);
  for (std::size_t j = 0; j < static_cast<std::size_t>(m); ++j) {
    const Hom<D> dw = with_last_row<D>(-(cs.dc[j] + w * cs.ds[j]) * s_inverse, 0.0);
    p.d_start[j] = dw / h;
    p.d_end[j] = with_last_row<D>(g_inverse *
                                      (unit_direction<D>(static_cast<int>(j), h * h) * cs.s +
                                       k_hat * cs.ds[j] + dw * cs.c + w * cs.dc[j]) /
                                      h,
                                  0.0);
  }
  p.ok = p.start.allFinite() && p.end.allFinite();
  return p;
}

template <int D>
struct Problem {
  std::vector<double> h;             // piece durations
  std::vector<Hom<D>> g, g_inverse;  // piece relative motions and their inverses
};

// The gradient in K_i of piece i's part of lambda^T c: its start velocity enters join i - 1
// with weight lambda_i-1 and its end velocity join i with -lambda_i (absent at the ends).
template <int D>
Eigen::Matrix<double, kUnknowns(D), 1> join_gradient(const PieceVelocities<D>& p,
                                                     const Eigen::VectorXd& lambda, int i, int n) {
  constexpr int m = kUnknowns(D);
  Eigen::Matrix<double, m, 1> g = Eigen::Matrix<double, m, 1>::Zero();
  for (int j = 0; j < m; ++j) {
    const auto u = static_cast<std::size_t>(j);
    if (i > 0) g(j) += lambda.segment<m>((i - 1) * m).dot(unknowns_of<D>(p.d_start[u]));
    if (i + 1 < n) g(j) -= lambda.segment<m>(i * m).dot(unknowns_of<D>(p.d_end[u]));
  }
  return g;
}

// The joins' curvature sum_j lambda_j Hess c_j, block diagonal in the pieces (c_j involves
// K_j and K_j+1 separately), by forward differences of join_gradient from the pieces `at` K,
// with step kSplineCurvatureStep (1 + |K_i|): its truncation and rounding errors, ~step and
// eps / step, are then both ~1e-8 relative, which keeps Newton's convergence fast where the
// jumps and hence the multipliers are large (Gauss-Newton alone, without this term, converges
// linearly at rates up to 0.9 there). Nothing where a perturbed piece has no velocity.
template <int D>
std::optional<Eigen::MatrixXd> join_curvature(const std::vector<Hom<D>>& k,
                                              const std::vector<PieceVelocities<D>>& at,
                                              const Problem<D>& pb, const Eigen::VectorXd& lambda) {
  constexpr int m = kUnknowns(D);
  const int n = static_cast<int>(k.size());
  Eigen::MatrixXd h = Eigen::MatrixXd::Zero(n * m, n * m);
  for (int i = 0; i < n; ++i) {
    const auto u = static_cast<std::size_t>(i);
    const double step = thresholds::kSplineCurvatureStep * (1.0 + k[u].cwiseAbs().maxCoeff());
    const auto gradient = join_gradient<D>(at[u], lambda, i, n);
    Eigen::Matrix<double, m, m> block;
    for (int l = 0; l < m; ++l) {
      const auto moved = piece_velocities<D>(Hom<D>(k[u] + unit_direction<D>(l, step)), pb.h[u],
                                             pb.g[u], pb.g_inverse[u]);
      if (!moved.ok) return std::nullopt;
      block.col(l) = (join_gradient<D>(moved, lambda, i, n) - gradient) / step;
    }
    h.block(i * m, i * m, m, m) = 0.5 * (block + block.transpose());
  }
  return h;
}

// SQP (uam_spline.hpp) from the piece accelerations `k`: each step minimises the jumps |R x|^2
// exactly (R the difference operator, so R^T R is the path Laplacian) plus the joins' curvature
// H (join_curvature, from the last step's multipliers; Gauss-Newton, H = 0, on the first step
// and wherever H is not available) subject to the joins linearised, c + J (x_new - x) = 0,
// through its KKT system
//   [R^T R + H  J^T] [x_new ]   [H x    ]
//   [J          0  ] [lambda] = [J x - c].
// The K_i when the joins are met to kSplineJoinTolerance eps of the velocities and the step
// falls within kSplineUpdateTolerance eps of them, or stagnates below kSplineStagnation of them
// (it no longer halves: the KKT solve's rounding, cond(KKT) eps, is reached); nothing when
// neither happens in `max_steps`. With `shift`, the joins solved are c = shift instead
// (the homotopy below).
template <int D>
std::optional<std::vector<Hom<D>>> minimise_jumps(std::vector<Hom<D>> k, const Problem<D>& pb,
                                                  int* iterations, int max_steps,
                                                  const Eigen::VectorXd* shift = nullptr) {
  constexpr int m = kUnknowns(D);
  const int n = static_cast<int>(k.size()), joins = n - 1, size = (n + joins) * m;
  Eigen::MatrixXd kkt = Eigen::MatrixXd::Zero(size, size);
  for (int i = 0; i < n; ++i) {
    const double degree = (i > 0) + (i + 1 < n);
    kkt.block(i * m, i * m, m, m).diagonal().setConstant(degree);
    if (i + 1 < n) {
      kkt.block(i * m, (i + 1) * m, m, m).diagonal().setConstant(-1.0);
      kkt.block((i + 1) * m, i * m, m, m).diagonal().setConstant(-1.0);
    }
  }
  const Eigen::MatrixXd laplacian = kkt.topLeftCorner(n * m, n * m);
  Eigen::MatrixXd banded(size, size);
  BandedLu lu;
  std::vector<int> interleaved;  // the band order of the unknowns (below)
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < m; ++j) interleaved.push_back(i * m + j);
    if (i + 1 < n)
      for (int j = 0; j < m; ++j) interleaved.push_back((n + i) * m + j);
  }
  Eigen::VectorXd lambda;
  double last_update = HUGE_VAL, update_before = HUGE_VAL;
  for (int step = 0; step <= max_steps; ++step) {
    std::vector<PieceVelocities<D>> p(static_cast<std::size_t>(n));
    double speed = 1.0, size_k = 0.0;
    for (int i = 0; i < n; ++i) {
      const auto u = static_cast<std::size_t>(i);
      p[u] = piece_velocities<D>(k[u], pb.h[u], pb.g[u], pb.g_inverse[u]);
      if (!p[u].ok) return std::nullopt;
      speed = std::max({speed, p[u].start.cwiseAbs().maxCoeff(), p[u].end.cwiseAbs().maxCoeff()});
      size_k = std::max(size_k, k[u].cwiseAbs().maxCoeff());
    }
    Eigen::VectorXd x(n * m), c(joins * m);
    for (int i = 0; i < n; ++i)
      x.segment(i * m, m) = unknowns_of<D>(k[static_cast<std::size_t>(i)]);
    for (int i = 0; i < joins; ++i) {
      const auto u = static_cast<std::size_t>(i);
      c.segment(i * m, m) = unknowns_of<D>(p[u + 1].start - p[u].end);
      for (int j = 0; j < m; ++j) {
        const auto uj = static_cast<std::size_t>(j);
        const auto right = unknowns_of<D>(p[u + 1].d_start[uj]),
                   left = unknowns_of<D>(-p[u].d_end[uj]);
        kkt.block((n + i) * m, (i + 1) * m + j, m, 1) = right;
        kkt.block((n + i) * m, i * m + j, m, 1) = left;
        kkt.block((i + 1) * m + j, (n + i) * m, 1, m) = right.transpose();
        kkt.block(i * m + j, (n + i) * m, 1, m) = left.transpose();
      }
    }
    if (shift) c -= *shift;
    const double join_miss = c.cwiseAbs().maxCoeff(), unit = 1.0 + size_k;
    const bool at_rounding =
        last_update <= thresholds::kSplineUpdateTolerance * thresholds::kEps * unit ||
        (last_update <= thresholds::kSplineStagnation * unit && last_update >= 0.5 * update_before);
    if (at_rounding && join_miss <= thresholds::kSplineJoinTolerance * thresholds::kEps * speed) {
      *iterations = step;
      return k;
    }
    if (step == max_steps) break;
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(size);
    rhs.tail(joins * m) = kkt.bottomLeftCorner(joins * m, n * m) * x - c;
    kkt.topLeftCorner(n * m, n * m) = laplacian;
    if (lambda.size() > 0) {
      if (const auto h = join_curvature<D>(k, p, pb, lambda)) {
        kkt.topLeftCorner(n * m, n * m) += *h;
        rhs.head(n * m) = *h * x;
      }
    }
    // In the order K_0, lambda_0, K_1, lambda_1, ..., K_n-1 the system is a band matrix:
    // K_i meets K_i+1 (the jumps' -I) 2m entries off the diagonal, lambda_i meets K_i and K_i+1
    // within 2m - 1.
    banded = kkt(interleaved, interleaved);
    if (!lu.factor(banded, 2 * m, 2 * m)) return std::nullopt;
    const auto solution = lu.solve_refined(banded, rhs(interleaved));
    if (!solution) return std::nullopt;
    Eigen::VectorXd next(n * m);
    lambda.resize(joins * m);
    for (int i = 0; i < size; ++i) {
      const int at = interleaved[static_cast<std::size_t>(i)];
      (at < n * m ? next(at) : lambda(at - n * m)) = (*solution)(i);
    }
    update_before = last_update;
    last_update = (next - x).cwiseAbs().maxCoeff();
    for (int i = 0; i < n; ++i)
      k[static_cast<std::size_t>(i)] = matrix_of<D>(next.segment<m>(i * m));
  }
  return std::nullopt;
}

// The joins' velocity gaps V_i+1 - V_end,i of the pieces of accelerations k, or nothing; with
// `speed`, the largest velocity entry (at least 1) as well.
template <int D>
std::optional<Eigen::VectorXd> join_gaps(const std::vector<Hom<D>>& k, const Problem<D>& pb,
                                         double* speed = nullptr) {
  constexpr int m = kUnknowns(D);
  const int n = static_cast<int>(k.size());
  std::vector<PieceVelocities<D>> p;
  if (speed) *speed = 1.0;
  for (int i = 0; i < n; ++i) {
    const auto u = static_cast<std::size_t>(i);
    p.push_back(piece_velocities<D>(k[u], pb.h[u], pb.g[u], pb.g_inverse[u]));
    if (!p.back().ok) return std::nullopt;
    if (speed)
      *speed = std::max(
          {*speed, p.back().start.cwiseAbs().maxCoeff(), p.back().end.cwiseAbs().maxCoeff()});
  }
  Eigen::VectorXd c((n - 1) * m);
  for (int i = 0; i + 1 < n; ++i)
    c.segment(i * m, m) = unknowns_of<D>(p[static_cast<std::size_t>(i) + 1].start -
                                         p[static_cast<std::size_t>(i)].end);
  return c;
}

// The homotopy from the pieces' SAMs, which meet the poses with velocity gaps c0 at the joins:
// minimise the jumps subject to c = (1 - p) c0 for p from 0 to 1, each step from the last
// solution in at most kSplineHomotopyIterations; steps grow by kKeyTimeStepGrowth after a
// success (as in key_times.cpp) and halve after a failure, down to kSplineHomotopyMinStep, and
// number at most kSplineHomotopySteps.
template <int D>
std::optional<std::vector<Hom<D>>> continue_from(const std::vector<Hom<D>>& start,
                                                 const Problem<D>& pb, int* iterations) {
  const auto c0 = join_gaps<D>(start, pb);
  if (!c0) return std::nullopt;
  std::vector<Hom<D>> k = start;
  double at = 0.0, step = 0.25;
  *iterations = 0;
  for (int taken = 0; at < 1.0 && taken < thresholds::kSplineHomotopySteps; ++taken) {
    const double next = std::min(1.0, at + step);
    const Eigen::VectorXd shift = (1.0 - next) * *c0;
    int used = 0;
    auto solved = minimise_jumps<D>(k, pb, &used, thresholds::kSplineHomotopyIterations, &shift);
    *iterations += used;
    if (solved) {
      k = std::move(*solved), at = next;
      step *= thresholds::kKeyTimeStepGrowth;
      continue;
    }
    step *= 0.5;
    if (step < thresholds::kSplineHomotopyMinStep) return std::nullopt;
  }
  if (at < 1.0) return std::nullopt;
  return k;
}

// The same problem run backwards: the pieces in reverse order, each from its end pose to its
// start (g and g_inverse exchanged), the same doubles as built from the reversed poses.
template <int D>
Problem<D> reversed(const Problem<D>& pb) {
  return {{pb.h.rbegin(), pb.h.rend()},
          {pb.g_inverse.rbegin(), pb.g_inverse.rend()},
          {pb.g.rbegin(), pb.g.rend()}};
}

// The jumps sum_j |K_j+1 - K_j|^2 of piece accelerations k and their largest entry; none()
// where the jumps are at the rounding of the SQP's steps (kSplineUpdateTolerance eps of
// 1 + |K|): a global minimum, as the jumps are >= 0.
struct Jumps {
  double squared = 0.0, size = 0.0;
  bool none() const {
    return std::sqrt(squared) <=
           thresholds::kSplineUpdateTolerance * thresholds::kEps * (1.0 + size);
  }
};

template <int D>
Jumps jumps_of(const std::vector<Hom<D>>& k) {
  Jumps j;
  for (std::size_t i = 0; i < k.size(); ++i) {
    j.size = std::max(j.size, k[i].cwiseAbs().maxCoeff());
    if (i + 1 < k.size()) j.squared += (k[i + 1] - k[i]).squaredNorm();
  }
  return j;
}

// The accelerations K_i (real time) of the spline problem `pb` through `poses` at `key_times`,
// and the Gauss-Newton steps taken, or nothing when no start converges.
template <int D>
std::optional<std::pair<std::vector<Hom<D>>, int>> find_accelerations(
    const std::vector<Vertices<D>>& poses, const Problem<D>& pb,
    const std::vector<double>& key_times) {
  const int n = static_cast<int>(poses.size()) - 1;

  // Starts: each piece's K from the UAMs at key times through the triples of poses that hold it
  // (their mean where two do; where neither exists, from the piece's SAM, K = L^2); every piece
  // at one triple's K, for each triple; every piece from its SAM.
  std::vector<std::optional<Hom<D>>> triple(static_cast<std::size_t>(n - 1));
  auto solve_triple = [&](int j) {
    const auto u = static_cast<std::size_t>(j);
    const double span = key_times[u + 2] - key_times[u];
    const auto uam = solve_uam_at_tau<D>({poses[u], poses[u + 1], poses[u + 2]},
                                         (key_times[u + 1] - key_times[u]) / span);
    if (uam) triple[u] = uam->local_acceleration() / (span * span);
  };
  solve_triple(0);
  // Poses of one UAM: the first triple's UAM at key times then meets every pose with C1 joins
  // and no jumps, which no spline improves on (the jumps are >= 0), so its K needs neither the
  // other triples' key-time solves nor the other starts. Where its joins close to
  // kSplineOneUamGap of the velocities, the SQP from it confirms that (or the search below runs).
  if (triple[0]) {
    const std::vector<Hom<D>> one(static_cast<std::size_t>(n), *triple[0]);
    double speed = 1.0;
    const auto gaps = join_gaps<D>(one, pb, &speed);
    if (gaps && gaps->cwiseAbs().maxCoeff() <= thresholds::kSplineOneUamGap * speed) {
      int taken = 0;
      auto found = minimise_jumps<D>(one, pb, &taken, thresholds::kSplineIterations);
      if (found && jumps_of<D>(*found).none()) return std::make_pair(std::move(*found), taken);
    }
  }
  for (int j = 1; j + 1 < n; ++j) solve_triple(j);
  std::vector<Hom<D>> from_sam(static_cast<std::size_t>(n), Hom<D>::Zero());
  for (int i = 0; i < n; ++i) {
    const auto u = static_cast<std::size_t>(i);
    const auto sam = solve_closed_form<D>(Method::kSam, {poses[u], poses[u + 1]});
    if (sam) from_sam[u] = sam->local_acceleration() / (pb.h[u] * pb.h[u]);
  }
  std::vector<Hom<D>> from_triples(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const auto u = static_cast<std::size_t>(i);
    Hom<D> sum = Hom<D>::Zero();
    int found = 0;
    if (i > 0 && triple[u - 1]) sum += *triple[u - 1], ++found;
    if (i + 1 < n && triple[u]) sum += *triple[u], ++found;
    from_triples[u] = found ? Hom<D>(sum / found) : from_sam[u];
  }
  // The converged start with the smallest jumps is taken. The search ends at one with none (a
  // single UAM through every pose, C2), or where a start converges to a minimiser found before
  // (its K_i within kSplineSameMinimiser of that one's): two starts agree on it.
  std::vector<std::vector<Hom<D>>> starts = {from_triples};
  for (const auto& t : triple)
    if (t) starts.push_back(std::vector<Hom<D>>(static_cast<std::size_t>(n), *t));
  starts.push_back(from_sam);
  int iterations = 0;
  std::optional<std::vector<Hom<D>>> k;
  std::vector<std::vector<Hom<D>>> minimisers;
  double least = HUGE_VAL;
  for (const auto& start : starts) {
    int taken = 0;
    auto found = minimise_jumps<D>(start, pb, &taken, thresholds::kSplineIterations);
    if (!found) continue;
    const Jumps measured = jumps_of<D>(*found);
    const double jumps = measured.squared, size = measured.size;
    const bool seen = std::any_of(minimisers.begin(), minimisers.end(), [&](const auto& other) {
      for (int j = 0; j < n; ++j) {
        const auto u = static_cast<std::size_t>(j);
        if (!(((*found)[u] - other[u]).cwiseAbs().maxCoeff() <=
              thresholds::kSplineSameMinimiser * (1.0 + size)))
          return false;
      }
      return true;
    });
    if (!seen) minimisers.push_back(*found);
    if (jumps < least) least = jumps, k = std::move(found), iterations = taken;
    if (seen || Jumps{least, size}.none()) break;
  }
  if (!k) k = continue_from<D>(from_sam, pb, &iterations);
  if (!k) return std::nullopt;
  return std::make_pair(std::move(*k), iterations);
}

}  // namespace

template <int D>
Result<UamSpline<D>> solve_uam_spline(const std::vector<Vertices<D>>& poses,
                                      std::vector<double> key_times) {
  const int count = static_cast<int>(poses.size());
  if (count < 2)
    return Failure{Reason::kInvalidInput,
                   "uam-spline takes at least 2 poses, not " + std::to_string(count)};
  if (key_times.empty())
    for (int i = 0; i < count; ++i) key_times.push_back(double(i) / (count - 1));
  if (static_cast<int>(key_times.size()) != count)
    return Failure{Reason::kInvalidInput, "uam-spline takes one key time per pose"};
  for (int i = 0; i < count; ++i) {
    const auto u = static_cast<std::size_t>(i);
    if (!std::isfinite(key_times[u]) || (i > 0 && !(key_times[u] - key_times[u - 1] > 0.0)))
      return Failure{Reason::kInvalidInput,
                     "the key times of uam-spline must be finite and increase"};
  }
  std::vector<Hom<D>> frames;
  for (int i = 0; i < count; ++i) {
    auto f = world_from_local<D>(poses[static_cast<std::size_t>(i)], "pose " + std::to_string(i));
    if (!f) return f.failure();
    frames.push_back(*f);
  }
  const int n = count - 1;
  if (n == 1) {  // no join: the steady UAM through both poses
    auto sam = solve_closed_form<D>(Method::kSam, poses);
    if (!sam) return sam.failure();
    return UamSpline<D>(std::move(key_times), {std::move(*sam)}, 0);
  }
  // Time reversal maps the problem to itself with the pieces in reverse order and each K_i
  // unchanged (docs/math.md, "UAM splines"), but the starts and their convergence are not
  // symmetric. So the K_i are searched for in a fixed orientation of the poses, the one of the
  // two that comes first in lexicographic order, then in the other if that finds none: poses
  // and their reversal (at key times -t_N-1 < ... < -t_0, whose gaps are the same doubles) run
  // the same computation and give the same K_i.
  const bool backwards = std::lexicographical_compare(
      poses.rbegin(), poses.rend(), poses.begin(), poses.end(),
      [](const Vertices<D>& a, const Vertices<D>& b) {
        return std::lexicographical_compare(a.data(), a.data() + a.size(), b.data(),
                                            b.data() + b.size());
      });
  Problem<D> pb;
  for (int i = 0; i < n; ++i) {
    const auto u = static_cast<std::size_t>(i);
    pb.h.push_back(key_times[u + 1] - key_times[u]);
    pb.g.push_back(relative_motion<D>(frames[u], frames[u + 1]));
    pb.g_inverse.push_back(relative_motion<D>(frames[u + 1], frames[u]));
  }
  const auto search = [&](bool backwards_in_time) {
    if (!backwards_in_time) return find_accelerations<D>(poses, pb, key_times);
    std::vector<double> keys;
    for (auto t = key_times.rbegin(); t != key_times.rend(); ++t) keys.push_back(-*t);
    auto found = find_accelerations<D>({poses.rbegin(), poses.rend()}, reversed<D>(pb), keys);
    if (found) std::reverse(found->first.begin(), found->first.end());
    return found;
  };
  auto found = search(backwards);
  if (!found) found = search(!backwards);
  if (!found)
    return Failure{Reason::kNotFound,
                   "no real C1 UAM spline through the poses was found: Gauss-Newton on the "
                   "piece accelerations converged from none of its starts (the triples' UAMs "
                   "at key times, and the pieces' SAMs), nor along the homotopy that closes "
                   "the SAMs' velocity gaps, in either time direction; no proof says that none "
                   "exists"};
  const std::vector<Hom<D>>& k = found->first;
  const int iterations = found->second;

  // The pieces, with W from the closed form's own C(1) and S(1), checked at their poses.
  std::vector<ClosedFormMotion<D>> pieces;
  const double scale = configuration_scale<D>(poses);
  const double bound = newton_pose_bound<D>(frames);
  double miss = 0.0;
  int worst = 0;
  for (int i = 0; i < n; ++i) {
    const auto u = static_cast<std::size_t>(i);
    const Hom<D> k_hat = pb.h[u] * pb.h[u] * k[u];
    const auto unit = ClosedFormMotion<D>::accelerated(Hom<D>::Identity(), k_hat, Hom<D>::Zero());
    const Eigen::FullPivLU<Hom<D>> s1(unit.sinhc_part(1.0));
    if (!s1.isInvertible())
      return Failure{Reason::kIllConditioned, "piece " + std::to_string(i) +
                                                  " has a singular S(1): its velocity is not "
                                                  "determined by its poses"};
    const Hom<D> s1_inverse = s1.inverse();
    Hom<D> w = with_last_row<D>((pb.g[u] - unit.cosh_part(1.0)) * s1_inverse, 0.0);
    // One step of refinement on the piece's own end pose, A(1) = G: W += (G - A(1)) S(1)^-1
    // (the rounding of W is amplified by cond(S(1)) at the end), kept where it helps.
    auto piece = ClosedFormMotion<D>::accelerated(frames[u], k_hat, w);
    const Hom<D> end_miss = pb.g[u] - piece.relative_pose(1.0);
    const Hom<D> refined_w = with_last_row<D>(w + end_miss * s1_inverse, 0.0);
    auto refined = ClosedFormMotion<D>::accelerated(frames[u], k_hat, refined_w);
    if ((pb.g[u] - refined.relative_pose(1.0)).cwiseAbs().maxCoeff() <
        end_miss.cwiseAbs().maxCoeff())
      piece = std::move(refined);
    pieces.push_back(std::move(piece));
    for (int end = 0; end < 2; ++end) {
      const Vertices<D> v = pieces.back().vertices(end);
      const double e =
          v.allFinite()
              ? (v - poses[u + static_cast<std::size_t>(end)]).cwiseAbs().maxCoeff() / scale
              : HUGE_VAL;
      if (!(e <= miss)) miss = e, worst = i + end;
    }
  }
  if (miss <= bound) return UamSpline<D>(std::move(key_times), std::move(pieces), iterations);
  std::ostringstream msg;
  msg.precision(3);
  msg << "the UAM spline found misses pose " << worst << " by " << miss
      << " of the poses' scale, beyond the " << bound << " their conditioning allows";
  return Failure{Reason::kIllConditioned, msg.str()};
}

template Result<UamSpline<2>> solve_uam_spline<2>(const std::vector<Vertices<2>>&,
                                                  std::vector<double>);
template Result<UamSpline<3>> solve_uam_spline<3>(const std::vector<Vertices<3>>&,
                                                  std::vector<double>);

}  // namespace uam
