// The seed of a test run: UAM_SEED if set, else a fixed default; printed on first use. And the
// sample counts of the sampled suites, each set by its own variable (scripts/test-sanitizers.sh
// lowers them: there every code path counts, not the statistics the plain run gives).
#pragma once

#include <algorithm>
#include <cstdlib>
#include <iostream>

namespace uam::testing {

inline unsigned test_seed() {
  static const unsigned seed = [] {
    const char* env = std::getenv("UAM_SEED");
    const unsigned s = env ? static_cast<unsigned>(std::strtoul(env, nullptr, 10)) : 20261214u;
    std::cout << "[seed] " << s << " (set UAM_SEED to replay another)\n";
    return s;
  }();
  return seed;
}

inline int sample_count(const char* variable, int fallback) {
  const char* n = std::getenv(variable);
  return n ? std::max(1, std::atoi(n)) : fallback;
}

}  // namespace uam::testing
