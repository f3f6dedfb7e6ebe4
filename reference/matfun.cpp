#include "reference/matfun.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>

#include "reference/matrix_functions.hpp"

namespace uam::reference {

namespace {

using Complex = Eigen::MatrixXcd;

DynamicMatrix frame_of(const DynamicMatrix& p) {
  const int n = static_cast<int>(p.rows());
  DynamicMatrix f = DynamicMatrix::Identity(n + 1, n + 1);
  for (int k = 0; k < n; ++k) f.block(0, k, n, 1) = p.col(k + 1) - p.col(0);
  f.block(0, n, n, 1) = p.col(0);
  return f;
}

bool degenerate(const DynamicMatrix& f) {
  const int n = static_cast<int>(f.rows()) - 1;
  DynamicMatrix e = f.topLeftCorner(n, n);
  for (int k = 0; k < n; ++k) {
    // By the largest entry first: the squared norm of a 1e-308 edge underflows.
    const double largest = e.col(k).cwiseAbs().maxCoeff();
    if (!(largest > 0.0)) return true;
    e.col(k) /= largest;
    e.col(k).normalize();
  }
  return !(std::abs(e.determinant()) >= 1e-10) || !e.allFinite();
}

// True when a real eigenvalue of the linear part lies in (-inf, cut].
bool on_cut(const DynamicMatrix& m, double cut) {
  const int n = static_cast<int>(m.rows()) - 1;
  Eigen::EigenSolver<DynamicMatrix> es(m.topLeftCorner(n, n), false);
  for (int k = 0; k < n; ++k) {
    const std::complex<double> z = es.eigenvalues()(k);
    if (std::abs(z.imag()) <= 1e-14 * std::max(1.0, std::abs(z)) && z.real() <= cut) return true;
  }
  return false;
}

Complex arccosh(const DynamicMatrix& x) {
  const int n = static_cast<int>(x.rows());
  const Complex xc = x.cast<std::complex<double>>();
  const Complex id = Complex::Identity(n, n);
  const Complex root = matrix_sqrt(xc - id) * matrix_sqrt(xc + id);
  return matrix_log(xc + root);
}

Complex cosh_of(const Complex& x) { return 0.5 * (matrix_exp(x) + matrix_exp(Complex(-x))); }

}  // namespace

// C(t) and S(t) as blocks of exp(t [[0, K], [I, 0]]).
static void c_and_s(const DynamicMatrix& k, double t, DynamicMatrix* c, DynamicMatrix* s) {
  const Eigen::Index n = k.rows();
  DynamicMatrix b = DynamicMatrix::Zero(2 * n, 2 * n);
  b.topRightCorner(n, n) = k;
  b.bottomLeftCorner(n, n).setIdentity();
  const DynamicMatrix e = matrix_exp(DynamicMatrix(t * b));
  *c = e.topLeftCorner(n, n);
  *s = e.bottomLeftCorner(n, n);
}

DynamicMatrix MatfunMotion::relative_pose(double t) const {
  if (method == Method::kSam) return matrix_exp(Complex(t * theta)).real();
  if (method == Method::kUamRest) return cosh_of(t * theta).real();
  DynamicMatrix c, s;
  c_and_s(acceleration, t, &c, &s);
  return c + velocity * s;
}

DynamicMatrix MatfunMotion::vertices(double t) const {
  const DynamicMatrix f = f0 * relative_pose(t);
  const int n = static_cast<int>(f.rows()) - 1;
  DynamicMatrix v(n, n + 1);
  v.col(0) = f.block(0, n, n, 1);
  for (int k = 1; k <= n; ++k) v.col(k) = v.col(0) + f.block(0, k - 1, n, 1);
  return v;
}

DynamicMatrix MatfunMotion::local_acceleration() const {
  const double factor = method == Method::kUamMid ? 4.0 : 1.0;
  return (factor * theta * theta).real();
}

namespace {

// The larger of the bounding-box diagonal of all vertices and their largest |coordinate|.
double scale_of(const std::vector<DynamicMatrix>& poses) {
  Eigen::VectorXd lo = poses[0].rowwise().minCoeff(), hi = poses[0].rowwise().maxCoeff();
  double m = 0.0;
  for (const auto& p : poses) {
    lo = lo.cwiseMin(p.rowwise().minCoeff());
    hi = hi.cwiseMax(p.rowwise().maxCoeff());
    m = std::max(m, p.cwiseAbs().maxCoeff());
  }
  // The diagonal at unit size: its squared norm would overflow at 1e308 and underflow at 1e-308.
  const double extent = (hi - lo).cwiseAbs().maxCoeff();
  const double diagonal = extent > 0.0 ? extent * ((hi - lo) / extent).norm() : 0.0;
  return std::max(std::min(diagonal, std::numeric_limits<double>::max()), m);
}

// max_i |P(t_i) - P_i| / scale over the poses (t_i = 0, 1 or 0, 1/2, 1); infinite if not finite.
double pose_residual(const MatfunMotion& m, const std::vector<DynamicMatrix>& poses) {
  const double scale = scale_of(poses);
  double worst = 0.0;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const double t = poses.size() == 2 ? double(i) : 0.5 * double(i);
    const DynamicMatrix v = m.vertices(t);
    if (!v.allFinite()) return HUGE_VAL;
    worst = std::max(worst, (v - poses[i]).cwiseAbs().maxCoeff() / scale);
  }
  return worst;
}

// The frames of the poses scaled by 1 / their largest |coordinate| (a common world scaling).
std::vector<DynamicMatrix> unit_scale_frames(const std::vector<DynamicMatrix>& poses) {
  double scale = 0.0;
  for (const auto& p : poses) scale = std::max(scale, p.cwiseAbs().maxCoeff());
  std::vector<DynamicMatrix> frames;
  for (const auto& p : poses)
    frames.push_back(frame_of(scale > 0.0 ? DynamicMatrix(p / scale) : p));
  return frames;
}

// G1 = F0^-1 F1 (uam-rest) or c = 1/2 Fm^-1 (F0 + F1) (uam-mid), at unit scale.
DynamicMatrix relative_of(Method method, const std::vector<DynamicMatrix>& poses) {
  const std::vector<DynamicMatrix> f = unit_scale_frames(poses);
  return method == Method::kUamMid ? DynamicMatrix(0.5 * f[1].inverse() * (f[0] + f[2]))
                                   : DynamicMatrix(f[0].inverse() * f[1]);
}

// How near 1 an eigenvalue of the linear part must be for the message to name it as the cause.
constexpr double kNearOne = 1e-3;

}  // namespace

