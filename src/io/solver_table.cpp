// The solver table as text and JSON (see solver_table.hpp).
#include "io/solver_table.hpp"

#include <algorithm>
#include <sstream>

namespace quasar::io {
namespace {

std::vector<std::string> objective_names(const synth::SolverRow& row) {
  std::vector<std::string> out;
  for (const auto& e : settings::Table<settings::Objective>::entries)
    if (row.objectives.contains(e.value)) out.emplace_back(e.name);
  return out;
}

std::string joined(const std::vector<std::string>& items, const char* sep) {
  std::string out;
  for (const auto& s : items) out += (out.empty() ? "" : sep) + s;
  return out;
}

}  // namespace

std::vector<std::string> solver_flags(const synth::SolverRow& row) {
  std::vector<std::string> f{"--engine", settings::name(row.engine), "--algorithm",
                             settings::name(row.algorithm)};
  if (row.store) {
    f.emplace_back("--explicit-store");
    f.emplace_back(settings::name(*row.store));
  }
  return f;
}

nlohmann::json solver_table_json() {
  using nlohmann::json;
  json rows = json::array();
  for (const auto& r : synth::solver_rows()) {
    rows.push_back({
        {"name", r.name},
        {"engine", settings::name(r.engine)},
        {"algorithm", settings::name(r.algorithm)},
        {"store", r.store ? json(settings::name(*r.store)) : json(nullptr)},
        {"objectives", objective_names(r)},
        {"default", r.is_default},
        {"fastest", r.fastest},
        {"product", {{"default", settings::name(r.default_domain)}, {"choosable", r.takes_domain}}},
        {"needs_game", r.needs_game},
        {"budget", r.takes_budget},
        {"iterations", r.iterations ? json(r.iterations) : json(nullptr)},
        {"summary", r.summary},
        {"flags", solver_flags(r)},
    });
  }
  return {{"format", kEnginesFormat}, {"engines", rows}};
}

std::string algorithm_help() {
  std::string out;
  for (const auto& e : settings::Table<settings::Engine>::entries) {
    std::vector<std::string> algorithms;
    for (const auto& a : settings::Table<settings::Algorithm>::entries) {
      std::vector<std::string> objectives;
      for (const auto& r : synth::solver_rows())
        if (r.engine == e.value && r.algorithm == a.value)
          for (const auto& o : objective_names(r))
            if (std::find(objectives.begin(), objectives.end(), o) == objectives.end())
              objectives.push_back(o);
      if (!objectives.empty())
        algorithms.push_back(std::string(a.name) + " (" + joined(objectives, ", ") + ")");
    }
    if (algorithms.empty()) continue;  // auto: no rows of its own
    out += (out.empty() ? "" : "; ") + std::string(e.name) + ": " + joined(algorithms, " | ");
  }
  // The defaults that are not vi (quasar solve --list-engines marks every default row).
  std::vector<std::string> defaults;
  for (const auto& r : synth::solver_rows())
    if (r.is_default && r.algorithm != settings::Algorithm::vi)
      defaults.push_back(joined(objective_names(r), ", ") + " on the " + settings::name(r.engine) +
                         " engine: " + settings::name(r.algorithm));
  out += ". Default vi";
  if (!defaults.empty()) out += " (" + joined(defaults, "; ") + ")";
  return out + "; the table: --list-engines";
}

std::string solver_table_text() {
  std::ostringstream os;
  for (const auto& r : synth::solver_rows()) {
    os << r.name << (r.is_default ? " (default)" : "") << "\n";
    os << "  " << r.summary << "\n";
    os << "  objectives: " << joined(objective_names(r), ", ") << "\n";
    os << "  flags:      " << joined(solver_flags(r), " ") << "\n";
    os << "  product:    " << settings::name(r.default_domain)
       << (r.takes_domain ? " (--product full | reachable)" : " (its own)") << "\n";
    os << "  iterations: " << (r.iterations ? r.iterations : "none") << "\n";
  }
  return os.str();
}

}  // namespace quasar::io
