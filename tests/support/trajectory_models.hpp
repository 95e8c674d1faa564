#pragma once
// Synthetic learned models for the trajectory tests (smooth curves, no files needed).
#include <cmath>
#include <random>

#include "ramo/core/trajectory/learned_model.hpp"

namespace ramo::test {

/// A curved approach (about 0.5 m long) with M smooth basis functions of a few cm,
/// sampled at K uniform values of s. `wiggle` scales the basis functions.
inline traj::LearnedModel syntheticModel(int K, int M, std::uint64_t seed = 7, double wiggle = 0.03) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  traj::LearnedModel m;
  m.samples.resize(K);
  m.mean.resize(K, 3);
  m.basis.resize(3 * K, M);
  for (int k = 0; k < K; ++k) {
    const double s = (k == K - 1) ? 1.0 : static_cast<double>(k) / (K - 1);
    m.samples(k) = s;
    m.mean.row(k) << 0.3 + 0.3 * s + 0.05 * std::sin(3.0 * s), -0.2 + 0.25 * s * s, 0.5 - 0.3 * s + 0.02 * std::cos(5.0 * s);
  }
  for (int j = 0; j < M; ++j) {
    const double a = u(rng), b = u(rng), c = u(rng), f = 1.0 + j;
    for (int k = 0; k < K; ++k) {
      const double s = m.samples(k);
      const double env = std::sin(M_PI * s);  // the demonstrations vary least at both ends
      m.basis(3 * k, j) = wiggle * env * a * std::sin(f * M_PI * s + b);
      m.basis(3 * k + 1, j) = wiggle * env * b * std::cos(f * M_PI * s + c);
      m.basis(3 * k + 2, j) = wiggle * env * c * std::sin(f * M_PI * s + a);
    }
  }
  m.sigma2 = 1e-6;
  m.eigenvalues = Eigen::VectorXd::LinSpaced(M, 1e-2, 1e-3);
  m.explained = Eigen::VectorXd::LinSpaced(M, 0.5, 1.0);
  m.d_aux = Vec3(0.1, 0.2, 1.0).normalized();
  m.source_files = {"synthetic"};
  m.source_count = M + 1;
  return m;
}

}  // namespace ramo::test
