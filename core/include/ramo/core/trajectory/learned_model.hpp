#pragma once
/// The learned PPCA motion model as data (start-up only; may allocate): what `ramo learn`
/// produces (core/learn), what the model YAML stores (config/model_loader.hpp) and what
/// `MotionModel<K, M>::load()` turns into the fixed-size run-time object. Paper eq. (1),
/// Tipping & Bishop (1999) maximum-likelihood PPCA. Units: m, m^2.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "ramo/core/so3.hpp"

namespace ramo::traj {

/// How the demonstrations were parameterised before resampling.
enum class Parameterisation : int {
  kArcLength = 0,  ///< normalised (smoothed) arc length, the default
  kTime = 1,       ///< normalised time
};

/// PPCA model of N demonstrations resampled at K values of s, with M latent variables.
/// Stacking: the 3K-vector of one trajectory is [x_0 y_0 z_0 x_1 y_1 z_1 ...].
struct LearnedModel {
  Eigen::VectorXd samples;      ///< K values of s, strictly increasing, samples(0) = 0, samples(K-1) = 1
  Eigen::MatrixXd mean;         ///< K x 3, b(s_k) (eq. 1), m
  Eigen::MatrixXd basis;        ///< 3K x M, column j = column j of W (stacked as above), m
  double sigma2 = 0.0;          ///< ML noise variance: mean of the discarded eigenvalues, m^2
  Eigen::VectorXd eigenvalues;  ///< lambda_1 >= ... >= lambda_M of the sample covariance, m^2
  Eigen::VectorXd explained;    ///< cumulative explained variance fractions, M entries in (0, 1]
  Vec3 d_aux = Vec3::UnitX();   ///< unit auxiliary direction of eq. (5)
  Parameterisation param = Parameterisation::kArcLength;
  std::vector<std::string> source_files;  ///< demonstration file names (N of them)
  int source_count = 0;                   ///< N, demonstrations used

  [[nodiscard]] int samplesCount() const { return static_cast<int>(samples.size()); }
  [[nodiscard]] int latentCount() const { return static_cast<int>(basis.cols()); }
};

[[nodiscard]] inline const char* toString(Parameterisation p) {
  return p == Parameterisation::kTime ? "time" : "arclength";
}

}  // namespace ramo::traj
