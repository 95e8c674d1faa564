#pragma once
/// The whole task YAML (docs/task-format.md): robot, model, deformation, hulls,
/// distances, profile, gains, monitors, skin, plus the object and tool sections of the
/// allowable manifold (task_manifold_loader.hpp). Start-up code: allocates, throws
/// ConfigError(file, line, what). Counts that must match the compiled deployment (joints,
/// K and M of the model, H bumps, tool DOF, hull spheres, skin cells) are checked by
/// toTask<D>() with a message naming the count that differs.

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "ramo/config/error.hpp"
#include "ramo/config/model_loader.hpp"
#include "ramo/config/reach.hpp"
#include "ramo/config/task_manifold_loader.hpp"
#include "ramo/config/urdf_loader.hpp"
#include "ramo/core/collision/convex.hpp"
#include "ramo/core/controller/controller.hpp"

namespace ramo::config {

/// A sphere of a hull as written in the file.
struct HullSphereDescription {
  Vec3 centre = Vec3::Zero();
  double radius = 0.0;
};

/// A sphere on one link of the arm (hulls.links: inline or a robot's sphere file).
struct LinkSphereDescription {
  std::string link;  ///< URDF link
  Vec3 centre = Vec3::Zero();  ///< in the link frame, m
  double radius = 0.0;
  std::string file;  ///< the file it was written in (the task file or the sphere file)
  int line = 0;
};

/// A pair of links whose spheres the self-collision check leaves alone ("tool": the tool hull).
struct SelfIgnoreDescription {
  std::string a, b;
  std::string file;
  int line = 0;
};

struct SkinCellDescription {
  std::string link;  ///< URDF link the cell sits on
  Pose offset;       ///< cell frame in the link frame; +z senses
  double influence = 0.15;
  double stop_distance = 0.05;
  int line = 0;
};

/// perception.self_filter (docs/task-format.md, "Self-filter"): what the perception side
/// removes from each cloud frame before the index is built (firmware/self_filter.hpp).
struct SelfFilterDescription {
  bool robot = true;            ///< the robot's parts (when the task has a link hull)
  /// The arm's surface model (a capsules file, arm_capsules.hpp), resolved; empty: the link
  /// hull's spheres and filter_only stand for the arm.
  std::string robot_model;
  int robot_model_line = 0;
  double robot_margin = 0.005;  ///< m around each sphere (see docs/firmware.md, "Self-filter": a wider band hides obstacles)
  bool object = true;           ///< the target object's solid
  bool has_solid = false;       ///< `solid` given in the file (else from the surface)
  collision::ConvexObstacle solid;  ///< in {obj}
  double object_margin = 0.005; ///< m around the solid (the object pose's error plus the camera's noise)
  double max_joint_lag = 0.01;  ///< s: a frame this much newer than the newest joint state takes it
  int line = 0;                 ///< of perception.self_filter (0: not in the file)
};

/// The task file with every count still dynamic (what the file says).
struct TaskDescription {
  std::string file;
  // robot
  std::string urdf, base_link, tip_link;  ///< urdf resolved relative to the task file
  Pose tool_offset;                       ///< task frame in the tip frame
  std::vector<double> joint_acceleration; ///< rad/s^2, one per joint or one for all
  std::vector<double> rest_posture;       ///< robot.rest_posture, rad per joint (empty: none)
  int robot_line = 0;
  // model
  std::string model;                      ///< resolved path
  bool model_in_object_frame = false;
  Pose model_reference;                   ///< object pose during the demonstrations (frame: object)
  int model_line = 0;
  // deformation
  std::vector<double> bump_centres, bump_widths;  ///< empty: evenly spaced
  double bump_overlap = 1.0;
  int deformation_line = 0;
  // hulls
  std::vector<HullSphereDescription> tool_hull, traj_hull;
  std::vector<double> instances;          ///< empty: the bump centres
  std::vector<LinkSphereDescription> link_hull;   ///< hulls.links (empty: none)
  /// The sphere file's `filter_only`: parts the camera sees that no joint moves (the J1
  /// housing on its axis), removed from the cloud by the self-filter, never avoided.
  std::vector<LinkSphereDescription> filter_spheres;
  bool self_collision = true;                     ///< check the arm's spheres against each other
  double self_threshold = 0.005;                  ///< m, d_th of the self-collision rows
  std::vector<SelfIgnoreDescription> self_ignore;
  std::string link_hull_file;                     ///< where the link spheres came from
  int link_hull_line = 0;                         ///< of hulls.links in the task file
  int hulls_line = 0, tool_hull_line = 0, traj_hull_line = 0, instances_line = 0;
  // scalars
  double dt = 0.001, d_th = 0.02, influence = 0.10;
  TrapezoidParams profile{0.1, 0.1};
  ConstraintGains gains;
  double goal_position_tol = 1e-3, goal_orientation_tol = 0.01, stall_timeout = 2.0;
  std::vector<SkinCellDescription> skin;
  int skin_line = 0;
  SelfFilterDescription self_filter;
  TaskManifoldDescription manifold;
};

/// The object's solid for the self-filter, in {obj}: the file's `perception.self_filter.solid`,
/// else one from the goal surface (sphere: that sphere; cylinder_side: the cylinder standing
/// on the object frame). False when neither (a plane, disk or box face alone does not say
/// how far the object reaches).
[[nodiscard]] bool objectSolid(const TaskDescription& d, collision::ConvexObstacle& solid);

/// Reads and validates the task file (values, ranges, keys); no compiled count is checked yet.
[[nodiscard]] TaskDescription loadTaskDescription(const std::string& path);

/// Everything a deployment needs to configure its Controller<D>.
template <class D>
struct Task {
  TaskDescription description;
  Chain<D::kJoints> chain;
  typename Controller<D>::Model model;
  typename Controller<D>::Deformation deformation;
  typename Controller<D>::Manifold manifold;
  Pose object_pose;
  ControllerConfig<D> config;
};

/// The link hull and the self-collision pairs of `c` from `d` (toTask's part for them): each
/// sphere moved into its chain body's frame, the pairs of spheres on bodies at least two
/// joints apart (the tool hull's on the last body) less `self_ignore` and less the pairs whose
/// distance no joint changes (found by sampling postures). Throws ConfigError
/// (the sphere's file and line) for a link off the chain, the base link, or a count over D's.
template <class D>
void toLinkHull(const TaskDescription& d, const Chain<D::kJoints>& chain, ControllerConfig<D>& c) {
  c.link_hull.clear();
  c.self_pairs.clear();
  c.self_threshold = d.self_threshold;
  std::vector<std::string> names;  // per arm sphere [links | tool], for the ignore list
  for (const LinkSphereDescription& s : d.link_hull) {
    const int link = findLink(chain, s.link);
    if (link < 0) {
      throw ConfigError(s.file, s.line, "link sphere on '" + s.link + "', which is not a link between " + d.base_link +
                                            " and " + d.tip_link + " in " + d.urdf);
    }
    const LinkDescription& ld = chain.description.links[static_cast<std::size_t>(link)];
    if (ld.body == 0) {
      throw ConfigError(s.file, s.line, "link sphere on '" + s.link + "', which does not move (it is fixed to " +
                                            d.base_link + "): what is around the base is the cell's, leave it out");
    }
    if (!c.link_hull.push_back({ld.body, ld.offset * s.centre, s.radius})) {
      throw ConfigError(s.file, s.line, "hulls.links: the file has " + std::to_string(d.link_hull.size()) +
                                            " spheres, the compiled deployment holds at most " +
                                            std::to_string(D::kLinkHullSpheres) + " (Dims::kLinkHullSpheres)");
    }
    names.push_back(s.link);
  }
  if (!d.self_collision || c.link_hull.empty()) return;
  std::vector<int> body;
  for (const collision::LinkSphere& ls : c.link_hull) body.push_back(ls.body);
  for (int i = 0; i < c.tool_hull.count; ++i) {
    body.push_back(D::kJoints);
    names.emplace_back("tool");
  }
  for (const SelfIgnoreDescription& ig : d.self_ignore) {
    for (const std::string& n : {ig.a, ig.b}) {
      if (n != "tool" && findLink(chain, n) < 0) {
        throw ConfigError(ig.file, ig.line, "self_collision.ignore names '" + n + "', which is not a link between " +
                                                d.base_link + " and " + d.tip_link + " (or 'tool')");
      }
    }
  }
  auto ignored = [&](const std::string& a, const std::string& b) {
    for (const SelfIgnoreDescription& ig : d.self_ignore) {
      if ((ig.a == a && ig.b == b) || (ig.a == b && ig.b == a)) return true;
    }
    return false;
  };
  // A pair whose distance no joint changes carries no information, and where it lies within
  // d_th it would hold a row active for ever: a sphere on a joint's axis and one that only turns
  // about that axis (the UR wrist-1 housing and the wrist-2 frame's origin). Such pairs are
  // found by sampling kFixedSamples postures (a deterministic low-discrepancy set over the
  // joint ranges, at most a turn each) and dropped when their distance varies by < 1 mm.
  constexpr int kFixedSamples = 64;
  const std::size_t n_arm = body.size();
  std::vector<double> d_min(n_arm * n_arm, 1e300), d_max(n_arm * n_arm, -1e300);
  {
    ChainData<D::kJoints> kin;
    typename Chain<D::kJoints>::VecJ q;
    std::vector<Vec3> w(n_arm);
    for (int k = 0; k < kFixedSamples; ++k) {
      for (int j = 0; j < D::kJoints; ++j) {
        // Weyl sequence: frac(k * sqrt(prime_j)), the joint range clipped to one turn about its middle.
        const double primes[] = {2, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37};
        const double f = std::fmod((k + 1) * std::sqrt(primes[j % 12]), 1.0);
        const double mid = 0.5 * (chain.lower[j] + chain.upper[j]);
        const double half = std::min(0.5 * (chain.upper[j] - chain.lower[j]), 3.141592653589793);
        q[j] = mid + (2.0 * f - 1.0) * half;
      }
      forwardKinematics(chain, kin, q);
      for (std::size_t i = 0; i < n_arm; ++i) {
        w[i] = i < c.link_hull.size() ? Vec3(kin.body[static_cast<std::size_t>(body[i])] * c.link_hull[i].centre)
                                      : Vec3(kin.tool * c.tool_hull.spheres[i - c.link_hull.size()].centre);
      }
      for (std::size_t i = 0; i < n_arm; ++i) {
        for (std::size_t j = i + 1; j < n_arm; ++j) {
          const double dist = (w[i] - w[j]).norm();
          d_min[i * n_arm + j] = std::min(d_min[i * n_arm + j], dist);
          d_max[i * n_arm + j] = std::max(d_max[i * n_arm + j], dist);
        }
      }
    }
  }
  for (std::size_t i = 0; i < body.size(); ++i) {
    for (std::size_t j = i + 1; j < body.size(); ++j) {
      if (std::abs(body[i] - body[j]) < 2 || ignored(names[i], names[j])) continue;
      if (d_max[i * n_arm + j] - d_min[i * n_arm + j] < 1e-3) continue;  // fixed by the geometry
      if (!c.self_pairs.push_back({static_cast<int>(i), static_cast<int>(j)})) {
        throw ConfigError(d.file, d.link_hull_line, "self-collision: the link hull makes more than " +
                                                   std::to_string(D::kSelfPairs) +
                                                   " sphere pairs (Dims::kSelfPairs): fewer spheres, or ignore pairs of "
                                                   "links the geometry keeps apart (self_collision.ignore)");
      }
    }
  }
}

/// Checks every count against D and builds the deployment's objects (the model and the
/// URDF are loaded here). Throws ConfigError naming the count that differs.
template <class D>
[[nodiscard]] std::unique_ptr<Task<D>> toTask(const TaskDescription& d) {
  auto t = std::make_unique<Task<D>>();
  t->description = d;
  auto count = [&](int line, const std::string& what, std::size_t got, int expected, const std::string& dims) {
    if (static_cast<int>(got) != expected) {
      throw ConfigError(d.file, line,
                        what + ": the file has " + std::to_string(got) + ", the compiled deployment expects " +
                            std::to_string(expected) + " (" + dims + ")");
    }
  };
  auto atMost = [&](int line, const std::string& what, std::size_t got, int capacity, const std::string& dims) {
    if (static_cast<int>(got) > capacity) {
      throw ConfigError(d.file, line,
                        what + ": the file has " + std::to_string(got) + ", the compiled deployment holds at most " +
                            std::to_string(capacity) + " (" + dims + ")");
    }
  };
  // Robot: the chain's joint count is checked by loadChain against D::kJoints.
  t->chain = loadChain<D::kJoints>(d.urdf, d.base_link, d.tip_link);
  t->chain.tool = d.tool_offset;
  auto& c = t->config;
  if (d.joint_acceleration.size() == 1) {
    c.joint_acceleration.setConstant(d.joint_acceleration[0]);
  } else {
    count(d.robot_line, "robot.joint_acceleration entries", d.joint_acceleration.size(), D::kJoints, "Dims::kJoints");
    for (int j = 0; j < D::kJoints; ++j) c.joint_acceleration[j] = d.joint_acceleration[static_cast<std::size_t>(j)];
  }
  if (!d.rest_posture.empty()) {
    count(d.robot_line, "robot.rest_posture entries", d.rest_posture.size(), D::kJoints, "Dims::kJoints");
    c.has_rest_posture = true;
    for (int j = 0; j < D::kJoints; ++j) {
      c.rest_posture[j] = d.rest_posture[static_cast<std::size_t>(j)];
      if (c.rest_posture[j] < t->chain.lower[j] || c.rest_posture[j] > t->chain.upper[j]) {
        throw ConfigError(d.file, d.robot_line, "robot.rest_posture: joint " + std::to_string(j + 1) + " = " +
                                                    std::to_string(c.rest_posture[j]) + " is outside its URDF limits");
      }
    }
  }
  // Model: K and M checked by loadMotionModel.
  loadMotionModel<D::kSamples, D::kLatent>(d.model, t->model);
  c.model_in_object_frame = d.model_in_object_frame;
  c.model_reference = d.model_reference;
  // Deformation.
  if (d.bump_centres.empty()) {
    t->deformation = traj::LocalDeformation<D::kBumps>::evenlySpaced(d.bump_overlap);
  } else {
    count(d.deformation_line, "deformation.centres", d.bump_centres.size(), D::kBumps, "Dims::kBumps, H");
    count(d.deformation_line, "deformation.widths", d.bump_widths.size(), D::kBumps, "Dims::kBumps, H");
    traj::BumpArray<D::kBumps> centres{}, widths{};
    for (int h = 0; h < D::kBumps; ++h) {
      centres[static_cast<std::size_t>(h)] = d.bump_centres[static_cast<std::size_t>(h)];
      widths[static_cast<std::size_t>(h)] = d.bump_widths[static_cast<std::size_t>(h)];
    }
    if (t->deformation.configure(centres, widths) != traj::DeformationStatus::kOk) {
      throw ConfigError(d.file, d.deformation_line, "deformation: widths must be > 0 and centres finite");
    }
  }
  // Manifold: the tool DOF count is checked by toTaskManifold.
  TaskManifold<D::kToolDofs> tm = toTaskManifold<D::kToolDofs>(d.manifold);
  t->manifold = tm.manifold;
  t->object_pose = tm.object_pose;
  checkGoalReach(t->chain, t->manifold, t->object_pose, d.file, d.manifold.object_line);
  // Hulls.
  atMost(d.tool_hull_line, "hulls.tool spheres", d.tool_hull.size(), D::kToolHullSpheres, "Dims::kToolHullSpheres");
  atMost(d.traj_hull_line, "hulls.trajectory spheres", d.traj_hull.size(), D::kTrajHullSpheres,
         "Dims::kTrajHullSpheres");
  c.tool_hull.count = static_cast<int>(d.tool_hull.size());
  for (std::size_t i = 0; i < d.tool_hull.size(); ++i) c.tool_hull.spheres[i] = {d.tool_hull[i].centre, d.tool_hull[i].radius};
  c.traj_hull.count = static_cast<int>(d.traj_hull.size());
  for (std::size_t i = 0; i < d.traj_hull.size(); ++i) c.traj_hull.spheres[i] = {d.traj_hull[i].centre, d.traj_hull[i].radius};
  toLinkHull<D>(d, t->chain, c);
  if (d.instances.empty()) {
    for (int h = 0; h < D::kBumps; ++h) {
      c.instance_s[static_cast<std::size_t>(h)] = t->deformation.centres()[static_cast<std::size_t>(h)];
    }
  } else {
    count(d.instances_line, "hulls.instances", d.instances.size(), D::kBumps, "Dims::kBumps, H");
    for (int h = 0; h < D::kBumps; ++h) c.instance_s[static_cast<std::size_t>(h)] = d.instances[static_cast<std::size_t>(h)];
  }
  // Skin.
  atMost(d.skin_line, "skin cells", d.skin.size(), D::kSkinCells, "Dims::kSkinCells");
  c.skin_count = static_cast<int>(d.skin.size());
  for (std::size_t i = 0; i < d.skin.size(); ++i) {
    const SkinCellDescription& s = d.skin[i];
    const int link = findLink(t->chain, s.link);
    if (link < 0) {
      throw ConfigError(d.file, s.line, "skin cell on link '" + s.link + "', which is not between " + d.base_link +
                                            " and " + d.tip_link + " in " + d.urdf);
    }
    const LinkDescription& ld = t->chain.description.links[static_cast<std::size_t>(link)];
    c.skin[i].body = ld.body;
    c.skin[i].offset = ld.offset * s.offset;
    c.skin[i].influence = s.influence;
    c.skin[i].stop_distance = s.stop_distance;
  }
  // Scalars.
  c.gains = d.gains;
  c.profile = d.profile;
  c.dt = d.dt;
  c.d_th = d.d_th;
  c.influence = d.influence;
  c.goal_position_tol = d.goal_position_tol;
  c.goal_orientation_tol = d.goal_orientation_tol;
  c.stall_timeout = d.stall_timeout;
  return t;
}

/// loadTaskDescription() then toTask<D>().
template <class D>
[[nodiscard]] std::unique_ptr<Task<D>> loadTask(const std::string& path) {
  return toTask<D>(loadTaskDescription(path));
}

}  // namespace ramo::config
