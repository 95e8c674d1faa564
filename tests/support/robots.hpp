#pragma once
// Test helpers: the shipped robots and seeded random configurations.
#include <random>
#include <string>

#include "ramo/core/chain.hpp"
#include "source_path.hpp"  // test::sourcePath, for the files that include this one

namespace ramo::test {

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
