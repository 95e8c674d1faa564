#pragma once
// Test helpers: the shipped robots and seeded random configurations.
#include <random>
#include <string>

#include "ramo/core/chain.hpp"

namespace ramo::test {

/// RAMO_SOURCE_DIR/rel. Appended, not `std::string(dir) + "/" + rel`: GCC 12 at -O3 reports a
/// bogus -Warray-bounds in that temporary's memcpy for some lengths of the checkout path (a CI
/// clone failed with it where a shorter path built).
inline std::string sourcePath(const std::string& rel) {
  std::string path(RAMO_SOURCE_DIR);
  path.reserve(path.size() + 1 + rel.size());
  path.push_back('/');
  path.append(rel);
  return path;
}

/// Uniform random joint vector inside the chain's limits (seeded engine, no global RNG).
template <int NJ>
typename Chain<NJ>::VecJ randomConfiguration(const Chain<NJ>& c, std::mt19937_64& rng) {
  typename Chain<NJ>::VecJ q;
  for (int i = 0; i < NJ; ++i) {
    std::uniform_real_distribution<double> d(c.lower[i], c.upper[i]);
    q[i] = d(rng);
  }
  return q;
}

}  // namespace ramo::test
