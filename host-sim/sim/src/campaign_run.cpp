// Campaigns: running the variants in parallel, deterministically, and judging them.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <mutex>
#include <thread>

#include "ramo/config/error.hpp"
#include "ramo/sim/campaign.hpp"

namespace ramo::sim {

const char* toString(RunOutcome o) {
  switch (o) {
    case RunOutcome::kContact: return "contact";
    case RunOutcome::kSafeStop: return "safe_stop";
    case RunOutcome::kBlocked: return "blocked";
    case RunOutcome::kTimeout: return "timeout";
    case RunOutcome::kGoalReached: return "goal_reached";
  }
  return "?";
}

namespace {

RunRecord record(int index, std::vector<DrawnValue> drawn, const SimResult& r) {
  RunRecord rec;
  rec.index = index;
  rec.drawn = std::move(drawn);
  rec.contact = !(r.min_clearance_m > 0.0);
  if (rec.contact) {
    rec.outcome = RunOutcome::kContact;
  } else if (r.goal_reached) {
    rec.outcome = RunOutcome::kGoalReached;
  } else if (r.final_state == "stopped" || r.final_state == "safe_stop" || r.final_state == "quick_stop") {
    rec.outcome = RunOutcome::kSafeStop;
  } else if (r.final_state == "hold") {
    rec.outcome = RunOutcome::kBlocked;
  } else {
    rec.outcome = RunOutcome::kTimeout;
  }
  rec.expected_met = r.expected_met;
  rec.unmet = r.unmet;
  rec.faults = r.faults;
  rec.final_state = r.final_state;
  rec.hold_reason = r.hold_reason;
  rec.min_clearance_m = r.min_clearance_m;
  rec.min_arm_clearance_m = r.min_arm_clearance_m;
  rec.min_arm_clearance_link = r.min_arm_clearance_link;
  rec.min_skin_distance_m = r.min_skin_true_m;
  rec.time_to_goal_s = r.time_to_goal_s;
  rec.time_to_stop_s = r.time_to_stop_s;
  rec.final_position_error_m = r.final_position_error_m;
  rec.final_orientation_error_rad = r.final_orientation_error_rad;
  rec.max_chi_lm = r.max_chi_lm;
  rec.stall_events = r.stall_events;
  rec.qp_fallbacks = r.qp_fallbacks;
  rec.sim_time_s = r.sim_time_s;
  rec.self_filter = r.self_filter;
  return rec;
}

void writeText(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (f == nullptr) throw config::ConfigError(path, 0, "cannot create the file");
  const bool ok = std::fwrite(text.data(), 1, text.size(), f) == text.size();
  if (std::fclose(f) != 0 || !ok) {
    std::remove(tmp.c_str());
    throw config::ConfigError(path, 0, "write failed (disk full?)");
  }
  std::filesystem::rename(tmp, path);
}

void progressBar(const std::string& name, int done, int total, int met) {
  const int width = 30;
  const int filled = total > 0 ? done * width / total : width;
  std::fprintf(stderr, "\r%s [%.*s%*s] %d/%d runs, %d met", name.c_str(), filled, "##############################",
               width - filled, "", done, total, met);
  if (done == total) std::fputc('\n', stderr);
  std::fflush(stderr);
}

}  // namespace

CampaignResult runCampaign(const Campaign& c, const CampaignOptions& o) {
  const auto wall0 = std::chrono::steady_clock::now();
  Campaign cc = c;
  if (o.runs > 0) cc.runs = o.runs;
  if (o.seed) cc.seed = *o.seed;
  CampaignResult res;
  res.name = cc.name;
  res.seed = cc.seed;
  res.runs.resize(static_cast<std::size_t>(cc.runs));
  const NominalPath nominal = nominalPath(cc);

  // Workers take run indices in order; each result lands in its own slot, so the records
  // (and the summaries) do not depend on the scheduling.
  std::atomic<int> next{0};
  std::atomic<int> done{0}, met{0};
  std::mutex err_mutex, progress_mutex;
  std::string first_error;
  const auto work = [&] {
    for (int i = next.fetch_add(1); i < cc.runs; i = next.fetch_add(1)) {
      try {
        std::vector<DrawnValue> drawn;
        const Scenario s = drawRun(cc, i, nominal, drawn);
        const SimResult r = runScenario(s, SimOptions{});
        RunRecord rec = record(i, std::move(drawn), r);
        if (rec.expected_met) met.fetch_add(1);
        res.runs[static_cast<std::size_t>(i)] = std::move(rec);
      } catch (const std::exception& e) {
        const std::lock_guard<std::mutex> lock(err_mutex);
        if (first_error.empty()) first_error = "run " + std::to_string(i) + ": " + e.what();
        next.store(cc.runs);
      }
      const int d = done.fetch_add(1) + 1;
      if (o.progress) {
        const std::lock_guard<std::mutex> lock(progress_mutex);
        progressBar(cc.name, d, cc.runs, met.load());
      }
    }
  };
  const int jobs = std::clamp(o.jobs, 1, 256);
  std::vector<std::thread> pool;
  for (int j = 1; j < jobs; ++j) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  if (!first_error.empty()) throw config::ConfigError(cc.file, 0, first_error);

  for (const RunRecord& r : res.runs) {
    res.expected_met += r.expected_met ? 1 : 0;
    res.contact_free += r.contact ? 0 : 1;
    res.goal_reached += r.outcome == RunOutcome::kGoalReached ? 1 : 0;
  }
  const auto check = [&](const char* what, const std::optional<double>& want, int count) {
    if (!want) return;
    const double got = static_cast<double>(count) / static_cast<double>(cc.runs);
    if (got + 1e-12 < *want) {
      char line[160];
      std::snprintf(line, sizeof line, "%s: %d of %d runs (%.1f %%), the file asks for %.1f %%", what, count, cc.runs,
                    100.0 * got, 100.0 * *want);
      res.threshold_failures.emplace_back(line);
    }
  };
  check("expected_met", cc.thresholds.expected_met, res.expected_met);
  check("contact_free", cc.thresholds.contact_free, res.contact_free);
  check("goal_reached", cc.thresholds.goal_reached, res.goal_reached);

  if (!o.out_dir.empty()) {
    // Start from an empty runs/ folder: never a mix of two campaigns' failed runs.
    const std::filesystem::path runs_dir = std::filesystem::path(o.out_dir) / "runs";
    std::filesystem::create_directories(o.out_dir);
    std::filesystem::remove_all(runs_dir);
    if (o.keep_failed) {
      // The failed runs again, with their full outputs (deterministic: the same run).
      for (RunRecord& r : res.runs) {
        if (r.expected_met) continue;
        char name[16];
        std::snprintf(name, sizeof name, "%04d", r.index);
        SimOptions so;
        so.out_dir = (runs_dir / name).string();
        std::vector<DrawnValue> drawn;
        const SimResult again = runScenario(drawRun(cc, r.index, nominal, drawn), so);
        r.out_dir = std::string("runs/") + name;
        if (again.expected_met != r.expected_met || again.min_clearance_m != r.min_clearance_m) {
          throw config::ConfigError(cc.file, 0, "run " + std::to_string(r.index) + " is not deterministic (its re-run differs)");
        }
      }
    }
    writeText((std::filesystem::path(o.out_dir) / "summary.json").string(), campaignSummaryJson(cc, res));
    writeText((std::filesystem::path(o.out_dir) / "summary.csv").string(), campaignSummaryCsv(res));
    writeText((std::filesystem::path(o.out_dir) / "summary.html").string(), campaignSummaryHtml(cc, res));
  }
  res.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return res;
}

}  // namespace ramo::sim
