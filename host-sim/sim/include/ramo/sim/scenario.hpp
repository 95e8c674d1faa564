#pragma once
/// A host-sim scenario (docs/scenario-format.md): which task and bus files, the initial
/// state, the scene (object, bin walls, clutter), moving obstacles and a human hand on
/// scripted paths, the sensors, faults at given times and the expected outcome.
/// Start-up code: loadScenario() allocates and throws config::ConfigError(file, line, what).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "ramo/config/deployment.hpp"
#include "ramo/config/error.hpp"
#include "ramo/core/so3.hpp"

namespace ramo::sim {

enum class ShapeKind { kSphere, kBox, kCylinder };
[[nodiscard]] const char* toString(ShapeKind k);

/// A solid: sphere size [r], box size [sx, sy, sz] (centred), cylinder [r, length] (axis z, centred).
struct Shape {
  ShapeKind kind = ShapeKind::kSphere;
  Vec3 size = Vec3::Zero();  ///< m; sphere: (r, 0, 0); cylinder: (r, length, 0)
};

/// A named solid at a fixed pose (bin wall, table, clutter).
struct SceneSolid {
  std::string name;
  Shape shape;
  Pose pose;
  bool in_cloud = true;  ///< the point cloud samples its surface
};

/// A time-stamped waypoint; positions between waypoints are linearly interpolated,
/// before the first / after the last the end waypoint holds.
struct Waypoint {
  double t = 0.0;  ///< s
  Vec3 position = Vec3::Zero();
};

/// A solid moving on a scripted path, present during [visible_from, visible_to].
struct MovingSolid {
  std::string name;
  Shape shape;
  Mat3 R = Mat3::Identity();
  std::vector<Waypoint> path;
  double visible_from = -1e300, visible_to = 1e300;  ///< s
  bool in_cloud = true;  ///< seen by the depth camera
  bool on_skin = true;   ///< seen by the skin cells
  /// The hand only (> 0): a person who stops short. The hand never moves nearer than this to
  /// the arm as it is (its link capsules and the tool hull, ground truth): where its path would,
  /// it waits where it is; if the arm comes nearer, that is the arm's doing.
  double keep_off = 0.0;
};

/// A scripted move of the object: from its pose at `t` to `pose` at `t + duration`
/// (position linear, orientation by slerp).
struct ObjectMove {
  double t = 0.0, duration = 0.0;
  Pose pose;
  /// false: `pose` is where the object ends (world). true: a displacement from the pose at
  /// the move's start: position + pose.p, orientation pose.R * R (campaigns draw these).
  bool relative = false;
};

struct CloudSensor {
  double rate_hz = 30.0;
  double points_per_m2 = 4000.0;  ///< surface density of the samples
  double noise_m = 0.001;         ///< sigma of the isotropic Gaussian noise per point
  std::uint64_t seed = 1;
  /// The camera sees the object and the robot's links (capsules beside the URDF, and the
  /// tool hull) as a real one does; the firmware's self-filter removes them (issue 18).
  bool include_object = true;
  bool include_robot = true;
  int max_points = 60000;
  double latency_s = 0.0;         ///< a frame sampled at t is handed over at t + latency
};

struct ObjectSensor {
  double rate_hz = 30.0;
  double position_noise_m = 0.0;     ///< sigma per axis
  double orientation_noise_rad = 0.0;///< sigma of a random rotation vector per axis
  std::uint64_t seed = 2;
};

struct SkinSensor {
  double rate_hz = 100.0;
  double noise_m = 0.0;              ///< sigma of the distance noise
  double field_of_view_rad = 0.35;   ///< half-angle of the cell's cone of sensing
  std::uint64_t seed = 3;
};

enum class FaultKind { kDropFrames, kSilenceHeartbeat, kSilenceDrive, kDriveFault, kBusOff, kCameraStall };
[[nodiscard]] const char* toString(FaultKind k);

struct FaultEvent {
  FaultKind kind = FaultKind::kDriveFault;
  double t = 0.0;          ///< s
  double duration = 0.0;   ///< s, kDropFrames and kCameraStall (0: until the end)
  std::string bus;         ///< interface name of bus.yaml (kDropFrames, kBusOff)
  std::string joint;       ///< URDF joint (drive faults)
  double drop_rate = 1.0;  ///< kDropFrames
  std::uint16_t emcy_code = 0x5530;  ///< kDriveFault
  int line = 0;
};

enum class Outcome { kGoalReached, kSafeStop };
[[nodiscard]] const char* toString(Outcome o);

struct Expected {
  Outcome outcome = Outcome::kGoalReached;
  std::optional<double> min_clearance_m;  ///< ground-truth clearance of tool and trajectory never below
  std::optional<double> min_arm_clearance_m;  ///< the arm's link capsules never below (needs an arm model)
  std::optional<double> max_time_s;       ///< goal reached (or stopped) by this time
  std::vector<std::string> faults;        ///< safe_stop: reasons that must be among the faults (fwFaultText)
  std::string hold_reason;                ///< the supervisor's last hold reason must be this ("": not checked)
};

struct Scenario {
  std::string file, name, description;
  std::string task_file, bus_file, robot_file;  ///< resolved paths (robot: "" = the task's URDF)
  config::Deployment deployment = config::Deployment::kSuction;
  double duration_s = 10.0;
  // initial state: joints, or a tool pose solved by IK from a seed
  std::vector<double> initial_joints;
  std::optional<Vec3> initial_tool_position;
  std::optional<Mat3> initial_tool_orientation;  ///< default: the task's tool.initial_orientation
  std::vector<double> ik_seed;
  int initial_line = 0;
  double drive_lag_s = 0.003;  ///< first-order following lag of the drives (0: none)
  double perception_max_age_s = 0.25;
  double blocked_timeout_s = 0.0;  ///< firmware option: blocked longer than this -> safe stop (0: hold)
  // scene
  std::optional<Pose> object_pose;  ///< default: the task's object pose
  int object_line = 0;              ///< line of `object:` (0: none), for the reach check
  Vec3 object_offset = Vec3::Zero();  ///< added to the object's start position (campaigns), m
  double object_yaw = 0.0;            ///< rotation of the start pose about world z (campaigns), rad
  std::optional<Shape> object_shape;  ///< default: from the task's surface
  std::vector<ObjectMove> object_moves;
  std::vector<SceneSolid> solids;
  std::vector<MovingSolid> obstacles;
  std::optional<MovingSolid> hand;  ///< a sphere (radius) on a path; on_skin, not in the cloud by default
  CloudSensor cloud;
  ObjectSensor object_sensor;
  SkinSensor skin;
  std::vector<FaultEvent> faults;
  Expected expected;
};

/// Reads and validates a scenario file; paths are resolved relative to it.
[[nodiscard]] Scenario loadScenario(const std::string& path);

}  // namespace ramo::sim
