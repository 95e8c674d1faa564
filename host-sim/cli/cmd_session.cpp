// ramo session replay DIR [--update-golden] [--tolerance COUNTS] [--cycles N] [--stream FILE] [--json]
// ramo session info DIR
//
// Replays a recorded session (docs/recording.md) through the firmware application and
// compares the commands it sends with the session's golden stream: exit 0 when they agree
// (bit for bit, or within --tolerance position counts), 1 when they differ, 2 for bad input.
// --update-golden writes the replay's stream as the new golden, on purpose, after a change
// that alters the controller's output.
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "ramo/config/bus_loader.hpp"
#include "ramo/config/deployment.hpp"
#include "ramo/config/file_check.hpp"
#include "ramo/config/task_loader.hpp"
#include "ramo/hal/candump_replay_bus.hpp"
#include "ramo/plant/session_replay.hpp"

namespace ramo::cli {
namespace {

namespace fs = std::filesystem;

struct SessionCliOptions {
  std::string dir, stream_out;
  bool update = false, json = false;
  int tolerance = -1;
  std::uint64_t cycles = 0;
};

struct ReplaySummary {
  std::uint64_t cycles = 0, steps = 0, qp_iterations_total = 0;
  int qp_iterations_max = 0;
  std::string final_state;
  std::string stream;
};

template <class D>
ReplaySummary replay(const firmware::SessionManifest& m, std::uint64_t cycles) {
  firmware::SessionReplayOptions o;
  o.max_cycles = cycles;
  firmware::SessionReplay<D> r(m, o);
  ReplaySummary s;
  s.cycles = r.run();
  s.steps = r.controllerSteps();
  s.qp_iterations_total = r.qpIterationsTotal();
  s.qp_iterations_max = r.qpIterationsMax();
  s.final_state = firmware::toString(r.app().state());
  s.stream = r.commands().text();
  return s;
}

ReplaySummary replayAny(const firmware::SessionManifest& m, std::uint64_t cycles) {
  return config::withDeployment(firmware::sessionDeployment(m),
                                [&](auto dims) { return replay<typename decltype(dims)::type>(m, cycles); });
}

/// The files a session names must be regular files (gzopen of a FIFO would block).
void checkSessionFiles(const firmware::SessionManifest& m) {
  config::requireInputFile((fs::path(m.dir) / m.bus_log).string(), "session bus_log");
  config::requireInputFile((fs::path(m.dir) / m.perception).string(), "session perception");
}

int runReplay(const SessionCliOptions& o) {
  const firmware::SessionManifest m = firmware::loadSessionManifest(o.dir);
  checkSessionFiles(m);
  if (!o.stream_out.empty()) {
    config::requireOutputFile(o.stream_out, "--stream",
                              {(fs::path(m.dir) / m.bus_log).string(), (fs::path(m.dir) / m.perception).string(),
                               (fs::path(m.dir) / "session.yaml").string(), m.task_file, m.bus_file});
  }
  const ReplaySummary s = replayAny(m, o.cycles);
  if (!o.stream_out.empty()) firmware::writeGzipFile(o.stream_out, s.stream);
  const std::string golden_path = m.golden.empty() ? std::string() : (fs::path(m.dir) / m.golden).string();
  nlohmann::json j = {{"session", m.name},
                      {"cycles", s.cycles},
                      {"controller_steps", s.steps},
                      {"qp_iterations_total", s.qp_iterations_total},
                      {"qp_iterations_max", s.qp_iterations_max},
                      {"final_state", s.final_state}};
  int rc = kExitOk;
  if (o.update) {
    firmware::SessionManifest w = m;
    if (w.golden.empty()) w.golden = "golden.txt.gz";
    firmware::writeGzipFile((fs::path(m.dir) / w.golden).string(), s.stream);
    if (m.golden.empty() || (o.cycles != 0 && o.cycles != m.cycles)) {
      if (o.cycles != 0) w.cycles = s.cycles;
      firmware::writeSessionManifest(m.dir, w);
    }
    j["golden"] = "updated";
  } else if (golden_path.empty()) {
    // A firmware recording has no golden, but its bus log holds what the firmware sent:
    // the replay must send the same frames in the same cycles.
    const std::string log = firmware::readFileMaybeGzip((fs::path(m.dir) / m.bus_log).string());
    const std::string tx = firmware::txStreamFromLog(log, m.period_s, s.cycles);
    if (tx.find(':') == std::string::npos) {
      j["golden"] = "none";
    } else {
      const firmware::StreamComparison c = firmware::compareCommandStreams(tx, firmware::framesOnly(s.stream), {});
      j["golden"] = c.equal ? "identical to the recorded frames" : "differs from the recorded frames";
      if (!c.equal) {
        j["first_difference_cycle"] = c.first_difference_cycle;
        j["differing_cycles"] = c.differing_lines;
        std::cerr << "ramo session: " << m.name << ": the replay's frames differ from the recorded ones at cycle "
                  << c.first_difference_cycle << " (" << c.differing_lines << " cycles differ)\n"
                  << c.what << "\n";
        rc = kExitFailed;
      }
    }
  } else {
    const std::string golden = firmware::readFileMaybeGzip(golden_path);
    firmware::StreamTolerance tol;
    if (o.tolerance >= 0) {
      tol.exact = false;
      tol.rpdo_counts = o.tolerance;
    }
    const firmware::StreamComparison c = firmware::compareCommandStreams(golden, s.stream, tol);
    j["golden"] = c.equal ? (tol.exact ? "identical" : "within tolerance") : "differs";
    j["max_rpdo_difference_counts"] = c.max_rpdo_difference;
    if (!c.equal) {
      j["first_difference_cycle"] = c.first_difference_cycle;
      j["differing_cycles"] = c.differing_lines;
      std::cerr << "ramo session: " << m.name << ": the commands differ from " << golden_path << " at cycle "
                << c.first_difference_cycle << " (" << c.differing_lines << " cycles differ)\n"
                << c.what << "\n";
      rc = kExitFailed;
    }
  }
  if (o.json) {
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << "session " << m.name << ": " << s.cycles << " cycles replayed, " << s.steps << " controller steps, QP iterations "
              << s.qp_iterations_total << " (max " << s.qp_iterations_max << "), final state " << s.final_state
              << "\ngolden: " << j["golden"].get<std::string>() << "\n";
  }
  return rc;
}

int runInfo(const SessionCliOptions& o) {
  const firmware::SessionManifest m = firmware::loadSessionManifest(o.dir);
  checkSessionFiles(m);
  const auto records = firmware::readPerceptionLog((fs::path(m.dir) / m.perception).string());
  std::size_t objects = 0, clouds = 0, points_max = 0;
  for (const firmware::PerceptionRecord& r : records) {
    if (r.kind == firmware::PerceptionRecord::Kind::kObject) {
      ++objects;
    } else {
      ++clouds;
      points_max = std::max(points_max, r.points.size());
    }
  }
  // Validated as the replay reads it: every non-blank line a candump frame.
  const std::string log_path = (fs::path(m.dir) / m.bus_log).string();
  const std::string log = firmware::readFileMaybeGzip(log_path);
  const hal::CandumpReplayBus parsed(log);  // the replay's own parser, every interface
  if (!parsed.issues().empty()) {
    const hal::CandumpIssue& first = parsed.issues().front();
    throw config::ConfigError(log_path, static_cast<int>(first.line),
                              std::string("bus log: ") + hal::toString(first.result) + " (" +
                                  std::to_string(parsed.malformedLines()) + " of " + std::to_string(parsed.linesRead()) +
                                  " lines malformed): not a candump -l log");
  }
  if (parsed.size() == 0) throw config::ConfigError(log_path, 0, "bus log: no frame");
  const std::size_t lines = parsed.size();
  // The task and bus it names load as the replay would load them.
  const config::TaskDescription task = config::loadTaskDescription(m.task_file);
  const std::size_t dofs = task.manifold.tool.size();
  const config::BusConfig bus = config::loadAndCheckBusConfig(m.bus_file);
  std::cout << "session " << m.name << " (recorded by " << m.recorded_by << ")\n"
            << "  task " << m.task_file << " (" << dofs << " tool DOF)\n  bus  " << m.bus_file << " (" << bus.buses.size()
            << " buses)\n"
            << "  " << m.cycles << " cycles of " << m.period_s * 1e3 << " ms\n"
            << "  bus log: " << lines << " frames\n"
            << "  perception: " << objects << " object poses, " << clouds << " clouds (up to " << points_max << " points)\n"
            << "  golden: " << (m.golden.empty() ? "none" : m.golden) << "\n";
  return kExitOk;
}

void addSessionCommand(CLI::App& app, Runner& run) {
  auto opts = std::make_shared<SessionCliOptions>();
  CLI::App* cmd = app.add_subcommand("session", "recorded sessions: replay against the golden, info (docs/recording.md)");
  cmd->require_subcommand(1);
  CLI::App* rep = cmd->add_subcommand("replay", "replay a session through the firmware and compare with its golden stream");
  rep->add_option("dir", opts->dir, "session directory (session.yaml)")->required();
  rep->add_flag("--update-golden", opts->update, "write the replay's command stream as the session's golden");
  rep->add_option("--tolerance", opts->tolerance,
                  "compare within this many position counts per RPDO target (hash not compared); default: bit for bit")
      ->check(CLI::NonNegativeNumber);
  rep->add_option("--cycles", opts->cycles, "replay only the first N cycles (0: all)");
  rep->add_option("--stream", opts->stream_out, "also write the replay's command stream here (gzip)");
  rep->add_flag("--json", opts->json, "print the summary as JSON");
  rep->callback([&run, opts] { run = [opts] { return runReplay(*opts); }; });
  CLI::App* info = cmd->add_subcommand("info", "what a session holds");
  info->add_option("dir", opts->dir, "session directory")->required();
  info->callback([&run, opts] { run = [opts] { return runInfo(*opts); }; });
}

const CommandRegistrar kRegisterSession(addSessionCommand);

}  // namespace
}  // namespace ramo::cli
