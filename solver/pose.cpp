#include "solver/pose.hpp"

#include <cmath>
#include <sstream>

#include "solver/thresholds.hpp"

namespace uam {

template <int D>
Result<Hom<D>> world_from_local(const Vertices<D>& pose, const std::string& name) {
  if (!pose.allFinite())
    return Failure{Reason::kInvalidInput, name + " has a non-finite coordinate"};
  Hom<D> f = Hom<D>::Identity();
  for (int k = 1; k <= D; ++k) f.template block<D, 1>(0, k - 1) = pose.col(k) - pose.col(0);
  f.template topRightCorner<D, 1>() = pose.col(0);
  // Normalise each edge first, so that neither tiny nor huge poses under- or overflow.
  Lin<D> unit_edges = f.template topLeftCorner<D, D>();
  bool finite = f.allFinite();
  for (int k = 0; k < D; ++k) {
    const double length = unit_edges.col(k).stableNorm();
    finite = finite && std::isfinite(length);
    unit_edges.col(k) /= length > 0.0 ? length : 1.0;
  }
  if (!finite)
    return Failure{Reason::kInvalidInput,
                   name + " has an edge whose length overflows double precision"};
  const double normalised = std::abs(unit_edges.determinant());
  if (!(normalised >= thresholds::kDegeneratePose)) {
    std::ostringstream msg;
    msg << name << " is degenerate: its vertices are " << (D == 2 ? "collinear" : "coplanar")
        << " or coincident (normalised " << (D == 2 ? "area" : "volume") << " " << normalised
        << " < " << thresholds::kDegeneratePose << ")";
    return Failure{Reason::kDegeneratePose, msg.str()};
  }
  return f;
}

template Result<Hom<2>> world_from_local<2>(const Vertices<2>&, const std::string&);
template Result<Hom<3>> world_from_local<3>(const Vertices<3>&, const std::string&);

}  // namespace uam
