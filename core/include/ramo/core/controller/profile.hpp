#pragma once
/// Reactive trapezoidal velocity profile v_s for the path coordinate s (constraint 5,
/// eq. 18). The profile is a function of the state, not of time, so that a held or
/// pushed-back motion (s stalls or decreases) resumes smoothly: every cycle the desired
/// velocity rises by at most a_max * dt from the previous desired value, never exceeds
/// v_max, and never exceeds the braking velocity that brings s to 1 with zero speed.

#include <algorithm>
#include <cmath>

namespace ramo {

struct TrapezoidParams {
  double v_max = 0.1;  ///< maximum path velocity, 1/s (s is normalised to [0, 1])
  double a_max = 0.1;  ///< maximum path acceleration, 1/s^2
};

/// Desired path velocity for this cycle.
/// @param s       current path coordinate, clamped to [0, 1]
/// @param v_prev  the profile's value of the previous cycle, 1/s; 0 at start. (Ramping
///                from the achieved s-dot instead would make a held motion lose its drive:
///                the controller limits joint accelerations so a restart is a ramp anyway.)
/// @param dt      cycle period, s (> 0)
[[nodiscard]] inline double trapezoidVelocity(const TrapezoidParams& p, double s, double v_prev, double dt) {
  const double remaining = std::max(0.0, 1.0 - std::clamp(s, 0.0, 1.0));
  if (remaining <= 0.0) return 0.0;
  // Discrete-time braking bound: the largest v from which decelerating by a_max*dt per
  // cycle still stops at s = 1 (v^2/(2a) + v dt/2 <= remaining).
  const double a = p.a_max;
  const double brake = -0.5 * a * dt + std::sqrt(0.25 * a * a * dt * dt + 2.0 * a * remaining);
  double v = std::min({p.v_max, std::max(v_prev, 0.0) + a * dt, brake});
  // Final approach: do not overshoot s = 1 within one cycle.
  v = std::min(v, remaining / dt);
  return std::max(v, 0.0);
}

}  // namespace ramo
