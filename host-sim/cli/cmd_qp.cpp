// ramo qp solve FILE.json [--max-iterations N]
//
// FILE: {"H":[[...]],"g":[...],"A":[[...]],"lbA":[...],"ubA":[...],"lb":[...],"ub":[...]}
// (docs/qp.md). A missing key means absent (H is required); null inside a bound list
// means no bound on that side. Prints {"status":...,"x":[...],"objective":f,"iterations":k}.
// Exit 0 optimal, 1 solved but not optimal (infeasible, iteration_limit, not_convex),
// 2 bad input (unreadable file, bad JSON, inconsistent dimensions, non-finite numbers,
// capacity exceeded, H not symmetric).
#include <cmath>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "qp_json.hpp"
#include "ramo/config/error.hpp"
#include "ramo/config/file_check.hpp"
#include "ramo/core/qp/qp.hpp"

namespace ramo::cli {
namespace {

constexpr int kN = kQpFileMaxVariables;
constexpr int kM = kQpFileMaxRows;
using Problem = QpFileProblem;

struct QpOptions {
  std::string file;
  int max_iterations = 1000;
};

int runQpSolve(const QpOptions& o) {
  std::string text;
  try {
    text = config::readInputFile(o.file, "QP problem file");
  } catch (const config::ConfigError& e) {
    std::cerr << "ramo qp solve: " << e.what() << "\n";
    return kExitBadInput;
  }
  auto p = std::make_unique<Problem>();
  try {
    readQpProblem(text, o.file, *p);
  } catch (const config::ConfigError& e) {
    std::cerr << "ramo qp solve: " << e.what() << "\n";
    return kExitBadInput;
  }
  auto solver = std::make_unique<qp::QpSolver<kN, kM>>();
  auto sol = std::make_unique<qp::QpSolution<kN, kM>>();
  solver->settings.max_iterations = o.max_iterations;
  const qp::QpStatus st = solver->solve(*p, *sol);
  if (st == qp::QpStatus::kInvalidProblem) {  // checked above; kept for completeness
    std::cerr << "ramo qp solve: " << o.file << ": invalid problem\n";
    return kExitBadInput;
  }
  nlohmann::ordered_json out;  // keys in the documented order
  out["status"] = qp::toString(st);
  if (qp::usable(st)) {
    out["x"] = nlohmann::ordered_json::array();
    for (int i = 0; i < p->n; ++i) out["x"].push_back(sol->x[i]);
    out["objective"] = sol->objective;
  } else {
    out["x"] = nullptr;
    out["objective"] = nullptr;
  }
  out["iterations"] = sol->iterations;
  if (st == qp::QpStatus::kIterationLimit) out["feasible"] = sol->feasible;
  std::cout << out.dump() << "\n";
  return st == qp::QpStatus::kOptimal ? kExitOk : kExitFailed;
}

void addQpCommand(CLI::App& app, Runner& run) {
  auto opts = std::make_shared<QpOptions>();
  CLI::App* qp_cmd = app.add_subcommand("qp", "the controller's QP solver");
  qp_cmd->require_subcommand(1);
  CLI::App* solve = qp_cmd->add_subcommand("solve", "solve a dense QP given as JSON (docs/qp.md), print the result as JSON");
  solve->add_option("FILE", opts->file, "problem file (JSON)")->required();
  solve->add_option("--max-iterations", opts->max_iterations, "active-set iteration cap")
      ->check(CLI::Range(1, 1000000));
  solve->callback([&run, opts] { run = [opts] { return runQpSolve(*opts); }; });
}

const CommandRegistrar kRegisterQp(addQpCommand);

}  // namespace
}  // namespace ramo::cli
