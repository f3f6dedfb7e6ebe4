// The named configurations of `uam compare` and `uam figure`: poses chosen to show one behaviour
// each. A configuration has P0, Pm, P1 (two-pose methods use P0 and P1) and, for the methods
// through any number of poses, an optional longer list.
#pragma once

#include <string>
#include <vector>

#include "solver/types.hpp"

namespace uam {

template <int D>
struct NamedConfiguration {
  std::string name, description;
  Vertices<D> p0, pm, p1;
  std::vector<Vertices<D>> sequence;  // for polysam / polyuam (empty: P0, Pm, P1)
};

const std::vector<NamedConfiguration<2>>& named_configurations_2d();
const std::vector<NamedConfiguration<3>>& named_configurations_3d();

/// The poses `method` takes from a configuration (empty when it needs more than it has).
template <int D>
std::vector<Vertices<D>> poses_for_method(const std::string& method,
                                          const NamedConfiguration<D>& c);

/// The unit simplex moved by [[e, t], [0, 1]].
template <int D>
Vertices<D> placed(const Lin<D>& e, const Eigen::Matrix<double, D, 1>& t);

}  // namespace uam
