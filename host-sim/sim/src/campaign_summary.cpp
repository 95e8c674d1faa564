// Campaign summaries: summary.json, summary.csv and a self-contained summary.html (inline
// SVG, no scripts). Deterministic: no wall-clock value is written.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "ramo/sim/campaign.hpp"
#include "run_outcome.hpp"  // Json, numOrNull

namespace ramo::sim {

namespace {

/// The runs' self-filter counts summed.
SimResult::SelfFilterTruth selfFilterTotal(const CampaignResult& r) {
  SimResult::SelfFilterTruth t;
  for (const RunRecord& rec : r.runs) {
    const SimResult::SelfFilterTruth& f = rec.self_filter;
    t.active = t.active || f.active;
    t.robot_points += f.robot_points;
    t.robot_removed += f.robot_removed;
    t.object_points += f.object_points;
    t.object_removed += f.object_removed;
    t.other_points += f.other_points;
    t.other_removed += f.other_removed;
    t.frames += f.frames;
    t.frames_unfiltered += f.frames_unfiltered;
    t.frames_dropped += f.frames_dropped;
  }
  return t;
}


Json optOrNull(const std::optional<double>& v) { return v ? Json(*v) : Json(nullptr); }

std::string num(double v) {
  if (!std::isfinite(v)) return std::isnan(v) ? "nan" : (v > 0 ? "inf" : "-inf");
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v == 0.0 ? 0.0 : v);
  return std::string(buf, r.ptr);
}

std::string fixed(double v, int digits) {
  if (!std::isfinite(v)) return num(v);
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

std::string escape(const std::string& s) {
  std::string o;
  for (char ch : s) {
    switch (ch) {
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '&': o += "&amp;"; break;
      case '"': o += "&quot;"; break;
      default: o += ch;
    }
  }
  return o;
}

std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string o = "\"";
  for (char ch : s) o += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return o + "\"";
}

/// Names of every drawn value, in order of first appearance over the runs.
std::vector<std::string> drawnNames(const CampaignResult& r) {
  std::vector<std::string> names;
  std::set<std::string> seen;
  for (const RunRecord& rec : r.runs) {
    for (const DrawnValue& d : rec.drawn) {
      if (seen.insert(d.name).second) names.push_back(d.name);
    }
  }
  return names;
}

std::string joined(const std::vector<std::string>& v, const char* sep) {
  std::string o;
  for (std::size_t i = 0; i < v.size(); ++i) o += (i ? sep : "") + v[i];
  return o;
}

constexpr RunOutcome kOutcomes[] = {RunOutcome::kGoalReached, RunOutcome::kContact, RunOutcome::kSafeStop, RunOutcome::kBlocked,
                                    RunOutcome::kTimeout};

const char* colour(RunOutcome o) {
  switch (o) {
    case RunOutcome::kGoalReached: return "#2e7d32";
    case RunOutcome::kContact: return "#c62828";
    case RunOutcome::kSafeStop: return "#ef6c00";
    case RunOutcome::kBlocked: return "#6a1b9a";
    case RunOutcome::kTimeout: return "#1565c0";
  }
  return "#000";
}

}  // namespace

