// Arena construction, turn-model names, and atomic-proposition resolution.
#include "game/arena.hpp"

#include <algorithm>
#include <cctype>
#include <unordered_map>

#include "common/error.hpp"
#include "common/text.hpp"

namespace quasar::game {

namespace {

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

bool starts_with_ci(const std::string& s, const std::string& prefix) {
  if (prefix.size() > s.size()) return false;
  for (std::size_t i = 0; i < prefix.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(s[i])) !=
        std::tolower(static_cast<unsigned char>(prefix[i])))
      return false;
  return true;
}

// "on(b0, l1)", "(on b0 l1)", "ON(B0,L1)" -> "on(b0,l1)"; anything else lower-cased and
// stripped of the blanks next to '(', ',' and ')'. A blank between two words stays
// ("on(b0 l1)" matches no atom, and the message names it as written).
std::string canonical_atom_spelling(const std::string& raw) {
  std::string s;
  for (char c : raw) s += std::isspace(static_cast<unsigned char>(c)) ? ' ' : c;
  s = lower(s);
  // Trim.
  auto b = s.find_first_not_of(' ');
  if (b == std::string::npos) return "";
  s = s.substr(b, s.find_last_not_of(' ') - b + 1);
  if (s.front() == '(' && s.back() == ')') {  // PDDL spelling
    std::vector<std::string> words;
    std::string w;
    for (char c : s.substr(1, s.size() - 2)) {
      if (c == ' ') {
        if (!w.empty()) words.push_back(w), w.clear();
      } else {
        w += c;
      }
    }
    if (!w.empty()) words.push_back(w);
    if (words.empty()) return s;
    std::string out = words[0];
    if (words.size() > 1) {
      out += '(';
      for (std::size_t i = 1; i < words.size(); ++i) out += (i > 1 ? "," : "") + words[i];
      out += ')';
    }
    return out;
  }
  auto is_mark = [](char c) { return c == '(' || c == ',' || c == ')'; };
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] != ' ') {
      out += s[i];
      continue;
    }
    const std::size_t next = s.find_first_not_of(' ', i);  // s is trimmed: never npos
    if (!out.empty() && !is_mark(out.back()) && !is_mark(s[next])) out += ' ';
    i = next - 1;
  }
  if (out.size() > 2 && out.ends_with("()")) out.resize(out.size() - 2);
  return out;
}

/// "on(b0,l1)" for "on(b0 l1)" (arguments separated by blanks), else empty.
std::string comma_spelling(const std::string& want) {
  const auto open = want.find('(');
  if (open == std::string::npos || want.find(' ', open) == std::string::npos) return "";
  std::string out = want;
  std::replace(out.begin() + std::ptrdiff_t(open), out.end(), ' ', ',');
  return out;
}

}  // namespace

std::vector<std::uint32_t> Arena::state_domain_sizes() const {
  std::vector<std::uint32_t> sizes;
  sizes.reserve(task.variables.size() + 1);
  for (const auto& v : task.variables) sizes.push_back(static_cast<std::uint32_t>(v.values.size()));
  if (human_bound) sizes.push_back(*human_bound + 1);
  return sizes;
}

std::vector<std::uint32_t> Arena::initial_state() const {
  std::vector<std::uint32_t> s = task.initial;
  if (human_bound) s.push_back(*human_bound);
  return s;
}

bool HumanRule::is_human(const std::string& action_name) const {
  return !reason(action_name).empty();
}

std::string HumanRule::reason(const std::string& action_name) const {
  for (const auto& n : names)
    if (lower(n) == lower(action_name)) return "named by the human rule";
  for (const auto& p : prefixes)
    if (starts_with_ci(action_name, p)) return "name starts with '" + lower(p) + "'";
  return "";
}

namespace {

std::string describe_rule(const HumanRule& rule) {
  std::string s;
  for (const auto& p : rule.prefixes) s += (s.empty() ? "" : ", ") + ("prefix '" + p + "'");
  for (const auto& n : rule.names) s += (s.empty() ? "" : ", ") + ("name '" + n + "'");
  return s.empty() ? "an empty rule" : s;
}

/// A non-default human rule whose prefix or name matches no action would silently give
/// every action to the robot (a different game than the user wrote): Error(usage).
void check_rule_matches(const HumanRule& rule, const std::vector<ActionOwner>& owners) {
  if (rule.is_default()) return;
  std::string actions;
  for (const auto& o : owners) actions += (actions.empty() ? "" : ", ") + o.action;
  auto fail = [&](const std::string& what) {
    throw Error(ErrorKind::usage,
                what + " matches no action of the problem's operators (actions: " + actions + ")");
  };
  for (const auto& n : rule.names)
    if (std::none_of(owners.begin(), owners.end(),
                     [&](const ActionOwner& o) { return lower(o.action) == lower(n); }))
      fail("the human action '" + n +
           "' (--human-action, or the scenario's \"human\": "
           "{\"names\"})");
  for (const auto& p : rule.prefixes)
    if (std::none_of(owners.begin(), owners.end(),
                     [&](const ActionOwner& o) { return starts_with_ci(o.action, p); }))
      fail("the human prefix '" + p +
           "' (--human-prefix, or the scenario's \"human\": "
           "{\"prefixes\"})");
}

}  // namespace

