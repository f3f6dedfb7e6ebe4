// The engine (include/uam/engine.hpp, measures.hpp) through the public headers alone, as a
// user's program sees it: every method from world-coordinate poses in general position, checked
// without an oracle (the poses are met at their key times, F'' by differences of F), and equal
// to the fixed-size API where both give the motion.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <string>
#include <uam/engine.hpp>
#include <uam/measures.hpp>

#include "testing/seed.hpp"

namespace uam {
namespace {

// A random simplex moved by random affine maps x -> M x + b (M = I + spread * noise): general
// position in world coordinates, no preferred frame.
std::vector<Eigen::MatrixXd> random_poses(std::mt19937_64& rng, int d, int count) {
  std::normal_distribution<double> n(0.0, 1.0);
  const auto noise = [&](int r, int c) {
    Eigen::MatrixXd m(r, c);
    for (int i = 0; i < r; ++i)
      for (int j = 0; j < c; ++j) m(i, j) = n(rng);
    return m;
  };
  Eigen::MatrixXd p0 = Eigen::MatrixXd::Zero(d, d + 1);
  p0.rightCols(d) = Eigen::MatrixXd::Identity(d, d);
  p0 += 0.3 * noise(d, d + 1);
  p0.colwise() += noise(d, 1).col(0);
  std::vector<Eigen::MatrixXd> poses = {p0};
  for (int k = 1; k < count; ++k) {
    const Eigen::MatrixXd m = Eigen::MatrixXd::Identity(d, d) + 0.5 * noise(d, d);
    Eigen::MatrixXd p = m * p0;
    p.colwise() += noise(d, 1).col(0);
    poses.push_back(p);
  }
  return poses;
}

// The times at which a problem's motion meets its poses.
std::vector<double> pose_times(const Problem& p) {
  if (!p.key_times.empty()) return p.key_times;
  std::vector<double> t;
  const auto n = static_cast<double>(p.poses.size());
  for (std::size_t i = 0; i < p.poses.size(); ++i) t.push_back(static_cast<double>(i) / (n - 1));
  return t;
}

double scale_of(const std::vector<Eigen::MatrixXd>& poses) {
  double s = 0.0;
  for (const auto& p : poses) s = std::max(s, p.cwiseAbs().maxCoeff());
  return s;
}

int poses_for(const MethodInfo& m) {
  return m.max_poses < 0 ? std::max(m.min_poses, 5) : m.min_poses;
}

TEST(Engine, EveryMethodMeetsItsPosesInBothDimensions) {
  std::mt19937_64 rng(20261222);
  const int problems = testing::sample_count("UAM_ENGINE_PROBLEMS", 24);
  for (const MethodInfo& method : methods()) {
    int solved = 0;
    for (int i = 0; i < problems; ++i) {
      const int d = 2 + i % 2;
      Problem p{method.name, random_poses(rng, d, poses_for(method))};
      if (method.name == "order-n-rest") p.order = 1 + i % 6;
      if (method.takes_key_times && i % 3 == 0) {
        double t = -1.0 + 0.1 * i;
        for (std::size_t k = 0; k < p.poses.size(); ++k)
          p.key_times.push_back(t += 0.3 + 0.05 * static_cast<double>(k));
      }
      const Result<SolvedMotion> m = solve(p);
      if (!m) {
        EXPECT_NE(m.failure().reason, Reason::kInvalidInput)
            << method.name << ": " << m.failure().message;
        continue;
      }
      ++solved;
      EXPECT_EQ(m->method(), method.name);
      EXPECT_EQ(m->dimension(), d);
      const std::vector<double> times = pose_times(p);
      for (std::size_t k = 0; k < times.size(); ++k)
        EXPECT_LE((m->vertices(times[k]) - p.poses[k]).cwiseAbs().maxCoeff(),
                  1e-9 * scale_of(p.poses))
            << method.name << " pose " << k;
      EXPECT_EQ(m->t_min() == 0.0 && m->t_max() == 1.0, method.unit_interval) << method.name;
      const bool k_constant = method.closed_form ||
                              (method.takes_order && p.order <= 2 && method.name == "order-n-rest");
      EXPECT_EQ(m->local_acceleration().has_value(), k_constant) << method.name;
      EXPECT_EQ(m->local_derivative().has_value(), method.takes_order || method.name == "order-3")
          << method.name;
    }
    EXPECT_GE(solved, problems / 4) << method.name;
  }
}

TEST(Engine, ClosedFormsEqualTheFixedSizeApiBitForBit) {
  std::mt19937_64 rng(7);
  int compared = 0;
  for (Method method : {Method::kSam, Method::kUamRest, Method::kUamMid}) {
    for (int i = 0; i < 30; ++i) {
      const std::vector<Eigen::MatrixXd> poses = random_poses(rng, 3, pose_count(method));
      const Result<SolvedMotion> any = solve(Problem{method_name(method), poses});
      const Result<Motion<3>> fixed =
          solve<3>(method, std::vector<Vertices<3>>(poses.begin(), poses.end()));
      ASSERT_EQ(any.ok(), fixed.ok());
      if (!fixed) {
        EXPECT_EQ(any.failure().message, fixed.failure().message);
        continue;
      }
      ++compared;
      for (double t : {-0.4, 0.0, 0.37, 0.5, 1.0, 1.6}) {
        EXPECT_EQ(any->vertices(t), Eigen::MatrixXd(fixed->vertices(t)));
        EXPECT_EQ(any->frame(t), Eigen::MatrixXd(fixed->frame(t)));
      }
      EXPECT_EQ(*any->local_acceleration(), Eigen::MatrixXd(fixed->local_acceleration()));
      EXPECT_EQ(*any->initial_velocity(), Eigen::MatrixXd(fixed->initial_velocity()));
    }
  }
  EXPECT_GE(compared, 40);
}

// At key times t0 < t1 < t2 the motion is read in their clock: F'' = F K with K in that clock
// (A'' = A K by central differences of the frames), and the poses are met at t0, t1, t2.
TEST(Engine, KeyTimedUamMidHasItsAccelerationInTheKeyTimesClock) {
  std::mt19937_64 rng(11);
  int checked = 0;
  for (int i = 0; i < 20; ++i) {
    Problem p{"uam-mid", random_poses(rng, 2 + i % 2, 3), {2.0, 2.0 + 0.4 + 0.05 * i, 5.5}};
    const Result<SolvedMotion> m = solve(p);
    if (!m) continue;
    ++checked;
    const Eigen::MatrixXd& k = *m->local_acceleration();
    for (double t : {1.5, 3.1, 5.0}) {
      const double h = 1e-3;
      const Eigen::MatrixXd second =
          (m->frame(t + h) - 2.0 * m->frame(t) + m->frame(t - h)) / (h * h);
      const Eigen::MatrixXd predicted = m->frame(t) * k;
      EXPECT_LE((second - predicted).cwiseAbs().maxCoeff(),
                1e-4 * (1.0 + predicted.cwiseAbs().maxCoeff()));
      const std::optional<FrameState> s = m->state(t);
      ASSERT_TRUE(s.has_value());
      EXPECT_LE((s->acceleration - predicted).cwiseAbs().maxCoeff(),
                1e-9 * (1.0 + predicted.cwiseAbs().maxCoeff()));
    }
  }
  EXPECT_GE(checked, 10);
}

// uniform_frames against frame(t_i) one by one: the closed forms (key times included) by the
// recurrences, within 1e-12 of the poses' scale with the ends exact, and not bit for bit (so
// that the recurrence, not the fallback, ran); a comparison motion by frame(t_i) itself.
TEST(Engine, UniformFramesAreTheFramesAtUniformTimes) {
  std::mt19937_64 rng(24);
  const struct {
    const char* method;
    int d;
    std::vector<double> keys;
    bool recurrence;
  } cases[] = {{"sam", 2, {}, true},
               {"uam-rest", 3, {}, true},
               {"uam-mid", 3, {}, true},
               {"uam-mid", 2, {1.0, 1.7, 3.0}, true},
               {"polar", 2, {}, false}};
  for (const auto& c : cases) {
    const int count = c.keys.empty() && c.method != std::string("uam-mid") ? 2 : 3;
    Problem p{c.method, random_poses(rng, c.d, count), c.keys};
    Result<SolvedMotion> m = solve(p);
    for (int retry = 0; !m && retry < 20; ++retry) {  // polar refuses a mirror image
      p.poses = random_poses(rng, c.d, count);
      m = solve(p);
    }
    ASSERT_TRUE(m.ok()) << c.method << ": " << m.failure().message;
    const int n = 9001, size = (c.d + 1) * (c.d + 1);  // three chunks of the sampler
    const double t0 = c.keys.empty() ? 0.0 : 0.5, t1 = c.keys.empty() ? 1.0 : 3.5;
    std::vector<double> out(static_cast<std::size_t>(n * size));
    m->uniform_frames(n, t0, t1, out.data());
    const double scale = std::max(1.0, scale_of(p.poses));
    double worst = 0.0;
    int bitwise_equal = 0;
    for (int i = 0; i < n; ++i) {
      const double t = i == n - 1 ? t1 : t0 + (t1 - t0) * (static_cast<double>(i) / (n - 1));
      const Eigen::MatrixXd want = m->frame(t);
      const Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>
          got(out.data() + i * size, c.d + 1, c.d + 1);
      const double error = (got - want).cwiseAbs().maxCoeff();
      worst = std::max(worst, error / scale);
      bitwise_equal += error == 0.0;
      if (i == 0 || i == n - 1) {
        EXPECT_EQ(error, 0.0) << c.method << " frame " << i;
      }
    }
    EXPECT_LT(worst, 1e-12) << c.method;
    if (c.recurrence) {
      EXPECT_LT(bitwise_equal, n / 2) << c.method << ": the frames of frame(t) itself";
    } else {
      EXPECT_EQ(bitwise_equal, n) << c.method;
    }
  }
}

TEST(Engine, InvalidProblemsFailWithTheWordsOfUamEval) {
  std::mt19937_64 rng(3);
  const auto two = random_poses(rng, 2, 2), three = random_poses(rng, 2, 3);
  const auto message = [](const Problem& p) {
    const Result<SolvedMotion> m = solve(p);
    EXPECT_FALSE(m.ok());
    EXPECT_EQ(m.failure().reason, Reason::kInvalidInput);
    return m.failure().message;
  };
  EXPECT_NE(message({"spline", two}).find("unknown method \"spline\""), std::string::npos);
  EXPECT_EQ(message({"uam-mid", two}), "method uam-mid takes 3 poses, got 2");
  EXPECT_EQ(message({"sam", two, {0, 1}}),
            "field \"key_times\" is taken by uam-mid, uam-spline and order-3 only");
  EXPECT_EQ(message({"uam-mid", three, {0, 0, 1}}),
            "field \"key_times\" must increase: key_times[1] = 0 is not above key_times[0] = 0");
  EXPECT_EQ(message({"polar", two, {}, Solver::kMatfun}),
            "the matfun solver takes sam, uam-rest and uam-mid only");
  auto nan = two;
  nan[1](1, 2) = std::nan("");
  EXPECT_EQ(message({"sam", nan}), "pose 1 point 2 coordinate 1 is not finite");
  auto mixed = two;
  mixed[1] = random_poses(rng, 3, 1)[0];
  EXPECT_NE(message({"sam", mixed}).find("every pose is D x (D+1) like pose 0"), std::string::npos);
  EXPECT_EQ(solve_all(Problem{"sam", two}).failure().message,
            "\"branches\": \"all\" is taken by uam-rest, uam-mid, order-3, order-n-rest and "
            "jerk-rest only");
}

TEST(Engine, ComparisonMotionsAreDefinedOnTheUnitInterval) {
  std::mt19937_64 rng(5);
  const Result<SolvedMotion> m = solve(Problem{"polar", random_poses(rng, 2, 2)});
  ASSERT_TRUE(m.ok());
  EXPECT_EQ(m->t_min(), 0.0);
  EXPECT_EQ(m->t_max(), 1.0);
  EXPECT_FALSE(m->has_analytic_derivatives());
  // Differenced derivatives still give F'' on the piece: compare with differences of frames.
  const std::optional<FrameState> s = m->state(0.4);
  ASSERT_TRUE(s.has_value());
  const double h = 1e-3;
  const Eigen::MatrixXd second =
      (m->frame(0.4 + h) - 2.0 * m->frame(0.4) + m->frame(0.4 - h)) / (h * h);
  EXPECT_LE((second - s->acceleration).cwiseAbs().maxCoeff(),
            1e-4 * (1.0 + second.cwiseAbs().maxCoeff()));
}

TEST(Engine, MatfunSolvesAnyDimensionAndAgreesWithTheClosedForm) {
  std::mt19937_64 rng(9);
  int agreed = 0;
  for (int i = 0; i < 10; ++i) {
    const auto poses = random_poses(rng, 3, 3);
    const Result<SolvedMotion> closed = solve(Problem{"uam-mid", poses});
    const Result<SolvedMotion> general = solve(Problem{"uam-mid", poses, {}, Solver::kMatfun});
    if (!closed || !general) continue;
    ++agreed;
    EXPECT_FALSE(general->state(0.3).has_value());
    EXPECT_LE((closed->vertices(0.3) - general->vertices(0.3)).cwiseAbs().maxCoeff(),
              1e-8 * scale_of(poses));
  }
  EXPECT_GE(agreed, 5);
  const auto four = random_poses(rng, 4, 2);
  const Result<SolvedMotion> m = solve(Problem{"sam", four, {}, Solver::kMatfun});
  ASSERT_TRUE(m.ok()) << m.failure().message;
  EXPECT_EQ(m->dimension(), 4);
  EXPECT_LE((m->vertices(1.0) - four[1]).cwiseAbs().maxCoeff(), 1e-9 * scale_of(four));
  EXPECT_FALSE(measure(*m).ok());
}

TEST(Engine, BatchesEqualTheLoopOfSingleSolves) {
  std::mt19937_64 rng(13);
  for (const char* method : {"uam-mid", "bisam", "uam-spline"}) {
    const int count = 40, d = 2, n = 3;
    std::vector<double> points;
    for (int i = 0; i < count; ++i)
      for (const Eigen::MatrixXd& p : random_poses(rng, d, n))
        points.insert(points.end(), p.data(), p.data() + p.size());
    points[7] = std::nan("");  // problem 0 has a non-finite coordinate
    const PoseBatch batch{method, Solver::kClosedForm, {}, d, n, points.data(), count};
    const std::vector<double> times = {0.0, 0.25, 0.8, 1.0};
    std::vector<double> out(count * times.size() * d * (d + 1));
    const std::vector<BatchStatus> status = sample_vertices_each(batch, times, out.data(), 2);
    const std::vector<Result<SolvedMotion>> solved = solve_each(batch, 2);
    EXPECT_EQ(status[0], batch_status(Reason::kInvalidInput));
    int exists = 0;
    for (int i = 0; i < count; ++i) {
      Problem p{method, {}};
      for (int k = 0; k < n; ++k)
        p.poses.push_back(
            Eigen::Map<const Eigen::MatrixXd>(points.data() + (i * n + k) * d * (d + 1), d, d + 1));
      const Result<SolvedMotion> single = solve(p);
      ASSERT_EQ(single.ok(), solved[i].ok()) << method << " " << i;
      EXPECT_EQ(single.ok(), status[i] == kBatchExists) << method << " " << i;
      if (!single) continue;
      ++exists;
      for (std::size_t j = 0; j < times.size(); ++j) {
        const Eigen::MatrixXd v = single->vertices(times[j]);
        EXPECT_EQ(v, solved[i]->vertices(times[j]));
        EXPECT_EQ(v, Eigen::Map<const Eigen::MatrixXd>(
                         out.data() + (i * times.size() + j) * d * (d + 1), d, d + 1));
      }
    }
    EXPECT_GE(exists, 10) << method;
  }
}

TEST(Engine, MeasuresOfASamAreSteady) {
  std::mt19937_64 rng(17);
  for (int i = 0; i < 10; ++i) {
    const Result<SolvedMotion> m = solve(Problem{"sam", random_poses(rng, 3, 2)});
    if (!m) continue;
    const Result<MotionMeasures> measures = measure(*m, 40);
    ASSERT_TRUE(measures.ok());
    EXPECT_TRUE(measures->analytic);
    EXPECT_LE(measures->unsteadiness_max, 1e-9 * (1.0 + measures->accel_mean_norm));  // W' = 0
    EXPECT_NE(measures_to_json(*measures).find("\"unsteadiness_max\""), std::string::npos);
    return;
  }
  FAIL() << "no SAM among the random cases";
}

TEST(Engine, FrameVerticesAreTheTranslationAndTheEdgesAddedToIt) {
  Eigen::MatrixXd f(3, 3);
  f << 2, 0, 5,  //
      1, 3, 7,   //
      0, 0, 1;
  Eigen::MatrixXd v(2, 3);
  v << 5, 7, 5,  //
      7, 8, 10;
  EXPECT_EQ(frame_vertices(f), v);
}

}  // namespace
}  // namespace uam

