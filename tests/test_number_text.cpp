// write_17_digits() against the library's "%.17g" (std::to_chars, general, precision 17), whose
// bytes `uam eval` has always printed: the same text for every double, on its exact fast path
// and off it.
#include <gtest/gtest.h>

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>

#include "io/number_text.hpp"

namespace uam {
namespace {

std::string library_text(double x) {
  char buf[64];
  return std::string(buf,
                     std::to_chars(buf, buf + sizeof buf, x, std::chars_format::general, 17).ptr);
}

std::string our_text(double x) {
  char buf[kNumberTextRoom];
  return std::string(buf, write_17_digits(buf, x));
}

// Counts the doubles on which the two differ, and shows the first few.
class Agreement {
 public:
  void check(double x) {
    ++checked_;
    const std::string expected = library_text(x), got = our_text(x);
    if (expected == got) return;
    if (++differ_ <= 5) ADD_FAILURE() << "for " << expected << " wrote " << got;
  }
  ~Agreement() { EXPECT_EQ(differ_, 0) << "of " << checked_ << " doubles"; }

 private:
  long checked_ = 0, differ_ = 0;
};

TEST(NumberText, AgreesWithTheLibraryOnRandomBitPatterns) {
  Agreement a;
  std::mt19937_64 rng(11);
  for (int i = 0; i < 400000; ++i) {
    const double x = std::bit_cast<double>(rng());
    if (std::isfinite(x)) a.check(x);
  }
}

TEST(NumberText, AgreesWithTheLibraryOnNumbersOfEveryMagnitude) {
  Agreement a;
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> decades(-12.0, 20.0);
  std::normal_distribution<double> normal;
  for (int i = 0; i < 200000; ++i) {
    const double x = std::pow(10.0, decades(rng));
    a.check(x);
    a.check(-x);
    a.check(normal(rng) * 3.0);          // the magnitudes of pose coordinates
    a.check(std::round(x * 1e6) / 1e6);  // short decimals, with trailing zeros to drop
  }
}

// Around each power of ten the decimal exponent changes: the exponent guess is corrected there,
// and a rounding up to the next power of ten adds a digit.
TEST(NumberText, AgreesWithTheLibraryNextToPowersOfTen) {
  Agreement a;
  for (int k = -8; k <= 20; ++k) {
    const double p = std::pow(10.0, k);
    double below = p, above = p;
    for (int step = 0; step < 40; ++step) {
      a.check(below);
      a.check(-above);
      below = std::nextafter(below, 0.0);
      above = std::nextafter(above, 1e300);
    }
  }
  a.check(9.9999999999999995e-5);  // rounds up to 1e-4, where fixed notation starts
  a.check(0.99999999999999999);
}

// Ties at the 17th digit (the exact value ends in 5 at the 18th) round to even: n / 4 for n
// just above 4 10^15 has 18 digits, ending in 25 or 75.
TEST(NumberText, RoundsTiesToEvenAsTheLibraryDoes) {
  Agreement a;
  for (std::int64_t n = 4'000'000'000'000'000; n < 4'000'000'000'020'000; ++n) {
    a.check(static_cast<double>(n) / 4.0);
    a.check(static_cast<double>(n) / 8.0);
  }
}

TEST(NumberText, AgreesWithTheLibraryAtTheEdges) {
  Agreement a;
  using limits = std::numeric_limits<double>;
  for (double x : {0.0, -0.0, 1.0, -1.0, 0.5, 1e-4, 1e-5, 9007199254740991.0, 9007199254740992.0,
                   9007199254740993.0, 1e17, limits::min(), limits::denorm_min(), limits::max(),
                   limits::lowest(), limits::epsilon()})
    a.check(x);
  for (std::int64_t n = 1; n < 20000; ++n) {
    a.check(static_cast<double>(n));
    a.check(static_cast<double>(n) / 1024.0);
    a.check(static_cast<double>(n) * 0.001);
  }
}

}  // namespace
}  // namespace uam
