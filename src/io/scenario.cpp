// Scenario files (JSON): see scenario.hpp for the keys.
#include "io/scenario.hpp"

#include <dlfcn.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "common/error.hpp"
#include "common/files.hpp"
#include "common/text.hpp"
#include "game/arena.hpp"
#include "io/json_text.hpp"
#include "synth/regret.hpp"

#ifndef QUASAR_DOMAINS_DIR
#define QUASAR_DOMAINS_DIR "domains"
#endif

namespace quasar::io {
namespace {

using nlohmann::json;

[[noreturn]] void bad(const std::string& source, const std::string& msg) {
  throw Error(ErrorKind::input, SourceLoc{source, 0, 0}, msg);
}

std::string resolve(const std::string& base, const std::string& p) {
  namespace fs = std::filesystem;
  const fs::path path(p);
  if (path.is_absolute() || base.empty()) return path.lexically_normal().string();
  return (fs::path(base) / path).lexically_normal().string();
}

std::string get_string(const json& j, const char* key, const std::string& source) {
  if (!j.at(key).is_string()) bad(source, std::string("\"") + key + "\" must be a string");
  return j.at(key).get<std::string>();
}

std::vector<std::string> get_strings(const json& j, const char* key, const std::string& source) {
  const json& v = j.at(key);
  if (v.is_string()) return {v.get<std::string>()};
  if (!v.is_array()) bad(source, std::string("\"") + key + "\" must be a string or a list");
  std::vector<std::string> out;
  for (const auto& e : v) {
    if (!e.is_string()) bad(source, std::string("\"") + key + "\" must list strings");
    out.push_back(e.get<std::string>());
  }
  return out;
}

bool get_bool(const json& j, const char* key, const std::string& source) {
  if (!j.at(key).is_boolean()) bad(source, std::string("\"") + key + "\" must be true or false");
  return j.at(key).get<bool>();
}

/// An integer in [lo, hi]; a float is accepted only if it is integral (3.0), never rounded.
std::int64_t get_int(const json& v, const std::string& key, std::int64_t lo, std::int64_t hi,
                     const std::string& source) {
  const std::string range =
      "\"" + key + "\" must be an integer from " + std::to_string(lo) + " to " + std::to_string(hi);
  if (v.is_number_unsigned()) {
    const auto u = v.get<std::uint64_t>();
    if (u > std::uint64_t(hi)) bad(source, range + " (got " + std::to_string(u) + ")");
    return std::int64_t(u);
  }
  if (v.is_number_integer()) {
    const auto i = v.get<std::int64_t>();
    if (i < lo || i > hi) bad(source, range + " (got " + std::to_string(i) + ")");
    return i;
  }
  if (v.is_number_float()) {
    const double d = v.get<double>();
    if (std::isfinite(d) && std::floor(d) == d && d >= double(lo) && d <= double(hi) &&
        d < 9.2e18 && d > -9.2e18)
      return std::int64_t(d);
    bad(source, range + " (got " + v.dump() + ")");
  }
  bad(source, range + " (got " + v.type_name() + std::string(")"));
}

/// A number that converts to double exactly (an integer above 2^53 may not: rejected).
double get_exact_number(const json& v, const std::string& key, const std::string& source) {
  if (v.is_number_unsigned() || v.is_number_integer()) {
    const bool neg = v.is_number_integer() && v.get<std::int64_t>() < 0;
    const double d = neg ? double(v.get<std::int64_t>()) : double(v.get<std::uint64_t>());
    const bool exact = neg ? (d >= -9.2e18 && std::int64_t(d) == v.get<std::int64_t>())
                           : (d < 1.8e19 && std::uint64_t(d) == v.get<std::uint64_t>());
    if (!exact)
      bad(source, "\"" + key + "\": " + v.dump() +
                      " is not exactly representable (use a smaller value or a power of two)");
    return d;
  }
  if (v.is_number_float() && std::isfinite(v.get<double>())) return v.get<double>();
  bad(source, "\"" + key + "\" must be a number (got " + v.type_name() + std::string(")"));
}

template <class F>
auto as_usage_input(const std::string& source, F&& f) {
  try {
    return f();
  } catch (const Error& e) {
    if (e.kind() == ErrorKind::usage) bad(source, e.message());
    throw;
  }
}

}  // namespace

synth::Objective parse_objective(const std::string& s) {
  return settings::parse<synth::Objective>(s);
}
synth::Engine parse_engine(const std::string& s) {
  return settings::parse<synth::Engine>(s);
}
synth::TrMode parse_tr(const std::string& s) {
  return settings::parse<synth::TrMode>(s);
}
Algorithm parse_algorithm(const std::string& s) {
  return settings::parse<Algorithm>(s);
}
const char* to_string(synth::Objective o) {
  return settings::name(o);
}
const char* to_string(synth::Engine e) {
  return settings::name(e);
}
const char* to_string(synth::TrMode t) {
  return settings::name(t);
}
const char* to_string(Algorithm a) {
  return settings::name(a);
}

namespace {

constexpr int kMaxJsonDepth = 32;

/// Where each object key of a JSON text is ("human.prefixes" -> line, column), found by a
/// scan before the real parse: nlohmann keeps the last of two equal keys and forgets
/// positions, and a scenario must name file:line:column for a duplicate or unknown key.
using KeyPositions = std::map<std::string, std::pair<int, int>>;

struct ScanFrame {
  bool object = false;
  bool expect_key = false;
  std::string path;  ///< "" at the top level, "human." inside "human", "x[]." in arrays
  std::string last_key;
  std::set<std::string> keys;
};

/// The key as JSON reads it (escapes decoded); the raw text if it is malformed (the real
/// parse reports that).
std::string decode_key(const std::string& raw) {
  try {
    return nlohmann::json::parse("\"" + raw + "\"").get<std::string>();
  } catch (const nlohmann::json::exception&) {
    return raw;
  }
}

KeyPositions scan_json(const std::string& text, const std::string& source_name) {
  KeyPositions where;
  std::vector<ScanFrame> stack;
  int line = 1, col = 1, key_line = 0, key_col = 0;
  bool in_string = false, escaped = false;
  std::string raw;
  for (char c : text) {
    if (in_string) {
      if (escaped) {
        escaped = false;
        raw += c;
      } else if (c == '\\') {
        escaped = true;
        raw += c;
      } else if (c == '"') {
        in_string = false;
        if (!stack.empty() && stack.back().object && stack.back().expect_key) {
          ScanFrame& f = stack.back();
          const std::string key = decode_key(raw);
          if (!f.keys.insert(key).second)
            throw Error(
                ErrorKind::input, SourceLoc{source_name, key_line, key_col},
                "duplicate key \"" + f.path + key + "\" (each key may appear once in an object)");
          where.emplace(f.path + key, std::make_pair(key_line, key_col));
          f.last_key = key;
          f.expect_key = false;
        }
      } else {
        raw += c;
      }
    } else if (c == '"') {
      in_string = true;
      raw.clear();
      key_line = line;
      key_col = col;
    } else if (c == '[' || c == '{') {
      if (static_cast<int>(stack.size()) + 1 > kMaxJsonDepth)
        throw Error(ErrorKind::input, SourceLoc{source_name, line, col},
                    "JSON nested deeper than " + std::to_string(kMaxJsonDepth) + " levels");
      ScanFrame f;
      f.object = c == '{';
      f.expect_key = f.object;
      if (!stack.empty())
        f.path = stack.back().path + (stack.back().object ? stack.back().last_key : "[]") + ".";
      stack.push_back(std::move(f));
    } else if (c == ']' || c == '}') {
      if (!stack.empty()) stack.pop_back();
    } else if (c == ',' && !stack.empty() && stack.back().object) {
      stack.back().expect_key = true;
    }
    if (c == '\n') {
      ++line;
      col = 1;
    } else {
      ++col;
    }
  }
  return where;
}

/// " (did you mean \"k\"?)" for the closest of `known`, if it is close.
std::string did_you_mean(const std::string& key, const std::set<std::string>& known) {
  const std::string* best = nullptr;
  std::size_t best_d = 0;
  for (const auto& k : known) {
    const std::size_t d = edit_distance(key, k);
    if (!best || d < best_d) {
      best = &k;
      best_d = d;
    }
  }
  const std::size_t limit = std::max<std::size_t>(2, key.size() / 3);
  return best && best_d <= limit ? " (did you mean \"" + *best + "\"?)" : "";
}

/// Error(input) at the key's position (when the scan found it), else naming the file only.
[[noreturn]] void bad_key(const std::string& source, const KeyPositions& where,
                          const std::string& key, const std::string& msg) {
  const auto it = where.find(key);
  if (it == where.end()) bad(source, msg);
  throw Error(ErrorKind::input, SourceLoc{source, it->second.first, it->second.second}, msg);
}

/// Every key of object `j` (at `path`, "human.") must be one of `known`.
void check_keys(const json& j, const std::set<std::string>& known, const std::string& path,
                const std::string& source, const KeyPositions& where) {
  for (auto it = j.begin(); it != j.end(); ++it)
    if (!known.count(it.key()))
      bad_key(source, where, path + it.key(),
              "unknown scenario key \"" + path + it.key() + "\"" + did_you_mean(it.key(), known));
}

}  // namespace

std::string domains_dir() {
  namespace fs = std::filesystem;
  if (const char* env = std::getenv("QUASAR_DOMAINS_DIR"); env && *env) return env;
  // The file that holds this function: the quasar executable, libquasar.so, or a program
  // linked with the static libquasar. An installed copy finds the domains installed beside
  // it (<prefix>/share/quasar/domains, a few levels above bin/, lib/ or a Python package);
  // a build tree (no such folder above it) uses its source tree's.
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&domains_dir), &info) != 0 && info.dli_fname) {
    std::error_code ec;
    fs::path dir = fs::weakly_canonical(fs::path(info.dli_fname), ec).parent_path();
    for (int up = 0; up < 5 && !ec && !dir.empty(); ++up, dir = dir.parent_path()) {
      const fs::path cand = dir / "share" / "quasar" / "domains";
      std::error_code missing;  // not found is not an error here
      if (fs::is_regular_file(cand / "franka-hri.pddl", missing)) return cand.string();
      if (dir == dir.parent_path()) break;
    }
  }
  return QUASAR_DOMAINS_DIR;
}

