#pragma once
/// Generates tests/data/enable_sequence.log: the shipped bus configuration started from
/// power-on to Operation enabled on every joint (VirtualBus + SimulatedCia402Drive, one
/// DriveRig per joint bus), 25 held cycles (one 20 ms heartbeat in operational), and the skin bus's cells, all recorded by
/// RecordingBus into one chronological candump -l log. Deterministic.

#include <string>
#include <vector>

#include "hal_rig.hpp"
#include "ramo/config/bus_loader.hpp"
#include "ramo/hal/skin.hpp"

namespace ramo::test {

/// Initial joint angle of the j-th drive in the log, rad.
inline double enableLogInitialRad(std::size_t j) { return 0.1 * static_cast<double>(j + 1) * (j % 2 == 0 ? 1.0 : -1.0); }

inline std::string generateEnableSequenceLog(const config::BusConfig& cfg, int hold_cycles = 25) {
  hal::CandumpWriter writer(static_cast<std::FILE*>(nullptr), 8u << 20, false);
  std::vector<std::unique_ptr<DriveRig>> rigs;
  std::size_t joint = 0;
  const config::BusEntry* skin_bus = nullptr;
  for (const config::BusEntry& b : cfg.buses) {
    if (b.skin && b.drives.empty()) skin_bus = &b;
    if (b.drives.empty()) continue;
    std::vector<hal::DriveConfig> drives;
    std::vector<double> initial;
    for (const config::DriveEntry& d : b.drives) {
      drives.push_back(d.drive);
      initial.push_back(enableLogInitialRad(joint++));
    }
    rigs.push_back(std::make_unique<DriveRig>(drives, initial, hal::VirtualFaults{}, b.interface.c_str()));
    hal::RecordingOptions ro;
    ro.interface = b.interface;
    rigs.back()->record(writer, ro);
  }
  // The skin: a sensor node and the master's recorder on their own medium.
  hal::VirtualMedium skin_medium;
  hal::VirtualBus& skin_master = skin_medium.attach(skin_bus != nullptr ? skin_bus->interface : "skin");
  hal::VirtualBus& skin_sensor = skin_medium.attach("skin-sensor");
  hal::RecordingOptions so;
  so.interface = std::string(skin_master.name());
  hal::RecordingBus skin_rec(skin_master, writer, so);
  hal::SkinEncoder enc;
  const auto period_cycles =
      skin_bus != nullptr ? static_cast<int>(skin_bus->skin->sample_period_s / cfg.cycle_period_s + 0.5) : 0;

  for (auto& r : rigs) r->startAndEnable();
  int held = -1;
  for (int k = 0; k < 2000 && held < hold_cycles; ++k) {
    for (auto& r : rigs) r->step();
    if (skin_bus != nullptr) {
      skin_rec.advanceTo(static_cast<std::int64_t>(k) * static_cast<std::int64_t>(cfg.cycle_period_s * 1e6));
      hal::CanFrame f;
      while (skin_rec.receive(f) == hal::ReceiveResult::kOk) {
      }
      if (k % period_cycles == 0) {
        for (int c = 0; c < skin_bus->skin->skin.cells; ++c) {
          const auto id = static_cast<std::uint8_t>(skin_bus->skin->skin.first_cell_id + c);
          const auto mm = static_cast<std::uint16_t>(c == 3 ? 10 : 300 + 10 * c - k);  // cell 4: too close
          static_cast<void>(skin_sensor.send(enc.encode(id, mm)));
        }
      }
    }
    bool all = true;
    for (auto& r : rigs) all = all && r->master().allOperational();
    if (all) ++held;
  }
  return std::string(writer.text());
}

}  // namespace ramo::test
