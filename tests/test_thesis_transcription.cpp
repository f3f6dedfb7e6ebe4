// The thesis's case-1 formulas as printed (reference/thesis.hpp) against the robust closed
// form: agreement wherever they are defined, and the breakdowns docs/thesis-errata.md lists.
#include <gtest/gtest.h>

#include <cstdio>
#include <iostream>
#include <map>

#include "reference/thesis.hpp"
#include "solver/solve.hpp"
#include "testing/sampling.hpp"
#include "testing/seed.hpp"

namespace uam {
namespace {

// The printed formulas divide by sqrt(dc), s and lambda^2 and subtract e^{t lambda} terms of
// the size of |G1|: on the sampled generic configurations (no divisor below 1e-3) they lose a
// few digits against the robust form (worst seen 6.3e-13), so agreement is asked to 1e-11.
constexpr double kPrintedAgreement = 1e-11;

TEST(ThesisTranscription, Case1AgreesWithTheRobustFormOnGenericConfigurations) {
  sampling::ConfigurationSampler<2> sampler(testing::test_seed() + 71);
  int compared = 0, complex_answers = 0;
  double worst = 0.0;
  for (int i = 0; i < 500; ++i) {
    const auto c = sampler.sample(sampling::Regime::kGeneric);
    const reference::ThesisCase1 thesis(c.p0, c.p1);
    const auto robust = solve_closed_form<2>(Method::kUamRest, {c.p0, c.p1});
    ASSERT_TRUE(thesis.ok()) << thesis.breakdown().equation << ": " << thesis.breakdown().reason;
    if (!robust) {
      // Where no real UAM exists the printed formulas still answer, with complex K.
      EXPECT_GT(thesis.imaginary_part(), 1e-8) << "#" << i;
      ++complex_answers;
      continue;
    }
    EXPECT_LT(thesis.imaginary_part(), 1e-8) << "#" << i;
    ++compared;
    const double scale = sampling::scale_of<2>({c.p0, c.p1});
    for (double t : {0.0, 0.3, 0.5, 1.0, 1.3}) {
      const double err = (thesis.vertices(t) - robust->vertices(t)).cwiseAbs().maxCoeff() / scale;
      worst = std::max(worst, err);
      EXPECT_LT(err, kPrintedAgreement) << "#" << i << " t=" << t;
    }
    const double k_err =
        (thesis.local_acceleration() - robust->local_acceleration()).cwiseAbs().maxCoeff();
    EXPECT_LT(k_err, kPrintedAgreement * (1 + robust->local_acceleration().norm())) << "#" << i;
  }
  std::cout << "[thesis] case 1: " << compared << " agree (worst " << worst << "), "
            << complex_answers << " complex where no real UAM exists\n";
  EXPECT_GT(compared, 400);
}

Vertices<2> moved_unit(const Eigen::Matrix2d& linear) {
  const Vertices<2> unit = (Vertices<2>() << 0, 1, 0, 0, 0, 1).finished();
  return sampling::moved<2>(unit, sampling::affine<2>(linear, Eigen::Vector2d(0.4, -0.3)));
}

// Each breakdown of the printed formulas (docs/thesis-errata.md) on a configuration where the
// robust closed form has a real UAM, which the printed formulas cannot give.
TEST(ThesisTranscription, Case1BreaksDownWhereItsFormulasDivideByZero) {
  const Vertices<2> unit = (Vertices<2>() << 0, 1, 0, 0, 0, 1).finished();
  struct Case {
    const char* what;
    Eigen::Matrix2d g;
    const char* equation;
  };
  Eigen::Matrix2d p;
  p << 1, 1, 1, 2;
  const Case cases[] = {
      {"anisotropic scaling (a21 = 0)", Eigen::Vector2d(2.0, 3.0).asDiagonal().toDenseMatrix(),
       "3.32"},
      {"uniform scaling (repeated eigenvalue)", 1.5 * Eigen::Matrix2d::Identity(), "3.41"},
      {"pure translation", Eigen::Matrix2d::Identity(), "3.32"},
      {"eigenvalue 1 (lambda = 0)", p * Eigen::Vector2d(1.0, 2.0).asDiagonal() * p.inverse(),
       "3.69"},
  };
  for (const Case& c : cases) {
    const Vertices<2> p1 = moved_unit(c.g);
    ASSERT_TRUE(solve_closed_form<2>(Method::kUamRest, {unit, p1}).ok()) << c.what;
    const reference::ThesisCase1 thesis(unit, p1);
    EXPECT_FALSE(thesis.ok()) << c.what;
    // lambda = 0 to rounding leaves the double integrals' 1/lambda^2 at 1e16: the 6 x 6 system
    // (3.59) is then numerically singular before 3.69 divides by an exact zero.
    const std::string eq = thesis.breakdown().equation;
    EXPECT_TRUE(eq == c.equation || (std::string(c.equation) == "3.69" && eq == "3.59"))
        << c.what << ": " << eq << " " << thesis.breakdown().reason;
  }
}

// Accuracy of the printed formulas as each divisor vanishes, against the robust form:
// a21 (3.32, 3.33: removable, the a21 cancels), s (3.41: a nearly repeated eigenvalue) and
// lambda3 (3.69-3.72: an eigenvalue of G1 near 1).
double printed_error(const Eigen::Matrix2d& g) {
  const Vertices<2> unit = (Vertices<2>() << 0, 1, 0, 0, 0, 1).finished();
  const Vertices<2> p1 = moved_unit(g);
  const reference::ThesisCase1 thesis(unit, p1);
  const auto robust = solve_closed_form<2>(Method::kUamRest, {unit, p1});
  if (!thesis.ok() || !robust.ok()) return HUGE_VAL;
  double err = 0.0;
  for (double t : {0.25, 0.5, 0.75})
    err = std::max(err, (thesis.vertices(t) - robust->vertices(t)).cwiseAbs().maxCoeff());
  return err;
}

TEST(ThesisTranscription, Case1AccuracyNearEachBreakdown) {
  Eigen::Matrix2d p;
  p << 1, 1, 1, 2;
  for (double delta : {1e-4, 1e-8, 1e-12}) {
    Eigen::Matrix2d a21, repeated, unit_eigenvalue;
    a21 << 2.0, 0.7, delta, 3.0;
    repeated << 2.0, 1.0, -delta, 2.0;
    unit_eigenvalue = p * Eigen::Vector2d(1.0 + delta, 2.0).asDiagonal() * p.inverse();
    const double e_a21 = printed_error(a21), e_s = printed_error(repeated),
                 e_lambda = printed_error(unit_eigenvalue);
    std::cout << "[thesis] divisor ~ " << delta << ": error " << e_a21 << " (a21), " << e_s
              << " (s), " << e_lambda << " (lambda3)\n";
    EXPECT_LT(e_a21, 1e-13);
    EXPECT_LT(e_s, 1e-13);
    // The double integrals (3.69-3.72) go like 1/lambda^2 and cancel to O(1): digits are lost
    // like eps / lambda3^2, and the 6 x 6 system is singular once lambda3^2 ~ eps.
    if (delta > 1e-6) {
      EXPECT_GT(e_lambda, 1e-13);
      EXPECT_LT(e_lambda, 1e-9);
    } else {
      EXPECT_EQ(e_lambda, HUGE_VAL);
    }
  }
}

// Where no real UAM from rest exists (an eigenvalue of G1 below -1), the printed formulas
// still return, with complex coefficients: the thesis's remark that case 1 always exists
// (docs/math.md's counterexample, eigenvalues -2 and -0.5).
TEST(ThesisTranscription, Case1ReturnsComplexCoefficientsWhereNoRealUamExists) {
  const Vertices<2> unit = (Vertices<2>() << 0, 1, 0, 0, 0, 1).finished();
  Eigen::Matrix2d g;
  g << -2.0, 0.3, 0.2, -0.5;
  const Vertices<2> p1 = moved_unit(g);
  EXPECT_FALSE(solve_closed_form<2>(Method::kUamRest, {unit, p1}).ok());
  const reference::ThesisCase1 thesis(unit, p1);
  ASSERT_TRUE(thesis.ok());
  EXPECT_GT(thesis.imaginary_part(), 0.1);
}

// Chapter 5's route for the UAM through an intermediate pose: with the errata corrected it agrees
// with the robust closed form wherever its formulas are defined; exactly as printed (5.112's
// sqrt(dc) = (lambda1 - lambda3) / 2, 5.67's last term) it does not reproduce the poses.
TEST(ThesisTranscription, Case2AgreesWithTheRobustFormOnlyWithTheErrataCorrected) {
  sampling::ConfigurationSampler<2> sampler(testing::test_seed() + 72);
  int compared = 0, broken = 0, printed_off = 0;
  double worst = 0.0, printed_best = HUGE_VAL;
  for (int i = 0; i < 500; ++i) {
    const auto c = sampler.sample(sampling::Regime::kGeneric);
    const auto robust = solve_closed_form<2>(Method::kUamMid, {c.p0, c.pm, c.p1});
    const reference::ThesisCase2 corrected(c.p0, c.pm, c.p1, reference::Printing::kCorrected);
    const reference::ThesisCase2 printed(c.p0, c.pm, c.p1, reference::Printing::kAsPrinted);
    if (!robust) continue;
    if (!corrected.ok()) {
      ++broken;
      continue;
    }
    ++compared;
    const double scale = sampling::scale_of<2>({c.p0, c.pm, c.p1});
    double err = 0.0, printed_err = 0.0;
    for (double t : {0.0, 0.25, 0.5, 0.75, 1.0}) {
      err = std::max(err, (corrected.vertices(t) - robust->vertices(t)).cwiseAbs().maxCoeff());
      if (printed.ok())
        printed_err = std::max(printed_err,
                               (printed.vertices(t) - robust->vertices(t)).cwiseAbs().maxCoeff());
    }
    worst = std::max(worst, err / scale);
    EXPECT_LT(err / scale, kPrintedAgreement) << "#" << i;
    EXPECT_LT(corrected.imaginary_part(), 1e-8) << "#" << i;
    if (!printed.ok() || !(printed_err / scale < 1e-3)) ++printed_off;
    if (printed.ok()) printed_best = std::min(printed_best, printed_err / scale);
  }
  std::cout << "[thesis] case 2 corrected: " << compared << " agree (worst " << worst << "), "
            << broken << " break down; as printed: " << printed_off << " of " << compared
            << " miss the poses by more than 1e-3 of the scale (closest " << printed_best << ")\n";
  EXPECT_GT(compared, 400);
  EXPECT_GT(printed_off, compared * 9 / 10);
}

// Case 2's breakdowns: P1 = P2 = 0 whenever G1 and Gm are both diagonal (an anisotropic
// scaling motion: 5.62 has no quadratic to solve), and complex answers where no real UAM
// exists (an eigenvalue of c below -1).
TEST(ThesisTranscription, Case2BreaksDownOnDiagonalMotionsAndGoesComplexWithoutARealUam) {
  const Vertices<2> unit = (Vertices<2>() << 0, 1, 0, 0, 0, 1).finished();
  const Vertices<2> pm = moved_unit(Eigen::Vector2d(1.5, 2.0).asDiagonal().toDenseMatrix());
  const Vertices<2> p1 = moved_unit(Eigen::Vector2d(2.0, 3.0).asDiagonal().toDenseMatrix());
  ASSERT_TRUE(solve_closed_form<2>(Method::kUamMid, {unit, pm, p1}).ok());
  const reference::ThesisCase2 diagonal(unit, pm, p1, reference::Printing::kCorrected);
  EXPECT_FALSE(diagonal.ok());
  EXPECT_EQ(diagonal.breakdown().equation, "5.62") << diagonal.breakdown().reason;

  // c = Gm^-1 (I + G1) / 2 with an eigenvalue near -1.5: Gm near I, G1 with eigenvalues -4
  // and -0.5.
  Eigen::Matrix2d p, gm, g1;
  p << 1, 1, 1, 2;
  gm << 1.0, 0.1, 0.05, 1.0;
  g1 = p * Eigen::Vector2d(-4.0, -0.5).asDiagonal() * p.inverse();
  const Vertices<2> q = moved_unit(gm), f = moved_unit(g1);
  ASSERT_FALSE(solve_closed_form<2>(Method::kUamMid, {unit, q, f}).ok());
  const reference::ThesisCase2 complex_answer(unit, q, f, reference::Printing::kCorrected);
  ASSERT_TRUE(complex_answer.ok()) << complex_answer.breakdown().reason;
  EXPECT_GT(complex_answer.imaginary_part(), 1e-3);
}

// Where case 2 (errata corrected) fails, by sampled regime: breakdowns (no answer), existence
// disagreements and pose errors above 1e-9 of the scale against the robust form. Printed for
// docs/thesis-errata.md; asserted where the route is sound (generic motions, similarities,
// extreme scales) and where it cannot answer at all (pure translations: P1 = P2 = 0).
TEST(ThesisTranscription, Case2FailureRegionsBySampledRegime) {
  for (sampling::Regime r : sampling::all_regimes()) {
    sampling::ConfigurationSampler<2> sampler(testing::test_seed() + 73);
    int both = 0, breakdowns = 0, disagree = 0, off = 0;
    double worst = 0.0;
    for (int i = 0; i < 400; ++i) {
      const auto c = sampler.sample(r);
      const auto robust = solve_closed_form<2>(Method::kUamMid, {c.p0, c.pm, c.p1});
      const reference::ThesisCase2 t(c.p0, c.pm, c.p1, reference::Printing::kCorrected);
      if (!t.ok()) {
        breakdowns += robust.ok();
        continue;
      }
      const bool real = t.imaginary_part() <= 1e-8;
      if (real != robust.ok()) {
        ++disagree;
        continue;
      }
      if (!real) continue;
      ++both;
      const double scale = sampling::scale_of<2>({c.p0, c.pm, c.p1});
      double e = 0.0;
      for (double tt : {0.25, 0.5, 0.75, 1.0})
        e = std::max(e, (t.vertices(tt) - robust->vertices(tt)).cwiseAbs().maxCoeff() / scale);
      off += !(e < 1e-9);
      worst = std::max(worst, e);
    }
    std::printf(
        "[thesis] case 2 %-17s agree %3d, break down %3d, existence differs %3d, "
        "error > 1e-9 %3d, worst %.2e\n",
        sampling::regime_name(r), both, breakdowns, disagree, off, worst);
    using sampling::Regime;
    if (r == Regime::kGeneric || r == Regime::kRotationScaling || r == Regime::kScaleExtremes) {
      EXPECT_EQ(disagree + off + breakdowns, 0) << sampling::regime_name(r);
    }
    if (r == Regime::kTranslation) {
      EXPECT_EQ(breakdowns, 400);
    }
  }
}

}  // namespace
}  // namespace uam
