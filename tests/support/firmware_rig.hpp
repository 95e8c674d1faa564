#pragma once
/// Test rig for the firmware application: suction_sphere.yaml + ur10e_3bus.yaml, the
/// application on a SimulatedClock against SimPlant (simulated CiA 402 drives on
/// VirtualBuses), the arm powered on at a configuration that puts the cup above the
/// learned path's mean start, pointing down (damped-least-squares IK below).

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <string>

#include "source_path.hpp"
#include "ramo/config/bus_loader.hpp"
#include "ramo/config/task_loader.hpp"
#include "ramo/firmware/application.hpp"
#include "ramo/plant/sim_plant.hpp"
#include "ramo/hal/recording_bus.hpp"

namespace ramo::test {

inline std::string firmwareSource(const std::string& rel) { return sourcePath(rel); }

/// Damped least squares on the tool pose (position and orientation): q with
/// tool(q) = (p, R) from `seed`. Start-up code.
template <int NJ>
Eigen::Matrix<double, NJ, 1> solveToolIk(const Chain<NJ>& chain, const Vec3& p, const Mat3& R, Eigen::Matrix<double, NJ, 1> q) {
  ChainData<NJ> data;
  typename Chain<NJ>::Jacobian J;
  for (int it = 0; it < 200; ++it) {
    forwardKinematics(chain, data, q);
    Eigen::Matrix<double, 6, 1> e;
    e.template head<3>() = p - data.tool.p;
    e.template tail<3>() = so3::log(R * data.tool.R.transpose());
    if (e.norm() < 1e-10) break;
    toolJacobian(data, chain, J);
    const double lambda2 = 1e-4;
    const Eigen::Matrix<double, 6, 6> A = J * J.transpose() + lambda2 * Eigen::Matrix<double, 6, 6>::Identity();
    q += J.transpose() * A.ldlt().solve(e);
  }
  return q;
}

struct FirmwareRig {
  using App = firmware::Application<SuctionDims>;
  using VecJ = App::VecJ;

  using EditTask = std::function<void(config::Task<SuctionDims>&)>;

  /// `record`: log every bus (both directions, " T"/" R" suffixes) into this writer.
  /// `edit`: changes the loaded task before the application is built (e.g. a task the
  /// loader would refuse).
  explicit FirmwareRig(firmware::FirmwareOptions options = {}, hal::CandumpWriter* record = nullptr,
                       const EditTask& edit = {}) {
    auto task = config::loadTask<SuctionDims>(firmwareSource("config/tasks/suction_sphere.yaml"));
    if (edit) edit(*task);
    bus = config::loadAndCheckBusConfig(firmwareSource("config/buses/ur10e_3bus.yaml"));
    VecJ seed;
    seed << 0.3, -1.9, 1.9, -1.571, -1.571, 0.0;
    q0 = solveToolIk<6>(task->chain, Vec3(0.21, -0.21, 0.56), so3::rpy(M_PI, 0.0, 0.0), seed);
    std::map<std::string, double> initial;
    for (std::size_t j = 0; j < task->chain.description.joints.size(); ++j) {
      initial[task->chain.description.joints[j].name] = q0[static_cast<Eigen::Index>(j)];
      names.push_back(task->chain.description.joints[j].name);
    }
    object = task->object_pose;
    plant = std::make_unique<firmware::SimPlant>(bus, initial);
    std::vector<hal::CanBus*> buses = plant->firmwareBuses();
    if (record != nullptr) {
      for (hal::CanBus*& b : buses) {
        hal::RecordingOptions ro;
        ro.direction_suffix = true;
        recorders.push_back(std::make_unique<hal::RecordingBus>(*b, *record, ro));
        b = recorders.back().get();
      }
    }
    app = std::make_unique<App>(std::move(task), bus, buses, options);
    app->perception().publishObject(object, 0);
  }

  /// One executor cycle + plant step; checks every commanded step against the limits.
  void step() {
    app->runCycle(*run_clock, plant.get());
    const VecJ& t = app->targets();
    if (app->commanding()) {
      if (have_prev) {
        const VecJ v = (t - prev_target) / app->period();
        const VecJ a = (v - prev_v) / app->period();
        for (int j = 0; j < 6; ++j) {
          worst_v_ratio = std::max(worst_v_ratio, std::abs(v[j]) / app->velocityLimit()[j]);
          if (have_prev_v) worst_a_ratio = std::max(worst_a_ratio, std::abs(a[j]) / app->accelerationLimit()[j]);
        }
        prev_v = v;
        have_prev_v = true;
      }
      const config::Task<SuctionDims>& task = app->task();
      for (int j = 0; j < 6; ++j) {
        worst_limit_excess = std::max({worst_limit_excess, t[j] - task.chain.upper[j], task.chain.lower[j] - t[j]});
      }
      prev_target = t;
      have_prev = true;
      // The drives follow the RPDO targets exactly (SimulatedCia402Drive, no lag): the
      // position on the bus is the target quantised to counts.
    } else {
      have_prev = have_prev_v = false;
    }
  }
  /// Steps until `pred` or `max` cycles; returns the cycles stepped.
  template <class Pred>
  int stepUntil(Pred pred, int max) {
    for (int k = 0; k < max; ++k) {
      if (pred()) return k;
      step();
    }
    return max;
  }
  int stepUntilState(firmware::SupervisorState s, int max) {
    return stepUntil([&] { return app->state() == s; }, max);
  }
  /// Publishes the object pose stamped now (live perception).
  void publishObject() { app->perception().publishObject(object, clock.nowNs()); }
  /// One camera frame now: the object pose and a point cloud that sees nothing near the
  /// arm (the rig's scene has no obstacle); live perception needs both fresh.
  void publishPerception() {
    publishObject();
    static_cast<void>(app->perception().publishCloud(nullptr, 0, clock.nowNs()));
  }
  /// Live perception every cycle: on to Approach (at most 3000 cycles), then `more` cycles.
  void stepLiveIntoApproach(int more) {
    for (int k = 0; k < 3000 && app->state() != firmware::SupervisorState::kApproach; ++k) {
      publishPerception();
      step();
    }
    for (int k = 0; k < more && app->state() == firmware::SupervisorState::kApproach; ++k) {
      publishPerception();
      step();
    }
  }

  config::BusConfig bus;
  std::unique_ptr<firmware::SimPlant> plant;
  std::vector<std::unique_ptr<hal::RecordingBus>> recorders;
  std::unique_ptr<App> app;
  firmware::SimulatedClock clock;
  firmware::Clock* run_clock = &clock;  ///< the executor's clock in step() (a test may swap it)
  VecJ q0 = VecJ::Zero();
  Pose object;
  std::vector<std::string> names;
  VecJ prev_target = VecJ::Zero(), prev_v = VecJ::Zero();
  bool have_prev = false, have_prev_v = false;
  double worst_v_ratio = 0.0, worst_a_ratio = 0.0;  ///< max |step| / limit over the run
  /// Largest distance of a position target beyond its joint's URDF limit, rad (-inf: none yet).
  double worst_limit_excess = -std::numeric_limits<double>::infinity();
};

}  // namespace ramo::test