Result<MatfunMotion> matfun_solve(Method method, const std::vector<DynamicMatrix>& poses) {
  auto m = matfun_start(method, poses);
  if (!m) return m;
  const double residual = pose_residual(*m, poses);
  if (residual <= kMatfunResidual) return m;
  std::ostringstream s;
  s.precision(3);
  s << "the matrix-function reference misses its poses by " << residual
    << " of their scale (its bar: " << kMatfunResidual << ")";
  // Its arccosh takes sqrt(X - I); X - I is singular, with a Jordan block, when the linear
  // part has the eigenvalue 1 (identical poses, translations, shears, 3D turns).
  if (method != Method::kSam) {
    const DynamicMatrix x = relative_of(method, poses);
    const int n = static_cast<int>(x.rows()) - 1;
    const Eigen::EigenSolver<DynamicMatrix> es(x.topLeftCorner(n, n), false);
    for (int k = 0; k < n; ++k)
      if (std::abs(es.eigenvalues()(k) - 1.0) <= kNearOne) {
        s << "; its arccosh goes through sqrt(X - I), which does not exist or is "
             "ill-conditioned here: the linear part of "
          << (method == Method::kUamRest ? "G1" : "c") << " has the eigenvalue "
          << es.eigenvalues()(k).real()
          << " at or next to 1 (identical poses, a translation, a shear or a 3D turn); the "
             "closed-form solver answers these";
        break;
      }
  }
  return Failure{Reason::kIllConditioned, s.str()};
}

Result<MatfunMotion> matfun_start(Method method, const std::vector<DynamicMatrix>& poses) {
  if (static_cast<int>(poses.size()) != pose_count(method))
    return Failure{Reason::kInvalidInput, std::string(method_name(method)) + " takes " +
                                              std::to_string(pose_count(method)) + " poses"};
  for (const auto& p : poses)
    if (p.rows() < 1 || p.cols() != p.rows() + 1 || p.rows() != poses[0].rows())
      return Failure{Reason::kInvalidInput,
                     "a pose in n dimensions is an n x (n+1) matrix of vertices, the same n for "
                     "every pose"};
  std::vector<DynamicMatrix> frames;
  for (const auto& p : poses) {
    frames.push_back(frame_of(p));
    if (degenerate(frames.back()))
      return Failure{Reason::kDegeneratePose,
                     "a pose is degenerate (its vertices do not span the space)"};
  }
  MatfunMotion m;
  m.method = method;
  m.f0 = frames[0];
  // The relative motions are invariant under a common scaling of the world: work at unit
  // scale, so that the frames' inverses neither overflow (poses of size 1e-308) nor underflow.
  frames = unit_scale_frames(poses);
  const DynamicMatrix f0_inv = frames[0].inverse();
  const Failure on_the_cut{Reason::kNoRealSolution,
                           "a real eigenvalue lies on the branch cut of the method (matfun "
                           "solver)"};
  if (method != Method::kUamMid) {
    const DynamicMatrix g1 = f0_inv * frames[1];
    if (on_cut(g1, method == Method::kSam ? 0.0 : -1.0)) return on_the_cut;
    m.theta = method == Method::kSam ? matrix_log(g1.cast<std::complex<double>>()) : arccosh(g1);
    return m;
  }
  const DynamicMatrix c = 0.5 * frames[1].inverse() * (frames[0] + frames[2]);
  if (on_cut(c, -1.0)) return on_the_cut;
  m.theta = arccosh(c);
  m.acceleration = (4.0 * m.theta * m.theta).real();
  DynamicMatrix c_half, s_half;
  c_and_s(m.acceleration, 0.5, &c_half, &s_half);
  m.velocity = (f0_inv * frames[1] - c) * s_half.inverse();
  return m;
}

}  // namespace uam::reference
