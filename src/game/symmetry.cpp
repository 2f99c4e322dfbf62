// Interchangeable objects and orbit representatives (see symmetry.hpp).
#include "game/symmetry.hpp"

#include <algorithm>
#include <numeric>
#include <unordered_map>
#include <unordered_set>

#include "common/error.hpp"
#include "game/compiled_ops.hpp"

namespace quasar::game {

SymmetryMode parse_symmetry_mode(const std::string& s) {
  if (s == "off") return SymmetryMode::off;
  if (s == "on") return SymmetryMode::on;
  if (s == "auto") return SymmetryMode::automatic;
  throw Error(ErrorKind::usage, "--symmetry must be on, off or auto, not '" + s + "'");
}

const char* symmetry_mode_name(SymmetryMode m) {
  switch (m) {
    case SymmetryMode::off:
      return "off";
    case SymmetryMode::on:
      return "on";
    case SymmetryMode::automatic:
      break;
  }
  return "auto";
}

std::vector<std::vector<std::string>> Symmetry::class_names() const {
  std::vector<std::vector<std::string>> out;
  for (const auto& c : classes_) {
    out.emplace_back();
    for (std::uint32_t o : c) out.back().push_back(object_names_[o]);
  }
  return out;
}

void Symmetry::apply_one(const Transposition& t, std::span<std::uint32_t> state,
                         std::vector<std::uint32_t>& tmp) const {
  tmp.assign(state.begin(), state.end());
  for (std::uint32_t v = 0; v < nv_; ++v)
    state[t.var_map[v]] = t.value_map[value_base_[v] + tmp[v]];
}

void Symmetry::apply(std::span<const std::uint32_t> swaps, std::span<std::uint32_t> state,
                     Scratch& scratch) const {
  for (std::uint32_t i : swaps) apply_one(swaps_[i], state, scratch.tmp);
}

std::uint32_t Symmetry::op_back(std::uint32_t op, std::span<const std::uint32_t> swaps) const {
  for (std::size_t i = swaps.size(); i-- > 0;) op = swaps_[swaps[i]].op_map[op];
  return op;
}

bool Symmetry::sort_class(std::uint32_t c, std::uint32_t mode, std::span<std::uint32_t> state,
                          Scratch& scratch, std::vector<std::uint32_t>* swaps) const {
  const std::size_t k = classes_[c].size();
  auto& keys = scratch.keys;
  if (keys.size() < k) keys.resize(k);
  for (std::size_t i = 0; i < k; ++i) keys[i].clear();
  const auto& begin = mention_begin_[c];
  const auto& ms = mentions_[c];
  for (std::uint32_t v = 0; v < nv_; ++v) {
    const std::uint32_t pair = value_base_[v] + state[v];
    for (std::uint32_t m = begin[pair]; m < begin[pair + 1]; ++m)
      keys[ms[m].member].push_back(ms[m].pattern[mode]);
  }
  for (std::size_t i = 0; i < k; ++i) std::sort(keys[i].begin(), keys[i].end());
  // Insertion sort by adjacent swaps: a swap of members j-1, j exchanges their keys (the
  // keys are preserved by the class's permutations), so the keys move with the state.
  bool swapped = false;
  for (std::size_t i = 1; i < k; ++i)
    for (std::size_t j = i; j > 0 && keys[j] < keys[j - 1]; --j) {
      const std::uint32_t t = first_swap_[c] + std::uint32_t(j - 1);
      apply_one(swaps_[t], state, scratch.tmp);
      std::swap(keys[j], keys[j - 1]);
      if (swaps) swaps->push_back(t);
      swapped = true;
    }
  return swapped;
}

void Symmetry::canonicalize(std::span<std::uint32_t> state, Scratch& scratch,
                            std::vector<std::uint32_t>* swaps) const {
  if (classes_.empty()) return;
  // Mode 0: keys that every class's permutations preserve; then rounds with the other
  // classes' members named (a tie in one class is broken by where the other class's
  // sorted members are), until a round changes nothing. The bound only guards against a
  // cycle; any stopping point is a member of the orbit.
  const std::uint32_t nc = std::uint32_t(classes_.size());
  for (std::uint32_t c = 0; c < nc; ++c) sort_class(c, 0, state, scratch, swaps);
  for (int round = 0; round < 8; ++round) {
    bool any = false;
    for (std::uint32_t c = 0; c < nc; ++c) any = sort_class(c, 1, state, scratch, swaps) || any;
    if (!any) break;
  }
}

PackedCanonizer::PackedCanonizer(const Symmetry& symmetry, const detail::Layout& layout)
    : sym_(symmetry), layout_(layout), values_(symmetry.num_vars()) {}

void PackedCanonizer::canonicalize(const std::uint64_t* key, std::uint64_t* out,
                                   std::vector<std::uint32_t>* swaps) {
  layout_.unpack(key, values_.data());
  sym_.canonicalize(values_, scratch_, swaps);
  layout_.pack(values_, out);
}

void PackedCanonizer::apply(std::span<const std::uint32_t> swaps, const std::uint64_t* key,
                            std::uint64_t* out) {
  layout_.unpack(key, values_.data());
  sym_.apply(swaps, values_, scratch_);
  layout_.pack(values_, out);
}

namespace {

/// The ground task in the forms the swap test compares.
struct TaskIndex {
  const pddl::Task& task;
  std::vector<std::uint32_t> domain, value_base;
  std::unordered_map<std::string, std::uint32_t> atom_of, op_of;
  std::unordered_set<std::string> statics;
  std::vector<std::uint8_t> owner;  ///< 0 neither, 1 robot, 2 human
  std::vector<std::vector<std::uint64_t>> pre;
  std::vector<std::vector<std::vector<std::uint64_t>>> eff;

