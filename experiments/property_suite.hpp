// `uam check`: the properties the thesis claims (sec. 3.7, 3.6, 2.1), tested on N random
// configurations per sampling regime (fixed seed) and on named adversarial configurations, for
// the closed forms and, measured alongside, for every comparison motion.
//
// Each row is (property, method, dimension) with a claim: "holds" (every case within the bar),
// "fails" (the thesis says it does not hold: at least kFailsFraction of the generic cases
// violate it beyond the bar), or "measured" (reported, no claim). A row that contradicts its
// claim fails the suite (exit 1), naming the property.
#pragma once

#include <functional>
#include <iosfwd>
#include <memory>
#include <string>
#include <uam/uam.hpp>
#include <vector>

#include "comparison/any_motion.hpp"

namespace uam {

template <int D>
using MotionFactory = std::function<Result<std::shared_ptr<const AnyMotion<D>>>(
    const std::string&, const std::vector<Vertices<D>>&)>;

/// The motions the suite checks: by default comparison/catalog.hpp's make_motion. Tests swap in
/// a deliberately broken one to see the suite fail.
struct MotionFactories {
  MotionFactory<2> two;
  MotionFactory<3> three;
  static MotionFactories standard();
};

enum class Claim { kHolds, kFails, kMeasured };

struct PropertyRow {
  std::string property, method;
  int dimension = 2;
  Claim claim = Claim::kMeasured;
  double bar = 0.0;       // the bar of the worst case (bars differ by regime)
  long cases = 0;         // cases measured
  long violations = 0;    // cases above the bar
  double worst = 0.0;     // largest violation
  double smallest = 0.0;  // smallest violation
  double worst_ratio = 0.0, smallest_ratio = 0.0;  // largest / smallest violation over its bar
  std::string worst_case;                          // where the largest violation was seen
  bool pass = true;
};

struct PropertyOptions {
  int configurations = 40;  // per sampling regime and dimension
  unsigned seed = 1;
  std::string json_path;  // also write the table as JSON
  std::string out_dir;    // also write check.csv, check.json and check.png / .svg there
  bool quiet = false;
};

/// "fails" claims need at least this fraction of the generic cases above the bar (a property
/// that fails generically can hold by accident on a few configurations, e.g. near the identity).
inline constexpr double kFailsFraction = 0.9;

/// Runs every property; rows in a fixed order.
std::vector<PropertyRow> run_properties(const PropertyOptions& options,
                                        const MotionFactories& factories, std::ostream& progress);

/// Prints the table (and writes JSON); 0 when every row passes, 1 otherwise.
int report_properties(const std::vector<PropertyRow>& rows, const PropertyOptions& options,
                      std::ostream& out, std::ostream& err);

/// run_properties with the standard motions, then report_properties.
int run_check(const PropertyOptions& options, std::ostream& out, std::ostream& err);

}  // namespace uam
