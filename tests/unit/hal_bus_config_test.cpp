// bus.yaml loader: the shipped configuration, its loads, joint names vs the URDF, errors
// with file:line, and the start-up refusal of an overloaded bus.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <unistd.h>

#include "ramo/config/bus_loader.hpp"
#include "ramo/config/urdf_loader.hpp"
#include "../support/robots.hpp"

namespace ramo::config {
namespace {

const std::string kShipped = test::sourcePath("config/buses/ur10e_3bus.yaml");

std::string writeTemp(const std::string& text) {
  static int n = 0;
  const std::string path = "/tmp/ramo_bus_" + std::to_string(::getpid()) + "_" + std::to_string(n++) + ".yaml";
  std::ofstream(path) << text;
  return path;
}

const char* kBase = R"(cycle_period_ms: 1.0
drive_defaults:
  counts_per_rev: 1048576
buses:
  - name: a
    interface: can0
    bitrate: 1000000
    drives:
      - {joint: j1, node_id: 1}
      - {joint: j2, node_id: 2, direction: -1, offset_rad: 0.25, counts_per_rad: 1000}
)";

TEST(BusConfig, ShippedConfigurationLoadsAndFitsTheLimit) {
  const BusConfig c = loadAndCheckBusConfig(kShipped);
  ASSERT_EQ(c.buses.size(), 4u);
  EXPECT_DOUBLE_EQ(c.cycle_period_s, 1e-3);
  std::size_t drives = 0;
  for (const BusEntry& b : c.buses) drives += b.drives.size();
  EXPECT_EQ(drives, 6u);
  ASSERT_TRUE(c.buses[3].skin.has_value());
  EXPECT_EQ(c.buses[3].skin->skin.cells, 16);
  EXPECT_EQ(c.buses[3].skin->skin.stale_cycles, 15u);
  const DriveEntry* w1 = c.findJoint("wrist_1_joint");
  ASSERT_NE(w1, nullptr);
  EXPECT_EQ(w1->drive.scale.direction, -1);
  EXPECT_NEAR(w1->drive.scale.counts_per_rad, 1048576.0 / (2.0 * 3.14159265358979), 1e-3);
  EXPECT_EQ(w1->drive.heartbeat_producer_ms, 20);
  EXPECT_EQ(w1->drive.heartbeat_timeout_cycles, 50u);
  EXPECT_EQ(c.findJoint("wrist_3_joint")->drive.scale.offset_rad, 0.5);
  const std::vector<BusLoadReport> loads = busLoads(c);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(loads[static_cast<std::size_t>(i)].load, 0.5215, 1e-9) << loads[static_cast<std::size_t>(i)].bus;
  EXPECT_NEAR(loads[3].load, 16 * 115 / 5e-3 / 1e6, 1e-9);  // 36.8 %
  for (const BusLoadReport& l : loads) {
    std::printf("bus %-6s %s worst-case load %5.1f %% (%zu periodic frames)\n", l.bus.c_str(), l.interface.c_str(),
                100 * l.load, l.frames.size());
  }
}

TEST(BusConfig, JointNamesAreThoseOfTheUrdf) {
  const BusConfig c = loadBusConfig(kShipped);
  const std::string urdf = test::sourcePath("config/robots/ur10e.urdf");
  const ChainDescription d = loadUrdfChain(urdf, "base_link", "flange");
  std::vector<std::string> names;
  for (const auto& j : d.joints) names.push_back(j.name);
  ASSERT_EQ(names.size(), 6u);
  EXPECT_NO_THROW(checkJointNames(c, names, urdf));
  names.back() = "wrist_3_joint_renamed";
  EXPECT_THROW(checkJointNames(c, names, urdf), ConfigError);
}

TEST(BusConfig, PandaConfigurationCarriesSevenDrivesOnFourBusesWithinTheLimit) {
  const std::string file = test::sourcePath("config/buses/panda_4bus.yaml");
  const BusConfig c = loadAndCheckBusConfig(file);
  ASSERT_EQ(c.buses.size(), 5u);
  const ChainDescription d =
      loadUrdfChain(test::sourcePath("config/robots/panda.urdf"), "panda_link0", "panda_link8");
  std::vector<std::string> names;
  for (const auto& j : d.joints) names.push_back(j.name);
  ASSERT_EQ(names.size(), 7u);
  EXPECT_NO_THROW(checkJointNames(c, names, file));
  // The figures in the file's comment: 52.15 % on the three two-drive buses, 28.825 % on
  // joint 7's bus, 36.8 % on the skin bus.
  const std::vector<BusLoadReport> loads = busLoads(c);
  ASSERT_EQ(loads.size(), 5u);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(loads[static_cast<std::size_t>(i)].load, 0.5215, 1e-9) << loads[static_cast<std::size_t>(i)].bus;
  EXPECT_NEAR(loads[3].load, 0.28825, 1e-9);
  EXPECT_NEAR(loads[4].load, 0.368, 1e-9);
  ASSERT_TRUE(c.buses[4].skin.has_value());
}

TEST(BusConfig, OverloadedBusIsRefusedWithItsLoad) {
  std::string text = kBase;
  text.replace(text.find("drive_defaults:\n"), 16, "drive_defaults:\n  tpdo_velocity: true\n");
  const std::string path = writeTemp(text);
  const BusConfig c = loadBusConfig(path);  // parses fine
  try {
    checkBusLoads(c);
    FAIL() << "expected the load check to refuse the bus";
  } catch (const ConfigError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("71.2 %"), std::string::npos) << msg;
    EXPECT_NE(msg.find("limit 70.0 %"), std::string::npos) << msg;
    EXPECT_EQ(e.line(), 6) << msg;
  }
  std::string relaxed = text;
  relaxed.replace(relaxed.find("    bitrate: 1000000\n"), 21, "    bitrate: 1000000\n    max_load_percent: 75\n");
  EXPECT_NO_THROW(loadAndCheckBusConfig(writeTemp(relaxed)));
  std::remove(path.c_str());
}

