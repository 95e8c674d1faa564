#include "ramo/sim/simulator.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <future>
#include <limits>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <random>
#include <thread>
#include <ctime>

#include "ramo/config/bus_loader.hpp"
#include "ramo/config/deployment.hpp"
#include "ramo/config/task_loader.hpp"
#include "ramo/firmware/application.hpp"
#include "ramo/plant/session_replay.hpp"
#include "ramo/plant/sim_plant.hpp"
#include "ramo/firmware/supervisor.hpp"
#include "ramo/hal/recording_bus.hpp"
#include "ramo/hal/skin.hpp"
#include "ramo/sim/arm_model.hpp"
#include "ramo/sim/scene.hpp"
#include "csv_writer.hpp"
#include "run_outcome.hpp"
#include "sim_world.hpp"

namespace ramo::sim {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double cpuSeconds(clockid_t id) {
  timespec ts{};
  clock_gettime(id, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

/// Damped least squares on the tool pose from `q` (start-up). Returns the residual norm.
template <int NJ>
double solveToolIk(const Chain<NJ>& chain, const Vec3& p, const Mat3& R, Eigen::Matrix<double, NJ, 1>& q) {
  ChainData<NJ> data;
  typename Chain<NJ>::Jacobian J;
  double err = kInf;
  for (int it = 0; it < 500; ++it) {
    forwardKinematics(chain, data, q);
    Eigen::Matrix<double, 6, 1> e;
    e.template head<3>() = p - data.tool.p;
    e.template tail<3>() = so3::log(R * data.tool.R.transpose());
    err = e.norm();
    if (err < 1e-10) break;
    toolJacobian(data, chain, J);
    const Eigen::Matrix<double, 6, 6> A = J * J.transpose() + 1e-4 * Eigen::Matrix<double, 6, 6>::Identity();
    q += J.transpose() * A.ldlt().solve(e);
  }
  return err;
}

template <class D>
void runDeployment(const Scenario& sc, const SimOptions& opt, SimResult& res) {
  using App = firmware::Application<D>;
  using VecJ = typename App::VecJ;
  constexpr int kJ = D::kJoints;
  constexpr int kM = D::kLatent;
  constexpr int kH = D::kBumps;
  constexpr int kT = D::kToolDofs;
  using Ctl = Controller<D>;

  // ---- start-up: files, names, initial state -------------------------------------------
  std::unique_ptr<config::Task<D>> task = config::loadTask<D>(sc.task_file);
  if (!sc.robot_file.empty() && std::filesystem::weakly_canonical(sc.robot_file) !=
                                    std::filesystem::weakly_canonical(task->description.urdf)) {
    throw config::ConfigError(sc.file, 0, "robot '" + sc.robot_file + "' is not the URDF of the task (" +
                                              task->description.urdf + ")");
  }
  const config::BusConfig bus = config::loadAndCheckBusConfig(sc.bus_file);
  const Chain<kJ> chain = task->chain;
  // Ground truth over the whole arm: the link capsules beside the URDF (none: the tool only).
  const std::string task_urdf = task->description.urdf;
  const ArmModel arm = loadArmModel(task_urdf, chain.description);
  std::vector<std::string> names;
  for (const JointDescription& j : chain.description.joints) names.push_back(j.name);
  for (const FaultEvent& f : sc.faults) {
    if (!f.joint.empty() && bus.findJoint(f.joint) == nullptr) {
      throw config::ConfigError(sc.file, f.line, "fault: joint '" + f.joint + "' has no drive in " + bus.file);
    }
    if (!f.bus.empty() && bus.findInterface(f.bus) == nullptr) {
      throw config::ConfigError(sc.file, f.line, "fault: no bus with interface '" + f.bus + "' in " + bus.file);
    }
  }
  VecJ q0 = VecJ::Zero();
  if (!sc.initial_joints.empty()) {
    if (static_cast<int>(sc.initial_joints.size()) != kJ) {
      throw config::ConfigError(sc.file, sc.initial_line, "initial.joints: " + std::to_string(sc.initial_joints.size()) +
                                                              " values, the chain has " + std::to_string(kJ) + " joints");
    }
    for (int j = 0; j < kJ; ++j) q0[j] = sc.initial_joints[static_cast<std::size_t>(j)];
  } else {
    VecJ seed;
    if (sc.ik_seed.empty()) {
      seed.setZero();
      if (kJ == 6) seed << 0.3, -1.9, 1.9, -1.571, -1.571, 0.0;
    } else {
      if (static_cast<int>(sc.ik_seed.size()) != kJ) {
        throw config::ConfigError(sc.file, sc.initial_line, "initial.seed: " + std::to_string(sc.ik_seed.size()) +
                                                                " values, the chain has " + std::to_string(kJ) + " joints");
      }
      for (int j = 0; j < kJ; ++j) seed[j] = sc.ik_seed[static_cast<std::size_t>(j)];
    }
    const Mat3 R0 = sc.initial_tool_orientation ? *sc.initial_tool_orientation : task->description.manifold.initial_tool_orientation;
    q0 = seed;
    if (solveToolIk<kJ>(chain, *sc.initial_tool_position, R0, q0) > 1e-6) {
      throw config::ConfigError(sc.file, sc.initial_line, "initial.tool_position: no joint solution found from the seed");
    }
  }
  for (int j = 0; j < kJ; ++j) {
    if (q0[j] < chain.lower[j] || q0[j] > chain.upper[j]) {
      throw config::ConfigError(sc.file, sc.initial_line, "initial: joint " + names[static_cast<std::size_t>(j)] +
                                                              " outside its URDF limits");
    }
  }
  // Object: pose and solid.
  Pose object0 = sc.object_pose ? *sc.object_pose : task->object_pose;
  object0.p += sc.object_offset;
  object0.R = so3::exp(Vec3(0.0, 0.0, sc.object_yaw)) * object0.R;
  Shape object_shape;
  Pose object_local;
  if (sc.object_shape) {
    object_shape = *sc.object_shape;
  } else if (const auto* sph = task->manifold.surface.template get<manifold::Sphere>()) {
    object_shape = {ShapeKind::kSphere, Vec3(sph->radius, 0, 0)};
  } else if (const auto* cyl = task->manifold.surface.template get<manifold::CylinderSide>()) {
    object_shape = {ShapeKind::kCylinder, Vec3(cyl->radius, cyl->height, 0)};
    object_local.p = Vec3(0, 0, cyl->height / 2);  // the object frame is at the base of the side
  } else {
    throw config::ConfigError(sc.file, 0, "object.shape: the task's surface has no default solid; give object.shape");
  }
  // Every pose the object takes (start, after each move) keeps the goal manifold within reach.
  config::checkGoalReach(chain, task->manifold, object0, sc.file, sc.object_line);
  for (const ObjectMove& m : sc.object_moves) {
    config::checkGoalReach(chain, task->manifold, objectPoseAt(object0, sc.object_moves, m.t + m.duration), sc.file,
                           sc.object_line);
  }
  const World world(sc, object0, object_shape, object_local);

  // Skin: the task's cells on the skin bus.
  int skin_bus = -1;
  for (std::size_t b = 0; b < bus.buses.size(); ++b) {
    if (bus.buses[b].skin && skin_bus < 0) skin_bus = static_cast<int>(b);
  }
  const typename Ctl::Config cfg = task->config;
  const int skin_cells = cfg.skin_count;

  std::map<std::string, double> initial;
  for (int j = 0; j < kJ; ++j) initial[names[static_cast<std::size_t>(j)]] = q0[j];
  firmware::SimPlantOptions popt;
  popt.drive_lag_s = sc.drive_lag_s;
  firmware::SimPlant plant(bus, initial, {}, popt);

  const bool files = !opt.out_dir.empty();
  if (files) std::filesystem::create_directories(opt.out_dir);
  const std::string dir = files ? opt.out_dir + "/" : std::string();
  std::unique_ptr<hal::CandumpWriter> log;
  std::vector<std::unique_ptr<hal::RecordingBus>> recorders;
  std::vector<hal::CanBus*> buses = plant.firmwareBuses();
  if (files) {
    log = std::make_unique<hal::CandumpWriter>(dir + "bus.log", std::size_t{4} << 20, true);
    if (!log->isOpen()) throw config::ConfigError(dir + "bus.log", 0, "cannot create the file");
    for (hal::CanBus*& b : buses) {
      hal::RecordingOptions ro;
      ro.direction_suffix = true;
      recorders.push_back(std::make_unique<hal::RecordingBus>(*b, *log, ro));
      b = recorders.back().get();
    }
  }
  // Recording (SimOptions::record): the frames the firmware sends, cycle by cycle (the
  // golden command stream), captured outermost, and every perception update.
  std::vector<std::unique_ptr<firmware::CaptureBus>> captures;
  std::vector<firmware::CaptureBus*> capture_ptrs;
  std::vector<std::string> interfaces;
  std::unique_ptr<firmware::PerceptionLogWriter> perception_log;
  firmware::CommandStream commands;
  if (opt.record) {
    if (!files) throw config::ConfigError(sc.file, 0, "recording needs an output directory");
    for (const FaultEvent& f : sc.faults) {
      if (f.kind == FaultKind::kBusOff) {
        throw config::ConfigError(sc.file, f.line, "fault bus_off: injected into the bus state, not as frames on the bus, "
                                                   "so a recording would not replay it; record a scenario without it");
      }
    }
    for (std::size_t b = 0; b < buses.size(); ++b) {
      captures.push_back(std::make_unique<firmware::CaptureBus>(*buses[b]));
      capture_ptrs.push_back(captures.back().get());
      buses[b] = captures.back().get();
      interfaces.push_back(bus.buses[b].interface);
    }
    perception_log = std::make_unique<firmware::PerceptionLogWriter>(dir + "perception.bin.gz");
    commands.reserve(static_cast<std::size_t>(std::llround(sc.duration_s / bus.cycle_period_s)) * 200);
  }
  firmware::FirmwareOptions fo;
  fo.perception_max_age_s = sc.perception_max_age_s;
  fo.blocked_timeout_s = sc.blocked_timeout_s;
  fo.watchdog_s = 0.0;  // simulated clock: no wake-up lateness
  const std::string dof_names_first = task->description.manifold.dof_names.empty() ? "" : task->description.manifold.dof_names[0];
  std::vector<std::string> tool_dof_names;
  for (std::size_t i = 2; i < task->description.manifold.dof_names.size(); ++i) {
    tool_dof_names.push_back(task->description.manifold.dof_names[i]);
  }
  App app(std::move(task), bus, buses, fo);
  Ctl& ctl = app.controller();
  const double dt = app.period();

  // ---- sensors ------------------------------------------------------------------------
  SensorRng cloud_rng(sc.cloud.seed), object_rng(sc.object_sensor.seed), skin_rng(sc.skin.seed);
  const auto gauss = [](SensorRng& r) { return r.gauss(); };
  const auto periodCycles = [dt](double rate) { return std::max<std::int64_t>(1, std::llround(1.0 / (rate * dt))); };
  const std::int64_t cloud_every = periodCycles(sc.cloud.rate_hz);
  const std::int64_t object_every = periodCycles(sc.object_sensor.rate_hz);
  const std::int64_t skin_every = periodCycles(sc.skin.rate_hz);
  const std::int64_t cloud_latency = std::llround(sc.cloud.latency_s / dt);
  // A frame and where its points came from: [0, n_other) the scene, then n_object of the
  // object, then the robot's (ground truth for the self-filter's counts).
  struct CloudFrame {
    std::vector<Vec3> pts;
    std::size_t n_other = 0, n_object = 0;
  };
  CloudFrame cloud, cloud_pending;
  std::vector<Vec3> first_cloud;
  std::int64_t cloud_pending_stamp = 0;  // acquisition time of cloud_pending, ns
  std::int64_t pending_due = -1;
  SceneNow now;
  hal::SkinEncoder skin_encoder;

  // The robot as the camera sees it: the arm's capsules and the tool hull's spheres, at the
  // joint positions of the frame's acquisition (sampled then, on the cycle thread, from a
  // generator of its own so the scene's points do not change with the arm's).
  const bool robot_in_cloud = sc.cloud.include_robot && !arm.file.empty();
  double robot_area = 0.0;
  if (robot_in_cloud) {
    for (const ArmCapsule& c : arm.capsules) robot_area += capsuleArea((c.b - c.a).norm(), c.radius);
    for (int i = 0; i < cfg.tool_hull.count; ++i) {
      robot_area += sampledArea({ShapeKind::kSphere, Vec3(cfg.tool_hull.spheres[static_cast<std::size_t>(i)].radius, 0, 0)});
    }
  }
  SensorRng robot_rng(sc.cloud.seed ^ 0x526F626F74ull);  // "Robot"
  // A hand that keeps off the arm (hand.keep_off, campaigns' vary.reach): placed each cycle
  // by the loop from the arm as it is, so the camera samples it at acquisition, as the robot.
  const bool hand_reacts = sc.hand && sc.hand->keep_off > 0.0;
  bool hand_placed = false;
  Vec3 hand_at = Vec3::Zero();
  ChainData<kJ> robot_kin;
  double cloud_density = sc.cloud.points_per_m2;  // of the last frame sampled (the robot's too)

  // The camera's frames depend only on the scripted scene and the cloud's own generator,
  // so the next frame is sampled ahead on a worker thread (deterministic: one frame at a
  // time, in order); the k-d tree is built when the frame is handed over.
  const auto sampleCloud = [&world, &sc, &cloud_rng, robot_area](double t, CloudFrame& f, double& density) {
    f.pts.clear();
    SceneNow scene_now;
    world.at(t, scene_now);
    std::vector<PlacedSolid> seen;
    for (const PlacedSolid& p : scene_now.solids) {
      if (p.in_cloud) seen.push_back(p);
    }
    const PlacedSolid object = world.objectSolid(t);
    double area = robot_area;
    for (const PlacedSolid& p : seen) area += sampledArea(p.shape);
    if (sc.cloud.include_object) area += sampledArea(object.shape);
    density = sc.cloud.points_per_m2;
    if (area * density > sc.cloud.max_points) density = sc.cloud.max_points / area * 0.98;
    for (std::size_t i = 0; i < seen.size(); ++i) {
      std::vector<const PlacedSolid*> others;  // what hides a part of seen[i]'s surface by touching it
      for (std::size_t j = 0; j < seen.size(); ++j) {
        if (j != i) others.push_back(&seen[j]);
      }
      others.push_back(&object);
      sampleSurface(seen[i], density, sc.cloud.noise_m, cloud_rng, f.pts, others);
    }
    f.n_other = f.pts.size();
    if (sc.cloud.include_object) {
      std::vector<const PlacedSolid*> others;
      for (const PlacedSolid& p : seen) others.push_back(&p);
      sampleSurface(object, density, sc.cloud.noise_m, cloud_rng, f.pts, others);
    }
    f.n_object = f.pts.size() - f.n_other;
  };
  const auto addRobot = [&](const VecJ& q, CloudFrame& f) {
    if (hand_reacts && hand_placed && sc.hand->in_cloud) {  // the scene's, counted with the rest
      std::vector<Vec3> hp;
      sampleSurface({sc.hand->shape, Pose{Mat3::Identity(), hand_at}}, cloud_density, sc.cloud.noise_m, robot_rng, hp);
      f.pts.insert(f.pts.begin() + static_cast<std::ptrdiff_t>(f.n_other), hp.begin(), hp.end());
      f.n_other += hp.size();
    }
    if (robot_in_cloud) {
      forwardKinematics(chain, robot_kin, q);
      for (const ArmCapsule& c : arm.capsules) {
        const Pose& body = robot_kin.body[static_cast<std::size_t>(c.body)];
        sampleCapsule(body * c.a, body * c.b, c.radius, cloud_density, sc.cloud.noise_m, robot_rng, f.pts);
      }
      for (int i = 0; i < cfg.tool_hull.count; ++i) {
        const auto& sp = cfg.tool_hull.spheres[static_cast<std::size_t>(i)];
        const PlacedSolid ball{{ShapeKind::kSphere, Vec3(sp.radius, 0, 0)}, Pose(robot_kin.tool.R, robot_kin.tool * sp.centre)};
        sampleSurface(ball, cloud_density, sc.cloud.noise_m, robot_rng, f.pts);
      }
    }
    const std::size_t max_points = static_cast<std::size_t>(sc.cloud.max_points);
    if (f.pts.size() > max_points) {
      f.pts.resize(max_points);
      f.n_other = std::min(f.n_other, max_points);
      f.n_object = std::min(f.n_object, max_points - f.n_other);
    }
    // float32 coordinates, as the perception feed (UDP) and the session recording carry them.
    firmware::roundToFloat(f.pts.data(), f.pts.size());
  };
  // After each hand-over: the filter's labels against where the points came from.
  // True when the frame went through the filter (or there is none): what the controller saw.
  const auto countFiltered = [&](const CloudFrame& f, collision::CloudBuildStatus st, SimResult::SelfFilterTruth& tr,
                                 std::uint64_t& before_joints) {
    const auto* filter = app.selfFilter();
    if (filter == nullptr) return true;
    tr.active = true;
    if (st == collision::CloudBuildStatus::kDropped) {
      ++tr.frames_dropped;
      return false;
    }
    const std::uint64_t bj = filter->stats().before_joints.load();
    if (bj != before_joints) {
      before_joints = bj;
      ++tr.frames_unfiltered;
      return false;
    }
    const auto& labels = filter->lastLabels();
    if (labels.size() != f.pts.size()) return false;
    ++tr.frames;
    for (std::size_t i = 0; i < labels.size(); ++i) {
      const bool removed = labels[i] != firmware::PointLabel::kKept;
      if (i < f.n_other) {
        ++tr.other_points;
        tr.other_removed += removed ? 1u : 0u;
      } else if (i < f.n_other + f.n_object) {
        ++tr.object_points;
        tr.object_removed += removed ? 1u : 0u;
      } else {
        ++tr.robot_points;
        tr.robot_removed += removed ? 1u : 0u;
      }
    }
    return true;
  };
  SimResult::SelfFilterTruth filter_truth;
  std::uint64_t filter_before_joints = 0;

  // ---- outputs ------------------------------------------------------------------------
  CsvWriter csv(files ? dir + "signals.csv" : std::string());
  if (files && !csv.ok()) throw config::ConfigError(dir + "signals.csv", 0, "cannot create the file");
  if (files) {
    const char* fixed[] = {"t"};
    csv.str(fixed[0]);
    for (int j = 0; j < kJ; ++j) csv.str(("q" + std::to_string(j + 1)).c_str());
    for (int j = 0; j < kJ; ++j) csv.str(("qd" + std::to_string(j + 1)).c_str());
    csv.str("s");
    csv.str("sd");
    for (int i = 0; i < kM; ++i) csv.str(("chi_lm" + std::to_string(i + 1)).c_str());
    for (int i = 0; i < kH; ++i) csv.str(("chi_N" + std::to_string(i + 1)).c_str());
    for (int i = 0; i < kH; ++i) csv.str(("chi_B" + std::to_string(i + 1)).c_str());
    csv.str("u");
    csv.str("v");
    for (int i = 0; i < kT; ++i) csv.str(("chi_tool_" + tool_dof_names[static_cast<std::size_t>(i)]).c_str());
    for (const char* c : {"tool_x", "tool_y", "tool_z", "f_lm_x", "f_lm_y", "f_lm_z", "goal_position_error",
                          "goal_orientation_error", "min_tool_distance", "min_traj_distance", "min_skin_distance",
                          "clearance", "qp_status", "qp_iterations", "state", "tracking_error", "sigma_min",
                          "damping", "obstacle_rate", "stalled", "tracking_rotation", "arm_clearance",
                          "min_link_distance", "min_self_distance"}) {
      csv.str(c);
    }
    csv.endLine();
  }
  // report data
  const std::int64_t frame_every = std::max<std::int64_t>(1, std::llround(1.0 / (30.0 * dt)));
  const std::int64_t max_cycles = std::llround(sc.duration_s / dt);
  const std::int64_t plot_every = std::max<std::int64_t>(1, (max_cycles + 1999) / 2000);
  Json frames = {{"t", Json::array()},         {"links", Json::array()}, {"tool_hull", Json::array()},
                 {"traj_hull", Json::array()}, {"path", Json::array()},  {"obstacles", Json::array()},
                 {"hand", Json::array()},      {"object_pose", Json::array()}, {"state", Json::array()},
                 {"skin_cells", Json::array()}, {"link_hull", Json::array()}};
  Json nominal_path = Json::array();
  Json plots = {{"t", Json::array()},   {"s", Json::array()},    {"sd", Json::array()},
                {"orientation_error", Json::array()}, {"clearance", Json::array()}, {"qp_iterations", Json::array()}};
  std::array<Json, 3> p_tool{Json::array(), Json::array(), Json::array()}, p_flm{Json::array(), Json::array(), Json::array()};
  std::vector<Json> p_lm(kM, Json::array()), p_n(kH, Json::array()), p_b(kH, Json::array());

  // ---- the loop -----------------------------------------------------------------------
  firmware::SimulatedClock clock;
  ChainData<kJ> kin;
  VecJ q_plant = q0;
  for (int j = 0; j < kJ; ++j) q_plant[j] = plant.positionRad(names[static_cast<std::size_t>(j)]);  // quantised to counts
  VecJ q_prev = q_plant;
  double min_clearance = kInf, min_skin_true = kInf, min_skin_ctl = kInf, max_v_ratio = 0.0;
  double min_arm_clearance = kInf;
  const bool judge_arm = !cfg.link_hull.empty() && !arm.file.empty();
  std::string min_arm_link;  // the link of the nearest capsule at min_arm_clearance
  int fallbacks = 0, skin_rows_max = 0, stall_events = 0;
  double max_chi_lm = 0.0;
  bool was_stalled = false;
  std::uint64_t skin_frames = 0, cloud_frames = 0;
  std::int64_t done_at = -1, stop_at = -1;
  std::vector<bool> fault_done(sc.faults.size(), false);
  std::vector<std::int64_t> drop_until(plant.busCount(), -1);
  std::int64_t camera_stalled_until = -1;  // no cloud is delivered before this cycle
  const auto wall0 = std::chrono::steady_clock::now();
  const double cpu0 = cpuSeconds(CLOCK_PROCESS_CPUTIME_ID), main0 = cpuSeconds(CLOCK_THREAD_CPUTIME_ID);
  std::future<std::pair<CloudFrame, double>> next_cloud = std::async(std::launch::deferred, [&sampleCloud] {
    std::pair<CloudFrame, double> f;
    sampleCloud(0.0, f.first, f.second);
    return f;
  });
  bool nominal_captured = false;
  std::int64_t k = 0;
  int last_pct = -1;
  for (; k < max_cycles; ++k) {
    const double t = static_cast<double>(k) * dt;
    const std::int64_t now_ns = clock.nowNs();
    // Faults due now.
    for (std::size_t i = 0; i < sc.faults.size(); ++i) {
      const FaultEvent& f = sc.faults[i];
      if (fault_done[i] || t + 1e-12 < f.t) continue;
      fault_done[i] = true;
      switch (f.kind) {
        case FaultKind::kDropFrames: {
          const auto b = static_cast<std::size_t>(plant.busIndex(f.bus));
          hal::VirtualFaults vf;
          vf.drop_rate = f.drop_rate;
          vf.seed = 1000 + i;
          plant.setBusFaults(b, vf);
          drop_until[b] = f.duration > 0.0 ? k + std::llround(f.duration / dt) : max_cycles + 1;
          break;
        }
        case FaultKind::kSilenceHeartbeat: plant.drive(f.joint).setHeartbeat(false); break;
        case FaultKind::kSilenceDrive: plant.drive(f.joint).setSilent(true); break;
        case FaultKind::kDriveFault: plant.injectFault(f.joint, f.emcy_code); break;
        case FaultKind::kBusOff:
          plant.firmwareBus(static_cast<std::size_t>(plant.busIndex(f.bus))).forceState(hal::BusState::kBusOff);
          break;
        case FaultKind::kCameraStall:
          camera_stalled_until = f.duration > 0.0 ? k + std::llround(f.duration / dt) : max_cycles + 1;
          break;
      }
    }
    for (std::size_t b = 0; b < drop_until.size(); ++b) {
      if (drop_until[b] >= 0 && k >= drop_until[b]) {
        plant.setBusFaults(b, {});
        drop_until[b] = -1;
      }
    }
    // Perception (the producer side, between cycles, stamped on the cycle clock).
    if (k % object_every == 0) {
      Pose p = world.object(t);
      if (sc.object_sensor.position_noise_m > 0.0) {
        const double nx = gauss(object_rng), ny = gauss(object_rng), nz = gauss(object_rng);
        p.p += sc.object_sensor.position_noise_m * Vec3(nx, ny, nz);
      }
      if (sc.object_sensor.orientation_noise_rad > 0.0) {
        const double rx = gauss(object_rng), ry = gauss(object_rng), rz = gauss(object_rng);
        p.R = so3::exp(sc.object_sensor.orientation_noise_rad * Vec3(rx, ry, rz)) * p.R;
      }
      app.perception().publishObject(p, now_ns);
      if (perception_log) perception_log->object(static_cast<std::uint64_t>(k), now_ns, p);
    }
    if (k % cloud_every == 0) {
      std::tie(cloud_pending, cloud_density) = next_cloud.get();
      addRobot(q_plant, cloud_pending);
      cloud_pending_stamp = now_ns;  // the frame was sampled at this cycle's time
      const double t_next = static_cast<double>(k + cloud_every) * dt;
      next_cloud = std::async(std::launch::async, [&sampleCloud, t_next] {
        std::pair<CloudFrame, double> f;
        sampleCloud(t_next, f.first, f.second);
        return f;
      });
      pending_due = k + cloud_latency;
    }
    if (pending_due >= 0 && k >= pending_due && k < camera_stalled_until) pending_due = -1;  // a stalled camera loses it
    if (pending_due >= 0 && k >= pending_due) {
      std::swap(cloud, cloud_pending);
      // Stamped with the acquisition time, not the delivery: the age the firmware checks
      // (perception_max_age) includes the latency.
      const collision::CloudBuildStatus st =
          app.perception().publishCloud(cloud.pts.data(), static_cast<int>(cloud.pts.size()), cloud_pending_stamp);
      const bool filtered = countFiltered(cloud, st, filter_truth, filter_before_joints);
      if (perception_log) {
        static_cast<void>(perception_log->cloud(static_cast<std::uint64_t>(k), cloud_pending_stamp, cloud.pts.data(),
                                                static_cast<int>(cloud.pts.size())));
      }
      pending_due = -1;
      ++cloud_frames;
      // The report shows the first cloud the controller avoided: the self-filter's kept points.
      if (first_cloud.empty() && filtered) {
        const auto* filter = app.selfFilter();
        for (std::size_t i = 0; i < cloud.pts.size(); ++i) {
          if (filter == nullptr || filter->lastLabels()[i] == firmware::PointLabel::kKept) first_cloud.push_back(cloud.pts[i]);
        }
      }
    }

    // One firmware cycle, then the plant (drives) reacts.
    app.runCycle(clock, &plant);
    if (opt.record) {
      commands.addCycle(static_cast<std::uint64_t>(k), firmware::toString(app.state()), firmware::commandHash(app), capture_ptrs,
                        interfaces);
    }

    // The robot as the drives moved it.
    for (int j = 0; j < kJ; ++j) q_plant[j] = plant.positionRad(names[static_cast<std::size_t>(j)]);
    const VecJ qd_plant = (q_plant - q_prev) / dt;
    q_prev = q_plant;
    for (int j = 0; j < kJ; ++j) max_v_ratio = std::max(max_v_ratio, std::abs(qd_plant[j]) / chain.velocity_limit[j]);
    forwardKinematics(chain, kin, q_plant);
    const double t_after = t + dt;
    world.at(t_after, now);
    if (hand_reacts) {
      // The scripted position unless it is nearer than keep_off to the arm as it is now; then
      // the hand waits where it was.
      const MovingSolid& h = *sc.hand;
      if (visibleAt(h, t_after)) {
        const Vec3 want = pathPosition(h.path, t_after);
        double gap = kInf;
        for (const ArmCapsule& cap : arm.capsules) {
          const Pose& body = kin.body[static_cast<std::size_t>(cap.body)];
          gap = std::min(gap, segmentDistance(want, body * cap.a, body * cap.b) - cap.radius);
        }
        for (int i = 0; i < cfg.tool_hull.count; ++i) {
          const auto& sp = cfg.tool_hull.spheres[static_cast<std::size_t>(i)];
          gap = std::min(gap, (want - kin.tool * sp.centre).norm() - sp.radius);
        }
        // Not shown before its path is clear of the arm: nobody puts a hand into a robot.
        if (gap - h.shape.size.x() >= h.keep_off) {
          hand_at = want;
          hand_placed = true;
        }
        if (hand_placed) {
          now.hand = hand_at;
          now.hand_present = true;
          now.solids.push_back({h.shape, Pose{Mat3::Identity(), hand_at}, h.in_cloud, true});
        }
      } else {
        hand_placed = false;
      }
    }
    // Ground-truth clearance of the tool hull against every solid, obstacle and the hand
    // (the object is the goal, not an obstacle); the arm's link capsules apart: measured,
    // judged only by expected.min_arm_clearance (docs/scenario-format.md, "Ground truth").
    double clearance = kInf, arm_clearance = kInf;
    int closest = -1;  // the capsule nearest at arm_clearance
    for (int i = 0; i < cfg.tool_hull.count; ++i) {
      const auto& sp = cfg.tool_hull.spheres[static_cast<std::size_t>(i)];
      const Vec3 c = kin.tool * sp.centre;
      for (const PlacedSolid& so : now.solids) clearance = std::min(clearance, signedDistance(so, c) - sp.radius);
    }
    for (std::size_t i = 0; i < arm.capsules.size(); ++i) {
      const ArmCapsule& cap = arm.capsules[i];
      const Pose& body = kin.body[static_cast<std::size_t>(cap.body)];
      const Vec3 a = body * cap.a, b = body * cap.b;
      for (const PlacedSolid& so : now.solids) {
        const double d = capsuleDistance(so, a, b, cap.radius, arm_clearance);
        if (d < arm_clearance) {
          arm_clearance = d;
          closest = static_cast<int>(i);
        }
      }
    }
    // With a link hull in the task the controller answers for the whole arm, and contact is
    // judged over it: `clearance` is then the nearer of the tool hull and the arm's capsules.
    if (judge_arm) clearance = std::min(clearance, arm_clearance);
    min_clearance = std::min(min_clearance, clearance);
    if (arm_clearance < min_arm_clearance) {
      min_arm_clearance = arm_clearance;
      min_arm_link = arm.capsules[static_cast<std::size_t>(closest)].link;
    }
    // Skin cells: distance along their normal to the hand and the obstacles, sent as skin
    // frames from the plant's node of the skin bus (the firmware decodes them next cycle).
    if (skin_bus >= 0 && skin_cells > 0 && (k + 1) % skin_every == 0) {
      const hal::SkinConfig& skc = bus.buses[static_cast<std::size_t>(skin_bus)].skin->skin;
      for (int c = 0; c < skin_cells; ++c) {
        const SkinCellConfig& cell = cfg.skin[static_cast<std::size_t>(c)];
        const Pose w = kin.body[static_cast<std::size_t>(cell.body)] * cell.offset;
        const Vec3 n = w.R.col(2);
        double d = kInf;
        for (const PlacedSolid& so : now.solids) {
          if (!so.on_skin) continue;
          const double m = cellDistance(so, w.p, n, sc.skin.field_of_view_rad);
          if (m >= 0.0) d = std::min(d, m);
        }
        min_skin_true = std::min(min_skin_true, d);
        if (std::isfinite(d) && sc.skin.noise_m > 0.0) d = std::max(0.0, d + sc.skin.noise_m * gauss(skin_rng));
        std::uint16_t mm = hal::kSkinNoTarget;
        std::uint8_t status = 0;
        if (!std::isfinite(d) || d * 1000.0 > skc.max_mm) {
          status = hal::skin_status::kNoTarget;
        } else if (d * 1000.0 < skc.min_mm) {
          status = hal::skin_status::kSaturated;
          mm = skc.min_mm;
        } else {
          mm = static_cast<std::uint16_t>(std::lround(d * 1000.0));
        }
        const auto id = static_cast<std::uint8_t>(skc.first_cell_id + c);
        plant.sendFromPlant(static_cast<std::size_t>(skin_bus), skin_encoder.encode(id, mm, status));
        ++skin_frames;
      }
    }

    // Signals of this cycle.
    const auto& out = app.controllerOutputs();
    const firmware::SupervisorState st = app.state();
    const bool stepping = st == firmware::SupervisorState::kApproach || st == firmware::SupervisorState::kHold ||
                          (st == firmware::SupervisorState::kDone && done_at == k);
    if (st == firmware::SupervisorState::kApproach || st == firmware::SupervisorState::kHold) {
      if (out.fallback) ++fallbacks;
      if (std::isfinite(out.min_skin_distance)) min_skin_ctl = std::min(min_skin_ctl, out.min_skin_distance);
      skin_rows_max = std::max(skin_rows_max, out.skin_rows);
      max_chi_lm = std::max(max_chi_lm, out.chi.template segment<kM>(Ctl::kIdxLm).cwiseAbs().maxCoeff());
      if (out.stalled && !was_stalled) ++stall_events;
      was_stalled = out.stalled;
    }
    if (k % 10 == 0) {
      res.tool_path_t.push_back(t_after);
      res.tool_path.push_back(kin.tool.p);
      if (opt.record_arm_path) {
        std::vector<std::pair<Vec3, Vec3>> segs;
        for (const ArmCapsule& cap : arm.capsules) {
          const Pose& body = kin.body[static_cast<std::size_t>(cap.body)];
          segs.emplace_back(body * cap.a, body * cap.b);
        }
        res.arm_path.push_back(std::move(segs));
        std::vector<Vec3> tool;
        for (int i = 0; i < cfg.tool_hull.count; ++i) tool.push_back(kin.tool * cfg.tool_hull.spheres[static_cast<std::size_t>(i)].centre);
        res.tool_sphere_path.push_back(std::move(tool));
        if (res.arm_path.size() == 1) {
          res.axis_origin = kin.origin_world[0];
          res.axis_dir = kin.axis_world[0];
        }
      }
    }
    if (st == firmware::SupervisorState::kDone && done_at < 0) done_at = k;
    if ((st == firmware::SupervisorState::kSafeStop || st == firmware::SupervisorState::kQuickStop ||
         st == firmware::SupervisorState::kStopped) &&
        stop_at < 0) {
      stop_at = k;
    }
    const VecJ& qm = app.measuredPositions();
    if (files) {
      csv.num(t);
      for (int j = 0; j < kJ; ++j) csv.num(qm[j]);
      for (int j = 0; j < kJ; ++j) csv.num(qd_plant[j]);
      const auto& chi = out.chi;
      csv.num(chi[Ctl::kIdxS]);
      csv.num(out.chi_dot[Ctl::kIdxS]);
      for (int i = 0; i < kM; ++i) csv.num(chi[Ctl::kIdxLm + i]);
      for (int i = 0; i < kH; ++i) csv.num(chi[Ctl::kIdxN + i]);
      for (int i = 0; i < kH; ++i) csv.num(chi[Ctl::kIdxB + i]);
      for (int i = 0; i < 2 + kT; ++i) csv.num(chi[Ctl::kIdxAm + i]);
      for (int i = 0; i < 3; ++i) csv.num(kin.tool.p[i]);
      for (int i = 0; i < 3; ++i) csv.num(out.f_lm[i]);
      csv.num(out.goal_position_error);
      csv.num(out.goal_orientation_error);
      csv.num(out.min_tool_distance);
      csv.num(out.min_traj_distance);
      csv.num(out.min_skin_distance);
      csv.num(clearance);
      csv.str(qp::toString(out.qp_status));
      csv.integer(out.qp_iterations);
      csv.str(firmware::toString(st));
      csv.num(out.tracking_error);
      csv.num(out.sigma_min);
      csv.num(out.damping);
      csv.num(out.obstacle_rate);
      csv.integer(out.stalled ? 1 : 0);
      csv.num(out.tracking_rotation);
      csv.num(arm_clearance);
      csv.num(out.min_link_distance);
      csv.num(out.min_self_distance);
      csv.endLine();
    }
    // Report data.
    if (ctl.started() && !nominal_captured) {
      for (int i = 0; i <= 30; ++i) {
        Pose f;
        ctl.trajectoryAt(static_cast<double>(i) / 30.0, f);
        nominal_path.push_back(vec3Json(f.p));
      }
      nominal_captured = true;
    }
    if (k % frame_every == 0) {
      frames["t"].push_back(t);
      Json links = Json::array();
      for (std::size_t b = 0; b < kin.body.size(); ++b) links.push_back(vec3Json(kin.body[b].p));
      links.push_back(vec3Json(kin.tip.p));
      links.push_back(vec3Json(kin.tool.p));
      frames["links"].push_back(links);
      Json th = Json::array();
      for (int i = 0; i < cfg.tool_hull.count; ++i) {
        const auto& sp = cfg.tool_hull.spheres[static_cast<std::size_t>(i)];
        const Vec3 c = kin.tool * sp.centre;
        th.push_back(Json::array({c.x(), c.y(), c.z(), sp.radius}));
      }
      frames["tool_hull"].push_back(th);
      // The link hull, the spheres of the link the controller found nearest anything flagged
      // (docs/report-data.md): mm-rounded, 33 spheres at 30 Hz are ~40 % of a B report.
      Json lh = Json::array();
      const auto mm = [](double x) { return std::round(x * 1e4) / 1e4; };
      const int nearest = app.controllerOutputs().closest_link_body;
      for (const collision::LinkSphere& ls : cfg.link_hull) {
        const Vec3 c = kin.body[static_cast<std::size_t>(ls.body)] * ls.centre;
        lh.push_back(Json::array({mm(c.x()), mm(c.y()), mm(c.z()), ls.radius, ls.body == nearest ? 1 : 0}));
      }
      frames["link_hull"].push_back(lh);
      Json trh = Json::array(), path = Json::array();
      if (ctl.started()) {
        for (int h = 0; h < kH; ++h) {
          Pose f;
          ctl.trajectoryAt(cfg.instance_s[static_cast<std::size_t>(h)], f);
          for (int i = 0; i < cfg.traj_hull.count; ++i) {
            const auto& sp = cfg.traj_hull.spheres[static_cast<std::size_t>(i)];
            const Vec3 c = f * sp.centre;
            trh.push_back(Json::array({c.x(), c.y(), c.z(), sp.radius}));
          }
        }
        for (int i = 0; i <= 30; ++i) {
          Pose f;
          ctl.trajectoryAt(static_cast<double>(i) / 30.0, f);
          path.push_back(vec3Json(f.p));
        }
      }
      frames["traj_hull"].push_back(trh);
      frames["path"].push_back(path);
      Json obs = Json::array();
      for (const MovingSolid& m : sc.obstacles) {
        if (visibleAt(m, t_after)) obs.push_back(solidJson(m.shape, Pose{m.R, pathPosition(m.path, t_after)}, m.name));
      }
      frames["obstacles"].push_back(obs);
      frames["hand"].push_back(now.hand_present ? vec3Json(now.hand) : Json(nullptr));
      frames["object_pose"].push_back(poseJson(world.object(t_after)));
      frames["state"].push_back(firmware::toString(st));
      Json cells = Json::array();
      for (int c = 0; c < skin_cells; ++c) {
        const SkinCellConfig& cell = cfg.skin[static_cast<std::size_t>(c)];
        const Pose w = kin.body[static_cast<std::size_t>(cell.body)] * cell.offset;
        cells.push_back(Json::array({w.p.x(), w.p.y(), w.p.z(), w.R(0, 2), w.R(1, 2), w.R(2, 2)}));
      }
      frames["skin_cells"].push_back(cells);
    }
    if (k % plot_every == 0) {
      plots["t"].push_back(t);
      plots["s"].push_back(out.chi[Ctl::kIdxS]);
      plots["sd"].push_back(out.chi_dot[Ctl::kIdxS]);
      for (int i = 0; i < 3; ++i) {
        p_tool[static_cast<std::size_t>(i)].push_back(kin.tool.p[i]);
        p_flm[static_cast<std::size_t>(i)].push_back(stepping || ctl.started() ? Json(out.f_lm[i]) : Json(nullptr));
      }
      plots["orientation_error"].push_back(ctl.started() ? Json(out.goal_orientation_error) : Json(nullptr));
      for (int i = 0; i < kM; ++i) p_lm[static_cast<std::size_t>(i)].push_back(out.chi[Ctl::kIdxLm + i]);
      for (int i = 0; i < kH; ++i) p_n[static_cast<std::size_t>(i)].push_back(out.chi[Ctl::kIdxN + i]);
      for (int i = 0; i < kH; ++i) p_b[static_cast<std::size_t>(i)].push_back(out.chi[Ctl::kIdxB + i]);
      plots["clearance"].push_back(numOrNull(clearance));
      plots["qp_iterations"].push_back(out.qp_iterations);
    }
    // Progress, pacing, end.
    if (opt.progress && k % 200 == 0) {
      const int pct = static_cast<int>(100 * k / max_cycles);
      if (pct != last_pct) {
        last_pct = pct;
        char bar[41];
        for (int i = 0; i < 40; ++i) bar[i] = i < pct * 40 / 100 ? '#' : '.';
        bar[40] = '\0';
        std::fprintf(stderr, "\r%s [%s] %3d%% t %.2f s %-10s", sc.name.c_str(), bar, pct, t, firmware::toString(st));
      }
    }
    if (opt.realtime && k % 10 == 0) {
      std::this_thread::sleep_until(wall0 + std::chrono::nanoseconds(static_cast<std::int64_t>(t * 1e9)));
    }
    if (done_at >= 0 && k - done_at >= std::llround(0.3 / dt)) break;
    if (st == firmware::SupervisorState::kStopped && k - stop_at >= std::llround(0.1 / dt)) break;
  }
  if (next_cloud.valid()) next_cloud.wait();
  if (opt.progress) std::fprintf(stderr, "\r%*s\r", 80, "");
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  res.cpu_time_s = cpuSeconds(CLOCK_PROCESS_CPUTIME_ID) - cpu0;
  res.main_thread_cpu_s = cpuSeconds(CLOCK_THREAD_CPUTIME_ID) - main0;
  if (files) csv.flush();
  if (log && !log->flush()) throw config::ConfigError(dir + "bus.log", 0, "write error");
  if (opt.record) {
    const auto recorded = static_cast<std::uint64_t>(std::min(k + 1, max_cycles));
    perception_log->close();
    if (log->linesDropped() != 0u) throw config::ConfigError(dir + "bus.log", 0, "bus log lines were dropped; the recording is incomplete");
    // The session's bus log holds what entered the cycle: the received lines (" R"). What the
    // firmware sent is the golden stream.
    {
      const std::string all = firmware::readFileMaybeGzip(dir + "bus.log");
      std::string rx;
      rx.reserve(all.size() / 2);
      std::size_t pos = 0;
      while (pos < all.size()) {
        std::size_t e = all.find('\n', pos);
        if (e == std::string::npos) e = all.size();
        const std::string_view line(all.data() + pos, e - pos);
        // The first line stays whatever its direction: it is the replay's time base.
        if (pos == 0 || !(line.size() >= 2 && line.substr(line.size() - 2) == " T")) {
          rx.append(line);
          rx += '\n';
        }
        pos = e + 1;
      }
      firmware::writeGzipFile(dir + "bus.log.gz", rx);
    }
    firmware::writeGzipFile(dir + "golden.txt.gz", commands.text());
    firmware::SessionManifest m;
    m.name = sc.name;
    m.recorded_by = "ramo sim";
    m.task_file = sc.task_file;
    m.bus_file = sc.bus_file;
    firmware::snapshotSessionConfig(opt.out_dir, m);
    m.cycles = recorded;
    m.period_s = dt;
    m.perception_max_age_s = fo.perception_max_age_s;
    m.hold_timeout_s = fo.hold_timeout_s;
    m.watchdog_s = fo.watchdog_s;
    m.blocked_timeout_s = fo.blocked_timeout_s;
    m.golden = "golden.txt.gz";
    firmware::writeSessionManifest(opt.out_dir, m);
  }

  // ---- metrics ------------------------------------------------------------------------
  const auto cycles_run = static_cast<std::uint64_t>(std::min(k + 1, max_cycles));
  res.scenario = sc.name;
  res.out_dir = opt.out_dir;
  res.cycles = cycles_run;
  res.sim_time_s = static_cast<double>(cycles_run) * dt;
  res.wall_time_s = wall;
  res.real_time_factor = wall > 0.0 ? res.sim_time_s / wall : 0.0;
  res.goal_reached = done_at >= 0;
  if (done_at >= 0) res.time_to_goal_s = static_cast<double>(done_at) * dt;
  if (stop_at >= 0) res.time_to_stop_s = static_cast<double>(stop_at) * dt;
  {
    const auto& out = app.controllerOutputs();
    res.final_position_error_m = (kin.tool.p - out.goal.p).norm();
    res.final_orientation_error_rad = so3::log(kin.tool.R * out.goal.R.transpose()).norm();
  }
  res.min_clearance_m = min_clearance;
  res.min_arm_clearance_m = min_arm_clearance;
  res.min_arm_clearance_link = min_arm_link;
  res.arm_modelled = !arm.file.empty();
  res.arm_model = arm.file.empty()
                      ? std::string("none (no ") +
                            std::filesystem::path(task_urdf).replace_extension(".capsules.yaml").filename().string() +
                            " beside the URDF)"
                      : std::to_string(arm.capsules.size()) + " capsules (" +
                            std::filesystem::path(arm.file).filename().string() + ")";
  res.max_joint_velocity_ratio = max_v_ratio;
  res.qp_fallbacks = fallbacks;
  res.max_chi_lm = max_chi_lm;
  res.stall_events = stall_events;
  res.hold_reason = firmware::toString(app.holdReason());
  res.max_step_us = static_cast<double>(app.stats().worst_compute_ns) / 1000.0;
  const std::string fault_text = faultList(app.faults(), res.faults);
  res.final_state = firmware::toString(app.state());
  res.skin_frames_sent = skin_frames;
  res.min_skin_true_m = min_skin_true;
  res.min_skin_controller_m = min_skin_ctl;
  res.skin_rows_max = skin_rows_max;
  res.cloud_frames = cloud_frames;
  res.cloud_points = static_cast<int>(cloud.pts.size());
  res.self_filter = filter_truth;
  if (opt.record_arm_path) {
    for (const ArmCapsule& cap : arm.capsules) {
      res.arm_capsule_link.push_back(cap.link);
      res.arm_capsule_radius.push_back(cap.radius);
    }
    for (int i = 0; i < cfg.tool_hull.count; ++i) res.tool_sphere_radius.push_back(cfg.tool_hull.spheres[static_cast<std::size_t>(i)].radius);
  }
  const Expected& ex = sc.expected;
  checkExpectations(ex, app.state() == firmware::SupervisorState::kStopped && app.faults() != 0u, fault_text, res);
  const Json metrics = metricsJson(res, app.stats().overruns);
  res.metrics_json = metrics.dump(2) + "\n";

  // Report data (docs/report-data.md).
  Json scene = sceneJson(sc, object_shape, object0 * object_local, first_cloud);
  Json mf = Json::array();
  {
    const auto& m = ctl.manifold();
    typename Ctl::ChiAm chi = Ctl::ChiAm::Zero();
    for (int i = 2; i < 2 + kT; ++i) {
      const double lo = m.bounds.lower[i], hi = m.bounds.upper[i];
      chi[i] = m.bounds.has_preferred[static_cast<std::size_t>(i)] ? m.bounds.preferred[i]
                                                                   : (std::isfinite(lo) && std::isfinite(hi) ? 0.5 * (lo + hi) : 0.0);
    }
    manifold::GoalPose<kT> gp;
    const int n = 40;
    for (int a = 0; a < n; ++a) {
      for (int b = 0; b < n; ++b) {
        chi[0] = m.bounds.lower[0] + (m.bounds.upper[0] - m.bounds.lower[0]) * a / (n - 1);
        chi[1] = m.bounds.lower[1] + (m.bounds.upper[1] - m.bounds.lower[1]) * b / (n - 1);
        static_cast<void>(manifold::goalPose(m, object0, chi, gp));
        if (gp.p.allFinite()) mf.push_back(vec3Json(gp.p));
      }
    }
  }
  scene["manifold"] = mf;
  frames["nominal_path"] = nominal_path;
  plots["tool"] = Json::array({p_tool[0], p_tool[1], p_tool[2]});
  plots["f_lm"] = Json::array({p_flm[0], p_flm[1], p_flm[2]});
  plots["chi_lm"] = p_lm;
  plots["chi_N"] = p_n;
  plots["chi_B"] = p_b;
  Json report = {{"version", 1},
                 {"scenario", sc.name},
                 {"description", sc.description},
                 {"expected", expectedJson(ex)},
                 {"metrics", metrics},
                 {"dims", {{"joints", kJ}, {"M", kM}, {"H", kH}, {"tool_dof", tool_dof_names}}},
                 {"scene", scene},
                 {"frames", frames},
                 {"plots", plots}};
  res.report_data_json = report.dump() + "\n";
  static_cast<void>(dof_names_first);
  if (files) writeRunFiles(dir, res);
}

}  // namespace

namespace {
// The run's output set (kOutputFiles and the session files) removed; throws when a file of it
// cannot be removed, since the new run would then mix with it.
void removeOutputs(const std::string& dir) {
  if (dir.empty()) return;
  std::vector<const char*> names(std::begin(kOutputFiles), std::end(kOutputFiles));
  names.insert(names.end(), std::begin(firmware::kSessionFiles), std::end(firmware::kSessionFiles));
  for (const char* name : names) {
    const std::filesystem::path f = std::filesystem::path(dir) / name;
    std::error_code ec;
    std::filesystem::remove(f, ec);
    if (std::filesystem::exists(f, ec)) {
      throw config::ConfigError(f.string(), 0, "cannot remove the previous run's output (the new run would mix with it)");
    }
  }
}
}  // namespace

SimResult runScenario(const Scenario& scenario, const SimOptions& options) {
  SimResult r;
  removeOutputs(options.out_dir);
  try {
    config::withDeployment(scenario.deployment,
                           [&](auto dims) { runDeployment<typename decltype(dims)::type>(scenario, options, r); });
  } catch (...) {
    try {
      removeOutputs(options.out_dir);
    } catch (const config::ConfigError&) {  // the run's own error is the one to report
    }
    throw;
  }
  return r;
}

SimResult runScenarioFile(const std::string& path, const SimOptions& options) { return runScenario(loadScenario(path), options); }

std::string reportDataJson(const SimResult& result) { return result.report_data_json; }

std::string defaultOutDir(const Scenario& scenario) { return "out/" + scenario.name; }

}  // namespace ramo::sim
