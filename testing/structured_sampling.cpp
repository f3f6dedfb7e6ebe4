#include "testing/structured_sampling.hpp"

#include <cmath>
#include <numbers>

#include "solver/pose.hpp"

namespace uam::sampling {

const std::vector<StructuredMap>& all_structured_maps() {
  static const std::vector<StructuredMap> m = {
      StructuredMap::kShear,           StructuredMap::kJordan,   StructuredMap::kUniformScaling,
      StructuredMap::kRepeatedScaling, StructuredMap::kRotation, StructuredMap::kHalfTurn,
      StructuredMap::kRotationScaling, StructuredMap::kIdentity, StructuredMap::kTranslation,
      StructuredMap::kReflection};
  return m;
}

const char* structured_map_name(StructuredMap m) {
  switch (m) {
    case StructuredMap::kShear:
      return "shear";
    case StructuredMap::kJordan:
      return "jordan";
    case StructuredMap::kUniformScaling:
      return "uniform-scaling";
    case StructuredMap::kRepeatedScaling:
      return "repeated-scaling";
    case StructuredMap::kRotation:
      return "rotation";
    case StructuredMap::kHalfTurn:
      return "half-turn";
    case StructuredMap::kRotationScaling:
      return "rotation-scaling";
    case StructuredMap::kIdentity:
      return "identity";
    case StructuredMap::kTranslation:
      return "translation";
    case StructuredMap::kReflection:
      return "reflection";
  }
  return "?";
}

template <int D>
Vertices<D> StructuredSampler<D>::first_pose(bool dyadic, double min_volume) {
  for (;;) {
    Vertices<D> v;
    for (int i = 0; i <= D; ++i)
      for (int k = 0; k < D; ++k) v(k, i) = dyadic ? dyadic_in(-3.0, 3.0) : uniform(-3.0, 3.0);
    Lin<D> e;
    for (int k = 0; k < D; ++k) e.col(k) = v.col(k + 1) - v.col(0);
    double lengths = 1.0;
    for (int k = 0; k < D; ++k) lengths *= e.col(k).norm();
    if (lengths > 0.0 && std::abs(e.determinant()) >= min_volume * lengths) return v;
  }
}

template <int D>
Lin<D> StructuredSampler<D>::directions(bool dyadic) {
  const int kind = integer(0, dyadic ? 1 : 2);
  Lin<D> q = Lin<D>::Zero();
  if (kind == 0) {  // signed, permuted axes
    std::array<int, D> perm;
    for (int k = 0; k < D; ++k) perm[k] = k;
    std::shuffle(perm.begin(), perm.end(), rng_);
    for (int k = 0; k < D; ++k) q(perm[k], k) = integer(0, 1) ? 1.0 : -1.0;
    return q;
  }
  if (kind == 1) {  // exact rational rotations, rounded once
    if constexpr (D == 2) {
      static constexpr int kTriples[][3] = {{3, 4, 5}, {5, 12, 13}, {8, 15, 17}, {7, 24, 25}};
      const auto& t = kTriples[integer(0, 3)];
      const double c = double(t[0]) / t[2], s = (integer(0, 1) ? 1.0 : -1.0) * t[1] / t[2];
      q << c, -s, s, c;
    } else {
      // The rotation of an integer quaternion (a, b, c, d), entries over n = a^2 + ... + d^2.
      int a = 0, b = 0, c = 0, d = 0;
      while (a == 0 && b == 0 && c == 0 && d == 0)
        a = integer(-3, 3), b = integer(-3, 3), c = integer(-3, 3), d = integer(-3, 3);
      const double n = a * a + b * b + c * c + d * d;
      q << a * a + b * b - c * c - d * d, 2 * (b * c - a * d), 2 * (b * d + a * c),
          2 * (b * c + a * d), a * a - b * b + c * c - d * d, 2 * (c * d - a * b),
          2 * (b * d - a * c), 2 * (c * d + a * b), a * a - b * b - c * c + d * d;
      q /= n;
    }
    return q;
  }
  if constexpr (D == 2) {
    return Eigen::Rotation2Dd(uniform(-std::numbers::pi, std::numbers::pi)).toRotationMatrix();
  } else {
    std::normal_distribution<double> normal(0.0, 1.0);
    Eigen::Quaterniond r(normal(rng_), normal(rng_), normal(rng_), normal(rng_));
    return r.normalized().toRotationMatrix();
  }
}

template <int D>
Eigen::Matrix<double, D, 1> StructuredSampler<D>::translation(bool dyadic) {
  Eigen::Matrix<double, D, 1> t;
  for (int k = 0; k < D; ++k) t(k) = dyadic ? dyadic_in(-2.0, 2.0) : uniform(-2.0, 2.0);
  return t;
}

template <int D>
Lin<D> StructuredSampler<D>::map_of(StructuredMap map, bool dyadic) {
  using Mat = Lin<D>;
  const Mat id = Mat::Identity();
  const Mat q = directions(dyadic);
  // A non-zero amount in [lo, hi]: a multiple of 1/16, or any double.
  auto amount = [&](double lo, double hi) {
    for (;;) {
      const double v = dyadic ? dyadic_in(lo, hi) : uniform(lo, hi);
      if (v != 0.0) return v;
    }
  };
  auto conjugated = [&](const Mat& m) { return Mat(q * m * q.transpose()); };
  switch (map) {
    case StructuredMap::kShear:
      return id + amount(-2.5, 2.5) * q.col(0) * q.col(1).transpose();
    case StructuredMap::kJordan: {
      const double a = amount(0.25, 2.5) * (integer(0, 4) == 0 ? -1.0 : 1.0);
      Mat j = a * id;
      j(0, 1) = amount(-2.0, 2.0);
      if constexpr (D == 3) {
        if (integer(0, 1))
          j(1, 2) = amount(-2.0, 2.0);  // size 3
        else
          j(2, 2) = a + std::copysign(amount(0.25, 1.0), a);  // size 2 beside a simple one
      }
      return conjugated(j);
    }
    case StructuredMap::kUniformScaling:
      return amount(0.25, 2.5) * id;
    case StructuredMap::kRepeatedScaling: {
      Mat s = amount(0.25, 2.5) * id;
      s(D - 1, D - 1) = amount(0.25, 2.5);
      if (D == 2 && integer(0, 1)) s(0, 0) = amount(0.25, 2.5);
      return conjugated(s);
    }
    case StructuredMap::kRotation:
    case StructuredMap::kRotationScaling: {
      Mat r = id;
      const int kind = integer(0, 2);
      Eigen::Matrix2d turn;
      if (kind == 0) {
        turn << 0, -1, 1, 0;  // quarter turn
      } else if (kind == 1) {
        turn << 0.6, -0.8, 0.8, 0.6;  // a Pythagorean angle (rounded once)
      } else {
        turn = Eigen::Rotation2Dd(uniform(-3.0, 3.0)).toRotationMatrix();
      }
      if (integer(0, 1)) turn.transposeInPlace();
      r.template topLeftCorner<2, 2>() = turn;
      const Mat m = conjugated(r);
      return map == StructuredMap::kRotation ? m : Mat(amount(0.25, 2.5) * m);
    }
    case StructuredMap::kHalfTurn: {
      Mat h = -id;
      if constexpr (D == 3) h(2, 2) = 1.0;
      return conjugated(h);
    }
    case StructuredMap::kIdentity:
    case StructuredMap::kTranslation:
      return id;
    case StructuredMap::kReflection:
      return id - 2.0 * q.col(0) * q.col(0).transpose();
  }
  return id;
}

template <int D>
StructuredCase<D> StructuredSampler<D>::sample(StructuredMap map, bool dyadic, bool perturb,
                                               double min_volume) {
  StructuredCase<D> c;
  c.map = map;
  c.p0 = first_pose(dyadic, min_volume);
  const bool always_moved = map == StructuredMap::kTranslation;
  auto affine_map = [&](const Lin<D>& l) {
    Hom<D> w = Hom<D>::Identity();
    w.template topLeftCorner<D, D>() = l;
    if (always_moved || integer(0, 1)) w.template topRightCorner<D, 1>() = translation(dyadic);
    return w;
  };
  Hom<D> w1 = affine_map(map_of(map, dyadic));
  Hom<D> wm;
  if (map == StructuredMap::kShear && integer(0, 1)) {
    // Half the shear and half the translation: without a translation the SAM's own midpoint
    // (then c = I exactly and the UAM through it is the SAM).
    wm = 0.5 * (w1 + Hom<D>::Identity());
  } else {
    wm = affine_map(map_of(map, dyadic));
  }
  c.unipotent = map == StructuredMap::kShear && !perturb;
  if (perturb) {
    c.perturbation = std::pow(10.0, uniform(-15.0, -6.0));
    std::normal_distribution<double> normal(0.0, 1.0);
    for (Hom<D>* w : {&w1, &wm}) {
      const double size = w->template topLeftCorner<D, D>().cwiseAbs().maxCoeff();
      for (int i = 0; i < D; ++i)
        for (int j = 0; j < D; ++j) (*w)(i, j) += c.perturbation * size * normal(rng_);
    }
  }
  c.w1 = w1;
  auto image = [&](const Hom<D>& w) {
    return Vertices<D>(
        ((w.template topLeftCorner<D, D>() * c.p0).colwise() + w.template topRightCorner<D, 1>())
            .eval());
  };
  c.p1 = image(w1);
  c.pm = image(wm);
  return c;
}

template class StructuredSampler<2>;
template class StructuredSampler<3>;

}  // namespace uam::sampling