  static std::string op_key(const std::string& name, const std::vector<std::string>& args,
                            std::uint32_t disjunct) {
    std::string k = name + "(";
    for (const auto& a : args) k += a + ",";
    return k + ")#" + std::to_string(disjunct);
  }
  static std::uint64_t lit(std::uint32_t var, std::uint32_t value, bool positive) {
    return (std::uint64_t(var) << 33) | (std::uint64_t(value) << 1) | (positive ? 1u : 0u);
  }
  /// Effects as sorted (condition..., assignment) word lists, the list sorted.
  template <class Map>
  std::vector<std::vector<std::uint64_t>> effects(const pddl::Operator& op, Map&& map) const {
    std::vector<std::vector<std::uint64_t>> out;
    for (const auto& e : op.effects) {
      std::vector<std::uint64_t> w;
      for (const auto& l : e.condition) w.push_back(map(l.var, l.value, l.positive));
      std::sort(w.begin(), w.end());
      w.push_back(~map(e.var, e.value, true));  // the assignment, marked
      out.push_back(std::move(w));
    }
    std::sort(out.begin(), out.end());
    return out;
  }

  TaskIndex(const Arena& arena) : task(arena.task), domain(arena.state_domain_sizes()) {
    value_base.resize(domain.size() + 1, 0);
    for (std::size_t v = 0; v < domain.size(); ++v) value_base[v + 1] = value_base[v] + domain[v];
    for (std::uint32_t i = 0; i < task.atoms.size(); ++i) atom_of.emplace(task.atoms[i].str(), i);
    for (const auto& a : task.static_atoms) statics.insert(a.str());
    owner.assign(task.operators.size(), 0);
    for (std::uint32_t o : arena.robot_ops) owner[o] = 1;
    for (std::uint32_t o : arena.human_ops) owner[o] = 2;
    auto id = [](std::uint32_t v, std::uint32_t x, bool p) { return lit(v, x, p); };
    for (std::uint32_t i = 0; i < task.operators.size(); ++i) {
      const auto& op = task.operators[i];
      op_of.emplace(op_key(op.name, op.args, op.disjunct), i);
      std::vector<std::uint64_t> p;
      for (const auto& l : op.precondition) p.push_back(id(l.var, l.value, l.positive));
      std::sort(p.begin(), p.end());
      pre.push_back(std::move(p));
      eff.push_back(effects(op, id));
    }
  }
};

std::string swapped(const std::string& x, const std::string& a, const std::string& b) {
  return x == a ? b : x == b ? a : x;
}

/// The variables and values of the swap of objects a and b, or nullopt.
bool map_variables(const TaskIndex& ix, const std::string& a, const std::string& b,
                   Transposition& t) {
  const pddl::Task& task = ix.task;
  const std::uint32_t nv = std::uint32_t(ix.domain.size());
  t.var_map.resize(nv);
  std::iota(t.var_map.begin(), t.var_map.end(), 0u);
  t.value_map.resize(ix.value_base[nv]);
  for (std::uint32_t v = 0; v < nv; ++v)
    for (std::uint32_t x = 0; x < ix.domain[v]; ++x) t.value_map[ix.value_base[v] + x] = x;
  for (const auto& s : task.static_atoms) {
    pddl::GroundAtom m = s;
    for (auto& arg : m.args) arg = swapped(arg, a, b);
    if (!ix.statics.count(m.str())) return false;
  }
  for (std::uint32_t v = 0; v < task.variables.size(); ++v) {
    const pddl::Variable& var = task.variables[v];
    std::int64_t target = -1;
    std::vector<std::int64_t> to(var.values.size(), -1);
    for (std::uint32_t x = 0; x < var.values.size(); ++x) {
      if (var.atom[x] < 0) continue;
      pddl::GroundAtom m = task.atoms[std::size_t(var.atom[x])];
      for (auto& arg : m.args) arg = swapped(arg, a, b);
      const auto it = ix.atom_of.find(m.str());
      if (it == ix.atom_of.end()) return false;
      const std::uint32_t tv = task.atom_var[it->second];
      if (target >= 0 && tv != target) return false;
      target = tv;
      to[x] = task.atom_value[it->second];
    }
    if (target < 0) continue;  // no atom: a constant variable, left as it is
    const pddl::Variable& tgt = task.variables[std::size_t(target)];
    if (tgt.values.size() != var.values.size()) return false;
    for (std::uint32_t x = 0; x < var.values.size(); ++x) {
      if (to[x] >= 0) continue;
      for (std::uint32_t y = 0; y < tgt.values.size(); ++y)
        if (tgt.atom[y] < 0) to[x] = y;  // "none of the group" ↔ "none of the group"
      if (to[x] < 0) return false;
    }
    std::vector<std::uint8_t> used(var.values.size(), 0);
    for (std::uint32_t x = 0; x < var.values.size(); ++x) {
      if (used[std::size_t(to[x])]++) return false;
      t.value_map[ix.value_base[v] + x] = std::uint32_t(to[x]);
    }
    t.var_map[v] = std::uint32_t(target);
  }
  return true;
}

std::optional<Transposition> make_transposition(const TaskIndex& ix, std::uint32_t oa,
                                                std::uint32_t ob,
                                                std::span<const Proposition> props) {
  const pddl::Task& task = ix.task;
  const std::string& a = task.objects[oa].name;
  const std::string& b = task.objects[ob].name;
  Transposition t;
  t.a = oa;
  t.b = ob;
  if (!map_variables(ix, a, b, t)) return std::nullopt;
  for (const Proposition& p : props)
    if (t.var_map[p.var] != p.var || t.value_map[ix.value_base[p.var] + p.value] != p.value)
      return std::nullopt;
  auto map = [&](std::uint32_t v, std::uint32_t x, bool pos) {
    return TaskIndex::lit(t.var_map[v], t.value_map[ix.value_base[v] + x], pos);
  };
  t.op_map.resize(task.operators.size());
  std::vector<std::string> args;
  std::vector<std::uint64_t> pre;
  for (std::uint32_t i = 0; i < task.operators.size(); ++i) {
    const pddl::Operator& op = task.operators[i];
    args = op.args;
    for (auto& arg : args) arg = swapped(arg, a, b);
    const auto it = ix.op_of.find(TaskIndex::op_key(op.name, args, op.disjunct));
    if (it == ix.op_of.end()) return std::nullopt;
    const std::uint32_t j = it->second;
    if (ix.owner[i] != ix.owner[j] || op.cost != task.operators[j].cost) return std::nullopt;
    pre.clear();
    for (const auto& l : op.precondition) pre.push_back(map(l.var, l.value, l.positive));
    std::sort(pre.begin(), pre.end());
    if (pre != ix.pre[j] || ix.effects(op, map) != ix.eff[j]) return std::nullopt;
    t.op_map[i] = j;
  }
  return t;
}

std::uint32_t find_root(std::vector<std::uint32_t>& p, std::uint32_t x) {
  while (p[x] != x) x = p[x] = p[p[x]];
  return x;
}

}  // namespace

Symmetry find_symmetry(const Arena& arena, std::span<const Proposition> props,
                       const Deadline& deadline) {
  const pddl::Task& task = arena.task;
  const TaskIndex ix(arena);
  Symmetry sym;
  sym.nv_ = std::uint32_t(ix.domain.size());
  sym.value_base_.assign(ix.value_base.begin(), ix.value_base.end());
  for (const auto& o : task.objects) sym.object_names_.push_back(o.name);

  // Classes per type signature: an object joins the first class whose first member it
  // swaps with (swaps with one member generate swaps with all: (a c) = (a b)(b c)(a b)).
  std::vector<std::vector<std::uint32_t>> classes;
  for (std::uint32_t o = 0; o < task.objects.size(); ++o) {
    deadline.check("symmetry detection");
    bool joined = false;
    for (auto& c : classes) {
      if (task.objects[c[0]].types != task.objects[o].types) continue;
      if (make_transposition(ix, c[0], o, props)) {
        c.push_back(o);
        joined = true;
        break;
      }
    }
    if (!joined) classes.push_back({o});
  }
  const std::uint32_t pairs = ix.value_base[sym.nv_];
  std::vector<std::int64_t> class_of(task.objects.size(), -1);
  for (auto& c : classes) {
    if (c.size() < 2) continue;
    const std::uint32_t id = std::uint32_t(sym.classes_.size());
    sym.first_swap_.push_back(std::uint32_t(sym.swaps_.size()));
    for (std::size_t i = 0; i + 1 < c.size(); ++i) {
      auto t = make_transposition(ix, c[i], c[i + 1], props);
      if (!t) throw Error(ErrorKind::internal, "symmetry: a class is not closed under swaps");
      sym.swaps_.push_back(std::move(*t));
    }
    for (std::uint32_t o : c) class_of[o] = id;
    sym.classes_.push_back(c);
  }
  // Variable orbits: under every class's swaps (mode 0), under class c's only (mode 1).
  auto orbits = [&](std::uint32_t from, std::uint32_t to) {
    std::vector<std::uint32_t> p(sym.nv_);
    std::iota(p.begin(), p.end(), 0u);
    for (std::uint32_t s = from; s < to; ++s)
      for (std::uint32_t v = 0; v < sym.nv_; ++v)
        p[find_root(p, v)] = find_root(p, sym.swaps_[s].var_map[v]);
    for (std::uint32_t v = 0; v < sym.nv_; ++v) p[v] = find_root(p, v);
    return p;
  };
  const std::vector<std::uint32_t> all = orbits(0, std::uint32_t(sym.swaps_.size()));
  std::unordered_map<std::string, std::uint32_t> pattern_id;
  auto intern = [&](const std::string& s) {
    return pattern_id.emplace(s, std::uint32_t(pattern_id.size())).first->second;
  };
  std::unordered_map<std::string, std::uint32_t> object_index;
  for (std::uint32_t o = 0; o < task.objects.size(); ++o) object_index[task.objects[o].name] = o;
  const std::uint32_t nc = std::uint32_t(sym.classes_.size());
  sym.mention_begin_.resize(nc);
  sym.mentions_.resize(nc);
  for (std::uint32_t c = 0; c < nc; ++c) {
    const std::uint32_t last =
        c + 1 < nc ? sym.first_swap_[c + 1] : std::uint32_t(sym.swaps_.size());
    const std::vector<std::uint32_t> own = orbits(sym.first_swap_[c], last);
    std::vector<std::int64_t> member(task.objects.size(), -1);
    for (std::uint32_t i = 0; i < sym.classes_[c].size(); ++i) member[sym.classes_[c][i]] = i;
    auto& begin = sym.mention_begin_[c];
    begin.assign(pairs + 1, 0);
    for (std::uint32_t v = 0; v < sym.nv_; ++v) {
      const bool task_var = v < task.variables.size();
      // The member every atom of v names (its own variable): its "none" value is its too.
      std::int64_t owner = -2;
      if (task_var)
        for (std::uint32_t x = 0; x < ix.domain[v]; ++x) {
          const std::int32_t at = task.variables[v].atom[x];
          if (at < 0) continue;
          std::int64_t m = -1;
          for (const auto& arg : task.atoms[std::size_t(at)].args)
            if (member[object_index.at(arg)] >= 0) m = m == -1 ? member[object_index.at(arg)] : -3;
          owner = owner == -2 ? m : owner == m ? owner : -1;
        }
      for (std::uint32_t x = 0; x < ix.domain[v]; ++x) {
        const std::uint32_t pair = ix.value_base[v] + x;
        begin[pair] = std::uint32_t(sym.mentions_[c].size());
        const std::int32_t at = task_var ? task.variables[v].atom[x] : -1;
        if (at < 0) {
          if (owner >= 0) {
            const std::uint32_t p0 = intern(std::to_string(all[v]) + "|none");
            const std::uint32_t p1 = intern(std::to_string(own[v]) + "|none'");
            sym.mentions_[c].push_back({std::uint32_t(owner), {p0, p1}});
          }
          continue;
        }
        const pddl::GroundAtom& atom = task.atoms[std::size_t(at)];
        for (const auto& self : atom.args) {
          const std::int64_t m = member[object_index.at(self)];
          if (m < 0) continue;
          std::string p[2] = {std::to_string(all[v]) + "|" + atom.predicate,
                              std::to_string(own[v]) + "'" + atom.predicate};
          for (const auto& arg : atom.args) {
            const std::int64_t k = class_of[object_index.at(arg)];
            p[0] += arg == self ? ",@" : k >= 0 ? ",#" + std::to_string(k) : "," + arg;
            p[1] += arg == self ? ",@" : k == c ? ",#" : "," + arg;
          }
          sym.mentions_[c].push_back({std::uint32_t(m), {intern(p[0]), intern(p[1])}});
        }
      }
    }
    begin[pairs] = std::uint32_t(sym.mentions_[c].size());
  }
  return sym;
}

}  // namespace quasar::game