namespace uam {
namespace {

// A well-shaped simplex of size `scale` in general position, at an offset of `offset` times
// its size from the origin, turned at random.
template <int D>
Vertices<D> sized_pose(std::mt19937_64& rng, double scale, double offset) {
  std::normal_distribution<double> n(0.0, 1.0);
  Vertices<D> v = Vertices<D>::Zero();
  v.template rightCols<D>() = Eigen::Matrix<double, D, D>::Identity();
  for (int i = 0; i < D; ++i)
    for (int j = 0; j <= D; ++j) v(i, j) += 0.2 * n(rng);
  Eigen::Matrix<double, D, D> q =
      Eigen::HouseholderQR<Eigen::Matrix<double, D, D>>(
          Eigen::Matrix<double, D, D>::NullaryExpr([&]() { return n(rng); }))
          .householderQ();
  Eigen::Matrix<double, D, 1> shift;
  for (int i = 0; i < D; ++i) shift(i) = offset * n(rng);
  return scale * ((q * v).colwise() + shift);
}

template <int D>
double own_scale(const Vertices<D>& p) {
  return p.cwiseAbs().maxCoeff();
}

// Each pose is met within 1e-12 of its own scale (the poses are well shaped: their conditioning
// is a few units), whatever the ratio of their sizes: the motion evaluates each time from its
// nearer pose (docs/math.md, "Evaluating from the nearer pose").
template <int D>
void expect_each_pose_keeps_its_digits() {
  std::mt19937_64 rng(20261222 + D);
  int solved = 0;
  double worst = 0.0;
  for (const double exponent : {0.0, 3.0, 10.0, 44.0, 100.0, 200.0})
    for (const Method method : {Method::kSam, Method::kUamRest, Method::kUamMid})
      for (int trial = 0; trial < 9; ++trial) {
        // Sizes shrinking (1, sqrt r, r), growing (r, 1, 1), or small in the middle only
        // (1, r, 1; uam-mid), r = 10^-exponent.
        const double r = std::pow(10.0, -exponent);
        const int pattern = method == Method::kUamMid ? trial % 3 : trial % 2;
        const std::array<double, 3> size = pattern == 0   ? std::array{1.0, std::sqrt(r), r}
                                           : pattern == 1 ? std::array{r, 1.0, 1.0}
                                                          : std::array{1.0, r, 1.0};
        std::vector<Vertices<D>> poses = {sized_pose<D>(rng, 1e50 * size[0], 0.5)};
        if (method == Method::kUamMid) poses.push_back(sized_pose<D>(rng, 1e50 * size[1], 0.5));
        poses.push_back(sized_pose<D>(rng, 1e50 * size[2], 0.5));
        const Result<Motion<D>> m = solve<D>(method, poses);
        if (!m) {
          EXPECT_NE(m.failure().reason, Reason::kIllConditioned)
              << method_name(method) << " ratio 1e-" << exponent << ": " << m.failure().message;
          continue;
        }
        ++solved;
        const std::vector<double> times = method == Method::kUamMid
                                              ? std::vector<double>{0.0, 0.5, 1.0}
                                              : std::vector<double>{0.0, 1.0};
        for (std::size_t k = 0; k < poses.size(); ++k) {
          const double err =
              (m->vertices(times[k]) - poses[k]).cwiseAbs().maxCoeff() / own_scale<D>(poses[k]);
          worst = std::max(worst, err);
          EXPECT_LE(err, 1e-12) << method_name(method) << " ratio 1e-" << exponent << " pose " << k;
        }
      }
  EXPECT_GE(solved, 40);
  std::printf("[nearer pose] %dD: %d motions, worst miss of a pose in its own scale %.3g\n", D,
              solved, worst);
}

TEST(NearerPose, EachPoseKeepsItsDigitsWhateverTheSizeRatio2D) {
  expect_each_pose_keeps_its_digits<2>();
}
TEST(NearerPose, EachPoseKeepsItsDigitsWhateverTheSizeRatio3D) {
  expect_each_pose_keeps_its_digits<3>();
}

// The tetrahedron of size 1e-89 to one of size 1e-133 (docs/reliability.md): the SAM used to
// meet P1 to 1e-16 of the first pose's scale only, 1e28 of P1's own.
TEST(NearerPose, ATetrahedronShrunkBy1e44KeepsItsDigits) {
  std::mt19937_64 rng(89);
  // P1: P0's shape, perturbed, moved and shrunk by 1e-44 (so that the SAM exists).
  const Vertices<3> shape = sized_pose<3>(rng, 1.0, 0.6);
  const std::vector<Vertices<3>> poses = {1e-89 * shape,
                                          1e-133 * (shape + 0.1 * sized_pose<3>(rng, 1.0, 3.0))};
  for (const Method method : {Method::kSam, Method::kUamRest}) {
    const Result<Motion<3>> m = solve<3>(method, poses);
    ASSERT_TRUE(m.ok()) << m.failure().message;
    EXPECT_LE((m->vertices(1.0) - poses[1]).cwiseAbs().maxCoeff(), 1e-14 * own_scale<3>(poses[1]));
  }
}

// A later pose 1e197 times smaller than the first and nearly flat (frame condition ~5e4, above
// kFlatFirstPose) is still the better base: from F0 it would keep none of its digits (the
// stress run's configuration 235507 missed it by 3e181 of its own scale), from its own frame
// it keeps all but ~log10(condition) of them.
TEST(NearerPose, ANearlyFlatTinyPoseIsStillABase) {
  std::mt19937_64 rng(235507);
  const Vertices<3> shape = sized_pose<3>(rng, 1.0, 0.6);
  // Squashed by 2e-5 along a direction in general position.
  const Eigen::Vector3d n = Eigen::Vector3d(0.48, -0.6, 0.64).normalized();
  const Eigen::Vector3d centre = shape.rowwise().mean();
  Vertices<3> flat = shape;
  for (int j = 0; j < 4; ++j) flat.col(j) -= (1.0 - 2e-5) * n.dot(shape.col(j) - centre) * n;
  const std::vector<Vertices<3>> poses = {1e11 * sized_pose<3>(rng, 1.0, 0.6), 1e-186 * flat};
  // cond_F of its edge matrix, above the 1e4 (kFlatFirstPose) past which a pose used to be
  // refused as a base; the bar is the solver's, 1e4 eps cond_F (kConditionedResidual).
  Eigen::Matrix3d edges;
  for (int j = 0; j < 3; ++j) edges.col(j) = flat.col(j + 1) - flat.col(0);
  const double condition = edges.norm() * edges.inverse().norm();
  ASSERT_GT(condition, 1e4);
  int solved = 0;
  for (const Method method : {Method::kSam, Method::kUamRest}) {
    const Result<Motion<3>> m = solve<3>(method, poses);
    if (!m) continue;
    ++solved;
    EXPECT_LE((m->vertices(1.0) - poses[1]).cwiseAbs().maxCoeff(),
              1e4 * 2.220446049250313e-16 * condition * own_scale<3>(poses[1]))
        << method_name(method) << ", frame condition " << condition;
  }
  EXPECT_GE(solved, 1);
}

// Where the evaluation changes base (t = 1/2; 1/4 and 3/4 for uam-mid), the two sides agree to
// rounding of the frames there, and so do their derivatives: the motion is one C-infinity curve.
TEST(NearerPose, TheHalvesAgreeAtTheSwitchWithTheirDerivatives) {
  std::mt19937_64 rng(12);
  int checked = 0;
  for (int trial = 0; trial < 30; ++trial) {
    const Method method = trial % 3 == 0   ? Method::kSam
                          : trial % 3 == 1 ? Method::kUamRest
                                           : Method::kUamMid;
    std::vector<Vertices<3>> poses = {sized_pose<3>(rng, 1.0, 0.5)};
    if (method == Method::kUamMid) poses.push_back(sized_pose<3>(rng, 1e-3, 0.5));
    poses.push_back(sized_pose<3>(rng, 1e-6, 0.5));
    const Result<Motion<3>> m = solve<3>(method, poses);
    if (!m) continue;
    ++checked;
    const std::vector<double> switches =
        method == Method::kUamMid ? std::vector<double>{0.25, 0.75} : std::vector<double>{0.5};
    for (double t : switches) {
      const double after = std::nextafter(t, 1.0);
      const Vertices<3> a = m->vertices(t), b = m->vertices(after);
      const double size = a.cwiseAbs().maxCoeff();
      EXPECT_LE((a - b).cwiseAbs().maxCoeff(), 1e-12 * size) << method_name(method) << " t=" << t;
      const Vertices<3> va = m->vertex_velocities(t), vb = m->vertex_velocities(after);
      EXPECT_LE((va - vb).cwiseAbs().maxCoeff(), 1e-10 * va.cwiseAbs().maxCoeff())
          << method_name(method);
      const Vertices<3> aa = m->vertex_accelerations(t), ab = m->vertex_accelerations(after);
      EXPECT_LE((aa - ab).cwiseAbs().maxCoeff(), 1e-9 * aa.cwiseAbs().maxCoeff())
          << method_name(method);
    }
  }
  EXPECT_GE(checked, 15);
}

}  // namespace
}  // namespace uam
