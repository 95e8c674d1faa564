#pragma once
/// Fault bits carried in the controller's Outputs. A set bit is a reason the command is
/// not the QP's optimum (or a warning the supervisor must act on); the command itself is
/// always safe.

#include <cstdint>

namespace ramo {

enum class Fault : std::uint32_t {
  kNone = 0,
  kNonFiniteInput = 1u << 0,   ///< NaN/Inf in q, qd, object pose, obstacle or skin input: rejected before the QP
  kQpInfeasible = 1u << 1,     ///< hard constraints contradict each other: safe stop command
  kQpIterationLimit = 1u << 2, ///< iteration cap reached without a feasible iterate: safe stop command
  kQpNumerical = 1u << 3,      ///< not convex / numerical failure in the solver: safe stop command
  kObjectUnknown = 1u << 4,    ///< object pose missing or stale: hold
  kSkinStale = 1u << 5,        ///< a configured skin cell is stale or out of range: treated as an obstacle at contact
  kClearance = 1u << 6,        ///< a hull distance is below d_th (monitor)
  kJointLimit = 1u << 7,       ///< a joint is at or beyond a position limit
  kStalled = 1u << 8,          ///< s has not advanced for the stall timeout (monitor)
  kNotStarted = 1u << 9,       ///< step() before a successful start(): safe stop command
  kBadTask = 1u << 10,         ///< a non-finite goal pose, or a row/bound the QP builder refused: safe stop command
};

struct FaultSet {
  std::uint32_t bits = 0;
  void set(Fault f) { bits |= static_cast<std::uint32_t>(f); }
  void clear() { bits = 0; }
  [[nodiscard]] bool has(Fault f) const { return (bits & static_cast<std::uint32_t>(f)) != 0; }
  [[nodiscard]] bool any() const { return bits != 0; }
  /// True when the command came from the safe fallback rather than the QP.
  [[nodiscard]] bool fallback() const {
    return has(Fault::kNonFiniteInput) || has(Fault::kNotStarted) || has(Fault::kObjectUnknown) || has(Fault::kQpInfeasible) || has(Fault::kQpIterationLimit) ||
           has(Fault::kQpNumerical) || has(Fault::kBadTask);
  }
};

[[nodiscard]] const char* toString(Fault f);

}  // namespace ramo
