#pragma once
/// SimPlant: the drive side of every bus of a bus.yaml as SimulatedCia402Drives on
/// in-process VirtualMedia, for host-sim and the firmware tests. firmwareBuses() are the
/// transports to give the Application; afterCycle() lets the drives react to what the
/// application sent (RPDO1 + SYNC) and answer (TPDO1, heartbeats, SDO answers) for the
/// next cycle. Construction allocates; afterCycle() does not.

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "ramo/config/bus_loader.hpp"
#include "ramo/firmware/application.hpp"
#include "ramo/hal/sim_drive.hpp"
#include "ramo/hal/virtual_bus.hpp"

namespace ramo::firmware {

/// Plant parameters beyond the bus file.
struct SimPlantOptions {
  double drive_lag_s = 0.0;  ///< first-order following lag time constant of every drive, s (0: none)
};

class SimPlant final : public CycleHook {
 public:
  /// `initial_rad`: power-on joint positions by URDF joint name (missing: 0).
  SimPlant(const config::BusConfig& bus, const std::map<std::string, double>& initial_rad, hal::VirtualFaults faults = {},
           const SimPlantOptions& options = {});

  /// The application's side of each bus, in bus.yaml order.
  [[nodiscard]] std::vector<hal::CanBus*> firmwareBuses();
  void afterCycle(std::uint64_t cycle) override;

  /// The simulated drive of a joint (fault injection), and its position in rad.
  [[nodiscard]] hal::SimulatedCia402Drive& drive(const std::string& joint);
  [[nodiscard]] double positionRad(const std::string& joint) const;
  /// The application's node of bus `i` (forceState(kBusOff) for bus-off tests).
  [[nodiscard]] hal::VirtualBus& firmwareBus(std::size_t i) { return *buses_[i].firmware; }
  /// Injects a drive fault: EMCY `code` and Fault state.
  void injectFault(const std::string& joint, std::uint16_t code);
  /// Index of the bus with this interface name in bus.yaml order, or -1.
  [[nodiscard]] int busIndex(const std::string& interface) const;
  /// Sends a frame from the plant's node of bus `i` (sensors, e.g. skin frames). No allocation.
  void sendFromPlant(std::size_t i, const hal::CanFrame& f) { static_cast<void>(buses_[i].plant->send(f)); }
  /// Changes the fault injection of bus `i`'s medium (drop rate etc.; reseeded from faults.seed).
  void setBusFaults(std::size_t i, const hal::VirtualFaults& faults) { buses_[i].medium->setFaults(faults); }
  /// Number of buses.
  [[nodiscard]] std::size_t busCount() const { return buses_.size(); }

 private:
  struct Sim {
    std::string joint;
    std::size_t bus = 0;
    hal::JointScale scale;
    std::unique_ptr<hal::SimulatedCia402Drive> drive;
  };
  struct Bus {
    std::unique_ptr<hal::VirtualMedium> medium;
    hal::VirtualBus* firmware = nullptr;
    hal::VirtualBus* plant = nullptr;
  };
  std::vector<Bus> buses_;
  std::vector<std::string> interfaces_;
  std::vector<Sim> sims_;
  bool powered_ = false;
  [[nodiscard]] const Sim& find(const std::string& joint) const;
};

}  // namespace ramo::firmware
