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
#include "ramo/config/error.hpp"
#include "ramo/config/file_check.hpp"
#include "ramo/core/qp/qp.hpp"

namespace ramo::cli {
namespace {

constexpr int kN = 64;
constexpr int kM = 128;
using Problem = qp::QpProblem<kN, kM>;

struct QpOptions {
  std::string file;
  int max_iterations = 1000;
};

struct BadInput {
  std::string what;
};

double number(const nlohmann::json& v, const std::string& where) {
  if (!v.is_number()) throw BadInput{where + " is not a number"};
  const double d = v.get<double>();
  if (!std::isfinite(d)) throw BadInput{where + " is not finite"};
  return d;
}

// A bound: a number or null (= no bound on that side, returned as `none`).
double bound(const nlohmann::json& v, const std::string& where, double none) {
  if (v.is_null()) return none;
  return number(v, where);
}

const nlohmann::json* member(const nlohmann::json& doc, const char* key) {
  const auto it = doc.find(key);
  return it == doc.end() ? nullptr : &*it;
}

std::size_t arrayLength(const nlohmann::json& v, const std::string& where) {
  if (!v.is_array()) throw BadInput{where + " is not an array"};
  return v.size();
}

std::string at(const char* key, std::size_t i) { return std::string(key) + "[" + std::to_string(i) + "]"; }

void parseProblem(const nlohmann::json& doc, Problem& p) {
  if (!doc.is_object()) throw BadInput{"the top level is not a JSON object"};
  for (const auto& [key, value] : doc.items()) {
    (void)value;
    if (key != "H" && key != "g" && key != "A" && key != "lbA" && key != "ubA" && key != "lb" && key != "ub")
      throw BadInput{"unknown key \"" + key + "\" (expected H, g, A, lbA, ubA, lb, ub)"};
  }
  const nlohmann::json* H = member(doc, "H");
  if (H == nullptr) throw BadInput{"\"H\" is missing (the Hessian is required)"};
  const std::size_t n = arrayLength(*H, "H");
  std::size_t m = 0;
  const nlohmann::json* A = member(doc, "A");
  if (A != nullptr) m = arrayLength(*A, "A");
  if (n > static_cast<std::size_t>(kN))
    throw BadInput{"capacity exceeded: " + std::to_string(n) + " variables, at most " + std::to_string(kN)};
  if (m > static_cast<std::size_t>(kM))
    throw BadInput{"capacity exceeded: " + std::to_string(m) + " rows in A, at most " + std::to_string(kM)};
  (void)p.resize(static_cast<int>(n), static_cast<int>(m));
  const auto idx = [](std::size_t i) { return static_cast<Eigen::Index>(i); };
  double hmax = 0.0;
  for (std::size_t r = 0; r < n; ++r) {
    const nlohmann::json& row = (*H)[r];
    if (arrayLength(row, at("H", r)) != n)
      throw BadInput{"H is not square: H has " + std::to_string(n) + " rows but H[" + std::to_string(r) + "] has " +
                     std::to_string(row.size()) + " entries"};
    for (std::size_t c = 0; c < n; ++c) {
      p.H(idx(r), idx(c)) = number(row[c], at("H", r) + "[" + std::to_string(c) + "]");
      hmax = std::max(hmax, std::abs(p.H(idx(r), idx(c))));
    }
  }
  for (std::size_t r = 0; r < n; ++r)
    for (std::size_t c = 0; c < r; ++c)
      if (std::abs(p.H(idx(r), idx(c)) - p.H(idx(c), idx(r))) > 1e-9 * (1.0 + hmax))
        throw BadInput{"H is not symmetric: H[" + std::to_string(r) + "][" + std::to_string(c) + "] != H[" +
                       std::to_string(c) + "][" + std::to_string(r) + "]"};
  const auto vector = [&](const char* key, std::size_t len, const char* len_of, auto&& set) {
    const nlohmann::json* v = member(doc, key);
    if (v == nullptr) return;
    if (arrayLength(*v, key) != len)
      throw BadInput{std::string(key) + " has " + std::to_string(v->size()) + " entries, expected " +
                     std::to_string(len) + " (" + len_of + ")"};
    for (std::size_t i = 0; i < len; ++i) set(i, (*v)[i], at(key, i));
  };
  vector("g", n, "the size of H", [&](std::size_t i, const nlohmann::json& v, const std::string& w) {
    p.g[idx(i)] = number(v, w);
  });
  vector("lb", n, "the size of H", [&](std::size_t i, const nlohmann::json& v, const std::string& w) {
    p.lb[idx(i)] = bound(v, w, -qp::kInf);
  });
  vector("ub", n, "the size of H", [&](std::size_t i, const nlohmann::json& v, const std::string& w) {
    p.ub[idx(i)] = bound(v, w, qp::kInf);
  });
  if (A == nullptr && (member(doc, "lbA") != nullptr || member(doc, "ubA") != nullptr)) {
    const nlohmann::json* l = member(doc, "lbA");
    const nlohmann::json* u = member(doc, "ubA");
    if ((l != nullptr && !(l->is_array() && l->empty())) || (u != nullptr && !(u->is_array() && u->empty())))
      throw BadInput{"lbA/ubA given without A"};
  }
  for (std::size_t r = 0; r < m; ++r) {
    const nlohmann::json& row = (*A)[r];
    if (arrayLength(row, at("A", r)) != n)
      throw BadInput{"A[" + std::to_string(r) + "] has " + std::to_string(row.size()) + " entries, expected " +
                     std::to_string(n) + " (the size of H)"};
    for (std::size_t c = 0; c < n; ++c) p.A(idx(r), idx(c)) = number(row[c], at("A", r) + "[" + std::to_string(c) + "]");
  }
  vector("lbA", m, "the rows of A", [&](std::size_t i, const nlohmann::json& v, const std::string& w) {
    p.lbA[idx(i)] = bound(v, w, -qp::kInf);
  });
  vector("ubA", m, "the rows of A", [&](std::size_t i, const nlohmann::json& v, const std::string& w) {
    p.ubA[idx(i)] = bound(v, w, qp::kInf);
  });
}

/// JSON text -> document; a key given twice in one object is refused (nlohmann keeps the
/// last silently, so "H" twice would solve another problem than the one a reader sees).
nlohmann::json parseUnique(const std::string& text) {
  std::vector<std::vector<std::string>> keys;  // the keys seen so far, per open object
  return nlohmann::json::parse(text, [&keys](int, nlohmann::json::parse_event_t ev, nlohmann::json& v) {
    using E = nlohmann::json::parse_event_t;
    if (ev == E::object_start) keys.emplace_back();
    if (ev == E::object_end && !keys.empty()) keys.pop_back();
    if (ev == E::key && !keys.empty()) {
      const std::string k = v.get<std::string>();
      for (const std::string& seen : keys.back()) {
        if (seen == k) throw BadInput{"key \"" + k + "\" given twice in one object"};
      }
      keys.back().push_back(k);
    }
    return true;
  });
}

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
    const nlohmann::json doc = parseUnique(text);
    parseProblem(doc, *p);
  } catch (const nlohmann::json::exception& e) {  // syntax errors, number overflow (1e999)
    std::cerr << "ramo qp solve: " << o.file << ": invalid JSON: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const BadInput& e) {
    std::cerr << "ramo qp solve: " << o.file << ": " << e.what << "\n";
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