std::string default_domain(const std::string& turns) {
  return domains_dir() +
         (turns == "alternating" ? "/franka-hri-alternating.pddl" : "/franka-hri.pddl");
}

namespace {

/// A number or a string ("1/3"), read exactly as a Rational.
Rational exact_rational(const json& v, const std::string& key, const std::string& source) {
  if (!v.is_number() && !v.is_string())
    bad(source, "\"" + key + "\" must be a number or a string such as \"1/3\"");
  // A JSON number prints as its shortest decimal ("0.1"), parsed exactly.
  const std::string text = v.is_string() ? v.get<std::string>() : v.dump();
  return as_usage_input(source, [&] { return Rational::parse(text, "\"" + key + "\""); });
}

void read_human_model(const json& j, Scenario& sc, const std::string& source) {
  if (j.contains("human_model")) {
    const std::string m = get_string(j, "human_model", source);
    sc.human_model =
        as_usage_input(source, [&] { return settings::parse<settings::HumanModel>(m); });
  }
  if (j.contains("intervention_probability"))
    sc.intervention_probability =
        exact_rational(j["intervention_probability"], "intervention_probability", source);
  if (j.contains("human_weights")) {
    if (!j["human_weights"].is_object())
      bad(source, "\"human_weights\" must be an object {\"action\": weight}");
    for (auto it = j["human_weights"].begin(); it != j["human_weights"].end(); ++it) {
      std::string name = it.key();
      for (char& c : name) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
      sc.human_weights[name] = exact_rational(it.value(), "human_weights." + it.key(), source);
    }
  }
}

/// The solver keys: objective, engine, tr, algorithm, ltlf_backend, empty_trace, product,
/// explicit_store, budget, reg_factor.
void read_solver_keys(const json& j, Scenario& sc, const std::string& source_name) {
  as_usage_input(source_name, [&] {
    if (j.contains("objective"))
      sc.objective = parse_objective(get_string(j, "objective", source_name));
    if (j.contains("engine")) sc.engine = parse_engine(get_string(j, "engine", source_name));
    if (j.contains("tr")) sc.tr = parse_tr(get_string(j, "tr", source_name));
    if (j.contains("algorithm"))
      sc.algorithm = parse_algorithm(get_string(j, "algorithm", source_name));
    return 0;
  });
  if (j.contains("ltlf_backend")) sc.ltlf_backend = get_string(j, "ltlf_backend", source_name);
  if (j.contains("empty_trace")) {
    sc.empty_trace = get_string(j, "empty_trace", source_name);
    if (sc.empty_trace != "accept" && sc.empty_trace != "reject")
      bad(source_name, "\"empty_trace\" must be \"accept\" or \"reject\"");
  }
  if (j.contains("product")) {
    const std::string p = get_string(j, "product", source_name);
    sc.product =
        as_usage_input(source_name, [&] { return settings::parse<settings::ProductDomain>(p); });
  }
  if (j.contains("explicit_store")) {
    const std::string st = get_string(j, "explicit_store", source_name);
    sc.explicit_store =
        as_usage_input(source_name, [&] { return settings::parse<settings::ExplicitStore>(st); });
  }
  as_usage_input(source_name, [&] {
    synth::check_budget_or_factor(j.contains("budget"), j.contains("reg_factor"), "\"budget\"",
                                  "\"reg_factor\"");
    return 0;
  });
  if (j.contains("budget")) {
    sc.budget = get_int(j["budget"], "budget", 0, kMaxBudget, source_name);
    sc.budget_name = "\"budget\" (" + source_name + ")";
  }
  if (j.contains("reg_factor")) {
    const json& f = j["reg_factor"];
    // A JSON number prints as its shortest decimal ("1.25"), parsed exactly.
    sc.reg_factor = f.is_string() ? f.get<std::string>() : f.dump();
    as_usage_input(source_name,
                   [&] { return synth::parse_reg_factor(sc.reg_factor, "\"reg_factor\""); });
  }
}

/// "expect" (the reference numbers) and "labels".
void read_expect_and_labels(const json& j, Scenario& sc, const std::string& source_name,
                            const KeyPositions& where) {
  if (j.contains("expect")) {
    const json& e = j["expect"];
    if (!e.is_object()) bad(source_name, "\"expect\" must be an object");
    check_keys(e, {"min_budget", "budget", "value", "iterations"}, "expect.", source_name, where);
    if (e.contains("min_budget"))
      sc.expect_min_budget =
          get_int(e["min_budget"], "expect.min_budget", 0, INT64_MAX - 2, source_name);
    if (e.contains("budget"))
      sc.expect_budget = get_int(e["budget"], "expect.budget", 0, INT64_MAX - 2, source_name);
    if (e.contains("value"))
      sc.expect_value = e["value"].is_null()
                            ? -1
                            : get_int(e["value"], "expect.value", 0, INT64_MAX - 2, source_name);
    if (e.contains("iterations"))
      sc.expect_iterations =
          std::uint32_t(get_int(e["iterations"], "expect.iterations", 0, UINT32_MAX, source_name));
  }
  if (j.contains("labels")) {
    if (!j["labels"].is_object()) bad(source_name, "\"labels\" must be an object");
    for (auto it = j["labels"].begin(); it != j["labels"].end(); ++it) {
      if (!it.value().is_string())
        bad(source_name, "label of \"" + it.key() + "\" must be a string");
      sc.labels[it.key()] = it.value().get<std::string>();
    }
  }
}

}  // namespace

