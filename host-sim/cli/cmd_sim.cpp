// ramo sim SCENARIO.yaml [--out DIR] [--realtime] [--quiet] [--record]
#include <unistd.h>

#include <iostream>

#include <filesystem>
#include <vector>

#include "commands.hpp"
#include "ramo/config/error.hpp"
#include "ramo/config/file_check.hpp"
#include "ramo/firmware/session_record.hpp"
#include "ramo/sim/report.hpp"
#include "ramo/sim/simulator.hpp"

namespace ramo::cli {
namespace {

struct SimCliOptions {
  std::string scenario, out;
  bool realtime = false, quiet = false, record = false;
};

int runSim(const SimCliOptions& o) {
  const sim::Scenario sc = sim::loadScenario(o.scenario);  // ConfigError -> exit 2 (main)
  sim::SimOptions so;
  so.out_dir = o.out.empty() ? sim::defaultOutDir(sc) : o.out;
  // The output folder and the files a run writes into it: never over a device, a FIFO or
  // a folder of that name, never over one of the run's inputs (file_check.hpp).
  if (std::error_code ec; std::filesystem::exists(so.out_dir, ec) && !std::filesystem::is_directory(so.out_dir, ec)) {
    throw config::ConfigError(so.out_dir, 0, "--out: exists and is not a directory");
  }
  const std::vector<std::string> inputs = {o.scenario, sc.task_file, sc.bus_file};
  std::vector<std::string> outputs(std::begin(sim::kOutputFiles), std::end(sim::kOutputFiles));
  outputs.insert(outputs.end(), std::begin(firmware::kSessionFiles), std::end(firmware::kSessionFiles));
  for (const std::string& name : outputs) {
    const std::string f = (std::filesystem::path(so.out_dir) / name).string();
    if (std::error_code ec; std::filesystem::exists(so.out_dir, ec)) config::requireOutputFile(f, "--out", inputs);
  }
  so.realtime = o.realtime;
  so.record = o.record;
  so.progress = !o.quiet && isatty(STDERR_FILENO) != 0;
  const sim::SimResult r = sim::runScenario(sc, so);
  if (!o.quiet) {
    std::cout << "scenario " << r.scenario << ": " << (r.goal_reached ? "goal reached" : "goal not reached");
    if (r.time_to_goal_s) std::cout << " at " << *r.time_to_goal_s << " s";
    std::cout << ", final state " << r.final_state;
    if (!r.faults.empty()) {
      std::cout << " (faults:";
      for (const std::string& f : r.faults) std::cout << " " << f << ";";
      std::cout << ")";
    }
    std::cout << "\n  min clearance " << r.min_clearance_m << " m, final position error " << r.final_position_error_m
              << " m, orientation error " << r.final_orientation_error_rad << " rad, QP fallbacks " << r.qp_fallbacks
              << "\n  " << r.cycles << " cycles, " << r.sim_time_s << " s simulated in " << r.wall_time_s << " s ("
              << r.real_time_factor << "x real time; CPU " << r.cpu_time_s << " s, "
              << (r.cpu_time_s > 0.0 ? r.sim_time_s / r.cpu_time_s : 0.0) << "x)\n";
    std::cout << "output: " << so.out_dir << " (signals.csv, bus.log, metrics.json, report_data.json"
              << (o.record ? "; session: session.yaml, bus.log.gz, perception.bin.gz, golden.txt.gz" : "") << ")\n";
    std::cout << "report: " << so.out_dir << "/report.html";
    if (!sim::reportTemplateAvailable()) {
      std::cout << " (data only: this build had no node/npm for the 3D view and plots, docs/report.md)";
    }
    std::cout << "\n";
  }
  if (!r.expected_met) {
    for (const std::string& u : r.unmet) std::cerr << "ramo sim: expectation not met: " << u << "\n";
    return kExitFailed;
  }
  if (!o.quiet) std::cout << "expected outcome met\n";
  return kExitOk;
}

void addSimCommand(CLI::App& app, Runner& run) {
  auto opts = std::make_shared<SimCliOptions>();
  CLI::App* cmd = app.add_subcommand("sim", "run a scenario on the simulated plant (docs/scenario-format.md)");
  cmd->add_option("scenario", opts->scenario, "scenario YAML file")->required()->check(CLI::ExistingFile);
  cmd->add_option("--out", opts->out, "output directory (default out/<scenario name>)");
  cmd->add_flag("--realtime", opts->realtime, "pace the simulation to the wall clock");
  cmd->add_flag("--quiet", opts->quiet, "no progress bar and no summary");
  cmd->add_flag("--record", opts->record,
                "also write a replayable session (session.yaml, bus.log.gz, perception.bin.gz, golden.txt.gz; "
                "docs/recording.md)");
  cmd->callback([&run, opts] { run = [opts] { return runSim(*opts); }; });
}

const CommandRegistrar kRegisterSim(addSimCommand);

}  // namespace
}  // namespace ramo::cli
