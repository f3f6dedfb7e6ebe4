#include "testing/sampling.hpp"

#include <cmath>
#include <numbers>

#include "solver/pose.hpp"

namespace uam::sampling {

const std::vector<Regime>& all_regimes() {
  static const std::vector<Regime> r = {
      Regime::kGeneric,      Regime::kNearIdentity,    Regime::kRotation,
      Regime::kNearHalfTurn, Regime::kUniformScaling,  Regime::kShear,
      Regime::kTranslation,  Regime::kRotationScaling, Regime::kScaleExtremes};
  return r;
}

const char* regime_name(Regime r) {
  switch (r) {
    case Regime::kGeneric:
      return "generic";
    case Regime::kNearIdentity:
      return "near-identity";
    case Regime::kRotation:
      return "rotation";
    case Regime::kNearHalfTurn:
      return "near-half-turn";
    case Regime::kUniformScaling:
      return "uniform-scaling";
    case Regime::kShear:
      return "shear";
    case Regime::kTranslation:
      return "translation";
    case Regime::kRotationScaling:
      return "rotation-scaling";
    case Regime::kScaleExtremes:
      return "scale-extremes";
  }
  return "?";
}

template <int D>
Vertices<D> moved(const Vertices<D>& p0, const Hom<D>& g) {
  return vertices_of<D>(*world_from_local<D>(p0, "p0") * g);
}

template <int D>
Vertices<D> ConfigurationSampler<D>::random_pose() {
  for (;;) {
    Vertices<D> v;
    for (int i = 0; i <= D; ++i)
      for (int k = 0; k < D; ++k) v(k, i) = uniform(-1.0, 1.0);
    Lin<D> e;
    for (int k = 0; k < D; ++k) e.col(k) = (v.col(k + 1) - v.col(0)).normalized();
    if (std::abs(e.determinant()) >= 0.3) return v;
  }
}

template <int D>
Lin<D> ConfigurationSampler<D>::rotation(double angle) {
  if constexpr (D == 2) {
    return Eigen::Rotation2Dd(angle).toRotationMatrix();
  } else {
    const Eigen::Vector3d axis(normal(), normal(), normal());
    return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
  }
}

template <int D>
Lin<D> ConfigurationSampler<D>::perturbed_identity(double spread) {
  Lin<D> m = Lin<D>::Identity();
  for (int i = 0; i < D; ++i)
    for (int j = 0; j < D; ++j) m(i, j) += spread * normal();
  return m;
}

template <int D>
Configuration<D> ConfigurationSampler<D>::sample(Regime r) {
  using Vec = Eigen::Matrix<double, D, 1>;
  auto random_vec = [&](double s) {
    Vec v;
    for (int k = 0; k < D; ++k) v(k) = s * normal();
    return v;
  };
  const double pi = std::numbers::pi;
  Configuration<D> c{r, random_pose(), {}, {}};
  Lin<D> l1 = Lin<D>::Identity(), lm = Lin<D>::Identity();
  Vec t1 = random_vec(1.0), tm = random_vec(1.0);
  switch (r) {
    case Regime::kGeneric:
    case Regime::kScaleExtremes:
      l1 = perturbed_identity(0.4);
      lm = perturbed_identity(0.2);
      break;
    case Regime::kNearIdentity:
      l1 = perturbed_identity(1e-8);
      lm = perturbed_identity(1e-8);
      t1 = random_vec(1e-8);
      tm = random_vec(1e-8);
      break;
    case Regime::kRotation: {
      const double angle = std::pow(10.0, uniform(-6.0, std::log10(pi - 1e-6)));
      l1 = rotation(angle);
      lm = rotation(uniform(-0.5, 0.5) * angle);
      break;
    }
    case Regime::kNearHalfTurn: {
      const double angle = pi - std::pow(10.0, uniform(-7.0, -3.0));
      l1 = rotation(angle);
      lm = rotation(0.5 * angle + uniform(-0.3, 0.3));
      break;
    }
    case Regime::kUniformScaling: {
      const double s = std::exp(uniform(-1.0, 1.0));
      l1 = s * Lin<D>::Identity();
      lm = std::sqrt(s) * (uniform(0.0, 1.0) < 0.5 ? Lin<D>::Identity() : perturbed_identity(0.1));
      break;
    }
    case Regime::kShear: {
      const double s = uniform(0.0, 1.0) < 0.5 ? 1.0 : std::exp(uniform(-0.7, 0.7));
      l1 = s * Lin<D>::Identity();
      l1(0, D - 1) += s * uniform(-3.0, 3.0);
      if (D == 3 && uniform(0.0, 1.0) < 0.5) l1(1, 2) += s * uniform(-2.0, 2.0);  // 3x3 block
      lm = std::sqrt(s) * Lin<D>::Identity();
      lm(0, D - 1) += std::sqrt(s) * uniform(-1.5, 1.5);
      break;
    }
    case Regime::kTranslation:
      break;
    case Regime::kRotationScaling: {
      const double angle = uniform(-2.5, 2.5), s = std::exp(uniform(-1.0, 1.0));
      l1 = s * rotation(angle);
      lm = std::sqrt(s) * rotation(0.5 * angle + uniform(-0.4, 0.4));
      break;
    }
  }
  c.p1 = moved<D>(c.p0, affine<D>(l1, t1));
  c.pm = moved<D>(c.p0, affine<D>(lm, tm));
  if (r == Regime::kScaleExtremes) {
    const double s = uniform(0.0, 1.0) < 0.5 ? 1e-6 : 1e6;
    const Vec offset = Vec::Constant(1e5);
    for (Vertices<D>* p : {&c.p0, &c.pm, &c.p1}) *p = ((s * *p).colwise() + offset).eval();
  }
  return c;
}

template class ConfigurationSampler<2>;
template class ConfigurationSampler<3>;
template Vertices<2> moved<2>(const Vertices<2>&, const Hom<2>&);
template Vertices<3> moved<3>(const Vertices<3>&, const Hom<3>&);

}  // namespace uam::sampling
