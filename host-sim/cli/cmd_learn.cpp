// ramo learn DEMO.csv... -o model.yaml [--samples K] [--param arclength|time]
//            [--latent M | --explained F] [--smooth-window S] [--arc-step M]
// Learns the PPCA motion model of eq. (1) (docs/learning.md). On any error nothing is
// written and the exit code is 2.
#include <iomanip>
#include <iostream>
#include <map>

#include "commands.hpp"
#include "ramo/config/file_check.hpp"
#include "ramo/config/model_loader.hpp"
#include "ramo/learn/ppca.hpp"

namespace ramo::cli {
namespace {

struct LearnCliOptions {
  std::vector<std::string> files;
  std::string output;
  learn::LearnOptions learn;
  traj::Parameterisation param = traj::Parameterisation::kArcLength;
  int latent = 0;
  double explained = 0.0;
};

int runLearn(const LearnCliOptions& o) {
  try {
    if (o.files.empty()) throw learn::LearnError("", 0, "no demonstration files given");
    learn::LearnOptions lo = o.learn;
    lo.param = o.param;
    lo.latent = o.latent;
    if (o.latent == 0 && o.explained > 0.0) lo.explained = o.explained;
    if (o.latent == 0 && o.explained == 0.0) lo.explained = 0.95;
    std::vector<learn::Demonstration> demos;
    demos.reserve(o.files.size());
    std::size_t rows = 0;
    // Files first (docs/learning.md): regular files only, each demonstration once, and the
    // output none of them; nothing is read before all of this holds.
    for (std::size_t i = 0; i < o.files.size(); ++i) {
      config::requireInputFile(o.files[i], "demonstration file");
      for (std::size_t k = 0; k < i; ++k) {
        if (config::sameFile(o.files[i], o.files[k])) {
          throw config::ConfigError(o.files[i], 0, "demonstration given twice (argument " + std::to_string(k + 1) + " is " +
                                                       o.files[k] + "): each demonstration counts once");
        }
      }
    }
    config::requireOutputFile(o.output, "-o", o.files);
    for (const auto& f : o.files) {
      demos.push_back(learn::readDemonstrationCsv(f));
      rows += demos.back().t.size();
    }
    const traj::LearnedModel m = learn::learnModel(demos, lo);
    config::saveLearnedModel(m, o.output);

    std::cout << "ramo learn: N = " << m.source_count << " demonstrations (" << rows << " rows), K = "
              << m.samplesCount() << " samples (" << traj::toString(m.param) << "), M = " << m.latentCount()
              << " latent variables\n";
    std::cout << std::setprecision(4);
    std::cout << "  explained variance:";
    for (Eigen::Index j = 0; j < m.explained.size(); ++j) std::cout << " " << 100.0 * m.explained(j) << "%";
    std::cout << "\n  eigenvalues (m^2):";
    for (Eigen::Index j = 0; j < m.eigenvalues.size(); ++j) std::cout << " " << m.eigenvalues(j);
    std::cout << "\n  sigma2 = " << m.sigma2 << " m^2 (rms " << std::sqrt(m.sigma2) * 1e3 << " mm per coordinate)"
              << (m.latentCount() == m.source_count - 1 ? "; M = N - 1 keeps every direction of variation" : "")
              << "\n  d_aux = [" << m.d_aux.x() << ", " << m.d_aux.y() << ", " << m.d_aux.z() << "]"
              << "\n  wrote " << o.output << "\n";
    return kExitOk;
  } catch (const learn::LearnError& e) {
    std::cerr << "ramo learn: " << e.what() << "\n";
    return kExitBadInput;
  }
}

void addLearnCommand(CLI::App& app, Runner& run) {
  auto opts = std::make_shared<LearnCliOptions>();
  CLI::App* cmd = app.add_subcommand("learn", "learn a PPCA motion model (eq. 1) from demonstration CSVs");
  cmd->add_option("demos", opts->files, "demonstration CSV files (header with t,x,y,z; s, m)");
  cmd->add_option("-o,--output", opts->output, "model YAML to write")->required();
  cmd->add_option("--samples", opts->learn.samples, "K, samples along s (default 100)")->check(CLI::Range(2, 100000));
  const std::map<std::string, traj::Parameterisation> params{{"arclength", traj::Parameterisation::kArcLength},
                                                             {"time", traj::Parameterisation::kTime}};
  cmd->add_option("--param", opts->param, "parameterisation: arclength (default) or time")
      ->transform(CLI::CheckedTransformer(params, CLI::ignore_case));
  CLI::Option* lat = cmd->add_option("--latent", opts->latent, "M, latent variables (1 <= M < N)")->check(CLI::PositiveNumber);
  CLI::Option* ex = cmd->add_option("--explained", opts->explained,
                                    "choose the smallest M explaining this fraction of the variance (default 0.95)")
                        ->check(CLI::Range(1e-12, 1.0));
  lat->excludes(ex);
  cmd->add_option("--smooth-window", opts->learn.smoothing_window,
                  "s, moving-average window before measuring arc length (default 0.04)")
      ->check(CLI::Range(0.0, 1e6));
  cmd->add_option("--arc-step", opts->learn.arc_step, "m, dead-band of the arc-length polyline (default 0.001)")
      ->check(CLI::Range(0.0, 1e6));
  cmd->callback([&run, opts] { run = [opts] { return runLearn(*opts); }; });
}

const CommandRegistrar kRegisterLearn(addLearnCommand);

}  // namespace
}  // namespace ramo::cli
