#include "analysis/measures.hpp"

#include <cmath>
#include <limits>

namespace uam {
namespace {

// Initial finite-difference step as a fraction of the piece length, and how many halvings the
// step control tries: the Richardson estimate errs by O(h^4) (1e-8 relative at h = 1e-2) and
// rounding by O(eps / h^2) for F''; the pair of successive estimates that agree best wins.
constexpr double kInitialStepFraction = 1e-2;
constexpr int kStepHalvings = 3;

template <int D>
MotionState<D> finite_difference_state(const AnyMotion<D>& m, int piece, double t, double len) {
  const Hom<D> f = m.piece_pose(piece, t);
  auto estimates = [&](double h, Hom<D>* d1, Hom<D>* d2) {
    const Hom<D> fp = m.piece_pose(piece, t + h), fm = m.piece_pose(piece, t - h);
    const Hom<D> fp2 = m.piece_pose(piece, t + 0.5 * h), fm2 = m.piece_pose(piece, t - 0.5 * h);
    const Hom<D> c1 = (fp - fm) / (2 * h), c1h = (fp2 - fm2) / h;
    const Hom<D> c2 = (fp - 2 * f + fm) / (h * h), c2h = (fp2 - 2 * f + fm2) / (0.25 * h * h);
    *d1 = (4 * c1h - c1) / 3;
    *d2 = (4 * c2h - c2) / 3;
  };
  double h = kInitialStepFraction * len;
  Hom<D> d1_prev, d2_prev;
  estimates(h, &d1_prev, &d2_prev);
  Hom<D> best1 = d1_prev, best2 = d2_prev;
  double best1_gap = HUGE_VAL, best2_gap = HUGE_VAL;
  for (int k = 0; k < kStepHalvings; ++k) {
    h *= 0.5;
    Hom<D> d1, d2;
    estimates(h, &d1, &d2);
    const double g1 = (d1 - d1_prev).norm(), g2 = (d2 - d2_prev).norm();
    if (g1 < best1_gap) best1_gap = g1, best1 = d1;
    if (g2 < best2_gap) best2_gap = g2, best2 = d2;
    d1_prev = d1;
    d2_prev = d2;
  }
  return MotionState<D>{f, best1, best2};
}

template <int D>
double cross_norm(const Eigen::Matrix<double, D, 1>& v, const Eigen::Matrix<double, D, 1>& a) {
  if constexpr (D == 2) {
    return std::abs(v.x() * a.y() - v.y() * a.x());
  } else {
    return v.cross(a).norm();
  }
}

double factorial(int d) { return d == 2 ? 2.0 : 6.0; }

}  // namespace

template <int D>
MotionState<D> world_state(const AnyMotion<D>& motion, double t, bool allow_analytic) {
  if (allow_analytic)
    if (auto s = motion.analytic_state(t)) return *s;
  const int piece = motion.piece_of(t);
  const std::vector<double> k = motion.knots();
  return finite_difference_state<D>(motion, piece, t, k[piece + 1] - k[piece]);
}

template <int D>
MotionMeasures measure_motion(const AnyMotion<D>& motion, int samples_per_piece,
                              bool allow_analytic) {
  using Vec = Eigen::Matrix<double, D, 1>;
  MotionMeasures out;
  out.method = motion.name();
  out.analytic = allow_analytic && motion.analytic_state(0.5).has_value();
  const std::vector<double> knots = motion.knots();
  const Lin<D> e0_inv = motion.pose(0.0).template topLeftCorner<D, D>().inverse();

  struct Sample {
    double t, weight, piece;
    Hom<D> k, dw;
    double volume;
    Vertices<D> vel, acc;
  };
  std::vector<Sample> samples;
  for (std::size_t p = 0; p + 1 < knots.size(); ++p) {
    const double len = knots[p + 1] - knots[p];
    for (int j = 0; j < samples_per_piece; ++j) {
      const double t = knots[p] + (j + 0.5) * len / samples_per_piece;
      MotionState<D> s = allow_analytic
                             ? world_state<D>(motion, t, true)
                             : finite_difference_state<D>(motion, static_cast<int>(p), t, len);
      if (!s.pose.allFinite() || !s.velocity.allFinite() || !s.acceleration.allFinite()) {
        out.finite = false;
        continue;
      }
      const Hom<D> f_inv = s.pose.inverse();
      const Hom<D> w = f_inv * s.velocity, k = f_inv * s.acceleration;
      const Lin<D> e = s.pose.template topLeftCorner<D, D>();
      const Lin<D> m = e * e0_inv;
      const Lin<D> mtm = m.transpose() * m;
      out.rigidity_deviation = std::max(out.rigidity_deviation, (mtm - Lin<D>::Identity()).norm());
      out.similarity_deviation =
          std::max(out.similarity_deviation, (mtm / (mtm.trace() / D) - Lin<D>::Identity()).norm());
      samples.push_back(Sample{t, len / samples_per_piece, static_cast<double>(p), k, k - w * w,
                               e.determinant() / factorial(D), vertices_of<D>(s.velocity),
                               vertices_of<D>(s.acceleration)});
    }
  }
  out.samples = static_cast<int>(samples.size());
  if (samples.empty()) return out;

  Hom<D> mean_k = Hom<D>::Zero();
  double total = 0.0;
  for (const auto& s : samples) mean_k += s.weight * s.k, total += s.weight;
  mean_k /= total;
  out.accel_mean_norm = mean_k.norm();
  out.min_signed_volume = out.max_signed_volume = samples[0].volume;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const auto& s = samples[i];
    const double dev = (s.k - mean_k).norm(), unsteady = s.dw.norm();
    out.accel_deviation_max = std::max(out.accel_deviation_max, dev);
    out.accel_deviation_integral += s.weight * dev;
    out.unsteadiness_max = std::max(out.unsteadiness_max, unsteady);
    out.unsteadiness_integral += s.weight * unsteady;
    out.min_signed_volume = std::min(out.min_signed_volume, s.volume);
    out.max_signed_volume = std::max(out.max_signed_volume, s.volume);
    if (i > 0 && (s.volume > 0) != (samples[i - 1].volume > 0)) ++out.volume_sign_changes;
  }

