// The existence region of the order-n motions from rest (docs/math.md, "Order-n motions from
// rest"), mapped by the solver itself: over a grid of eigenvalues lambda = a + i b, a 2D pose is
// moved by a world map with eigenvalues lambda and conj lambda (b != 0), or lambda and 1.2 on the
// real axis (b = 0), composed with a rotation of the frame and a translation, and solved at each
// order n = 1 .. 4. Each cell says whether a real motion was returned on the principal branch,
// on the real roots past the cut (n >= 3), or why none was. The region's boundary on the real
// axis is then compared with lambda_c(n) from the critical point of F_n.
#pragma once

#include <iosfwd>
#include <string>

namespace uam {

struct OrderRegionOptions {
  std::string out_dir = "results/order-n";
  int nx = 133, ny = 81;  // cells along Re lambda in [-25, 8] and Im lambda in [-10, 10]
};

/// Writes order-region.csv (a row per order and cell), order-region.json (per order: lambda_c,
/// the counts, the boundary found on the real axis) and order-region.png / .svg; prints a
/// summary. 0 when the boundary on the grid agrees with lambda_c at every order, 1 when not, 3
/// on a write failure.
int run_order_region(const OrderRegionOptions& options, std::ostream& out, std::ostream& err);

}  // namespace uam