Scenario parse_scenario(const std::string& text, const std::string& base_dir,
                        const std::string& source_name) {
  const KeyPositions where = scan_json(text, source_name);
  const json j = parse_json_text(text, source_name);
  if (!j.is_object()) bad(source_name, "a scenario must be a JSON object");
  static const std::set<std::string> known = {"name",
                                              "domain",
                                              "problem",
                                              "task",
                                              "aliases",
                                              "alias_pij",
                                              "human",
                                              "turns",
                                              "human_bound",
                                              "weight",
                                              "facts",
                                              "set",
                                              "unit_costs",
                                              "objective",
                                              "engine",
                                              "tr",
                                              "algorithm",
                                              "ltlf_backend",
                                              "product",
                                              "expect",
                                              "comment",
                                              "reference",
                                              "budget",
                                              "reg_factor",
                                              "empty_trace",
                                              "explicit_store",
                                              "labels",
                                              "human_model",
                                              "intervention_probability",
                                              "human_weights"};
  check_keys(j, known, "", source_name, where);

  Scenario sc;
  sc.source = source_name;
  try {
    if (j.contains("name")) sc.name = get_string(j, "name", source_name);
    for (const char* k : {"problem", "task"})
      if (!j.contains(k)) bad(source_name, std::string("missing \"") + k + "\"");
    if (j.contains("domain")) {
      // "" would resolve to the scenario's folder, or to the default domain: neither is
      // what an empty value says. Leave the key out for the default.
      const std::string d = get_string(j, "domain", source_name);
      if (d.empty())
        bad_key(source_name, where, "domain",
                "\"domain\" is empty (leave the key out for the default domain)");
      sc.domain = resolve(base_dir, d);
    }
    sc.problem = resolve(base_dir, get_string(j, "problem", source_name));
    sc.task = get_string(j, "task", source_name);
    if (j.contains("aliases")) {
      if (!j["aliases"].is_object()) bad(source_name, "\"aliases\" must be an object");
      for (auto it = j["aliases"].begin(); it != j["aliases"].end(); ++it) {
        if (!it.value().is_string())
          bad(source_name, "alias \"" + it.key() + "\" must name an atom");
        as_usage_input(source_name, [&] {
          game::check_alias_name(it.key());
          return 0;
        });
        std::string name = it.key();
        for (char& c : name) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        if (!sc.aliases.emplace(name, it.value().get<std::string>()).second)
          bad(source_name, "alias \"" + it.key() + "\" is defined twice (aliases ignore case)");
      }
    }
    if (j.contains("alias_pij")) sc.alias_pij = get_bool(j, "alias_pij", source_name);
    if (j.contains("human")) {
      const json& h = j["human"];
      if (h.is_string()) {
        sc.human_prefixes = {h.get<std::string>()};
      } else {
        if (!h.is_object()) bad(source_name, "\"human\" must be an object or a prefix string");
        check_keys(h, {"prefixes", "names"}, "human.", source_name, where);
        if (h.contains("prefixes")) sc.human_prefixes = get_strings(h, "prefixes", source_name);
        if (h.contains("names")) sc.human_names = get_strings(h, "names", source_name);
      }
    }
    if (j.contains("turns")) sc.turns = get_string(j, "turns", source_name);
    if (j.contains("human_bound") && !j["human_bound"].is_null())
      sc.human_bound =
          std::uint32_t(get_int(j["human_bound"], "human_bound", 0, UINT32_MAX, source_name));
    if (j.contains("weight")) {
      sc.weight = get_exact_number(j["weight"], "weight", source_name);
      if (!valid_weight(*sc.weight))
        bad_key(source_name, where, "weight",
                "\"weight\" (the weighting factor) must be an integer in [1, 2^53] (got " +
                    j["weight"].dump() + ")");
    }
    if (j.contains("facts")) sc.facts = get_strings(j, "facts", source_name);
    if (j.contains("set")) {
      if (!j["set"].is_object()) bad(source_name, "\"set\" must be an object of numbers");
      for (auto it = j["set"].begin(); it != j["set"].end(); ++it)
        sc.set[it.key()] = get_exact_number(it.value(), "set." + it.key(), source_name);
    }
    if (j.contains("unit_costs")) sc.unit_costs = get_bool(j, "unit_costs", source_name);
    read_solver_keys(j, sc, source_name);
    read_human_model(j, sc, source_name);
    read_expect_and_labels(j, sc, source_name, where);
  } catch (const json::exception& e) {
    // Every key is type-checked above; this only guards against a missed case.
    bad(source_name, std::string("bad value: ") + e.what());
  }
  if (sc.domain.empty()) sc.domain = default_domain(sc.turns);
  return sc;
}

Scenario load_scenario(const std::string& path) {
  const std::string text = read_text_file(path, "scenario file");
  const std::string base = std::filesystem::path(path).parent_path().string();
  return parse_scenario(text, base, path);
}

}  // namespace quasar::io
