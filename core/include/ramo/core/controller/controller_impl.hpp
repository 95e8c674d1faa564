#pragma once
/// Implementation of Controller<D> (controller.hpp). Included by the one .cpp per
/// deployment that instantiates it; nothing else needs this header.
///
/// Over 600 lines on purpose: step() (~300 of them) adds every constraint row of one cycle,
/// 1 to 8 in the paper's numbering (sec. V), in one function, because that order is the
/// QP's row order and so fixes the command bit for bit (tests/replay); one reading shows
/// it whole. The rest is set-up (configure, start) and the hull collection that feeds
/// constraint 7; those are the parts to move out when the file grows.

#include <algorithm>
#include <cmath>

#include "ramo/core/controller/controller.hpp"
#include "ramo/core/controller/safe_stop.hpp"
#include "ramo/core/qp/qp_builder_impl.hpp"
#include "ramo/core/qp/qp_solver_impl.hpp"

namespace ramo {

namespace detail {
inline bool finitePose(const Pose& p) { return p.R.allFinite() && p.p.allFinite(); }
}  // namespace detail

template <class D>
Controller<D>::Controller() {
  for (auto& c : candidates_) c.row.setZero();
}

template <class D>
ControllerStatus Controller<D>::configure(const Chain<kJ>& chain, const Model& model, const Deformation& deformation,
                                          const Manifold& manifold, const Config& config) {
  const ConstraintGains& g = config.gains;
  const double ks[] = {g.k1, g.k2, g.k3, g.k4, g.k6, g.k_tool, g.k_traj, g.k_skin};
  const double ws[] = {g.w2, g.w3, g.w4, g.w5, g.w6, g.w_tool, g.w_traj, g.w_skin};
  for (double k : ks) {
    if (!(k > 0.0) || !std::isfinite(k)) return ControllerStatus::kBadConfig;
  }
  for (double w : ws) {
    if (!(w > 0.0) || !std::isfinite(w)) return ControllerStatus::kBadConfig;
  }
  if (!(g.k_prior > 0.0) || !(g.w_prior >= 0.0) || !(g.latent_bound > 0.0) || !(g.k_safe > 0.0) || !(g.w_safe > 0.0) ||
      !(g.safe_fraction >= 0.0 && g.safe_fraction < 1.0) || !(g.damping_max >= 0.0) || !(g.damping_zone > 0.0) ||
      !(config.stall_fraction >= 0.0 && config.stall_fraction < 1.0) ||
      !(config.obstacle_rate_filter > 0.0 && config.obstacle_rate_filter <= 1.0) || !(config.obstacle_rate_max >= 0.0) ||
      !(config.obstacle_rate_deadband >= 0.0) || !(config.object_rate_filter > 0.0 && config.object_rate_filter <= 1.0) ||
      !(config.object_pose_gap > 0.0)) {
    return ControllerStatus::kBadConfig;
  }
  if (!(config.dt > 0.0) || !(g.regularisation > 0.0) || !(config.profile.v_max > 0.0) ||
      !(config.profile.a_max > 0.0) || !(config.d_th >= 0.0) || !(config.influence > 0.0) ||
      !(config.self_threshold >= 0.0)) {
    return ControllerStatus::kBadConfig;
  }
  for (int i = 0; i < kJ; ++i) {
    if (!(config.joint_acceleration[i] > 0.0)) return ControllerStatus::kBadConfig;
  }
  if (config.tool_hull.count < 0 || config.tool_hull.count > D::kToolHullSpheres || config.traj_hull.count < 0 ||
      config.traj_hull.count > D::kTrajHullSpheres) {
    return ControllerStatus::kBadConfig;
  }
  const int arm_spheres = static_cast<int>(config.link_hull.size()) + config.tool_hull.count;
  for (const collision::LinkSphere& ls : config.link_hull) {
    if (ls.body < 1 || ls.body > kJ || !ls.centre.allFinite() || !(ls.radius > 0.0) || !std::isfinite(ls.radius)) {
      return ControllerStatus::kBadConfig;
    }
  }
  for (const collision::SelfPair& p : config.self_pairs) {
    if (p.a < 0 || p.b < 0 || p.a >= arm_spheres || p.b >= arm_spheres || p.a == p.b) return ControllerStatus::kBadConfig;
  }
  for (double s : config.instance_s) {
    if (!(s >= 0.0 && s <= 1.0)) return ControllerStatus::kBadConfig;
  }
  if (config.skin_count < 0 || config.skin_count > D::kSkinCells) return ControllerStatus::kBadSkinCell;
  for (int c = 0; c < config.skin_count; ++c) {
    const auto& cell = config.skin[static_cast<std::size_t>(c)];
    if (cell.body < 0 || cell.body > kJ || !(cell.influence > 0.0) || !(cell.stop_distance >= 0.0)) {
      return ControllerStatus::kBadSkinCell;
    }
  }
  chain_ = chain;
  model_ = model;
  deformation_ = deformation;
  manifold_ = manifold;
  config_ = config;
  solver_.settings.max_iterations = D::kQpIterationCap;
  solver_.resetWarmStart();
  configured_ = true;
  state_.started = false;
  return ControllerStatus::kOk;
}

template <class D>
bool Controller<D>::inputsFinite(const Inputs& in) const {
  if (!std::isfinite(in.t) || !in.q.allFinite() || !in.qd.allFinite()) return false;
  if (in.object_known && !detail::finitePose(in.object)) return false;
  if (in.obstacle_count < 0 || in.obstacle_count > D::kConvexObstacles) return false;
  if (in.obstacle_count > 0 && in.obstacles == nullptr) return false;
  for (int i = 0; i < in.obstacle_count; ++i) {
    const collision::ConvexObstacle& o = in.obstacles[i];
    if (!detail::finitePose(o.pose) || !std::isfinite(o.radius) || !std::isfinite(o.half_length) ||
        !o.half_extents.allFinite()) {
      return false;
    }
  }
  for (int c = 0; c < config_.skin_count; ++c) {
    const SkinReading& r = in.skin[static_cast<std::size_t>(c)];
    if (r.valid && std::isnan(r.distance)) return false;
  }
  return true;
}

template <class D>
void Controller<D>::evaluateTrajectoryWorld(double s, traj::TrajectoryPoint<kM, kH>& pt) const {
  const ChiTraj chi_traj = state_.chi.template segment<kTraj>(kIdxLm);
  traj::evaluateTrajectory(model_, deformation_, state_.orientation, s, chi_traj, pt);
  // Model frame -> world (rotation only for directions and Jacobians).
  const Mat3& Rm = state_.model_frame.R;
  pt.position.p = state_.model_frame * pt.position.p;
  pt.position.f_lm = state_.model_frame * pt.position.f_lm;
  pt.position.dp_ds = Rm * pt.position.dp_ds;
  pt.position.dp_dchi = Rm * pt.position.dp_dchi;
}

template <class D>
void Controller<D>::trajectoryAt(double s, Pose& out) const {
  traj::TrajectoryPoint<kM, kH> pt;
  evaluateTrajectoryWorld(s, pt);
  out.p = pt.position.p;
  out.R = pt.orientation.R;
}

template <class D>
ControllerStatus Controller<D>::start(const Inputs& in) {
  if (!configured_) return ControllerStatus::kNotConfigured;
  if (!in.q.allFinite() || !detail::finitePose(in.object)) return ControllerStatus::kNonFiniteStart;
  forwardKinematics(chain_, kin_, in.q);
  const Pose tool0 = kin_.tool;
  // configure() checked the pairs; here config_ is the configured one.
  placeArmSpheres();
  for (const collision::SelfPair& p : config_.self_pairs) {
    Vec3 n;
    if (selfPairDistance(p, n) < 0.0) return ControllerStatus::kSelfCollision;
  }
  state_.orientation.setStart(tool0.R);
  manifold::setInitialTaskFrame(manifold_, in.object.R, tool0.R);
  state_.model_frame = config_.model_in_object_frame ? in.object * config_.model_reference.inverse() : Pose::identity();

  state_.chi.setZero();
  // chi_am: preferred value, else the middle of finite bounds, else 0.
  const auto& b = manifold_.bounds;
  ChiAm am = ChiAm::Zero();
  for (int i = 0; i < kAm; ++i) {
    if (b.has_preferred[static_cast<std::size_t>(i)]) {
      am[i] = b.preferred[i];
    } else if (std::isfinite(b.lower[i]) && std::isfinite(b.upper[i])) {
      am[i] = 0.5 * (b.lower[i] + b.upper[i]);
    } else if (std::isfinite(b.lower[i])) {
      am[i] = std::max(0.0, b.lower[i]);
    } else if (std::isfinite(b.upper[i])) {
      am[i] = std::min(0.0, b.upper[i]);
    }
  }
  state_.chi.template segment<kAm>(kIdxAm) = am;
  if (manifold::goalPose(manifold_, in.object, am, goal_) == manifold::ManifoldStatus::kNonFinite || !goal_.p.allFinite() ||
      !goal_.R.allFinite()) {
    return ControllerStatus::kBadGoal;
  }
  state_.orientation.setTarget(goal_.R);

  // chi_lm: PPCA posterior mean (W'W + sigma^2 I)^-1 W' r for the two conditions
  // f_lm(0) = p_tool and f_lm(1) = p_G, with W the stacked world-frame bases.
  typename Model::Point p0, p1;
  const typename Model::VecM zero = Model::VecM::Zero();
  model_.evaluate(0.0, zero, p0);
  model_.evaluate(1.0, zero, p1);
  Eigen::Matrix<double, 6, kM> W;
  W.template topRows<3>() = state_.model_frame.R * p0.W;
  W.template bottomRows<3>() = state_.model_frame.R * p1.W;
  Eigen::Matrix<double, 6, 1> r;
  r.template head<3>() = tool0.p - state_.model_frame * p0.f;
  r.template tail<3>() = goal_.p - state_.model_frame * p1.f;
  // The observation noise of the two conditions is the model's own sigma^2, but at least
  // (kStartConditionSigma)^2: with M = N - 1 the PPCA fit explains the demonstrations
  // exactly (sigma^2 = 0) and the posterior would be plain least squares, free to leave the
  // demonstrated space to meet a goal the demonstrations never went to.
  constexpr double kStartConditionSigma = 0.01;  // m
  const double sigma2 = std::max(model_.sigma2(), kStartConditionSigma * kStartConditionSigma);
  Eigen::Matrix<double, kM, kM> A = W.transpose() * W;
  A.diagonal().array() += sigma2;
  const double bound = config_.gains.latent_bound;
  state_.chi.template segment<kM>(kIdxLm) = A.ldlt().solve(W.transpose() * r).cwiseMax(-bound).cwiseMin(bound);

  state_.chi_dot.setZero();
  state_.qd_cmd = in.qd;
  state_.v_s = 0.0;
  state_.steps = 0;
  state_.stall_check_step = 0;
  state_.stall_check_s = 0.0;
  state_.stall_check_goal = (tool0.p - goal_.p).norm();
  state_.expected_progress = 0.0;
  state_.stalled = false;
  for (SphereTrack& tr : state_.tracks) tr = SphereTrack{};
  for (SkinTrack& tr : state_.skin_tracks) tr = SkinTrack{};
  state_.last_object = in.object;
  state_.last_object_step = 0;
  state_.have_object = true;
  state_.object_v.setZero();
  state_.object_w.setZero();
  solver_.resetWarmStart();
  state_.started = true;
  return ControllerStatus::kOk;
}

template <class D>
void Controller<D>::addDistanceCandidate(double d, const RowV& row, RowFamily family, double rate, int body) {
  if (candidate_count_ >= static_cast<int>(candidates_.size())) {
    // Full: replace the farthest candidate if this one is nearer.
    int far = 0;
    for (int i = 1; i < candidate_count_; ++i) {
      if (candidates_[static_cast<std::size_t>(i)].distance > candidates_[static_cast<std::size_t>(far)].distance) {
        far = i;
      }
    }
    if (candidates_[static_cast<std::size_t>(far)].distance <= d) return;
    candidates_[static_cast<std::size_t>(far)] = DistanceCandidate{d, row, family, rate, body};
  } else {
    candidates_[static_cast<std::size_t>(candidate_count_++)] = DistanceCandidate{d, row, family, rate, body};
  }
  switch (family) {
    case RowFamily::kToolDistance: min_tool_ = std::min(min_tool_, d); break;
    case RowFamily::kLinkDistance:
      if (d < min_link_) {
        min_link_ = d;
        closest_link_body_ = body;
      }
      break;
    case RowFamily::kSelfDistance: min_self_ = std::min(min_self_, d); break;
    default: min_traj_ = std::min(min_traj_, d); break;
  }
}

template <class D>
void Controller<D>::placeArmSpheres() {
  const int nl = static_cast<int>(config_.link_hull.size());
  for (int i = 0; i < nl; ++i) {
    const collision::LinkSphere& ls = config_.link_hull[static_cast<std::size_t>(i)];
    auto& ws = arm_spheres_[static_cast<std::size_t>(i)];
    ws.centre = kin_.body[static_cast<std::size_t>(ls.body)] * ls.centre;
    ws.radius = ls.radius;
  }
  for (int i = 0; i < config_.tool_hull.count; ++i) {
    auto& ws = arm_spheres_[static_cast<std::size_t>(nl + i)];
    ws.centre = kin_.tool * config_.tool_hull.spheres[static_cast<std::size_t>(i)].centre;
    ws.radius = config_.tool_hull.spheres[static_cast<std::size_t>(i)].radius;
  }
}

template <class D>
void Controller<D>::collectArmSphere(const Inputs& in, int body, const collision::WorldSphere& ws, int track,
                                     RowFamily family) {
  const double reach = config_.d_th + config_.influence;
  RowV row;
  Eigen::Matrix<double, 1, kJ> rj;
  collision::Proximity prox;
  const bool near = in.cloud != nullptr && in.cloud->query(ws, reach, prox);
  const double rate = trackSphere(track, in, ws, near ? &prox : nullptr);
  if (near) {
    collision::distanceRowJoints(kin_, chain_, body, ws.centre, prox.gradient, rj);
    row.setZero();
    row.template head<kJ>() = rj;
    addDistanceCandidate(prox.distance, row, family, rate, body);
  }
  for (int o = 0; o < in.obstacle_count; ++o) {
    if (collision::distance(ws, in.obstacles[o], reach, prox)) {
      collision::distanceRowJoints(kin_, chain_, body, ws.centre, prox.gradient, rj);
      row.setZero();
      row.template head<kJ>() = rj;
      addDistanceCandidate(prox.distance, row, family, 0.0, body);
    }
  }
}

template <class D>
void Controller<D>::collectToolHull(const Inputs& in) {
  const int nl = static_cast<int>(config_.link_hull.size());
  for (int i = 0; i < config_.tool_hull.count; ++i) {
    collectArmSphere(in, kJ, arm_spheres_[static_cast<std::size_t>(nl + i)], i, RowFamily::kToolDistance);
  }
}

template <class D>
void Controller<D>::collectLinkHull(const Inputs& in) {
  // The link spheres' tracks follow the tool's (slots kToolHullSpheres + i).
  const int nl = static_cast<int>(config_.link_hull.size());
  for (int i = 0; i < nl; ++i) {
    collectArmSphere(in, config_.link_hull[static_cast<std::size_t>(i)].body, arm_spheres_[static_cast<std::size_t>(i)],
                     D::kToolHullSpheres + i, RowFamily::kLinkDistance);
  }
}

template <class D>
double Controller<D>::selfPairDistance(const collision::SelfPair& p, Vec3& n) const {
  const auto& a = arm_spheres_[static_cast<std::size_t>(p.a)];
  const auto& b = arm_spheres_[static_cast<std::size_t>(p.b)];
  const Vec3 ab = a.centre - b.centre;
  const double len = ab.norm();
  // Coincident centres (only in a broken configuration): any unit normal; the row still
  // asks the two apart.
  n = len > 1e-12 ? Vec3(ab / len) : Vec3::UnitZ();
  return len - a.radius - b.radius;
}

template <class D>
void Controller<D>::collectSelfPairs() {
  // d = |c_a - c_b| - r_a - r_b between two spheres on the arm: dd/dq = n' (J_a - J_b), n the
  // unit vector from c_b to c_a; nothing outside the arm moves it, so no rate is fed forward.
  const double reach = config_.self_threshold + config_.influence;
  RowV row;
  Eigen::Matrix<double, 3, kJ> Ja, Jb;
  for (const collision::SelfPair& p : config_.self_pairs) {
    Vec3 n;
    const double d = selfPairDistance(p, n);
    if (!(d < reach)) continue;
    pointJacobianLinear(kin_, chain_, armSphereBody(p.a), arm_spheres_[static_cast<std::size_t>(p.a)].centre, Ja);
    pointJacobianLinear(kin_, chain_, armSphereBody(p.b), arm_spheres_[static_cast<std::size_t>(p.b)].centre, Jb);
    row.setZero();
    row.template head<kJ>() = n.transpose() * (Ja - Jb);
    addDistanceCandidate(d, row, RowFamily::kSelfDistance);
  }
}

template <class D>
double Controller<D>::trackSphere(int sphere, const Inputs& in, const collision::WorldSphere& ws,
                                  const collision::Proximity* prox) {
  // The obstacle part of dd/dt at the sphere's current position, between two cloud frames:
  // the new frame's distance against the old frame's nearest point seen from here
  // (|c - p_old| - r: exact for a point, close for a surface patch). The robot's own motion
  // does not enter (both distances are taken at the same c). Filtered over frames, limited;
  // only a closing obstacle is fed forward (a receding one never lets the hull approach).
  SphereTrack& tr = state_.tracks[static_cast<std::size_t>(sphere)];
  if (prox == nullptr || in.cloud == nullptr) {
    tr = SphereTrack{};
    return 0.0;
  }
  // A new frame, or the first one this sphere sees (stamps are compared, never tested
  // against 0: a replayed session stamps relative to its start, its first frame at 0).
  const std::uint64_t stamp = in.cloud->stamp();
  if (!tr.valid || stamp != tr.stamp) {
    const double gap = static_cast<double>(stamp - tr.stamp) * 1e-9;
    if (tr.valid && stamp > tr.stamp && gap < 0.25) {
      const double before = (ws.centre - tr.point).norm() - ws.radius;
      const double lim = config_.obstacle_rate_max;
      const double raw = std::clamp((prox->distance - before) / gap, -lim, lim);
      tr.rate += config_.obstacle_rate_filter * (raw - tr.rate);
    } else {
      tr.rate = 0.0;
    }
    tr.stamp = stamp;
    tr.point = prox->point;
    tr.valid = true;
  }
  return std::min(tr.rate + config_.obstacle_rate_deadband, 0.0);
}

template <class D>
double Controller<D>::skinSeparation(int cell, const Inputs& in, const RowV& row) {
  // The person's approach speed from the cell's successive samples: the distance closes at
  // v_h + n' v_cell, the cell's own speed towards the person taken from the measured joint
  // speeds (row = n' J_cell). Dated by the sample's age (a sample repeated over cycles is
  // one sample), filtered per sample, never negative (a receding person gives no credit)
  // and limited to 2 m/s, the hand speed ISO 13855 assumes; a gap over 0.25 s restarts it.
  constexpr double kFilter = 0.5, kSpeedMax = 2.0, kGapMax = 0.25;
  const SkinReading& rd = in.skin[static_cast<std::size_t>(cell)];
  SkinTrack& tr = state_.skin_tracks[static_cast<std::size_t>(cell)];
  const double t = in.t - rd.age;
  if (!tr.valid) {
    tr = SkinTrack{t, rd.distance, 0.0, true};
  } else if (t > tr.t + 0.5 * config_.dt) {
    const double gap = t - tr.t;
    if (gap < kGapMax) {
      const double own = row.template head<kJ>().dot(in.qd);
      const double raw = std::clamp(-(rd.distance - tr.distance) / gap - own, 0.0, kSpeedMax);
      tr.speed += kFilter * (raw - tr.speed);
    } else {
      tr.speed = 0.0;
    }
    tr.t = t;
    tr.distance = rd.distance;
  }
  return tr.speed;
}

template <class D>
void Controller<D>::addDamping(double r, const VecJ& v_min, Outputs& out) {
  // Damped least squares in the QP, with the damping on the smallest singular value only
  // ("numerical filtering", Maciejewski & Klein 1988; Chiaverini 1997): near a singularity the
  // follow rows would ask for unbounded joint speed along v_min, the joint direction that
  // moves the task least; a weight w6 lambda^2 on v_min' qdot bounds it (the tool then lags in
  // the lost task direction). Damping every qdot_j instead also charged the motion in the
  // well-conditioned directions, and the cheapest answer of the QP to that charge was to slow
  // the whole path (w5 = 0.5 against w6 lambda^2 on six joints: docs/controller.md).
  const ConstraintGains& g = config_.gains;
  const double lambda2 = r < 1.0 ? g.damping_max * g.damping_max * (1.0 - r * r) : 0.0;
  out.damping = lambda2;
  if (!(lambda2 > 0.0)) return;
  RowV row = RowV::Zero();
  row.template head<kJ>() = v_min.transpose();
  status(builder_.addSoftEquality(row, 0.0, g.w6 * lambda2), out);
  logRow(RowFamily::kDamping, lambda2, 0.0, row);
}

template <class D>
void Controller<D>::trackObject(const Inputs& in) {
  const bool moved = !state_.have_object || in.object.p != state_.last_object.p || in.object.R != state_.last_object.R;
  const double gap = static_cast<double>(state_.steps - state_.last_object_step) * config_.dt;
  if (!moved) {
    if (gap > config_.object_pose_gap) {
      state_.object_v.setZero();
      state_.object_w.setZero();
    }
    return;
  }
  if (state_.have_object && gap > 0.0 && gap <= config_.object_pose_gap) {
    const double a = config_.object_rate_filter;
    state_.object_v += a * ((in.object.p - state_.last_object.p) / gap - state_.object_v);
    state_.object_w += a * (so3::log(in.object.R * state_.last_object.R.transpose()) / gap - state_.object_w);
  } else {
    state_.object_v.setZero();
    state_.object_w.setZero();
  }
  state_.last_object = in.object;
  state_.last_object_step = state_.steps;
  state_.have_object = true;
}

template <class D>
void Controller<D>::updateStallMonitor(double v_s, Outputs& out) {
  state_.expected_progress += v_s * config_.dt;
  if (out.goal_reached) {
    state_.stalled = false;
  } else if (static_cast<double>(state_.steps - state_.stall_check_step) * config_.dt >= config_.stall_timeout) {
    const double s = state_.chi[kIdxS];
    const double f = config_.stall_fraction;
    const bool progressed = s - state_.stall_check_s > f * state_.expected_progress && state_.expected_progress > 1e-9;
    const bool closer = state_.stall_check_goal - out.goal_position_error > f * state_.stall_check_goal;
    state_.stalled = !progressed && !closer;
    state_.stall_check_step = state_.steps;
    state_.stall_check_s = s;
    state_.stall_check_goal = out.goal_position_error;
    state_.expected_progress = 0.0;
  }
  out.stalled = state_.stalled;
  if (state_.stalled) out.faults.set(Fault::kStalled);
}

template <class D>
void Controller<D>::collectTrajectoryHull(const Inputs& in) {
  const double reach = config_.d_th + config_.influence;
  const auto& hull = config_.traj_hull;
  if (hull.count == 0) return;
  const double s_now = state_.chi[kIdxS];
  RowV row;
  for (int h = 0; h < kH + 1; ++h) {
    // H instances at their s, plus one at the goal (s = 1) when configured.
    if (h == kH && !config_.goal_instance) break;
    const double sh = h < kH ? config_.instance_s[static_cast<std::size_t>(h)] : 1.0;
    // An instance the tool has passed (or reached) no longer shapes the motion.
    if (sh < s_now || (h == kH && s_now >= 1.0)) continue;
    evaluateTrajectoryWorld(sh, inst_);
    const Mat3& Rf = inst_.orientation.R;
    // d(omega_f)/d(chi_am) at this instance: d_target * dw_dchi.
    const Eigen::Matrix<double, 3, kAm> dw_am = inst_.orientation.d_target * goal_.dw_dchi;
    for (int i = 0; i < hull.count; ++i) {
      const auto k = static_cast<std::size_t>(i);
      collision::WorldSphere ws;
      const Vec3 arm = Rf * hull.spheres[k].centre;
      ws.centre = inst_.position.p + arm;
      ws.radius = hull.spheres[k].radius;
      auto emit = [&](const collision::Proximity& prox) {
        row.setZero();
        // c = f_p(s_h, chi_traj) + R_f(s_h) o: dc/dchi_traj = dp_dchi, dc/dchi_am = -[R_f o]x dw_am.
        row.template segment<kTraj>(kJ + kIdxLm) = prox.gradient.transpose() * inst_.position.dp_dchi;
        row.template segment<kAm>(kJ + kIdxAm) = -(prox.gradient.transpose() * so3::hat(arm) * dw_am);
        // The instance moves with a model in the object frame: dd/dt = grad . v_frame(c).
        addDistanceCandidate(prox.distance, row, RowFamily::kTrajDistance,
                             std::min(0.0, prox.gradient.dot(frameVelocity(ws.centre, in.object))));
      };
      collision::Proximity prox;
      if (in.cloud != nullptr && in.cloud->query(ws, reach, prox)) emit(prox);
      for (int o = 0; o < in.obstacle_count; ++o) {
        if (collision::distance(ws, in.obstacles[o], reach, prox)) emit(prox);
      }
    }
  }
}

template <class D>
void Controller<D>::fallbackCommand(const Inputs& in, Outputs& out) {
  // Limit-aware stop from the measured q (the plant integrates q_target = q + qd_cmd dt
  // below); a non-finite q_i makes joint i brake at its acceleration limit.
  state_.qd_cmd = safeStopVelocity<kJ>(in.q, chain_.lower, chain_.upper, config_.joint_acceleration, config_.dt, state_.qd_cmd);
  state_.chi_dot.setZero();
  out.fallback = true;
  out.qd_cmd = state_.qd_cmd;
  out.q_target = in.q.allFinite() ? VecJ(in.q + state_.qd_cmd * config_.dt) : VecJ(out.q_target);
  out.chi = state_.chi;
  out.chi_dot = state_.chi_dot;
}

template <class D>
void Controller<D>::step(const Inputs& in, Outputs& out) {
  std::int64_t (*const clock)() = config_.clock_ns;
  const std::int64_t t0 = clock != nullptr ? clock() : 0;
  std::int64_t mark = t0;
  auto lap = [&](std::int64_t& slot) {
    if (clock == nullptr) return;
    const std::int64_t now = clock();
    slot = now - mark;
    mark = now;
  };
  out.timing = StepTiming{};
  out.faults.clear();
  out.fallback = false;
  out.goal_reached = false;
  out.stalled = false;
  out.distance_rows = out.distance_candidates = out.skin_rows = 0;
  out.qp_iterations = 0;
  out.min_tool_distance = out.min_traj_distance = out.min_skin_distance = out.skin_sdot_max = out.min_link_distance =
      out.min_self_distance = std::numeric_limits<double>::infinity();
  out.closest_link_body = -1;
  out.obstacle_rate = out.sigma_min = out.damping = out.person_speed = 0.0;
  build_error_ = qp::BuildStatus::kOk;
  if (!state_.started) {
    out.faults.set(Fault::kNotStarted);
    fallbackCommand(in, out);
    return;
  }
  ++state_.steps;
  if (!inputsFinite(in)) {
    out.faults.set(Fault::kNonFiniteInput);
    fallbackCommand(in, out);
    return;
  }
  forwardKinematics(chain_, kin_, in.q);
  out.tool = kin_.tool;
  if (!in.object_known) {
    out.faults.set(Fault::kObjectUnknown);
    fallbackCommand(in, out);
    return;
  }

  const ConstraintGains& g = config_.gains;
  const double dt = config_.dt;
  const double s = state_.chi[kIdxS];
  const ChiAm am = state_.chi.template segment<kAm>(kIdxAm);
  // A model that moves with the object follows it all the way (not only at start): the
  // goal stays where the demonstrations ended relative to the object, inside the prior.
  trackObject(in);
  if (config_.model_in_object_frame) state_.model_frame = in.object * config_.model_reference.inverse();
  out.object_velocity = state_.object_v;
  lap(out.timing.kinematics);

  // Goal on the manifold and the orientation profile's target.
  // A non-finite goal (e.g. a surface too large for double precision) is a fault, never a
  // QP that is "optimal" about NaN targets.
  if (manifold::goalPose(manifold_, in.object, am, goal_) == manifold::ManifoldStatus::kNonFinite || !goal_.p.allFinite() ||
      !goal_.R.allFinite() || !goal_.dp_dchi.allFinite() || !goal_.dw_dchi.allFinite()) {
    out.faults.set(Fault::kBadTask);
    fallbackCommand(in, out);
    return;
  }
  state_.orientation.setTarget(goal_.R);
  manifold::manifoldRows(manifold_, am, manifold_rows_);
  lap(out.timing.manifold);
  evaluateTrajectoryWorld(s, here_);
  evaluateTrajectoryWorld(1.0, end_);
  lap(out.timing.trajectory);

  log_.count = 0;
  Builder& b = builder_;
  status(b.begin(problem_, kJ, kF, g.regularisation), out);
  RowV row;

  // 8: joint velocity bounds that keep every joint stoppable inside its position limits
  // (exact for the integration q += qd_cmd dt, safe_stop.hpp) and within the acceleration
  // limit of the last command, so the command never jumps; braking wins where they disagree.
  VecJ lbq, ubq;
  jointCommandBounds<kJ>(in.q, chain_.lower, chain_.upper, chain_.velocity_limit, config_.joint_acceleration, dt,
                         state_.qd_cmd, lbq, ubq);
  for (int j = 0; j < kJ; ++j) {
    status(b.setBounds(j, lbq[j], ubq[j]), out);
    if (in.q[j] <= chain_.lower[j] || in.q[j] >= chain_.upper[j]) out.faults.set(Fault::kJointLimit);
  }
  // Joint-limit damper (a velocity damper, Faverjon & Tournassoud 1987): within limit_zone
  // of a limit, qdot_j towards it <= k_limit * (distance - limit_margin), soft (w_limit):
  // the approach becomes exponential towards the margin, and a joint inside the margin is
  // asked back out at k_limit per unit of intrusion; the hard bounds above stay the
  // guarantee. Without it the safety layer's cheapest escape was often to fold the UR
  // elbow onto its limit +-pi, its singular fold, where the arm stays (A_crossing: 4 of the
  // 5 misses ended at q3 = 3.14 with sigma_min = 0).
  if (g.limit_zone > 0.0) {
    for (int j = 0; j < kJ; ++j) {
      const double to_upper = chain_.upper[j] - in.q[j], to_lower = in.q[j] - chain_.lower[j];
      if (!(to_upper < g.limit_zone) && !(to_lower < g.limit_zone)) continue;
      row.setZero();
      row[j] = 1.0;
      const double hi = to_upper < g.limit_zone ? g.k_limit * (to_upper - g.limit_margin) : qp::kInf;
      const double lo = to_lower < g.limit_zone ? -g.k_limit * (to_lower - g.limit_margin) : -qp::kInf;
      status(b.addSoftInequality(row, lo, hi, g.w_limit), out);
      logRow(RowFamily::kJointLimit, std::min(to_upper, to_lower), g.k_limit, row);
    }
  }
  // s stays in [0, 1]; it may run backwards (pushed back by an obstacle), at most v_max. The
  // bound is set once below, after the safety layer and the skin may have lowered s_hi.
  const double s_lo = std::max(-config_.profile.v_max, -s / dt);
  double s_hi = std::min(config_.profile.v_max, (1.0 - s) / dt);
  // PPCA prior on chi_lm: hard bounds at latent_bound standard deviations (the path stays in
  // the demonstrated space) and a soft pull towards the prior mean 0.
  for (int i = 0; i < kM; ++i) {
    const double x = state_.chi[kIdxLm + i], lim = g.latent_bound;
    status(b.setBounds(kJ + kIdxLm + i, std::min(0.0, (-lim - x) / dt), std::max(0.0, (lim - x) / dt)), out);
    row.setZero();
    row[kJ + kIdxLm + i] = 1.0;
    const double w_prior = g.w_prior * (1.0 - s);
    if (w_prior > 0.0) {
      status(b.addSoftEquality(row, -g.k_prior * x, w_prior), out);
      logRow(RowFamily::kLatentPrior, x, g.k_prior, row);
    }
  }

  // 7's candidates first (their rows enter below, in the paper's order): the preferred values
  // yield to the link hull's and the self-collision's distances.
  std::int64_t build_before = 0;
  lap(build_before);
  candidate_count_ = 0;
  min_tool_ = min_traj_ = min_link_ = min_self_ = std::numeric_limits<double>::infinity();
  closest_link_body_ = -1;
  placeArmSpheres();
  collectToolHull(in);
  collectLinkHull(in);
  collectSelfPairs();
  collectTrajectoryHull(in);
  lap(out.timing.distances);
  // Preferred values yield to the arm (issue 18, docs/controller.md "The preferred values yield
  // to the arm"): they are the demonstrations' way in (use case B: from the top), the weakest
  // wish of the task (w2 = 0.1). When a link comes within reach of something in the cell, the
  // way out is often the manifold's other poses (B: tilting the approach moves the forearm
  // off the bin's rim); a preference pulling back to the top held 18 of 40 shifted-bin runs
  // of B at s = 0.99 (blocked). Its weight fades from w2 at d_th + influence to 0 at d_th.
  // Not the self-collision pairs: the UR's wrist spheres sit 1-2 cm apart all the time, and a
  // preference that never acts let D's goal slide round the cylinder and come back too late.
  const double w_preferred = g.w2 * std::clamp((min_link_ - config_.d_th) / config_.influence, 0.0, 1.0);

  // 1 and 2: manifold bounds (hard) and preferred values (soft).
  for (int r = 0; r < manifold_rows_.count; ++r) {
    const auto& mr = manifold_rows_.rows[static_cast<std::size_t>(r)];
    switch (mr.kind) {
      case manifold::ManifoldRowKind::kBound:
        status(b.setBounds(kJ + kIdxAm + mr.variable, g.k1 * (mr.lower - mr.value), g.k1 * (mr.upper - mr.value)), out);
        break;
      case manifold::ManifoldRowKind::kNonlinearBound:
        row.setZero();
        row.template segment<kAm>(kJ + kIdxAm) = mr.gradient;
        status(b.addHardInequality(row, std::isfinite(mr.lower) ? g.k1 * (mr.lower - mr.value) : -qp::kInf,
                                   std::isfinite(mr.upper) ? g.k1 * (mr.upper - mr.value) : qp::kInf),
               out);
        logRow(RowFamily::kManifoldNonlinear, mr.value, g.k1, row);
        break;
      case manifold::ManifoldRowKind::kPreferred:
        row.setZero();
        row.template segment<kAm>(kJ + kIdxAm) = mr.gradient;
        if (w_preferred > 0.0) {
          status(b.addSoftEquality(row, -g.k2 * mr.value, w_preferred), out);
          logRow(RowFamily::kPreferred, mr.value, g.k2, row);
        }
        break;
    }
  }

  // 3: f_p(1, chi_traj) - p_G(chi_am) -> 0.
  {
    const Vec3 e3 = end_.position.p - goal_.p;
    // de3/dt from the object's motion: the path's end moves with a model in the object
    // frame, the goal always does.
    const Vec3 v_goal = state_.object_v + state_.object_w.cross(goal_.p - in.object.p);
    const Vec3 de3_dt = frameVelocity(end_.position.p, in.object) - v_goal;
    for (int a = 0; a < 3; ++a) {
      row.setZero();
      row.template segment<kTraj>(kJ + kIdxLm) = end_.position.dp_dchi.row(a);
      row.template segment<kAm>(kJ + kIdxAm) = -goal_.dp_dchi.row(a);
      status(b.addSoftEquality(row, -g.k3 * e3[a] - de3_dt[a], g.w3), out);
      logRow(RowFamily::kGoal, e3[a], g.k3, row);
    }
  }
  // 4: deformation amplitudes -> 0.
  for (int h = 0; h < 2 * kH; ++h) {
    row.setZero();
    row[kJ + kIdxN + h] = 1.0;
    status(b.addSoftEquality(row, -g.k4 * state_.chi[kIdxN + h], g.w4), out);
    logRow(RowFamily::kAmplitude, state_.chi[kIdxN + h], g.k4, row);
  }
  // 5: sdot follows the reactive trapezoid (eq. 13, no feedback term).
  // The profile runs on its own desired value: a held motion keeps asking for v_max and
  // the joint acceleration bounds above make the restart a ramp.
  const double v_s = trapezoidVelocity(config_.profile, s, state_.v_s, dt);
  state_.v_s = v_s;
  row.setZero();
  row[kJ + kIdxS] = 1.0;
  status(b.addSoftEquality(row, v_s, g.w5), out);
  logRow(RowFamily::kProgress, v_s, 0.0, row);

  // 6: task frame follows f(s, chi_traj): position (eq. 19) and orientation (eq. 20).
  typename Chain<kJ>::Jacobian Jt;
  toolJacobian(kin_, chain_, Jt);
  // The right singular vector of the smallest of the six task singular values is the joint
  // direction that moves the task least: the damping acts along it alone (below).
  const Eigen::JacobiSVD<typename Chain<kJ>::Jacobian> svd(Jt, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const int i_min = std::min(6, kJ) - 1;
  const double sigma = svd.singularValues()[i_min];
  const VecJ v_min = svd.matrixV().col(i_min);
  out.sigma_min = sigma;
  // Rest posture (redundant arms): the self-motion, the joint directions beyond the six task
  // singular vectors, which no task row sees, goes towards robot.rest_posture: one soft row
  // n.qdot = n.(k_rest (q_rest - q)) per such direction n (the 7-joint arm: one). In all the
  // joint directions instead, the rows fought the task: the Panda's B reached its goal 1.9 s
  // later and, until the weight faded with s, 2.9 mm off.
  if constexpr (kJ > 6) {
    if (config_.has_rest_posture) {
      VecJ v_rest;
      for (int j = 0; j < kJ; ++j) {
        v_rest[j] = std::clamp(g.k_rest * (config_.rest_posture[j] - in.q[j]), -g.rest_speed, g.rest_speed);
      }
      for (int c = 6; c < kJ; ++c) {
        const VecJ n = svd.matrixV().col(c);
        row.setZero();
        row.template head<kJ>() = n.transpose();
        status(b.addSoftEquality(row, n.dot(v_rest), g.w_rest), out);
      }
    }
  }
  // Where sigma_min lies in the damping zone, 0..1 (1: outside it). The damping, the demand
  // off u_min and the orientation's yield all fade with it.
  const double r = std::min(1.0, sigma / g.damping_zone);
  {
    // The task velocity [v; w] that advancing s asks for, per unit sdot, without the part
    // along the lost task direction u_min near a singularity (faded in with the damping):
    // the arm cannot make that part, and left in, the cheapest way for the QP to shrink
    // the residual it leaves was to slow the whole path (docs/controller.md).
    Eigen::Matrix<double, 6, 1> t6;
    t6.head<3>() = here_.position.dp_ds;
    const Mat3 E = kin_.tool.R * here_.orientation.R.transpose();
    t6.tail<3>() = E * here_.orientation.omega_s;
    if (r < 1.0) {
      const Eigen::Matrix<double, 6, 1> u = svd.matrixU().col(i_min);
      t6 -= (1.0 - r * r) * u.dot(t6) * u;
    }
    const Vec3 e6 = kin_.tool.p - here_.position.p;
    const Vec3 de6_dt = -frameVelocity(here_.position.p, in.object);
    for (int a = 0; a < 3; ++a) {
      row.setZero();
      row.template head<kJ>() = Jt.row(a);
      row[kJ + kIdxS] = -t6[a];
      row.template segment<kTraj>(kJ + kIdxLm) = -here_.position.dp_dchi.row(a);
      status(b.addSoftEquality(row, -g.k6 * e6[a] - de6_dt[a], g.w6), out);
      logRow(RowFamily::kFollowPosition, e6[a], g.k6, row);
    }
    const Vec3 delta = so3::rotationError(kin_.tool.R, here_.orientation.R);
    const auto dd = so3::rotationErrorDerivative(kin_.tool.R, here_.orientation.R, delta);
    const Eigen::Matrix<double, 3, kJ> Jq = dd.d_omega * Jt.template bottomRows<3>();
    const Vec3 Js = -(dd.d_omega * t6.tail<3>());
    const Eigen::Matrix<double, 3, kAm> Jam = dd.d_omega_f * here_.orientation.d_target * goal_.dw_dchi;
    // The goal orientation turns with the object: d(delta)/dt = d_omega_f d_target w_obj.
    const Vec3 ddelta_dt = dd.d_omega_f * (here_.orientation.d_target * state_.object_w);
    // Near a singularity the orientation yields to the position (docs/controller.md,
    // "Orientation yields at a singularity"): the 6-D path cannot be followed there, the
    // position is what the demonstrations and the bends around obstacles define, while the
    // orientation en route is only an interpolation R_0 -> R_G. Inside the damping zone the
    // weight falls as w6 (f + (1 - f)(sigma / zone)^2), f = orientation_floor; outside it,
    // and so at a goal away from the singular set, it is w6.
    const double w_orientation = g.w6 * (g.orientation_floor + (1.0 - g.orientation_floor) * r * r);
    for (int a = 0; a < 3; ++a) {
      row.setZero();
      row.template head<kJ>() = Jq.row(a);
      row[kJ + kIdxS] = Js[a];
      row.template segment<kAm>(kJ + kIdxAm) = Jam.row(a);
      status(b.addSoftEquality(row, -g.k6 * delta[a] - ddelta_dt[a], w_orientation), out);
      logRow(RowFamily::kFollowOrientation, delta[a], g.k6, row);
    }
  }
  addDamping(r, v_min, out);

  std::int64_t build_mid = 0, distance_rows_time = 0;
  lap(build_mid);
  // 7: hull distances >= d_th; the kMaxDistanceRows nearest become soft inequalities.
  out.distance_candidates = candidate_count_;
  for (int i = 0; i < candidate_count_; ++i) order_[static_cast<std::size_t>(i)] = i;
  const int keep = std::min(candidate_count_, D::kMaxDistanceRows);
  if (candidate_count_ > keep) {
    std::nth_element(order_.begin(), order_.begin() + keep, order_.begin() + candidate_count_, [&](int x, int y) {
      const double dx = candidates_[static_cast<std::size_t>(x)].distance;
      const double dy = candidates_[static_cast<std::size_t>(y)].distance;
      return dx < dy || (dx == dy && x < y);  // deterministic tie-break
    });
    std::sort(order_.begin(), order_.begin() + keep);
  }
  // Retreat along the path (below): how urgently a closing obstacle asks for it, 0..1.
  constexpr double kRetreatHorizon = 0.5;  // s
  double retreat = 0.0;
  for (int i = 0; i < keep; ++i) {
    const DistanceCandidate& c = candidates_[static_cast<std::size_t>(order_[static_cast<std::size_t>(i)])];
    // The arm's rows (tool, links, self) share the tool hull's gains and safety layer.
    const bool arm = c.family != RowFamily::kTrajDistance;
    const double k = arm ? g.k_tool : g.k_traj;
    double w = arm ? g.w_tool : g.w_traj;
    // Self distances are the model's own, exact: their threshold has no sensing margin.
    const double d_th = c.family == RowFamily::kSelfDistance ? config_.self_threshold : config_.d_th;
    double lower = -k * (c.distance - d_th);
    if (arm) {
      // Safety layer: below d_th the row tightens and its weight rises to w_safe at d_safe;
      // the obstacle's closing rate is fed forward (eq. 12's -de/dt).
      const double d_safe = g.safe_fraction * d_th;
      lower = std::max(lower, -g.k_safe * (c.distance - d_safe)) - c.rate;
      if (c.distance < d_th) {
        const double a = std::clamp((d_th - c.distance) / std::max(d_th - d_safe, 1e-9), 0.0, 1.0);
        w = g.w_tool + a * (g.w_safe - g.w_tool);
      }
      out.obstacle_rate = std::min(out.obstacle_rate, c.rate);
      if (c.rate < 0.0) {
        // Time to contact at d_safe at the closing rate, against the retreat horizon.
        const double ttc = std::max(c.distance - d_safe, 0.0) / -c.rate;
        retreat = std::max(retreat, std::clamp(1.0 - ttc / kRetreatHorizon, 0.0, 1.0));
      }
    }
    if (!arm) lower -= c.rate;
    const qp::BuildStatus st = b.addSoftInequality(c.row, lower, qp::kInf, w);
    status(st, out);
    if (st == qp::BuildStatus::kOk) {
      ++out.distance_rows;
      logRow(c.family, c.distance, k, c.row);
    }
  }
  if (retreat > 0.0) {
    // Retreat along the path from an obstacle that closes on the tool hull: the way the tool
    // came was free, and a tool held where it stands is in the way of what moves (a crossing
    // sphere dragged the tool's 26 cm hull along its route and parked beside it:
    // docs/controller.md "Retreat"). s runs back at up to v_max, by how soon the obstacle
    // would reach d_safe (within kRetreatHorizon); the follow rows bring the tool along
    // within the joint bounds, the distance rows still keep it off everything else.
    s_hi = std::max(s_lo, std::min(s_hi, -retreat * config_.profile.v_max));
  }
  out.min_tool_distance = min_tool_;
  out.min_traj_distance = min_traj_;
  out.min_link_distance = min_link_;
  out.closest_link_body = closest_link_body_;
  out.min_self_distance = min_self_;
  lap(distance_rows_time);
  out.timing.distances += distance_rows_time;
  if (std::min({min_tool_, min_traj_, min_link_}) < config_.d_th || min_self_ < config_.self_threshold) {
    out.faults.set(Fault::kClearance);
  }

  // 8: the skin, speed and separation monitoring in the spirit of ISO/TS 15066 (docs/controller.md
  // "The skin protects people"). For every cell within its influence, with S_p its protective
  // separation distance (stop distance + the person's approach speed v_h times the reaction
  // time): the cell point's speed towards the person n' v_cell <= k_skin (d - S_p) - v_h, so
  // that d stays above S_p however fast the person comes (v_h fed forward, as the obstacle's
  // rate for the tool); below S_p the bound is negative, the link retreats, and the row's
  // weight rises to w_safe as the tool hull's does. The approach itself slows: sdot <= v_max
  // (d - S_p) / (influence - S_p), i.e. 0 at S_p and below (held, not pushed back: a
  // retreat along the path would be a guess about where the person is).
  double sdot_cap = qp::kInf;
  for (int c = 0; c < config_.skin_count; ++c) {
    const auto k = static_cast<std::size_t>(c);
    const SkinReading& rd = in.skin[k];
    const SkinCellConfig& cell = config_.skin[k];
    if (!rd.valid) {
      out.faults.set(Fault::kSkinStale);
      state_.skin_tracks[k] = SkinTrack{};
      continue;
    }
    out.min_skin_distance = std::min(out.min_skin_distance, rd.distance);
    if (rd.distance >= cell.influence) {
      state_.skin_tracks[k] = SkinTrack{};
      continue;
    }
    const Pose frame = kin_.body[static_cast<std::size_t>(cell.body)] * cell.offset;
    Eigen::Matrix<double, 3, kJ> Jv;
    pointJacobianLinear(kin_, chain_, cell.body, frame.p, Jv);
    row.setZero();
    row.template head<kJ>() = frame.R.col(2).transpose() * Jv;
    const double v_h = skinSeparation(c, in, row);
    const double s_p = cell.stop_distance + v_h * g.skin_reaction_time;
    out.person_speed = std::max(out.person_speed, v_h);
    double w = g.w_skin;
    if (rd.distance < s_p) w = g.w_safe;
    const qp::BuildStatus st = b.addSoftInequality(row, -qp::kInf, g.k_skin * (rd.distance - s_p) - v_h, w);
    status(st, out);
    if (st == qp::BuildStatus::kOk) {
      ++out.skin_rows;
      logRow(RowFamily::kSkin, rd.distance, g.k_skin, row);
    }
    const double span = cell.influence - s_p;
    const double f = span > 0.0 ? std::clamp((rd.distance - s_p) / span, 0.0, 1.0) : 0.0;
    sdot_cap = std::min(sdot_cap, f * config_.profile.v_max);
  }
  if (sdot_cap < qp::kInf) {
    out.skin_sdot_max = sdot_cap;
    s_hi = std::max(s_lo, std::min(s_hi, sdot_cap));
  }
  status(b.setBounds(kJ + kIdxS, s_lo, s_hi), out);

  status(b.finish(), out);
  out.qp_variables = problem_.n;
  out.qp_rows = problem_.m;
  lap(out.timing.qp_build);
  out.timing.qp_build += build_before + build_mid;
  if (build_error_ != qp::BuildStatus::kOk) {
    // A row or bound did not enter the QP (non-finite, or over the compiled capacity): the
    // problem solved would not be the task's, so the command is the safe stop.
    out.faults.set(Fault::kBadTask);
    fallbackCommand(in, out);
    fillOutputs(in, out);
    updateStallMonitor(0.0, out);
    if (clock != nullptr) out.timing.total = clock() - t0;
    return;
  }
  const qp::QpStatus st = solver_.solve(problem_, solution_);
  lap(out.timing.qp_solve);
  out.qp_status = st;
  out.qp_iterations = solution_.iterations;
  out.active_constraints = solution_.active;
  const bool use = st == qp::QpStatus::kOptimal || (st == qp::QpStatus::kIterationLimit && solution_.feasible);
  if (!use) {
    switch (st) {
      case qp::QpStatus::kIterationLimit: out.faults.set(Fault::kQpIterationLimit); break;
      case qp::QpStatus::kInfeasible: out.faults.set(Fault::kQpInfeasible); break;
      default: out.faults.set(Fault::kQpNumerical); break;
    }
    fallbackCommand(in, out);
    fillOutputs(in, out);
    updateStallMonitor(0.0, out);
    if (clock != nullptr) out.timing.total = clock() - t0;
    return;
  }

  // Integrate the feature variables; the joints are integrated by the drives.
  state_.qd_cmd = solution_.x.template head<kJ>();
  state_.chi_dot = solution_.x.template segment<kF>(kJ);
  state_.chi += state_.chi_dot * dt;
  state_.chi[kIdxS] = std::clamp(state_.chi[kIdxS], 0.0, 1.0);
  out.v_s = v_s;
  out.qd_cmd = state_.qd_cmd;
  out.q_target = in.q + state_.qd_cmd * dt;
  out.chi = state_.chi;
  out.chi_dot = state_.chi_dot;
  fillOutputs(in, out);
  updateStallMonitor(v_s, out);
  if (clock != nullptr) out.timing.total = clock() - t0;
}

template <class D>
void Controller<D>::fillOutputs(const Inputs& in, Outputs& out) {
  out.p_f = here_.position.p;
  out.f_lm = here_.position.f_lm;
  out.goal.p = goal_.p;
  out.goal.R = goal_.R;
  out.goal_position_error = (kin_.tool.p - goal_.p).norm();
  out.goal_orientation_error = so3::log(kin_.tool.R * goal_.R.transpose()).norm();
  out.tracking_error = (kin_.tool.p - here_.position.p).norm();
  out.tracking_rotation = so3::log(kin_.tool.R * here_.orientation.R.transpose()).norm();
  const double s = state_.chi[kIdxS];
  out.goal_reached = s >= 1.0 - 1e-9 && out.goal_position_error <= config_.goal_position_tol &&
                     out.goal_orientation_error <= config_.goal_orientation_tol;
  static_cast<void>(in);
}

}  // namespace ramo
