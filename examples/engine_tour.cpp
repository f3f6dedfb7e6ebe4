// Four motions through the one engine (<uam/engine.hpp>), as a user's program calls it: a
// uam-mid at key times (0, 0.3, 1), a uam-spline through 5 poses, polar, and a 4D motion of the
// matrix-function solver. Each prints its vertices at a few times and how far it is from the
// poses at its key times; the program fails if any motion is missing or misses a pose.
#include <cmath>
#include <cstdio>
#include <uam/engine.hpp>
#include <vector>

namespace {

// A pose in D dimensions: the unit simplex, scaled, turned in the (0, 1) plane and moved.
Eigen::MatrixXd pose(int d, double scale, double angle, double shift) {
  Eigen::MatrixXd v = Eigen::MatrixXd::Zero(d, d + 1);
  for (int i = 0; i < d; ++i) v(i, i + 1) = scale * (1.0 + 0.1 * i);
  Eigen::MatrixXd turn = Eigen::MatrixXd::Identity(d, d);
  turn(0, 0) = turn(1, 1) = std::cos(angle);
  turn(1, 0) = std::sin(angle);
  turn(0, 1) = -turn(1, 0);
  return (turn * v).array() + shift;
}

// Solves the problem, prints its vertices at `times`, and returns its largest miss of a pose at
// its key time (the method's own times where the problem gives none), or -1 if it failed.
double show(const char* title, const uam::Problem& problem, const std::vector<double>& keys) {
  const uam::Result<uam::SolvedMotion> motion = uam::solve(problem);
  if (!motion) {
    std::printf("%s: no motion (%s): %s\n", title, uam::reason_name(motion.failure().reason),
                motion.failure().message.c_str());
    return -1.0;
  }
  std::printf("%s (%dD, %s)\n", title, motion->dimension(), motion->method().c_str());
  for (double t : {keys.front(), 0.5 * (keys.front() + keys.back()), keys.back()}) {
    const Eigen::MatrixXd v = motion->vertices(t);
    std::printf("  t = %.2f:", t);
    for (Eigen::Index p = 0; p < v.cols(); ++p) {
      std::printf(" (");
      for (Eigen::Index k = 0; k < v.rows(); ++k) std::printf(k ? ", %.4f" : "%.4f", v(k, p));
      std::printf(")");
    }
    std::printf("\n");
  }
  double miss = 0.0;
  for (std::size_t i = 0; i < keys.size(); ++i)
    miss = std::fmax(miss, (motion->vertices(keys[i]) - problem.poses[i]).cwiseAbs().maxCoeff());
  std::printf("  largest miss of a pose at its key time: %.3g\n", miss);
  return miss;
}

}  // namespace

int main() {
  double worst = 0.0;
  bool failed = false;
  const auto add = [&](double miss) {
    failed = failed || miss < 0.0;
    worst = std::fmax(worst, miss);
  };
  const std::vector<double> mid_keys = {0.0, 0.3, 1.0};
  add(show(
      "uam-mid at key times (0, 0.3, 1)",
      {"uam-mid", {pose(2, 1, 0, 0), pose(2, 1.3, 0.4, 0.5), pose(2, 1.1, 0.9, 1.5)}, mid_keys},
      mid_keys));
  std::vector<Eigen::MatrixXd> five;
  for (int i = 0; i < 5; ++i) five.push_back(pose(3, 1.0 + 0.1 * i, 0.3 * i, 0.4 * i));
  add(show("uam-spline through 5 poses", {"uam-spline", five}, {0.0, 0.25, 0.5, 0.75, 1.0}));
  add(show("polar", {"polar", {pose(2, 1, 0, 0), pose(2, 2, 1.2, 1)}}, {0.0, 1.0}));
  add(show("4D sam (matfun solver)",
           {"sam", {pose(4, 1, 0, 0), pose(4, 1.5, 0.7, 0.3)}, {}, uam::Solver::kMatfun},
           {0.0, 1.0}));
  std::printf("largest miss of any pose: %.3g\n", worst);
  return !failed && worst < 1e-9 ? 0 : 1;
}
