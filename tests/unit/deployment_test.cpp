// config::deploymentOf / withDeployment: the one dispatch from a task file to a Controller<D>.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <type_traits>

#include "../support/robots.hpp"
#include "ramo/config/deployment.hpp"
#include "ramo/config/task_loader.hpp"

namespace ramo {
namespace {

template <class D>
struct Seen {
  static constexpr int kToolDofs = D::kToolDofs;
};

TEST(Deployment, ShippedTasksSelectTheirDeployment) {
  const config::TaskDescription suction =
      config::loadTaskDescription(test::sourcePath("config/tasks/suction_sphere.yaml"));
  const config::TaskDescription gripper =
      config::loadTaskDescription(test::sourcePath("config/tasks/gripper_cylinder.yaml"));
  EXPECT_EQ(config::deploymentOf(suction), config::Deployment::kSuction);
  EXPECT_EQ(config::deploymentOf(gripper), config::Deployment::kGripper);
}

/// The Panda task `file` selects `d` where the build compiled it, else is refused at `robot:`.
void expectPandaSelects(const std::string& file, config::Deployment d, bool compiled) {
  const config::TaskDescription panda = config::loadTaskDescription(test::sourcePath(file));
  if (compiled) {
    EXPECT_EQ(config::deploymentOf(panda), d) << file;
    return;
  }
  try {
    (void)config::deploymentOf(panda);
    ADD_FAILURE() << file << ": a 7-joint task selected a deployment this build did not compile";
  } catch (const config::ConfigError& e) {
    EXPECT_EQ(e.line(), panda.robot_line) << e.what();
  }
}

TEST(Deployment, PandaTasksSelectTheSevenJointDeploymentsByTheirJointCount) {
  // The same tool DOF counts as suction_sphere.yaml and gripper_cylinder.yaml: the chain tells.
  expectPandaSelects("config/tasks/suction_panda.yaml", config::Deployment::kSuction7, RAMO_HAS_SUCTION7 == 1);
  expectPandaSelects("config/tasks/gripper_panda.yaml", config::Deployment::kGripper7, RAMO_HAS_GRIPPER7 == 1);
}

TEST(Deployment, JointCountNoDeploymentTakesIsRefusedAtTheRobotLine) {
  try {
    (void)config::deploymentFor(8, 1, "task.yaml", 23, 17);
    FAIL() << "an 8-joint chain selected a deployment";
  } catch (const config::ConfigError& e) {
    EXPECT_EQ(e.file(), "task.yaml");
    EXPECT_EQ(e.line(), 23);
    EXPECT_NE(std::string(e.what()).find("robot: the chain from base to tip has 8 movable joints (with 1 tool DOF); "
                                         "this build's deployments take 6 joints + 1 tool DOF (suction, SuctionDims), "
                                         "6 joints + 3 tool DOF (gripper, GripperDims)"),
              std::string::npos)
        << e.what();
  }
  EXPECT_EQ(config::deploymentFor(6, 3, "task.yaml", 23, 17), config::Deployment::kGripper);
}

TEST(Deployment, VisitorGetsTheDeploymentsDims) {
  const auto dims_of = [](config::Deployment d) {
    return config::withDeployment(d, [](auto dims) {
      using D = typename decltype(dims)::type;
      if constexpr (std::is_same_v<D, SuctionDims>) return std::string("SuctionDims");
      if constexpr (std::is_same_v<D, GripperDims>) return std::string("GripperDims");
      if constexpr (std::is_same_v<D, Suction7Dims>) return std::string("Suction7Dims");
      if constexpr (std::is_same_v<D, Gripper7Dims>) return std::string("Gripper7Dims");
      return std::string("other");
    });
  };
  EXPECT_EQ(dims_of(config::Deployment::kSuction), "SuctionDims");
  EXPECT_EQ(dims_of(config::Deployment::kGripper), "GripperDims");
  for (const config::DeploymentInfo& i : config::kDeployments) {
    EXPECT_EQ(dims_of(i.deployment), i.dims) << i.name;
    EXPECT_EQ(config::withDeployment(i.deployment, [](auto dims) { return Seen<typename decltype(dims)::type>::kToolDofs; }),
              i.tool_dofs)
        << i.name;
  }
}

TEST(Deployment, NamesRoundTrip) {
  for (const config::DeploymentInfo& i : config::kDeployments) {
    EXPECT_EQ(config::deploymentNamed(config::toString(i.deployment)), i.deployment) << i.name;
  }
  EXPECT_EQ(config::deploymentNamed("suction"), config::Deployment::kSuction);
  EXPECT_EQ(config::deploymentNamed("gripper"), config::Deployment::kGripper);
  EXPECT_FALSE(config::deploymentNamed("Suction"));
  EXPECT_FALSE(config::deploymentNamed("vacuum"));
  EXPECT_FALSE(config::deploymentNamed(""));
  std::string names = "suction, gripper";
#if RAMO_HAS_SUCTION7
  EXPECT_EQ(config::deploymentNamed("suction7"), config::Deployment::kSuction7);
  names += ", suction7";
#else
  EXPECT_FALSE(config::deploymentNamed("suction7"));  // not compiled in this build
#endif
#if RAMO_HAS_GRIPPER7
  EXPECT_EQ(config::deploymentNamed("gripper7"), config::Deployment::kGripper7);
  names += ", gripper7";
#else
  EXPECT_FALSE(config::deploymentNamed("gripper7"));
#endif
  EXPECT_EQ(config::deploymentNames(), names);
}

TEST(Deployment, TaskFittingNoDeploymentIsRefusedAtItsToolLine) {
  std::ifstream in(test::sourcePath("config/tasks/suction_sphere.yaml"));
  std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  const std::string from = "dofs: suction";
  ASSERT_NE(text.find(from), std::string::npos);
  text.replace(text.find(from), from.size(), "dofs: [theta_z, phi_z]");
  const std::string bound = "    theta_z: [-pi, pi]";
  ASSERT_NE(text.find(bound), std::string::npos);
  text.insert(text.find(bound), "    phi_z: [0.0, 0.03]\n");  // every tool DOF needs its bounds
  for (const std::string rel : {"robots/", "models/"}) {  // the copy's relative paths, made absolute
    for (std::size_t at = text.find("../" + rel); at != std::string::npos; at = text.find("../" + rel, at)) {
      text.replace(at, 3 + rel.size(), test::sourcePath("config/" + rel));
    }
  }
  const std::string path = test::sourcePath("build/test-tasks/deployment_two_dofs.yaml");
  std::filesystem::create_directories(std::filesystem::path(path).parent_path());
  std::ofstream(path) << text;
  const config::TaskDescription d = config::loadTaskDescription(path);
  ASSERT_EQ(d.manifold.tool.size(), 2u);
  try {
    (void)config::deploymentOf(d);
    FAIL() << "a task with 2 tool DOF selected a deployment";
  } catch (const config::ConfigError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.line(), 17);  // tool.dofs in suction_sphere.yaml
    EXPECT_NE(std::string(e.what()).find("tool.dofs: 2 tool DOF on a 6-joint chain; this build's deployments take "
                                         "6 joints + 1 tool DOF (suction, SuctionDims), 6 joints + 3 tool DOF "
                                         "(gripper, GripperDims)"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace ramo
