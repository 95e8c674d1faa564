// ramo campaign CAMPAIGN.yaml [--out DIR] [--runs N] [--seed S] [--jobs J] [--quiet]
#include <unistd.h>

#include <iostream>
#include <optional>
#include <string>
#include <vector>
#include <thread>

#include "commands.hpp"
#include "ramo/sim/campaign.hpp"

namespace ramo::cli {
namespace {

struct CampaignCliOptions {
  std::string file, out;
  int runs = 0, jobs = 0;
  std::vector<std::string> thresholds;  ///< NAME=FRACTION, overriding the file's pass: entries
  long long seed = -1;
  bool quiet = false;
};

int runCampaignCommand(const CampaignCliOptions& o) {
  sim::Campaign c = sim::loadCampaign(o.file);  // ConfigError -> exit 2 (main)
  for (const std::string& t : o.thresholds) {
    const auto eq = t.find('=');
    double v = -1.0;
    if (eq != std::string::npos) {
      try {
        v = std::stod(t.substr(eq + 1));
      } catch (const std::exception&) {
        v = -1.0;
      }
    }
    const std::string name = eq == std::string::npos ? t : t.substr(0, eq);
    std::optional<double>* slot = name == "expected_met"   ? &c.thresholds.expected_met
                                  : name == "contact_free" ? &c.thresholds.contact_free
                                  : name == "goal_reached" ? &c.thresholds.goal_reached
                                                           : nullptr;
    if (slot == nullptr || !(v >= 0.0 && v <= 1.0)) {
      std::cerr << "ramo campaign: --threshold '" << t
                << "': expected expected_met|contact_free|goal_reached=FRACTION with the fraction in [0, 1]\n";
      return kExitBadInput;
    }
    *slot = v;
  }
  sim::CampaignOptions co;
  co.out_dir = o.out.empty() ? "out/campaign_" + c.name : o.out;
  co.runs = o.runs;
  if (o.seed >= 0) co.seed = static_cast<std::uint64_t>(o.seed);
  co.jobs = o.jobs > 0 ? o.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  co.progress = !o.quiet && isatty(STDERR_FILENO) != 0;
  const sim::CampaignResult r = sim::runCampaign(c, co);
  const auto pct = [&](int k) { return 100.0 * k / static_cast<double>(r.runs.size()); };
  if (!o.quiet) {
    std::cout << "campaign " << r.name << " (seed " << r.seed << "): " << r.runs.size() << " runs in " << r.wall_time_s << " s on "
              << co.jobs << " jobs\n"
              << "  expected outcome met " << r.expected_met << " (" << pct(r.expected_met) << " %), no contact "
              << r.contact_free << " (" << pct(r.contact_free) << " %), goal reached " << r.goal_reached << " ("
              << pct(r.goal_reached) << " %)\n";
    for (const sim::RunRecord& rec : r.runs) {
      if (rec.expected_met) continue;
      std::cout << "  run " << rec.index << ": " << sim::toString(rec.outcome);
      for (const std::string& u : rec.unmet) std::cout << "; " << u;
      std::cout << "\n";
    }
    std::cout << "summary: " << co.out_dir << "/summary.html (summary.json, summary.csv)\n";
  }
  if (!r.passed()) {
    for (const std::string& f : r.threshold_failures) std::cerr << "ramo campaign: threshold not met: " << f << "\n";
    return kExitFailed;
  }
  if (!o.quiet) std::cout << "thresholds met\n";
  return kExitOk;
}

void addCampaignCommand(CLI::App& app, Runner& run) {
  auto opts = std::make_shared<CampaignCliOptions>();
  CLI::App* cmd = app.add_subcommand("campaign", "run randomized variants of a scenario and judge them (docs/campaign-format.md)");
  cmd->add_option("campaign", opts->file, "campaign YAML file")->required()->check(CLI::ExistingFile);
  cmd->add_option("--out", opts->out, "output directory (default out/campaign_<name>)");
  cmd->add_option("--runs", opts->runs, "number of runs (default: the file's)")->check(CLI::Range(1, 100000));
  cmd->add_option("--seed", opts->seed, "campaign seed (default: the file's)")->check(CLI::Range(0LL, 2147483647LL));
  cmd->add_option("--jobs,-j", opts->jobs, "parallel runs (default: the number of cores)")->check(CLI::Range(1, 256));
  cmd->add_option("--threshold", opts->thresholds,
                  "NAME=FRACTION (expected_met, contact_free, goal_reached): overrides the file's pass: entry; repeatable. "
                  "A short smoke run cannot resolve the file's 200-run thresholds (one run in 20 is 5 %)");
  cmd->add_flag("--quiet", opts->quiet, "no progress bar and no summary");
  cmd->callback([&run, opts] { run = [opts] { return runCampaignCommand(*opts); }; });
}

const CommandRegistrar kRegisterCampaign(addCampaignCommand);

}  // namespace
}  // namespace ramo::cli
