#pragma once
/// Safe fallback command (issue 7, DESIGN.md): when the QP cannot give a usable answer
/// (and in the firmware's fault stop), every joint decelerates to standstill within its
/// acceleration limit and inside its position limits (safeStopVelocity). The stop is
/// path-synchronous while that is safe: all joints scale their velocity by the same factor
/// so that they reach zero together and the robot keeps moving along the direction it had
/// (no swerve), as a category-2 stop does; a joint that the common ramp would carry past
/// its limit brakes harder, onto its stoppable bound (stoppableSpeed). Also the controller's
/// joint velocity bounds (QP row 8).

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>

namespace ramo {

/// Largest speed v >= 0 (rad/s, or m/s) from which a joint that brakes by a dt per cycle,
/// as the controller integrates it, comes to rest within room (rad, or m) of its limit.
/// @param room  distance to the limit ahead, rad; <= 0 (or NaN) gives 0
/// @param a     deceleration limit, rad/s^2 (> 0)
/// @param dt    cycle period, s (> 0)
///
/// Derivation. Controller::step commands v_k and the joint moves q_{k+1} = q_k + v_k dt
/// (q_target = q + qd_cmd dt), the command changing by at most a dt per cycle. The
/// shortest stop after a command v is therefore v, v - a dt, v - 2 a dt, ... while
/// positive, then 0: D(v) = dt * (sum of the positive terms). The first n terms cover
/// D_n(v) = n dt (v - (n - 1) a dt / 2), and that sum is largest when it takes exactly the
/// positive terms, so D(v) = max_{n >= 1} D_n(v). Hence
///   D(v) <= room  <=>  v <= g(n) = room / (n dt) + (n - 1) a dt / 2  for every n >= 1,
/// and the exact bound is min_n g(n). g is convex in n; g(n) <= g(n + 1) iff r <= n (n + 1) / 2
/// with r = room / (a dt^2), so the minimum is at the n with n (n - 1) / 2 <= r <= n (n + 1) / 2,
/// n = floor((1 + sqrt(8 r + 1)) / 2); its neighbours n +- 1 are taken as well, so a
/// rounded square root cannot miss it. g(1) = room / dt is the one-cycle room cap.
/// (The continuous-time bound v^2 / (2a) + v dt / 2 <= room used before equals D(v) only
/// when v is a multiple of a dt; otherwise D(v) is larger by a dt^2 f (1 - f) / 2 <= a dt^2 / 8,
/// f the fractional part of v / (a dt), and a joint braking onto its limit ended up to
/// a dt^2 / 8 beyond it: docs/adversarial.md.)
///
/// Why it holds cycle after cycle: D(v) = v dt + D(max(v - a dt, 0)). A command
/// v <= stoppableSpeed(room) leaves room' = room - v dt >= D(max(v - a dt, 0)), so the next
/// cycle's bound is >= v - a dt, the acceleration limit can always meet it ("braking wins"
/// in jointCommandBounds() is never needed) and the joint never passes its limit, up to
/// floating-point rounding.
[[nodiscard]] inline double stoppableSpeed(double room, double a, double dt) {
  if (!(room > 0.0)) return 0.0;
  const double r = room / (a * dt * dt);
  if (!(r < 1e300)) return std::numeric_limits<double>::infinity();  // no limit in reach
  const double n = std::floor(0.5 * (1.0 + std::sqrt(8.0 * r + 1.0)));
  auto g = [&](double m) {
    m = std::max(m, 1.0);
    return room / (m * dt) + 0.5 * (m - 1.0) * a * dt;
  };
  return std::min(g(n), std::min(g(n - 1.0), g(n + 1.0)));
}

/// Velocity command for the next cycle of a safe stop that keeps every joint inside its
/// position limits (joint limits first, path synchrony whenever it is safe).
/// @param q       joint positions the command is applied from, rad: the integration is
///                q += out * dt (Controller::step: the measured q; firmware: the position
///                target). A non-finite q_i counts as "at its limit" (joint i brakes at a_max_i)
/// @param lower, upper  joint position limits, rad (infinite: no limit)
/// @param a_max   per-joint deceleration limits, rad/s^2 (> 0)
/// @param dt      cycle period, s (> 0)
/// @param qd      current (last) joint velocity commands, rad/s; non-finite entries give 0
/// @return        the next commands: every |qd_i| decreases by at most a_max_i dt, never
///                changes sign, and each joint stays within its limits (below)
///
/// The stop is path-synchronous while that is safe: all joints scale their velocity by the
/// same factor 1 - dt / T, T = max_i |qd_i| / a_max_i (the longest stopping time), so they
/// reach zero together and the robot keeps moving along the direction it had (no swerve),
/// as a category-2 stop does. That common ramp is the shortest ratio-keeping stop for
/// every joint at once: the common factor cannot fall faster than dt / T per cycle
/// without the slowest joint braking harder than a_max. So when it would carry a joint
/// past its limit, no stop that keeps the ratio and the acceleration limits exists, and
/// slowing all joints harder is not an option; only that joint leaves the ratio: its
/// command is capped at its exact discrete stoppable speed stoppableSpeed(room) (room to
/// the limit it moves towards), which is the least extra braking that still keeps it
/// inside its limit (it lands on the limit at rest at the latest). The other joints keep
/// the common ramp and their mutual ratios, so the path deviation is the smallest that
/// meets the limits and the stop takes no longer than the synchronous one (a safety
/// assessor's order: joint limits (hard), then acceleration limits, then path synchrony).
///
/// Why it holds: the cap is at least |qd_i| - a_max_i dt whenever the last command qd_i
/// respected the stoppable bound from the previous position (stoppableSpeed's "why it
/// holds cycle after cycle"; QP row 8, jointCommandBounds), so the capped joint brakes by
/// at most a_max_i dt, and every later stop command is again within its stoppable bound:
/// by induction no joint ever passes its limit (up to rounding), and the joint never
/// needs more than a_max_i dt. Only a command that was already too fast for its room
/// (from outside those bounds, e.g. a joint beyond its limit, or started that fast) can
/// leave the cap below |qd_i| - a_max_i dt; then the joint brakes at the maximum rate
/// a_max_i dt per cycle, the shortest stop there is, and may pass the limit.
///
/// Allocation-free, deterministic, no exceptions. Bit-identical to the plain synchronous
/// ramp whenever no cap binds.
template <int NJ>
[[nodiscard]] Eigen::Matrix<double, NJ, 1> safeStopVelocity(const Eigen::Matrix<double, NJ, 1>& q,
                                                             const Eigen::Matrix<double, NJ, 1>& lower,
                                                             const Eigen::Matrix<double, NJ, 1>& upper,
                                                             const Eigen::Matrix<double, NJ, 1>& a_max, double dt,
                                                             const Eigen::Matrix<double, NJ, 1>& qd) {
  // Time to stop for each joint at its own limit; the slowest sets the common ramp.
  double t_stop = 0.0;
  for (int i = 0; i < NJ; ++i) {
    if (std::isfinite(qd[i])) t_stop = std::max(t_stop, std::abs(qd[i]) / a_max[i]);
  }
  Eigen::Matrix<double, NJ, 1> out = Eigen::Matrix<double, NJ, 1>::Zero();
  // Every |qd_i| <= a_max_i dt: standing still next cycle is within the acceleration
  // limits and moves no joint further.
  if (t_stop <= dt) return out;
  const double scale = 1.0 - dt / t_stop;
  for (int i = 0; i < NJ; ++i) {
    if (!std::isfinite(qd[i])) continue;
    const double ramp = qd[i] * scale;  // the synchronous command
    const double v = std::abs(qd[i]);
    // Room to the limit joint i moves towards (NaN for a non-finite q: stoppableSpeed gives 0).
    const double room = qd[i] > 0.0 ? upper[i] - q[i] : q[i] - lower[i];
    const double cap = stoppableSpeed(room, a_max[i], dt);
    if (std::abs(ramp) <= cap) {
      out[i] = ramp;
    } else {
      // Brake harder than the ramp onto the stoppable bound, but by at most a_max dt.
      out[i] = std::copysign(std::max(cap, v - a_max[i] * dt), qd[i]);
    }
  }
  return out;
}

/// Joint velocity bounds that keep each joint able to stop inside its position limits
/// with deceleration a_max (rad/s^2), as the controller integrates it (stoppableSpeed()),
/// and within its velocity limit (rad/s):
/// qd_i <= min(v_max, stoppableSpeed(upper - q)), qd_i >= -min(v_max, stoppableSpeed(q - lower)).
/// A joint at or beyond a limit may only move back.
template <int NJ>
void stoppableVelocityBounds(const Eigen::Matrix<double, NJ, 1>& q, const Eigen::Matrix<double, NJ, 1>& lower,
                             const Eigen::Matrix<double, NJ, 1>& upper, const Eigen::Matrix<double, NJ, 1>& v_max,
                             const Eigen::Matrix<double, NJ, 1>& a_max, double dt,
                             Eigen::Matrix<double, NJ, 1>& lb, Eigen::Matrix<double, NJ, 1>& ub) {
  for (int i = 0; i < NJ; ++i) {
    ub[i] = std::min(v_max[i], stoppableSpeed(upper[i] - q[i], a_max[i], dt));
    lb[i] = -std::min(v_max[i], stoppableSpeed(q[i] - lower[i], a_max[i], dt));
  }
}

/// Hard bounds on the next joint velocity command (QP row 8, docs/controller.md): the
/// stoppable bounds above intersected with a_max dt around the last command qd_prev, so
/// the command never jumps. Where the two disagree (a joint too fast to stop in its room:
/// only if it got there from outside these bounds, e.g. started moving that fast or
/// beyond a limit), braking wins: lo = hi = the last command braked by a_max dt, but not
/// past the stoppable bound.
/// @param qd_prev  last joint velocity command, rad/s
/// @param lo, hi   bounds for the next command, rad/s (lo <= hi)
template <int NJ>
void jointCommandBounds(const Eigen::Matrix<double, NJ, 1>& q, const Eigen::Matrix<double, NJ, 1>& lower,
                        const Eigen::Matrix<double, NJ, 1>& upper, const Eigen::Matrix<double, NJ, 1>& v_max,
                        const Eigen::Matrix<double, NJ, 1>& a_max, double dt,
                        const Eigen::Matrix<double, NJ, 1>& qd_prev, Eigen::Matrix<double, NJ, 1>& lo,
                        Eigen::Matrix<double, NJ, 1>& hi) {
  Eigen::Matrix<double, NJ, 1> lb, ub;
  stoppableVelocityBounds<NJ>(q, lower, upper, v_max, a_max, dt, lb, ub);
  for (int i = 0; i < NJ; ++i) {
    const double dv = a_max[i] * dt;
    double l = std::max(lb[i], qd_prev[i] - dv);
    double h = std::min(ub[i], qd_prev[i] + dv);
    if (l > h) l = h = qd_prev[i] > 0.0 ? std::max(qd_prev[i] - dv, lb[i]) : std::min(qd_prev[i] + dv, ub[i]);
    lo[i] = l;
    hi[i] = h;
  }
}

}  // namespace ramo
