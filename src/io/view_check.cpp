// The input checks of `quasar view` (see view_check.hpp). They follow what the page's
// script (play_page.cpp) and the DOT writer read: a key the script reads is checked for the
// type it is read as; keys nothing reads are left alone.
#include "io/view_check.hpp"

#include <cstdint>
#include <set>
#include <string>

#include "common/error.hpp"
#include "io/explain.hpp"
#include "io/report.hpp"

namespace quasar::io {
namespace {

using nlohmann::json;

// Values are shown by the page's script as JavaScript numbers: exact up to 2^53.
constexpr std::int64_t kMaxShown = std::int64_t{1} << 53;

/// One file's checks: `at` is the key path of the value being checked.
class Checker {
 public:
  explicit Checker(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(const std::string& at, const std::string& what, const json& got) const {
    std::string shown = got.dump();
    if (shown.size() > 60) shown = shown.substr(0, 57) + "...";
    throw Error(ErrorKind::input, SourceLoc{source_, 0, 0},
                at + ": " + what + " (got " + shown + ")");
  }

  static std::string key(const std::string& at, const char* k) {
    return (at.empty() ? "" : at + ".") + "\"" + k + "\"";
  }
  static std::string index(const std::string& at, std::size_t i) {
    return at + "[" + std::to_string(i) + "]";
  }

  /// j[k], which must exist.
  const json& need(const json& j, const char* k, const std::string& at) const {
    if (!j.contains(k)) fail(at.empty() ? "the file" : at, std::string("missing \"") + k + "\"", j);
    return j[k];
  }

  void object(const json& v, const std::string& at) const {
    if (!v.is_object()) fail(at, "must be an object", v);
  }
  void array(const json& v, const std::string& at) const {
    if (!v.is_array()) fail(at, "must be a list", v);
  }
  void string(const json& v, const std::string& at) const {
    if (!v.is_string()) fail(at, "must be a string", v);
  }
  void string_or_null(const json& v, const std::string& at) const {
    if (!v.is_string() && !v.is_null()) fail(at, "must be a string or null", v);
  }
  void boolean(const json& v, const std::string& at) const {
    if (!v.is_boolean()) fail(at, "must be true or false", v);
  }
  void integer(const json& v, const std::string& at, bool null_ok) const {
    if (null_ok && v.is_null()) return;
    const char* what = null_ok ? "must be an integer or null" : "must be an integer";
    if (!v.is_number_integer()) fail(at, what, v);
    if (v.is_number_unsigned()
            ? v.get<std::uint64_t>() > std::uint64_t(kMaxShown)
            : (v.get<std::int64_t>() > kMaxShown || v.get<std::int64_t>() < -kMaxShown))
      fail(at, std::string(what) + " of at most 2^53 in magnitude (the page shows it exactly)", v);
  }
  void strings(const json& v, const std::string& at) const {
    array(v, at);
    for (std::size_t i = 0; i < v.size(); ++i) string(v[i], index(at, i));
  }
  /// Optional key: checked with f when present.
  template <class F>
  void optional(const json& j, const char* k, const std::string& at, F f) const {
    if (j.contains(k)) f(j[k], key(at, k));
  }

  void format(const json& j, const char* want) const {
    const json& f = need(j, "format", "");
    if (!f.is_string() || f.get<std::string>() != want)
      fail("\"format\"", std::string("must be \"") + want + "\"", f);
  }

 private:
  std::string source_;
};

void check_state(const Checker& c, const json& s, const std::string& at, bool regret, bool manip) {
  c.object(s, at);
  if (s.contains("atoms") || !manip) c.strings(c.need(s, "atoms", at), Checker::key(at, "atoms"));
  c.integer(c.need(s, "dfa", at), Checker::key(at, "dfa"), false);
  c.optional(s, "accepting", at, [&](const json& v, const std::string& k) { c.boolean(v, k); });
  c.optional(s, "value", at, [&](const json& v, const std::string& k) { c.integer(v, k, true); });
  c.optional(s, "k", at, [&](const json& v, const std::string& k) { c.integer(v, k, false); });
  c.optional(s, "dead", at, [&](const json& v, const std::string& k) { c.boolean(v, k); });
  if (regret) {
    c.integer(c.need(s, "u", at), Checker::key(at, "u"), true);
    c.integer(c.need(s, "b", at), Checker::key(at, "b"), true);
  }
  if (!manip) return;
  const json& boxes = c.need(s, "boxes", at);
  c.object(boxes, Checker::key(at, "boxes"));
  for (auto it = boxes.begin(); it != boxes.end(); ++it)
    c.string(it.value(), Checker::key(at, "boxes") + ".\"" + it.key() + "\"");
  const json& r = c.need(s, "robot", at);
  const std::string ra = Checker::key(at, "robot");
  c.object(r, ra);
  for (const char* k : {"at", "holding", "heading_to"})
    c.optional(r, k, ra, [&](const json& v, const std::string& p) { c.string_or_null(v, p); });
}

/// world: kind; in a manipulation world, locations and boxes. Returns whether it is one.
bool check_world(const Checker& c, const json& w) {
  c.object(w, "\"world\"");
  const json& kind = c.need(w, "kind", "\"world\"");
  c.string(kind, "\"world\".\"kind\"");
  if (kind != "manipulation") return false;
  for (const char* list : {"locations", "boxes"}) {
    const std::string at = Checker::key("\"world\"", list);
    const json& l = c.need(w, list, "\"world\"");
    c.array(l, at);
    for (std::size_t i = 0; i < l.size(); ++i) {
      const std::string ai = Checker::index(at, i);
      c.object(l[i], ai);
      c.string(c.need(l[i], "name", ai), Checker::key(ai, "name"));
      const char* other = std::string(list) == "boxes" ? "label" : "region";
      c.string(c.need(l[i], other, ai), Checker::key(ai, other));
    }
  }
  return true;
}

void check_step(const Checker& c, const json& s, const std::string& at, bool regret, bool manip) {
  c.object(s, at);
  const json& robot = c.need(s, "robot", at);
  c.object(robot, Checker::key(at, "robot"));
  c.string(c.need(robot, "name", Checker::key(at, "robot")),
           Checker::key(at, "robot") + ".\"name\"");
  const json& h = c.need(s, "human", at);
  const std::string ha = Checker::key(at, "human");
  if (!h.is_object() && h != "pass") c.fail(ha, "must be \"pass\" or an object", h);
  if (h.is_object()) {
    c.string(c.need(h, "name", ha), Checker::key(ha, "name"));
    if (manip) {
      const json& moves = c.need(h, "moves", ha);
      const std::string ma = Checker::key(ha, "moves");
      c.array(moves, ma);
      for (std::size_t i = 0; i < moves.size(); ++i) {
        const std::string mi = Checker::index(ma, i);
        c.object(moves[i], mi);
        for (const char* k : {"from", "to"})
          c.optional(moves[i], k, mi,
                     [&](const json& v, const std::string& p) { c.string_or_null(v, p); });
      }
    }
  }
  for (const char* k : {"cost", "cost_so_far"})
    c.integer(c.need(s, k, at), Checker::key(at, k), false);
  c.optional(s, "optimal", at, [&](const json& v, const std::string& k) { c.strings(v, k); });
  c.optional(s, "matters", at, [&](const json& v, const std::string& k) { c.boolean(v, k); });
  check_state(c, c.need(s, "after", at), Checker::key(at, "after"), regret, manip);
}

void check_explanation(const Checker& c, const json& e) {
  const std::string at = "\"explanation\"";
  c.object(e, at);
  c.integer(c.need(e, "dead_step", at), Checker::key(at, "dead_step"), true);
  const json& m = c.need(e, "moves_that_matter", at);
  c.array(m, Checker::key(at, "moves_that_matter"));
  c.optional(e, "blockable_conjuncts", at, [&](const json& v, const std::string& k) {
    if (!v.is_null()) c.strings(v, k);
  });
}

}  // namespace

void check_play_file(const json& j, const std::string& source) {
  const Checker c(source);
  c.object(j, "the file");
  c.format(j, "quasar-play");
  const json& version = c.need(j, "version", "");
  if (version != 1) c.fail("\"version\"", "must be 1 (the version this quasar reads)", version);
  for (const char* k : {"scenario", "task", "objective", "end"})
    c.optional(j, k, "", [&](const json& v, const std::string& p) { c.string(v, p); });
  c.need(j, "objective", "");
  bool regret = false;
  c.optional(j, "regret", "", [&](const json& v, const std::string& p) {
    c.boolean(v, p);
    regret = v.get<bool>();
  });
  c.optional(j, "finished", "", [&](const json& v, const std::string& p) { c.boolean(v, p); });
  c.integer(c.need(j, "total_cost", ""), "\"total_cost\"", false);
  for (const char* k : {"play_regret", "initial_value"})
    c.optional(j, k, "", [&](const json& v, const std::string& p) { c.integer(v, p, true); });
  const bool manip = check_world(c, c.need(j, "world", ""));
  check_state(c, c.need(j, "initial", ""), "\"initial\"", regret, manip);
  const json& steps = c.need(j, "steps", "");
  c.array(steps, "\"steps\"");
  for (std::size_t i = 0; i < steps.size(); ++i)
    check_step(c, steps[i], Checker::index("\"steps\"", i), regret, manip);
  if (j.contains("explanation") && !j["explanation"].is_null())
    check_explanation(c, j["explanation"]);
}

void check_strategy_file(const json& j, const std::string& source) {
  const Checker c(source);
  c.object(j, "the file");
  const json& f = c.need(j, "format", "");
  if (f != kStrategyFormat && f != kRegretStrategyFormat)
    c.fail("\"format\"",
           std::string("must be \"") + kStrategyFormat + "\" or \"" + kRegretStrategyFormat + "\"",
           f);
  c.string(c.need(j, "objective", ""), "\"objective\"");
  c.optional(j, "tie_break", "", [&](const json& v, const std::string& p) { c.string(v, p); });
  c.optional(j, "truncated", "", [&](const json& v, const std::string& p) { c.boolean(v, p); });
  for (const char* k : {"initial_value", "regret", "budget"})
    c.optional(j, k, "", [&](const json& v, const std::string& p) { c.integer(v, p, true); });
  const json& states = c.need(j, "states", "");
  c.array(states, "\"states\"");
  std::set<std::int64_t> ids;
  for (std::size_t i = 0; i < states.size(); ++i) {
    const std::string at = Checker::index("\"states\"", i);
    const json& s = states[i];
    c.object(s, at);
    const json& id = c.need(s, "id", at);
    c.integer(id, Checker::key(at, "id"), false);
    if (id.get<std::int64_t>() < 0)
      c.fail(Checker::key(at, "id"), "must be a state number (>= 0)", id);
    if (!ids.insert(id.get<std::int64_t>()).second)
      c.fail(Checker::key(at, "id"), "is the id of an earlier state too", id);
  }
  for (std::size_t i = 0; i < states.size(); ++i) {
    const std::string at = Checker::index("\"states\"", i);
    const json& s = states[i];
    c.object(c.need(s, "vars", at), Checker::key(at, "vars"));
    c.optional(s, "atoms", at, [&](const json& v, const std::string& p) { c.strings(v, p); });
    c.integer(c.need(s, "dfa", at), Checker::key(at, "dfa"), false);
    c.optional(s, "accepting", at, [&](const json& v, const std::string& p) { c.boolean(v, p); });
    for (const char* k : {"value", "regret", "u", "b", "k", "best_alternative"})
      c.optional(s, k, at, [&](const json& v, const std::string& p) { c.integer(v, p, true); });
    c.optional(s, "action", at, [&](const json& a, const std::string& p) {
      if (a.is_null()) return;
      c.object(a, p);
      c.string(c.need(a, "name", p), Checker::key(p, "name"));
      c.strings(c.need(a, "args", p), Checker::key(p, "args"));
    });
    c.strings(c.need(s, "optimal", at), Checker::key(at, "optimal"));
    const json& succ = c.need(s, "successors", at);
    const std::string sa = Checker::key(at, "successors");
    c.array(succ, sa);
    for (std::size_t k = 0; k < succ.size(); ++k) {
      const std::string ek = Checker::index(sa, k);
      c.object(succ[k], ek);
      c.string(c.need(succ[k], "human", ek), Checker::key(ek, "human"));
      const json& to = c.need(succ[k], "to", ek);
      c.integer(to, Checker::key(ek, "to"), false);
      if (!ids.count(to.get<std::int64_t>()))
        c.fail(Checker::key(ek, "to"), "names no state of the file (a dangling successor)", to);
    }
  }
}

void check_counter_strategy_file(const json& j, const std::string& source) {
  const Checker c(source);
  c.object(j, "the file");
  c.format(j, kCounterStrategyFormat);
  const json& w = c.need(j, "witness_play", "");
  c.object(w, "\"witness_play\"");
  try {
    check_play_file(w, source);
  } catch (const Error& e) {
    throw Error(ErrorKind::input, SourceLoc{source, 0, 0},
                std::string("\"witness_play\": ") + e.message());
  }
}

ViewInput check_view_input(const json& j, const std::string& source) {
  const std::string f = j.is_object() && j.contains("format") && j["format"].is_string()
                            ? j["format"].get<std::string>()
                            : "";
  if (f == "quasar-play") {
    check_play_file(j, source);
    return ViewInput::play;
  }
  if (f == kCounterStrategyFormat) {
    check_counter_strategy_file(j, source);
    return ViewInput::counter_strategy;
  }
  if (f == kStrategyFormat || f == kRegretStrategyFormat) {
    check_strategy_file(j, source);
    return ViewInput::strategy;
  }
  throw Error(
      ErrorKind::input, SourceLoc{source, 0, 0},
      std::string(j.is_object() && j.contains("format") ? "unknown \"format\" " + j["format"].dump()
                                                        : std::string("no \"format\" key")) +
          ": view reads a play file (\"quasar-play\", from quasar play --record), a strategy "
          "file (\"" +
          kStrategyFormat + "\" or \"" + kRegretStrategyFormat +
          "\") or a counter-strategy file (\"" + kCounterStrategyFormat +
          "\"), from quasar solve --strategy-out");
}

}  // namespace quasar::io
