#pragma once
/// Safe fallback command (issue 7, DESIGN.md): when the QP cannot give a usable answer,
/// every joint decelerates to standstill within its acceleration limit. The stop is
/// path-synchronous: all joints scale their velocity by the same factor so that they
/// reach zero together and the robot keeps moving along the direction it had (no
/// swerve), as a category-2 stop does.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

namespace ramo {

/// Velocity command for the next cycle of a synchronised stop.
/// @param qd      current commanded joint velocities, rad/s
/// @param a_max   per-joint deceleration limits, rad/s^2 (> 0)
/// @param dt      cycle period, s
/// @return        joint velocities that decrease every |qd_i| by at most a_max_i * dt
template <int NJ>
[[nodiscard]] Eigen::Matrix<double, NJ, 1> safeStopVelocity(const Eigen::Matrix<double, NJ, 1>& qd,
                                                             const Eigen::Matrix<double, NJ, 1>& a_max, double dt) {
  // Time to stop for each joint at its own limit; the slowest sets the common ramp.
  double t_stop = 0.0;
  for (int i = 0; i < NJ; ++i) {
    if (std::isfinite(qd[i])) t_stop = std::max(t_stop, std::abs(qd[i]) / a_max[i]);
  }
  Eigen::Matrix<double, NJ, 1> out = Eigen::Matrix<double, NJ, 1>::Zero();
  if (t_stop <= dt) return out;
  const double scale = 1.0 - dt / t_stop;
  for (int i = 0; i < NJ; ++i) out[i] = std::isfinite(qd[i]) ? qd[i] * scale : 0.0;
  return out;
}

/// Joint velocity bounds that keep each joint able to stop inside its position limits
/// with deceleration a_max (rad/s^2), and within its velocity limit (rad/s):
/// qd_i <= min(v_max, sqrt(2 a (upper - q))), qd_i >= max(-v_max, -sqrt(2 a (q - lower))).
/// A joint already beyond a limit may only move back. In the last cycles before a limit
/// the one-cycle room cap may ask for up to 2 a_max dt of braking in one cycle.
template <int NJ>
void stoppableVelocityBounds(const Eigen::Matrix<double, NJ, 1>& q, const Eigen::Matrix<double, NJ, 1>& lower,
                             const Eigen::Matrix<double, NJ, 1>& upper, const Eigen::Matrix<double, NJ, 1>& v_max,
                             const Eigen::Matrix<double, NJ, 1>& a_max, double dt,
                             Eigen::Matrix<double, NJ, 1>& lb, Eigen::Matrix<double, NJ, 1>& ub) {
  for (int i = 0; i < NJ; ++i) {
    const double room_up = upper[i] - q[i];
    const double room_down = q[i] - lower[i];
    // Discrete braking bound as in trapezoidVelocity(): v^2/(2a) + v dt/2 <= room.
    auto brake = [&](double room) {
      if (room <= 0.0) return 0.0;
      const double a = a_max[i];
      // ... and never more than the room left within one cycle.
      return std::min(room / dt, -0.5 * a * dt + std::sqrt(0.25 * a * a * dt * dt + 2.0 * a * room));
    };
    ub[i] = std::min(v_max[i], brake(room_up));
    lb[i] = -std::min(v_max[i], brake(room_down));
  }
}

}  // namespace ramo
