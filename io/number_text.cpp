#include "io/number_text.hpp"

#include <array>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace uam {

namespace {

__extension__ typedef unsigned __int128 Uint128;

// 10^k for k = 0 ... 21, exact.
constexpr std::array<Uint128, 22> kPowersOfTen = [] {
  std::array<Uint128, 22> p{};
  p[0] = 1;
  for (std::size_t k = 1; k < p.size(); ++k) p[k] = p[k - 1] * 10;
  return p;
}();

constexpr std::uint64_t kTenTo16 = 10'000'000'000'000'000ULL;
constexpr std::uint64_t kTenTo17 = 100'000'000'000'000'000ULL;

// floor(n log10 2) for |n| < 1700, by the fixed-point log10(2) ~ 78913 / 2^18.
constexpr int floor_log10_pow2(int n) { return (n * 78913) >> 18; }

// The doubles nearest 10^j for j = -4 ... 17, to guess the decimal exponent of a number in one
// comparison; scale() then says whether the guess was right.
constexpr std::array<double, 22> kPowersOfTenNear = {1e-4, 1e-3, 1e-2, 1e-1, 1e0,  1e1, 1e2,  1e3,
                                                     1e4,  1e5,  1e6,  1e7,  1e8,  1e9, 1e10, 1e11,
                                                     1e12, 1e13, 1e14, 1e15, 1e16, 1e17};

// "00" ... "99".
constexpr std::array<char, 200> kDigitPairs = [] {
  std::array<char, 200> t{};
  for (int i = 0; i < 100; ++i) {
    t[static_cast<std::size_t>(2 * i)] = static_cast<char>('0' + i / 10);
    t[static_cast<std::size_t>(2 * i + 1)] = static_cast<char>('0' + i % 10);
  }
  return t;
}();

// The 8 decimal digits of n < 10^8 at out.
void write_8_digits(char* out, std::uint32_t n) {
  for (int i = 6; i >= 0; i -= 2) {
    std::memcpy(out + i, &kDigitPairs[2 * (n % 100)], 2);
    n /= 100;
  }
}

// m 10^k / 2^s rounded to nearest (ties to even) when its integer part has exactly 17 digits,
// else which way it misses; m < 2^53, k <= 21 and s < 128 keep m 10^k below 2^124.
struct Scaled {
  std::uint64_t digits;  // the quotient, rounded to nearest, ties to even
  bool overflow;         // the unrounded quotient has more than 17 digits
  bool underflow;        // the unrounded quotient has fewer than 17 digits
};

Scaled scale(std::uint64_t m, int k, int s) {
  const Uint128 n = Uint128{m} * kPowersOfTen[static_cast<std::size_t>(k)];
  const Uint128 q = n >> s;
  if (q >= kTenTo17) return {0, true, false};
  if (q < kTenTo16) return {0, false, true};
  auto digits = static_cast<std::uint64_t>(q);
  if (s > 0) {
    const Uint128 rest = n & ((Uint128{1} << s) - 1);
    const Uint128 half = Uint128{1} << (s - 1);
    if (rest > half || (rest == half && (digits & 1) != 0)) ++digits;
  }
  return {digits, false, false};
}

}  // namespace

char* write_17_digits(char* out, double x) {
  const auto bits = std::bit_cast<std::uint64_t>(x);
  const int biased = static_cast<int>((bits >> 52) & 0x7ff);
  // x = m 2^e with m of 53 bits; the fast path needs e <= 0 (|x| < 2^53) and a normal x.
  const int e = biased - 1075;
  const std::uint64_t m = (bits & ((std::uint64_t{1} << 52) - 1)) | (std::uint64_t{1} << 52);
  // |x| in [2^(e+52), 2^(e+53)), so its decimal exponent E is floor_log10_pow2(e + 52) or one
  // more; digits = round(|x| 10^(16 - E)) has 17 digits exactly for the right E.
  int exponent = floor_log10_pow2(e + 52);
  if (biased == 0 || e > 0 || exponent < -5)
    return std::to_chars(out, out + kNumberTextRoom, x, std::chars_format::general, 17).ptr;
  // One comparison with the nearest double to 10^(E + 1) decides E but for numbers within
  // rounding of a power of ten; scale() catches those, and the guess is corrected once.
  if (exponent >= -5 && std::abs(x) >= kPowersOfTenNear[static_cast<std::size_t>(exponent + 5)])
    ++exponent;
  if (exponent < -4)
    return std::to_chars(out, out + kNumberTextRoom, x, std::chars_format::general, 17).ptr;
  Scaled scaled = scale(m, 16 - exponent, -e);
  if (scaled.overflow && exponent < 16) scaled = scale(m, 16 - ++exponent, -e);
  if (scaled.underflow && exponent > -4) scaled = scale(m, 16 - --exponent, -e);
  if (scaled.overflow || scaled.underflow)
    return std::to_chars(out, out + kNumberTextRoom, x, std::chars_format::general, 17).ptr;
  std::uint64_t digits = scaled.digits;
  if (digits == kTenTo17) {  // rounded up to the next power of ten
    digits = kTenTo16;
    ++exponent;
  }

  // The 17 digits, most significant first; then "%g" with precision 17 is fixed notation for
  // -4 <= E < 17 (all of the fast path), trailing zeros and a bare point dropped.
  // Copies are of fixed length (no library call for a variable one): text is padded, and out
  // has kNumberTextRoom bytes of scratch, more than the text needs.
  char text[32] = {};
  text[0] = static_cast<char>('0' + digits / kTenTo16);
  digits %= kTenTo16;
  write_8_digits(text + 1, static_cast<std::uint32_t>(digits / 100'000'000));
  write_8_digits(text + 9, static_cast<std::uint32_t>(digits % 100'000'000));
  int last = 16;
  while (last > 0 && text[last] == '0') --last;
  if (bits >> 63) *out++ = '-';
  if (exponent >= 0) {  // d.ddd with E + 1 digits before the point
    const int whole = exponent + 1;
    std::memcpy(out, text, 17);
    std::memcpy(out + whole + 1, text + whole, 16);
    out[whole] = '.';
    return out + (last >= whole ? last + 2 : whole);
  }
  std::memcpy(out, "0.000", 5);  // 0.dd with -E - 1 zeros after the point
  const int zeros = -exponent - 1;
  std::memcpy(out + 2 + zeros, text, 17);
  return out + 2 + zeros + last + 1;
}

}  // namespace uam