std::string campaignSummaryJson(const Campaign& c, const CampaignResult& r) {
  Json runs = Json::array();
  for (const RunRecord& rec : r.runs) {
    Json params = Json::object();
    for (const DrawnValue& d : rec.drawn) params[d.name] = d.text.empty() ? Json(d.number) : Json(d.text);
    runs.push_back({{"index", rec.index},
                    {"params", params},
                    {"outcome", toString(rec.outcome)},
                    {"expected_met", rec.expected_met},
                    {"unmet", rec.unmet},
                    {"contact", rec.contact},
                    {"min_clearance_m", numOrNull(rec.min_clearance_m)},
                    {"min_arm_clearance_m", numOrNull(rec.min_arm_clearance_m)},
                    {"min_arm_clearance_link", rec.min_arm_clearance_link},
                    {"min_skin_distance_m", numOrNull(rec.min_skin_distance_m)},
                    {"time_to_goal_s", optOrNull(rec.time_to_goal_s)},
                    {"time_to_stop_s", optOrNull(rec.time_to_stop_s)},
                    {"final_position_error_m", numOrNull(rec.final_position_error_m)},
                    {"final_orientation_error_rad", numOrNull(rec.final_orientation_error_rad)},
                    {"max_chi_lm", numOrNull(rec.max_chi_lm)},
                    {"stall_events", rec.stall_events},
                    {"qp_fallbacks", rec.qp_fallbacks},
                    {"final_state", rec.final_state},
                    {"hold_reason", rec.hold_reason},
                    {"faults", rec.faults},
                    {"outputs", rec.out_dir.empty() ? Json(nullptr) : Json(rec.out_dir)}});
  }
  Json outcomes = Json::object();
  for (RunOutcome o : kOutcomes) {
    outcomes[toString(o)] = std::count_if(r.runs.begin(), r.runs.end(), [o](const RunRecord& x) { return x.outcome == o; });
  }
  const SimResult::SelfFilterTruth filter = selfFilterTotal(r);
  Json thresholds = {{"expected_met", optOrNull(c.thresholds.expected_met)},
                     {"contact_free", optOrNull(c.thresholds.contact_free)},
                     {"goal_reached", optOrNull(c.thresholds.goal_reached)}};
  const Json j = {{"campaign", r.name},
                  {"base", c.base.name},
                  {"seed", r.seed},
                  {"runs", r.runs.size()},
                  {"expected_met", r.expected_met},
                  {"contact_free", r.contact_free},
                  {"goal_reached", r.goal_reached},
                  {"outcomes", outcomes},
                  {"self_filter", selfFilterJson(filter)},
                  {"thresholds", thresholds},
                  {"passed", r.passed()},
                  {"threshold_failures", r.threshold_failures},
                  {"results", runs}};
  return j.dump(1) + "\n";
}

std::string campaignSummaryCsv(const CampaignResult& r) {
  const std::vector<std::string> names = drawnNames(r);
  std::string o =
      "index,outcome,expected_met,contact,min_clearance_m,time_to_goal_s,time_to_stop_s,final_position_error_m,"
      "final_orientation_error_rad,max_chi_lm,stall_events,qp_fallbacks,final_state,hold_reason";
  for (const std::string& n : names) o += "," + csvField(n);
  o += "\n";
  for (const RunRecord& rec : r.runs) {
    o += std::to_string(rec.index) + "," + toString(rec.outcome) + "," + (rec.expected_met ? "1" : "0") + "," +
         (rec.contact ? "1" : "0") + "," + num(rec.min_clearance_m) + "," + (rec.time_to_goal_s ? num(*rec.time_to_goal_s) : "") +
         "," + (rec.time_to_stop_s ? num(*rec.time_to_stop_s) : "") + "," + num(rec.final_position_error_m) + "," +
         num(rec.final_orientation_error_rad) + "," + num(rec.max_chi_lm) + "," + std::to_string(rec.stall_events) + "," +
         std::to_string(rec.qp_fallbacks) + "," + csvField(rec.final_state) + "," + csvField(rec.hold_reason);
    std::map<std::string, const DrawnValue*> by;
    for (const DrawnValue& d : rec.drawn) by[d.name] = &d;
    for (const std::string& n : names) {
      const auto it = by.find(n);
      o += ",";
      if (it != by.end()) o += it->second->text.empty() ? num(it->second->number) : csvField(it->second->text);
    }
    o += "\n";
  }
  return o;
}