TEST(BusConfig, ErrorsCarryFileAndLine) {
  struct Case {
    std::string from, to;
    int line;
    const char* what;
  };
  const Case cases[] = {
      {"node_id: 2,", "node_id: 1,", 10, "used twice"},
      {"node_id: 2,", "node_id: 200,", 10, "node_id must be in [1, 127]"},
      {"direction: -1", "direction: 0", 10, "direction must be 1 or -1"},
      {"    bitrate: 1000000\n", "    bitrate: 2000000\n", 7, "bitrate"},
      {"    interface: can0\n", "    interfaces: can0\n", 6, "unknown key 'interfaces'"},
      {"cycle_period_ms: 1.0", "cycle_period_ms: fast", 1, "must be a number"},
      {"{joint: j1, node_id: 1}", "{joint: j2, node_id: 3}", 10, "two drives"},
      {"  counts_per_rev: 1048576\n", "  heartbeat_ms: 20\n", 9, "counts_per_rad or counts_per_rev"},
      {"drives:", "drives: [", 9, ""},  // YAML syntax error
  };
  for (const Case& c : cases) {
    std::string text = kBase;
    const std::size_t at = text.find(c.from);
    ASSERT_NE(at, std::string::npos) << c.from;
    text.replace(at, c.from.size(), c.to);
    const std::string path = writeTemp(text);
    try {
      static_cast<void>(loadBusConfig(path));
      ADD_FAILURE() << "no error for " << c.to;
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.file(), path);
      if (c.line > 0 && c.to.find('[') == std::string::npos) {
        EXPECT_EQ(e.line(), c.line) << e.what();
      } else {
        EXPECT_GT(e.line(), 0) << e.what();
      }
      EXPECT_NE(std::string(e.what()).find(c.what), std::string::npos) << e.what();
    }
    std::remove(path.c_str());
  }
  EXPECT_THROW(loadBusConfig("/nonexistent/bus.yaml"), ConfigError);
}

}  // namespace
}  // namespace ramo::config
