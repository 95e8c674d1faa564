// The problem file of `ramo qp solve` (qp_json.hpp, docs/qp.md).
#include "qp_json.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "ramo/config/error.hpp"

namespace ramo::cli {
namespace {

using Problem = QpFileProblem;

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
  if (n > static_cast<std::size_t>(kQpFileMaxVariables))
    throw BadInput{"capacity exceeded: " + std::to_string(n) + " variables, at most " +
                   std::to_string(kQpFileMaxVariables)};
  if (m > static_cast<std::size_t>(kQpFileMaxRows))
    throw BadInput{"capacity exceeded: " + std::to_string(m) + " rows in A, at most " + std::to_string(kQpFileMaxRows)};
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

/// 1-based line of byte `byte` (nlohmann counts from 1; 0 = unknown) of `text`.
int lineAt(const std::string& text, std::size_t byte) {
  if (byte == 0) return 0;
  const std::size_t end = std::min(byte - 1, text.size());
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(end), '\n'));
}

}  // namespace

void readQpProblem(const std::string& text, const std::string& file, QpFileProblem& p) {
  try {
    const nlohmann::json doc = parseUnique(text);
    parseProblem(doc, p);
  } catch (const nlohmann::json::parse_error& e) {  // syntax errors, number overflow (1e999)
    throw config::ConfigError(file, lineAt(text, e.byte), std::string("invalid JSON: ") + e.what());
  } catch (const nlohmann::json::exception& e) {
    throw config::ConfigError(file, 0, std::string("invalid JSON: ") + e.what());
  } catch (const BadInput& e) {
    throw config::ConfigError(file, 0, e.what);
  }
}

}  // namespace ramo::cli