Arena make_arena(pddl::Task task, const ArenaOptions& options) {
  if (options.turns == TurnModel::alternating && !options.human_bound)
    throw Error(ErrorKind::usage,
                "the alternating turn model needs a human bound (--human-bound K)");
  if (task.initial.size() != task.variables.size())
    throw Error(ErrorKind::internal, "task: initial state size differs from the variable count");
  if (task.declares_human && !options.human.is_default())
    throw Error(ErrorKind::usage,
                "the domain declares its human actions with (:human-actions ...); a human "
                "rule (--human-prefix, --human-action or the scenario's \"human\") does not "
                "apply to it");
  Arena arena;
  std::map<std::string, std::size_t> owner_of;  // action name -> index in arena.owners
  std::map<std::string, std::int64_t> human_cost;
  for (std::uint32_t i = 0; i < task.operators.size(); ++i) {
    const pddl::Operator& op = task.operators[i];
    auto [it, fresh] = owner_of.emplace(op.name, arena.owners.size());
    if (fresh) {
      ActionOwner o;
      o.action = op.name;
      if (task.declares_human) {
        o.human = std::find(task.human_actions.begin(), task.human_actions.end(), op.name) !=
                  task.human_actions.end();
        o.reason = o.human ? "declared in the domain's (:human-actions ...)"
                           : "not in the domain's (:human-actions ...)";
      } else {
        o.reason = options.human.reason(op.name);
        o.human = !o.reason.empty();
        if (!o.human) o.reason = "matches no human rule";
      }
      arena.owners.push_back(std::move(o));
    }
    ActionOwner& owner = arena.owners[it->second];
    ++owner.operators;
    if (owner.human) {
      arena.human_ops.push_back(i);
      if (task.has_costs && op.cost != 0) human_cost.emplace(op.name, op.cost);
    } else {
      arena.robot_ops.push_back(i);
    }
    if (options.unit_costs) task.operators[i].cost = 1;
  }
  if (!task.declares_human) check_rule_matches(options.human, arena.owners);
  if (arena.human_ops.empty() && !arena.robot_ops.empty())
    task.warnings.push_back("no action is the human's (" +
                            (task.declares_human ? std::string("the domain's (:human-actions ...)")
                                                 : "human rule: " + describe_rule(options.human)) +
                            "): the human can only pass");
  for (const auto& [name, cost] : human_cost)
    task.warnings.push_back("human action '" + name + "' has a cost (e.g. " + std::to_string(cost) +
                            "); the game charges only the robot's actions, so it is ignored");
  if (arena.robot_ops.empty())
    throw Error(ErrorKind::input,
                "the task has no robot operator (every ground operator is the human's)");
  arena.task = std::move(task);
  arena.turns = options.turns;
  arena.human_bound = options.human_bound;
  return arena;
}

std::pair<std::string, std::string> parse_alias(const std::string& spec) {
  auto eq = spec.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == spec.size())
    throw Error(ErrorKind::usage, "alias '" + spec + "' is not of the form NAME=ATOM");
  std::string name = spec.substr(0, eq);
  std::string atom = spec.substr(eq + 1);
  auto trim = [](std::string x) {
    auto b = x.find_first_not_of(" \t");
    if (b == std::string::npos) return std::string();
    return x.substr(b, x.find_last_not_of(" \t") - b + 1);
  };
  name = trim(name);
  atom = trim(atom);
  if (name.empty() || atom.empty())
    throw Error(ErrorKind::usage, "alias '" + spec + "' is not of the form NAME=ATOM");
  check_alias_name(name);
  return {lower(name), atom};
}

void check_alias_name(const std::string& name) {
  // A formula's unquoted atoms are made of these characters: any other name could only be
  // written quoted, and "" or "a b" is a typo far more often than intended.
  const bool word = !name.empty() && std::all_of(name.begin(), name.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.';
  });
  if (!word)
    throw Error(ErrorKind::usage, "alias name '" + name +
                                      "' must be a non-empty word of letters, digits, '_' and "
                                      "'.' (as a formula's atoms are written)");
  static const char* const keywords[] = {"true", "false", "tt", "ff", "0", "1", "xor",
                                         "U",    "R",     "V",  "W",  "M", "WX"};
  bool is_keyword = !name.empty() && std::all_of(name.begin(), name.end(), [](char c) {
    return c == 'F' || c == 'G' || c == 'X' || c == 'N';
  });
  for (const char* k : keywords) is_keyword = is_keyword || name == k || lower(name) == k;
  if (is_keyword)
    throw Error(ErrorKind::usage, "alias name '" + name +
                                      "' is an LTLf keyword or operator (a formula reads it as "
                                      "that, never as the alias); choose another name");
}

void add_alias(AliasTable& table, const std::string& spec) {
  auto [name, atom] = parse_alias(spec);
  auto [it, fresh] = table.emplace(name, atom);
  if (!fresh)
    throw Error(ErrorKind::usage,
                "alias '" + name + "' is defined twice ('" + it->second + "' and '" + atom + "')");
}

