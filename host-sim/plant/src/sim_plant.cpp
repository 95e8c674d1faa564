#include "ramo/plant/sim_plant.hpp"

#include <algorithm>
#include <stdexcept>

namespace ramo::firmware {

SimPlant::SimPlant(const config::BusConfig& bus, const std::map<std::string, double>& initial_rad, hal::VirtualFaults faults,
                   const SimPlantOptions& options) {
  for (std::size_t b = 0; b < bus.buses.size(); ++b) {
    const config::BusEntry& e = bus.buses[b];
    Bus vb;
    vb.medium = std::make_unique<hal::VirtualMedium>(faults);
    vb.firmware = &vb.medium->attach(e.interface);
    vb.plant = &vb.medium->attach(e.interface + "_plant");
    buses_.push_back(std::move(vb));
    interfaces_.push_back(e.interface);
    for (const config::DriveEntry& d : e.drives) {
      hal::SimDriveConfig s;
      s.node_id = d.drive.node_id;
      s.cycle_period_us = d.drive.cycle_period_us;
      const auto it = initial_rad.find(d.joint);
      s.initial_counts = d.drive.scale.toCounts(it == initial_rad.end() ? 0.0 : it->second);
      if (options.drive_lag_s > 0.0) s.lag_fraction = std::min(1.0, bus.cycle_period_s / options.drive_lag_s);
      sims_.push_back({d.joint, b, d.drive.scale, std::make_unique<hal::SimulatedCia402Drive>(s)});
    }
  }
}

std::vector<hal::CanBus*> SimPlant::firmwareBuses() {
  std::vector<hal::CanBus*> out;
  for (Bus& b : buses_) out.push_back(b.firmware);
  return out;
}

const SimPlant::Sim& SimPlant::find(const std::string& joint) const {
  for (const Sim& s : sims_) {
    if (s.joint == joint) return s;
  }
  throw std::invalid_argument("SimPlant: no drive for joint " + joint);
}

int SimPlant::busIndex(const std::string& interface) const {
  for (std::size_t i = 0; i < interfaces_.size(); ++i) {
    if (interfaces_[i] == interface) return static_cast<int>(i);
  }
  return -1;
}

hal::SimulatedCia402Drive& SimPlant::drive(const std::string& joint) { return *find(joint).drive; }

double SimPlant::positionRad(const std::string& joint) const {
  const Sim& s = find(joint);
  return s.scale.toRad(s.drive->positionCounts());
}

void SimPlant::injectFault(const std::string& joint, std::uint16_t code) {
  const Sim& s = find(joint);
  hal::TxBatch tx;
  s.drive->injectFault(code, tx);
  for (const hal::CanFrame& f : tx) static_cast<void>(buses_[s.bus].plant->send(f));
}

void SimPlant::afterCycle(std::uint64_t cycle) {
  static_cast<void>(cycle);
  for (std::size_t b = 0; b < buses_.size(); ++b) {
    Bus& vb = buses_[b];
    hal::TxBatch answers;
    if (!powered_) {
      for (Sim& s : sims_) {
        if (s.bus == b) s.drive->powerOn(answers);
      }
    }
    vb.medium->tick();
    hal::CanFrame f;
    while (vb.plant->receive(f) == hal::ReceiveResult::kOk) {
      for (Sim& s : sims_) {
        if (s.bus == b) s.drive->onFrame(f, answers);
      }
      if (answers.size > hal::TxBatch::kCapacity / 2) {
        for (const hal::CanFrame& a : answers) static_cast<void>(vb.plant->send(a));
        answers.clear();
      }
    }
    for (Sim& s : sims_) {
      if (s.bus == b) s.drive->tick(answers);
    }
    for (const hal::CanFrame& a : answers) static_cast<void>(vb.plant->send(a));
  }
  powered_ = true;
}

}  // namespace ramo::firmware
