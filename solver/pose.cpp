#include "solver/pose.hpp"

#include <cmath>
#include <sstream>

#include "solver/thresholds.hpp"

namespace uam {

template <int D>
Result<Hom<D>> world_from_local(const Vertices<D>& pose, std::string_view name) {
  if (!pose.allFinite())
    return Failure{Reason::kInvalidInput, std::string(name) + " has a non-finite coordinate"};
  Hom<D> f = Hom<D>::Identity();
  for (int k = 1; k <= D; ++k) f.template block<D, 1>(0, k - 1) = pose.col(k) - pose.col(0);
  f.template topRightCorner<D, 1>() = pose.col(0);
  // |det E| / prod |e_k| from the edges scaled by their largest entries (by an exact power of
  // two where that entry is normal: |e| p lies in [1, 2 sqrt D]), so that neither tiny nor huge
  // poses under- or overflow.
  if (!f.allFinite())
    return Failure{Reason::kInvalidInput,
                   std::string(name) + " has an edge whose length overflows double precision"};
  Lin<D> edges = f.template topLeftCorner<D, D>();
  double lengths = 1.0;
  for (int k = 0; k < D; ++k) {
    const double largest = edges.col(k).cwiseAbs().maxCoeff();
    if (!(largest > 0.0)) continue;  // coincident vertices: det 0 below
    if (const double p = power_of_two_scale(largest); p > 0.0)
      edges.col(k) *= p;
    else
      edges.col(k) /= largest;
    lengths *= edges.col(k).norm();
  }
  const double normalised = std::abs(edges.determinant()) / lengths;
  if (!(normalised >= thresholds::kDegeneratePose)) {
    std::ostringstream msg;
    msg << name << " is degenerate: its vertices are " << (D == 2 ? "collinear" : "coplanar")
        << " or coincident (normalised " << (D == 2 ? "area" : "volume") << " " << normalised
        << " < " << thresholds::kDegeneratePose << ")";
    return Failure{Reason::kDegeneratePose, msg.str()};
  }
  return f;
}

template Result<Hom<2>> world_from_local<2>(const Vertices<2>&, std::string_view);
template Result<Hom<3>> world_from_local<3>(const Vertices<3>&, std::string_view);

}  // namespace uam
