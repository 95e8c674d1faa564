// ramo fk --urdf FILE --base LINK --tip LINK --q q1,...,qn
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "commands.hpp"
#include "ramo/config/urdf_loader.hpp"

namespace ramo::cli {
namespace {

struct FkOptions {
  std::string urdf, base, tip;
  std::vector<double> q;
};

template <int NJ>
nlohmann::json fk(const FkOptions& o) {
  const Chain<NJ> chain = config::loadChain<NJ>(o.urdf, o.base, o.tip);
  typename Chain<NJ>::VecJ q;
  for (int i = 0; i < NJ; ++i) q[i] = o.q[static_cast<std::size_t>(i)];
  ChainData<NJ> data;
  forwardKinematics(chain, data, q);
  typename Chain<NJ>::Jacobian J;
  pointJacobian(data, chain, NJ, data.tip.p, J);
  nlohmann::json out;
  out["position"] = {data.tip.p.x(), data.tip.p.y(), data.tip.p.z()};
  out["rotation"] = nlohmann::json::array();
  for (int r = 0; r < 3; ++r) out["rotation"].push_back({data.tip.R(r, 0), data.tip.R(r, 1), data.tip.R(r, 2)});
  out["jacobian"] = nlohmann::json::array();
  for (int r = 0; r < 6; ++r) {
    nlohmann::json row = nlohmann::json::array();
    for (int c = 0; c < NJ; ++c) row.push_back(J(r, c));
    out["jacobian"].push_back(row);
  }
  return out;
}

int runFk(const FkOptions& o) {
  const ChainDescription d = config::loadUrdfChain(o.urdf, o.base, o.tip);
  if (d.joints.size() != o.q.size()) {
    std::cerr << "ramo fk: --q has " << o.q.size() << " values but the chain " << o.base << " -> " << o.tip
              << " has " << d.joints.size() << " movable joints\n";
    return kExitBadInput;
  }
  for (std::size_t i = 0; i < o.q.size(); ++i) {
    if (!std::isfinite(o.q[i])) {
      std::cerr << "ramo fk: --q value " << i + 1 << " is not finite\n";
      return kExitBadInput;
    }
  }
  nlohmann::json out;
  switch (d.joints.size()) {
    case 6: out = fk<6>(o); break;
    case 7: out = fk<7>(o); break;
    default:
      std::cerr << "ramo fk: chains of " << d.joints.size() << " joints are not compiled in (6 and 7 are)\n";
      return kExitBadInput;
  }
  std::cout << out.dump() << "\n";
  return kExitOk;
}

void addFkCommand(CLI::App& app, Runner& run) {
  auto opts = std::make_shared<FkOptions>();
  CLI::App* cmd = app.add_subcommand("fk", "forward kinematics and Jacobian of a URDF chain, as JSON");
  cmd->add_option("--urdf", opts->urdf, "robot description")->required()->check(CLI::ExistingFile);
  cmd->add_option("--base", opts->base, "base link")->required();
  cmd->add_option("--tip", opts->tip, "tip link")->required();
  cmd->add_option("--q", opts->q, "joint positions, rad or m, comma separated")->required()->delimiter(',');
  cmd->callback([&run, opts] { run = [opts] { return runFk(*opts); }; });
}

const CommandRegistrar kRegisterFk(addFkCommand);

}  // namespace

}  // namespace ramo::cli
