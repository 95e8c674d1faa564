#pragma once
/// The problem file of `ramo qp solve` (docs/qp.md): JSON text -> a dense QP of at most
/// 64 variables and 128 rows. Every problem is a config::ConfigError(file, line, what):
/// the line of a JSON syntax error, 0 for the others (nlohmann keeps no positions).

#include <string>

#include "ramo/core/qp/qp.hpp"

namespace ramo::cli {

inline constexpr int kQpFileMaxVariables = 64;
inline constexpr int kQpFileMaxRows = 128;
using QpFileProblem = qp::QpProblem<kQpFileMaxVariables, kQpFileMaxRows>;

/// Parses `text` (the content of `file`) into `p`: unknown keys, a key given twice in one
/// object, non-numbers, non-finite numbers (1e999), a non-square or non-symmetric H,
/// inconsistent lengths and a problem above the capacity are refused.
void readQpProblem(const std::string& text, const std::string& file, QpFileProblem& p);

}  // namespace ramo::cli
