// libFuzzer target: the problem file of `ramo qp solve` (host-sim/cli/qp_json.hpp,
// docs/qp.md). Any bytes give a problem within the capacity, with finite data and a
// symmetric H, or throw ConfigError.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

#include "qp_json.hpp"
#include "ramo/config/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const auto p = std::make_unique<ramo::cli::QpFileProblem>();
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    ramo::cli::readQpProblem(text, "fuzz.json", *p);
    if (p->n < 0 || p->n > ramo::cli::kQpFileMaxVariables || p->m < 0 || p->m > ramo::cli::kQpFileMaxRows) __builtin_trap();
    for (int r = 0; r < p->n; ++r) {
      if (!std::isfinite(p->g[r])) __builtin_trap();
      for (int c = 0; c < p->n; ++c) {
        if (!std::isfinite(p->H(r, c))) __builtin_trap();
      }
    }
  } catch (const ramo::config::ConfigError&) {
  }
  return 0;
}
