// The seed of a test run: UAM_SEED if set, else a fixed default; printed on first use.
#pragma once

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

}  // namespace uam::testing
