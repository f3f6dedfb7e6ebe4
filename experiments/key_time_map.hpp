// `uam key-times`: where the UAM through three poses exists as the intermediate key time moves,
// over a family of configurations (docs/math.md, "Key times"). The family is 2D, in world
// coordinates: P0 a fixed triangle, P2 = M(theta) P0 with M a rotation by theta composed with a
// 1.3x stretch along a 30-degree axis and a translation, P1 = M(theta / 2)^(1/2) P0 lifted off
// the straight path; the map is over (tau, theta), tau in (0, 1), theta in [0, 360] degrees.
// Every cell is solved by the continued Newton solve (solver/key_times.hpp) and, independently,
// by the Ceres fit at the same key times from its own parabola start
// (reference/least_squares.hpp), and classified by which found a UAM and whether they agree.
#pragma once

#include <iosfwd>
#include <string>

namespace uam {

struct KeyTimeMapOptions {
  std::string out_dir = "results/key-times";
  int nx = 48, ny = 36;  // cells along tau and theta
};

/// Writes key-time-map.csv (a row per cell), key-time-map.json (the counts) and
/// key-time-map.png / .svg; prints the counts. 0 on success, 3 on a write failure.
int run_key_time_map(const KeyTimeMapOptions& options, std::ostream& out, std::ostream& err);

}  // namespace uam