  double largest_volume = 0.0;
  for (const auto& s : samples) largest_volume = std::max(largest_volume, std::abs(s.volume));
  for (std::size_t i = 1; i + 1 < samples.size(); ++i) {
    const double v = std::abs(samples[i].volume);
    if (v <= std::abs(samples[i - 1].volume) && v < std::abs(samples[i + 1].volume) &&
        v < kNearZeroVolumeFraction * largest_volume)
      ++out.volume_zero_touches;
  }

  for (int v = 0; v <= D; ++v) {
    VertexMeasures vm;
    double mean_speed = 0.0;
    for (const auto& s : samples) mean_speed += s.weight * s.vel.col(v).norm();
    mean_speed /= total;
    vm.arc_length = mean_speed * total;
    vm.min_curvature = HUGE_VAL;
    for (std::size_t i = 0; i < samples.size(); ++i) {
      const Vec vel = samples[i].vel.col(v), acc = samples[i].acc.col(v);
      const double speed = vel.norm();
      vm.peak_speed = std::max(vm.peak_speed, speed);
      const bool interior = i > 0 && i + 1 < samples.size() &&
                            samples[i - 1].piece == samples[i].piece &&
                            samples[i + 1].piece == samples[i].piece;
      const bool slow = speed < kCuspSpeedFraction * mean_speed;
      if (interior && slow) {
        const Vec before = samples[i - 1].vel.col(v), after = samples[i + 1].vel.col(v);
        if (speed <= before.norm() && speed <= after.norm() && before.dot(after) < 0) {
          ++vm.cusps;
          vm.cusp_times.push_back(samples[i].t);
        }
      }
      if (!slow && speed > 0) {
        const double kappa = cross_norm<D>(vel, acc) / (speed * speed * speed);
        vm.min_curvature = std::min(vm.min_curvature, kappa);
        vm.max_curvature = std::max(vm.max_curvature, kappa);
      }
    }
    if (!std::isfinite(vm.min_curvature)) vm.min_curvature = 0.0;
    out.vertices.push_back(vm);
  }
  return out;
}

template MotionState<2> world_state<2>(const AnyMotion<2>&, double, bool);
template MotionState<3> world_state<3>(const AnyMotion<3>&, double, bool);
template MotionMeasures measure_motion<2>(const AnyMotion<2>&, int, bool);
template MotionMeasures measure_motion<3>(const AnyMotion<3>&, int, bool);

}  // namespace uam
