// Doubles as text to 17 significant digits, the form `uam eval` answers in.
#pragma once

namespace uam {

/// The room write_17_digits() needs at its output: the text is at most 25 characters (sign, 17
/// digits, point and "e-308"), and it uses the rest as scratch.
inline constexpr int kNumberTextRoom = 40;

/// Writes x at `out` exactly as std::to_chars(out, end, x, std::chars_format::general, 17)
/// does (printf's "%.17g": the correctly rounded 17-digit decimal, ties to even, trailing zeros
/// dropped) and returns the end of what it wrote. `out` has room for kNumberTextRoom.
/// Numbers of magnitude in [1e-4, 2^53), which are most of what eval prints, take an exact
/// integer path several times faster than the library's; all others go to the library.
char* write_17_digits(char* out, double x);

}  // namespace uam