std::string atom_name(const pddl::GroundAtom& atom) {
  if (atom.args.empty()) return atom.predicate;
  std::string s = atom.predicate + '(';
  for (std::size_t i = 0; i < atom.args.size(); ++i) s += (i ? "," : "") + atom.args[i];
  return s + ')';
}

std::string operator_name(const pddl::Operator& op) {
  std::string s = op.name + '(';
  for (std::size_t i = 0; i < op.args.size(); ++i) s += (i ? "," : "") + op.args[i];
  return s + ')';
}

AliasTable reference_aliases(const pddl::Task& task) {
  AliasTable table;
  auto single_digit = [](const std::string& obj, char prefix) -> int {
    if (obj.size() != 2 || obj[0] != prefix || !std::isdigit(static_cast<unsigned char>(obj[1])))
      return -1;
    return obj[1] - '0';
  };
  for (const auto& a : task.atoms) {
    if (a.predicate != "on" || a.args.size() != 2) continue;
    int b = single_digit(a.args[0], 'b');
    int l = single_digit(a.args[1], 'l');
    if (b < 0 || l < 0) continue;
    const char name[] = {'p', static_cast<char>('0' + b), static_cast<char>('0' + l), '\0'};
    table[name] = atom_name(a);
  }
  return table;
}

Proposition resolve_proposition(const pddl::Task& task, const std::string& name,
                                const AliasTable& aliases) {
  if (task.atom_var.size() != task.atoms.size() || task.atom_value.size() != task.atoms.size())
    throw Error(ErrorKind::internal, "task: atom_var/atom_value do not cover the atoms");
  std::string key = lower(name);
  std::string target = name;
  for (const auto& [alias, atom] : aliases)
    if (lower(alias) == key) {
      target = atom;
      break;
    }
  std::string want = canonical_atom_spelling(target);
  for (std::uint32_t i = 0; i < task.atoms.size(); ++i)
    if (atom_name(task.atoms[i]) == want)
      return Proposition{name, task.atom_var[i], task.atom_value[i]};

  // Nothing matched: name the closest atoms and aliases.
  std::vector<std::pair<std::size_t, std::string>> cands;
  for (const auto& a : task.atoms) {
    std::string n = atom_name(a);
    cands.emplace_back(edit_distance(want, n), n);
  }
  for (const auto& [alias, atom] : aliases)
    cands.emplace_back(edit_distance(key, lower(alias)), alias + " (= " + atom + ")");
  std::stable_sort(cands.begin(), cands.end(),
                   [](const auto& x, const auto& y) { return x.first < y.first; });
  std::string msg = "unknown atomic proposition '" + name + "'";
  if (target != name) msg += " (alias of '" + target + "')";
  if (const std::string commas = comma_spelling(want); !commas.empty())
    msg += ": arguments are separated by commas (\"" + commas + "\")";
  else
    msg += ": no ground atom of the task is spelled '" + want + "'";
  if (!cands.empty()) {
    msg += "; closest: ";
    for (std::size_t i = 0; i < std::min<std::size_t>(3, cands.size()); ++i)
      msg += (i ? ", " : "") + cands[i].second;
  }
  throw Error(ErrorKind::input, msg);
}

std::optional<bool> constant_proposition(const pddl::Task& task, const std::string& name,
                                         const AliasTable& aliases) {
  const std::string key = lower(name);
  std::string target = name;
  for (const auto& [alias, atom] : aliases)
    if (lower(alias) == key) {
      target = atom;
      break;
    }
  const std::string want = canonical_atom_spelling(target);
  for (const auto& a : task.static_atoms)
    if (atom_name(a) == want) return true;
  // pred(a,b,...) with a known predicate of that arity and existing objects.
  const auto open = want.find('(');
  const std::string pred = want.substr(0, open);
  std::vector<std::string> args;
  if (open != std::string::npos) {
    if (want.back() != ')') return std::nullopt;
    std::string w;
    for (char c : want.substr(open + 1, want.size() - open - 2)) {
      if (c == ',') {
        args.push_back(w);
        w.clear();
      } else {
        w += c;
      }
    }
    args.push_back(w);
  }
  bool known = false;
  for (const auto* list : {&task.atoms, &task.static_atoms})
    for (const auto& a : *list)
      if (a.predicate == pred && a.args.size() == args.size()) known = true;
  if (!known) return std::nullopt;
  for (const auto& arg : args)
    if (std::none_of(task.objects.begin(), task.objects.end(),
                     [&](const pddl::Object& o) { return o.name == arg; }))
      return std::nullopt;
  return false;
}

std::vector<std::uint32_t> true_atoms(const pddl::Task& task,
                                      std::span<const std::uint32_t> state) {
  std::vector<std::uint32_t> out;
  for (std::uint32_t i = 0; i < task.atoms.size(); ++i)
    if (state[task.atom_var[i]] == task.atom_value[i]) out.push_back(i);
  return out;
}

}  // namespace quasar::game
