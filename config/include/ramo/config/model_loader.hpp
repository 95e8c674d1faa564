#pragma once
/// The learned motion model file (YAML, written by `ramo learn`, format in docs/learning.md):
///
///   format: ramo-motion-model/1      # optional on read
///   param: arclength                 # or time; optional on read (default arclength)
///   samples: [0, 0.0101, ..., 1]     # K values of s
///   mean: [[x, y, z], ...]           # K rows, m
///   basis: [[[x, y, z], ...], ...]   # M lists of K rows: column j of W, m
///   sigma2: 1.0e-6                   # m^2
///   eigenvalues: [l1, ..., lM]       # m^2, descending
///   explained: [e1, ..., eM]         # cumulative fractions
///   d_aux: [x, y, z]                 # unit
///   source: {files: [a.csv, ...], N: 5}
///
/// Every problem throws ConfigError with the file and the 1-based line of the offending node.

#include <string>

#include "ramo/config/error.hpp"
#include "ramo/core/trajectory/learned_model.hpp"
#include "ramo/core/trajectory/motion_model.hpp"

namespace ramo::config {

/// Reads and checks a model file: required keys, types, finite numbers, K >= 2 samples
/// strictly increasing from 0 to 1, K mean rows, M basis lists of K rows, M eigenvalues
/// and explained fractions, sigma2 >= 0, d_aux non-zero (normalised on read).
traj::LearnedModel loadLearnedModel(const std::string& path);

/// The YAML text of a model (numbers with 17 significant digits: reading it back gives
/// the same doubles).
std::string emitLearnedModel(const traj::LearnedModel& m);

/// Writes emitLearnedModel(m) to `path` atomically (temporary file + rename); throws
/// ConfigError if it cannot be written.
void saveLearnedModel(const traj::LearnedModel& m, const std::string& path);

/// loadLearnedModel() then MotionModel<K, M>::load(); a K or M different from the
/// compiled one is reported with both counts.
template <int K, int M>
void loadMotionModel(const std::string& path, traj::MotionModel<K, M>& out) {
  const traj::LearnedModel m = loadLearnedModel(path);
  const traj::ModelStatus st = out.load(m);
  if (st == traj::ModelStatus::kSampleCountMismatch || st == traj::ModelStatus::kLatentCountMismatch) {
    throw ConfigError(path, 0,
                      "model has K = " + std::to_string(m.samplesCount()) + " samples and M = " +
                          std::to_string(m.latentCount()) + " latent variables, the compiled deployment expects K = " +
                          std::to_string(K) + ", M = " + std::to_string(M) + " (re-run ramo learn with --samples " +
                          std::to_string(K) + " --latent " + std::to_string(M) + ")");
  }
  if (st != traj::ModelStatus::kOk) throw ConfigError(path, 0, traj::toString(st));
}

}  // namespace ramo::config