std::string campaignSummaryHtml(const Campaign& c, const CampaignResult& r) {
  const auto n = static_cast<double>(std::max<std::size_t>(1, r.runs.size()));
  std::string h = "<!doctype html>\n<html><head><meta charset=\"utf-8\"><title>campaign " + escape(r.name) +
                  "</title>\n<style>body{font:14px sans-serif;margin:2em;max-width:1100px}table{border-collapse:collapse;margin:1em 0}"
                  "td,th{border:1px solid #ccc;padding:3px 8px;text-align:right}th{background:#f4f4f4}"
                  ".fail{color:#c62828;font-weight:bold}.pass{color:#2e7d32;font-weight:bold}"
                  ".plots{display:flex;flex-wrap:wrap;gap:12px}svg{border:1px solid #ddd;background:#fff}</style></head><body>\n";
  h += "<h1>Campaign " + escape(r.name) + "</h1>\n<p>" + escape(c.description) + "</p>\n";
  h += "<p>Base scenario <code>" + escape(c.base.name) + "</code>, seed " + std::to_string(r.seed) + ", " +
       std::to_string(r.runs.size()) + " runs: " +
       (r.passed() ? "<span class=\"pass\">PASSED</span>" : "<span class=\"fail\">FAILED</span>") + "</p>\n";
  for (const std::string& f : r.threshold_failures) h += "<p class=\"fail\">" + escape(f) + "</p>\n";

  h += "<table><tr><th>measure</th><th>runs</th><th>share</th><th>required</th></tr>\n";
  const auto line = [&](const char* what, int count, const std::optional<double>& want) {
    h += std::string("<tr><td style=\"text-align:left\">") + what + "</td><td>" + std::to_string(count) + "</td><td>" +
         fixed(100.0 * count / n, 1) + " %</td><td>" + (want ? fixed(100.0 * *want, 1) + " %" : "") + "</td></tr>\n";
  };
  line("expected outcome met", r.expected_met, c.thresholds.expected_met);
  line("no contact (clearance &gt; 0)", r.contact_free, c.thresholds.contact_free);
  line("goal reached", r.goal_reached, c.thresholds.goal_reached);
  for (RunOutcome o : kOutcomes) {
    const int k = static_cast<int>(std::count_if(r.runs.begin(), r.runs.end(), [o](const RunRecord& x) { return x.outcome == o; }));
    h += std::string("<tr><td style=\"text-align:left;color:") + colour(o) + "\">outcome " + toString(o) + "</td><td>" +
         std::to_string(k) + "</td><td>" + fixed(100.0 * k / n, 1) + " %</td><td></td></tr>\n";
  }
  h += "</table>\n";
  if (const SimResult::SelfFilterTruth f = selfFilterTotal(r); f.active) {
    const auto pct = [](std::uint64_t a, std::uint64_t b) { return b > 0 ? fixed(100.0 * static_cast<double>(a) / static_cast<double>(b), 2) + " %" : std::string("-"); };
    h += "<h2>Self-filter (all runs)</h2>\n<table><tr><th>points the camera saw of</th><th>points</th><th>removed</th></tr>\n";
    h += "<tr><td style=\"text-align:left\">the robot</td><td>" + std::to_string(f.robot_points) + "</td><td>" + pct(f.robot_removed, f.robot_points) + "</td></tr>\n";
    h += "<tr><td style=\"text-align:left\">the object</td><td>" + std::to_string(f.object_points) + "</td><td>" + pct(f.object_removed, f.object_points) + "</td></tr>\n";
    h += "<tr><td style=\"text-align:left\">the rest</td><td>" + std::to_string(f.other_points) + "</td><td>" + pct(f.other_removed, f.other_points) + "</td></tr>\n";
    h += "</table>\n<p>" + std::to_string(f.frames) + " frames filtered, " + std::to_string(f.frames_unfiltered) +
         " passed whole before the first joint state, " + std::to_string(f.frames_dropped) + " dropped.</p>\n";
  }

  // One scatter per drawn numeric value: x the value, y the run's minimum clearance.
  h += "<h2>Outcome against each drawn value</h2>\n<p>y: ground-truth minimum clearance (m, clipped to "
       "[-0.05, 0.15]); colour: outcome (";
  for (RunOutcome o : kOutcomes) h += std::string("<span style=\"color:") + colour(o) + "\">" + toString(o) + "</span> ";
  h += ")</p>\n<div class=\"plots\">\n";
  for (const std::string& name : drawnNames(r)) {
    double lo = 1e300, hi = -1e300;
    bool numeric = true;
    for (const RunRecord& rec : r.runs) {
      for (const DrawnValue& d : rec.drawn) {
        if (d.name != name) continue;
        numeric = numeric && d.text.empty();
        lo = std::min(lo, d.number);
        hi = std::max(hi, d.number);
      }
    }
    if (!numeric || !(hi >= lo)) continue;
    if (hi - lo < 1e-12) hi = lo + 1.0;
    const double W = 320, H = 200, m = 34;
    h += "<svg width=\"320\" height=\"200\" viewBox=\"0 0 320 200\"><text x=\"160\" y=\"14\" text-anchor=\"middle\">" +
         escape(name) + "</text>";
    const double y0 = H - m - (0.0 + 0.05) / 0.2 * (H - 2 * m);
    h += "<line x1=\"" + num(m) + "\" x2=\"" + num(W - 8) + "\" y1=\"" + fixed(y0, 1) + "\" y2=\"" + fixed(y0, 1) +
         "\" stroke=\"#c62828\" stroke-dasharray=\"3,3\"/>";
    h += "<text x=\"" + num(m) + "\" y=\"" + num(H - 8) + "\" font-size=\"10\">" + fixed(lo, 3) + "</text><text x=\"" +
         num(W - 8) + "\" y=\"" + num(H - 8) + "\" font-size=\"10\" text-anchor=\"end\">" + fixed(hi, 3) + "</text>";
    for (const RunRecord& rec : r.runs) {
      for (const DrawnValue& d : rec.drawn) {
        if (d.name != name) continue;
        const double x = m + (d.number - lo) / (hi - lo) * (W - m - 8);
        const double yc = std::clamp(std::isfinite(rec.min_clearance_m) ? rec.min_clearance_m : 0.15, -0.05, 0.15);
        const double y = H - m - (yc + 0.05) / 0.2 * (H - 2 * m);
        h += "<circle cx=\"" + fixed(x, 1) + "\" cy=\"" + fixed(y, 1) + "\" r=\"3\" fill=\"" + colour(rec.outcome) +
             "\"><title>run " + std::to_string(rec.index) + ": " + toString(rec.outcome) + "</title></circle>";
      }
    }
    h += "</svg>\n";
  }
  h += "</div>\n";

  // Failed runs (with their outputs) and the slowest successful ones.
  std::vector<const RunRecord*> failed, slow;
  for (const RunRecord& rec : r.runs) {
    if (!rec.expected_met) {
      failed.push_back(&rec);
    } else if (rec.time_to_goal_s) {
      slow.push_back(&rec);
    }
  }
  std::stable_sort(slow.begin(), slow.end(), [](const RunRecord* a, const RunRecord* b) { return *a->time_to_goal_s > *b->time_to_goal_s; });
  if (slow.size() > 10) slow.resize(10);
  const auto table = [&](const char* title, const std::vector<const RunRecord*>& rows) {
    h += std::string("<h2>") + title + "</h2>\n<table><tr><th>run</th><th>outcome</th><th>clearance m</th><th>time to goal s</th>"
                                      "<th>final error m</th><th>max |chi_lm|</th><th>stalls</th><th>why</th><th>drawn</th></tr>\n";
    for (const RunRecord* rec : rows) {
      std::vector<std::string> params;
      for (const DrawnValue& d : rec->drawn) params.push_back(d.name + "=" + (d.text.empty() ? fixed(d.number, 3) : d.text));
      const std::string idx = std::to_string(rec->index);
      h += "<tr><td>" + (rec->out_dir.empty() ? idx : "<a href=\"" + escape(rec->out_dir) + "/report.html\">" + idx + "</a>") +
           "</td><td style=\"color:" + colour(rec->outcome) + "\">" + toString(rec->outcome) + "</td><td>" +
           fixed(rec->min_clearance_m, 4) + "</td><td>" + (rec->time_to_goal_s ? fixed(*rec->time_to_goal_s, 2) : "") +
           "</td><td>" + fixed(rec->final_position_error_m, 4) + "</td><td>" + fixed(rec->max_chi_lm, 2) + "</td><td>" +
           std::to_string(rec->stall_events) + "</td><td style=\"text-align:left\">" +
           escape(joined(rec->unmet, "; ") + (rec->hold_reason.empty() ? "" : " [hold: " + rec->hold_reason + "]")) +
           "</td><td style=\"text-align:left;font-size:11px\">" + escape(joined(params, ", ")) + "</td></tr>\n";
    }
    h += "</table>\n";
  };
  table("Runs that missed their expected outcome", failed);
  table("Slowest runs that met it", slow);
  h += "</body></html>\n";
  return h;
}

}  // namespace ramo::sim
