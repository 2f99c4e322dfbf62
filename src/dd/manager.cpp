// Public API of quasar::dd: handles, argument checks, interning, and the entry points that
// wrap the recursive operations (see internal.hpp for the store and the GC protocol).
#include <algorithm>
#include <cmath>
#include <sstream>
#include <unordered_map>

#include "dd/internal.hpp"

namespace quasar::dd {

using namespace detail;

namespace {

[[noreturn]] void usage(const std::string& msg) {
  throw Error(ErrorKind::usage, "dd: " + msg);
}

}  // namespace

// ============================================================================ handles

Bdd::Bdd(Manager* m, std::uint32_t e) : mgr_(m), edge_(e) {
  if (e > 1u) mgr_->impl_->ref(e >> 1);
}
Bdd::Bdd(const Bdd& o) : mgr_(o.mgr_), edge_(o.edge_) {
  if (mgr_ && edge_ > 1u) mgr_->impl_->ref(edge_ >> 1);
}
Bdd::Bdd(Bdd&& o) noexcept : mgr_(o.mgr_), edge_(o.edge_) {
  o.mgr_ = nullptr;
  o.edge_ = 0;
}
Bdd& Bdd::operator=(const Bdd& o) {
  if (o.mgr_ && o.edge_ > 1u) o.mgr_->impl_->ref(o.edge_ >> 1);
  if (mgr_ && edge_ > 1u) mgr_->impl_->deref(edge_ >> 1);
  mgr_ = o.mgr_;
  edge_ = o.edge_;
  return *this;
}
Bdd& Bdd::operator=(Bdd&& o) noexcept {
  if (this != &o) {
    if (mgr_ && edge_ > 1u) mgr_->impl_->deref(edge_ >> 1);
    mgr_ = o.mgr_;
    edge_ = o.edge_;
    o.mgr_ = nullptr;
    o.edge_ = 0;
  }
  return *this;
}
Bdd::~Bdd() {
  if (mgr_ && edge_ > 1u) mgr_->impl_->deref(edge_ >> 1);
}

bool Bdd::is_true() const {
  if (!mgr_) usage("empty BDD handle");
  return edge_ == kTrue;
}
bool Bdd::is_false() const {
  if (!mgr_) usage("empty BDD handle");
  return edge_ == kFalse;
}
bool Bdd::is_const() const {
  if (!mgr_) usage("empty BDD handle");
  return edge_ <= 1u;
}

Add::Add(Manager* m, std::uint32_t n) : mgr_(m), node_(n) {
  mgr_->impl_->ref(n);
}
Add::Add(const Add& o) : mgr_(o.mgr_), node_(o.node_) {
  if (mgr_) mgr_->impl_->ref(node_);
}
Add::Add(Add&& o) noexcept : mgr_(o.mgr_), node_(o.node_) {
  o.mgr_ = nullptr;
  o.node_ = 0;
}
Add& Add::operator=(const Add& o) {
  if (o.mgr_) o.mgr_->impl_->ref(o.node_);
  if (mgr_) mgr_->impl_->deref(node_);
  mgr_ = o.mgr_;
  node_ = o.node_;
  return *this;
}
Add& Add::operator=(Add&& o) noexcept {
  if (this != &o) {
    if (mgr_) mgr_->impl_->deref(node_);
    mgr_ = o.mgr_;
    node_ = o.node_;
    o.mgr_ = nullptr;
    o.node_ = 0;
  }
  return *this;
}
Add::~Add() {
  if (mgr_) mgr_->impl_->deref(node_);
}

// ============================================================================ Bdd members

#define QDD_IMPL(h)                             \
  if (!(h).mgr_) usage("empty BDD/ADD handle"); \
  Manager::Impl& m = *(h).mgr_->impl_

void Manager::Impl::check_var(Var v) const {
  if (v >= num_vars)
    usage("variable " + std::to_string(v) + " out of range (the manager has " +
          std::to_string(num_vars) + " variables)");
}

std::uint32_t Manager::Impl::bdd_arg(const Bdd& g) const {
  if (!g.valid()) usage("empty BDD handle");
  if (g.manager() != owner) usage("BDD handles of two managers mixed");
  return std::uint32_t(g.id());
}
std::uint32_t Manager::Impl::add_arg(const Add& g) const {
  if (!g.valid()) usage("empty ADD handle");
  if (g.manager() != owner) usage("ADD handles of two managers mixed");
  return std::uint32_t(g.id());
}
std::uint32_t Manager::Impl::cube_arg(const Bdd& cube) const {
  if (!cube.valid()) usage("empty VarSet (default-constructed; use Manager::var_set)");
  if (cube.manager() != owner) usage("VarSet of another manager");
  return std::uint32_t(cube.id());
}

Var Bdd::top_var() const {
  QDD_IMPL(*this);
  if (edge_ <= 1u) usage("top_var of a constant BDD");
  return m.level2var[m.level(edge_)];
}
Bdd Bdd::high() const {
  QDD_IMPL(*this);
  if (edge_ <= 1u) usage("high() of a constant BDD");
  std::uint32_t e0, e1;
  m.cof(edge_, m.level(edge_), e0, e1);
  return Bdd(mgr_, e1);
}
Bdd Bdd::low() const {
  QDD_IMPL(*this);
  if (edge_ <= 1u) usage("low() of a constant BDD");
  std::uint32_t e0, e1;
  m.cof(edge_, m.level(edge_), e0, e1);
  return Bdd(mgr_, e0);
}
Bdd Bdd::operator!() const {
  if (!mgr_) usage("empty BDD handle");
  return Bdd(mgr_, edge_ ^ 1u);
}
Bdd Bdd::operator&(const Bdd& g) const {
  QDD_IMPL(*this);
  const std::uint32_t a = edge_, b = m.bdd_arg(g);
  return Bdd(mgr_, m.run([&] { return m.and_rec(a, b); }));
}
Bdd Bdd::operator|(const Bdd& g) const {
  QDD_IMPL(*this);
  const std::uint32_t a = edge_, b = m.bdd_arg(g);
  return Bdd(mgr_, m.run([&] { return m.or_rec(a, b); }));
}
Bdd Bdd::operator^(const Bdd& g) const {
  QDD_IMPL(*this);
  const std::uint32_t a = edge_, b = m.bdd_arg(g);
  return Bdd(mgr_, m.run([&] { return m.xor_rec(a, b); }));
}
Bdd& Bdd::operator&=(const Bdd& g) {
  return *this = *this & g;
}
Bdd& Bdd::operator|=(const Bdd& g) {
  return *this = *this | g;
}
Bdd& Bdd::operator^=(const Bdd& g) {
  return *this = *this ^ g;
}
Bdd Bdd::xnor(const Bdd& g) const {
  return !(*this ^ g);
}
Bdd Bdd::implies(const Bdd& g) const {
  QDD_IMPL(*this);
  const std::uint32_t a = edge_, b = m.bdd_arg(g);
  return Bdd(mgr_, m.run([&] { return m.or_rec(a ^ 1u, b); }));
}

// ============================================================================ Add members

bool Add::is_const() const {
  QDD_IMPL(*this);
  return m.is_aterm(node_);
}
Value Add::value() const {
  QDD_IMPL(*this);
  if (!m.is_aterm(node_)) usage("value() of a non-constant ADD");
  return m.aval(node_);
}
Var Add::top_var() const {
  QDD_IMPL(*this);
  if (m.is_aterm(node_)) usage("top_var of a constant ADD");
  return m.level2var[m.alevel(node_)];
}
Add Add::high() const {
  QDD_IMPL(*this);
  if (m.is_aterm(node_)) usage("high() of a constant ADD");
  return Add(mgr_, m.node(node_).hi);
}
Add Add::low() const {
  QDD_IMPL(*this);
  if (m.is_aterm(node_)) usage("low() of a constant ADD");
  return Add(mgr_, m.node(node_).lo);
}
Add Add::operator+(const Add& g) const {
  if (!mgr_) usage("empty ADD handle");
  return mgr_->apply(AddOp::plus, *this, g);
}
Add Add::operator-(const Add& g) const {
  if (!mgr_) usage("empty ADD handle");
  return mgr_->apply(AddOp::minus, *this, g);
}
Add Add::operator*(const Add& g) const {
  if (!mgr_) usage("empty ADD handle");
  return mgr_->apply(AddOp::times, *this, g);
}
Add min(const Add& f, const Add& g) {
  if (!f.valid()) usage("empty ADD handle");
  return f.manager()->apply(AddOp::min, f, g);
}
Add max(const Add& f, const Add& g) {
  if (!f.valid()) usage("empty ADD handle");
  return f.manager()->apply(AddOp::max, f, g);
}

#undef QDD_IMPL

// ============================================================================ Manager

Manager::Manager(Options options) : impl_(std::make_unique<Impl>(this, options)) {}
Manager::~Manager() = default;

Var Manager::new_var() {
  Impl& m = *impl_;
  if (m.num_vars >= kMaxVars) usage("too many variables");
  // A new variable starts at the bottom level.
  m.var2level.push_back(m.num_vars);
  m.level2var.push_back(m.num_vars);
  if (!m.by_level.empty()) m.by_level.emplace_back();
  return m.num_vars++;
}
std::vector<Var> Manager::new_vars(std::size_t n) {
  std::vector<Var> out;
  out.reserve(n);
  for (std::size_t i = 0; i < n; ++i) out.push_back(new_var());
  return out;
}
std::size_t Manager::num_vars() const {
  return impl_->num_vars;
}

Bdd Manager::bdd_true() {
  return Bdd(this, kTrue);
}
Bdd Manager::bdd_false() {
  return Bdd(this, kFalse);
}
Bdd Manager::var(Var v) {
  Impl& m = *impl_;
  m.check_var(v);
  return Bdd(this, m.run([&] { return m.literal(m.var2level[v]); }));
}
Bdd Manager::nvar(Var v) {
  Impl& m = *impl_;
  m.check_var(v);
  return Bdd(this, m.run([&] { return m.literal(m.var2level[v]) ^ 1u; }));
}

Bdd Manager::cube(std::span<const Var> vars, std::span<const bool> values) {
  Impl& m = *impl_;
  if (vars.size() != values.size()) usage("cube: vars and values differ in length");
  std::vector<std::pair<Var, bool>> lits;
  for (std::size_t i = 0; i < vars.size(); ++i) {
    m.check_var(vars[i]);
    lits.emplace_back(vars[i], values[i]);
  }
  std::sort(lits.begin(), lits.end());
  for (std::size_t i = 1; i < lits.size(); ++i)
    if (lits[i].first == lits[i - 1].first && lits[i].second != lits[i - 1].second)
      return bdd_false();  // x & !x
  lits.erase(std::unique(lits.begin(), lits.end()), lits.end());
  return Bdd(this, m.run([&] {
    std::vector<std::pair<std::uint32_t, bool>> at;  // by level, bottom literal built first
    at.reserve(lits.size());
    for (const auto& [v, b] : lits) at.emplace_back(m.var2level[v], b);
    std::sort(at.begin(), at.end());
    std::uint32_t r = kTrue;
    for (std::size_t i = at.size(); i-- > 0;)
      r = at[i].second ? m.make_bdd(at[i].first, kFalse, r) : m.make_bdd(at[i].first, r, kFalse);
    return r;
  }));
}

Bdd Manager::cube(std::span<const Var> vars, const std::vector<bool>& values) {
  std::unique_ptr<bool[]> buf(new bool[values.size() + 1]);
  for (std::size_t i = 0; i < values.size(); ++i) buf[i] = values[i];
  return cube(vars, std::span<const bool>(buf.get(), values.size()));
}

Bdd Manager::ite(const Bdd& f, const Bdd& g, const Bdd& h) {
  Impl& m = *impl_;
  const std::uint32_t a = m.bdd_arg(f), b = m.bdd_arg(g), c = m.bdd_arg(h);
  return Bdd(this, m.run([&] { return m.ite_rec(a, b, c); }));
}

VarSet Manager::var_set(std::span<const Var> vars) {
  Impl& m = *impl_;
  std::vector<Var> sorted(vars.begin(), vars.end());
  for (Var v : sorted) m.check_var(v);
  std::sort(sorted.begin(), sorted.end());
  sorted.erase(std::unique(sorted.begin(), sorted.end()), sorted.end());
  VarSet vs;
  auto [it, fresh] = m.varset_ids.emplace(sorted, std::uint32_t(m.varset_ids.size() + 1));
  (void)fresh;
  vs.id_ = it->second;
  vs.cube_ = Bdd(this, m.run([&] { return m.positive_cube(sorted); }));  // levels inside
  vs.vars_ = std::move(sorted);
  return vs;
}

Bdd Manager::exists(const Bdd& f, const VarSet& vs) {
  Impl& m = *impl_;
  const std::uint32_t a = m.bdd_arg(f), c = m.cube_arg(vs.cube_);
  return Bdd(this, m.run([&] { return m.exists_rec(a, c); }));
}
Bdd Manager::forall(const Bdd& f, const VarSet& vs) {
  Impl& m = *impl_;
  const std::uint32_t a = m.bdd_arg(f), c = m.cube_arg(vs.cube_);
  return Bdd(this, m.run([&] { return m.exists_rec(a ^ 1u, c) ^ 1u; }));
}
Bdd Manager::and_exists(const Bdd& f, const Bdd& g, const VarSet& vs) {
  Impl& m = *impl_;
  const std::uint32_t a = m.bdd_arg(f), b = m.bdd_arg(g), c = m.cube_arg(vs.cube_);
  return Bdd(this, m.run([&] { return m.and_exists_rec(a, b, c); }));
}

Bdd Manager::restrict(const Bdd& f, Var v, bool value) {
  Impl& m = *impl_;
  const std::uint32_t a = m.bdd_arg(f);
  m.check_var(v);
  return Bdd(this, m.run([&] {
    return m.cofactor_rec(a, m.literal(m.var2level[v]) ^ (value ? 0u : 1u));
  }));
}

Bdd Manager::simplify(const Bdd& f, const Bdd& care) {
  Impl& m = *impl_;
  const std::uint32_t a = m.bdd_arg(f), c = m.bdd_arg(care);
  return Bdd(this, m.run([&] { return m.simplify_rec(a, c); }));
}

Bdd Manager::cofactor(const Bdd& f, const Bdd& cube) {
  Impl& m = *impl_;
  const std::uint32_t a = m.bdd_arg(f), c = m.bdd_arg(cube);
  if (c == kFalse) usage("cofactor by the false cube");
  for (std::uint32_t e = c; e > 1u;) {
    std::uint32_t e0, e1;
    m.cof(e, m.level(e), e0, e1);
    if (e0 == kFalse)
      e = e1;
    else if (e1 == kFalse)
      e = e0;
    else
      usage("cofactor: the second argument is not a cube");
  }
  return Bdd(this, m.run([&] { return m.cofactor_rec(a, c); }));
}

Bdd Manager::compose(const Bdd& f, Var v, const Bdd& g) {
  Impl& m = *impl_;
  const std::uint32_t a = m.bdd_arg(f), b = m.bdd_arg(g);
  m.check_var(v);
  return Bdd(this, m.run([&] { return m.compose_rec(a, m.var2level[v], b); }));
}

Substitution Manager::substitution(std::span<const std::pair<Var, Bdd>> map) {
  Impl& m = *impl_;
  std::vector<std::uint32_t> key;
  for (const auto& [v, g] : map) {
    m.check_var(v);
    const std::uint32_t e = m.bdd_arg(g);
    if (key.size() <= v) key.resize(v + 1, kNone);
    if (key[v] != kNone) usage("substitution maps variable " + std::to_string(v) + " twice");
    key[v] = e;
  }
  // Identity entries (v -> var(v)) are no substitution at all.
  for (std::size_t v = 0; v < key.size(); ++v) {
    if (key[v] == kNone) continue;
    const std::uint32_t e = key[v];
    if (e > 1u && m.level(e) == m.var2level[v] && (e & 1u) == 0 && m.node(e >> 1).lo == kFalse &&
        m.node(e >> 1).hi == kTrue)
      key[v] = kNone;
  }
  while (!key.empty() && key.back() == kNone) key.pop_back();
  auto it = m.subst_ids.find(key);
  std::uint32_t id;
  if (it != m.subst_ids.end()) {
    id = it->second;
  } else {
    id = std::uint32_t(m.substs.size());
    if (id >= kKeyMask) usage("too many distinct substitutions");
    SubstRec rec;
    rec.map = key;
    m.level_map(rec);
    for (std::uint32_t e : key)
      if (e != kNone && e > 1u)
        m.ref(e >> 1);  // interned substitutions live as long as the manager
    m.substs.push_back(std::move(rec));
    m.subst_ids.emplace(key, id);
  }
  Substitution s;
  s.id_ = id;
  s.mgr_ = this;
  s.map_.resize(key.size());
  for (std::size_t v = 0; v < key.size(); ++v)
    if (key[v] != kNone) s.map_[v] = Bdd(this, key[v]);
  return s;
}

namespace {
std::uint32_t subst_id(const Manager* self, std::uint32_t raw_id, const Manager* owner) {
  if (raw_id == 0 || owner == nullptr) usage("empty Substitution (use Manager::substitution)");
  if (owner != self) usage("Substitution of another manager");
  return raw_id;
}
}  // namespace

Bdd Manager::vector_compose(const Bdd& f, const Substitution& s) {
  Impl& m = *impl_;
  const std::uint32_t a = m.bdd_arg(f);
  const std::uint32_t sid = subst_id(this, s.id_, s.mgr_);
  return Bdd(this, m.run([&] { return m.vcompose_rec(a, sid); }));
}

Permutation Manager::permutation(std::span<const std::pair<Var, Var>> map) {
  Impl& m = *impl_;
  std::vector<std::uint32_t> key;
  std::vector<Var> targets;
  for (const auto& [v, w] : map) {
    m.check_var(v);
    m.check_var(w);
    if (key.size() <= v) key.resize(v + 1, kNone);
    if (key[v] != kNone) usage("permutation maps variable " + std::to_string(v) + " twice");
    key[v] = w;
    targets.push_back(w);
  }
  std::sort(targets.begin(), targets.end());
  if (std::adjacent_find(targets.begin(), targets.end()) != targets.end())
    usage("permutation is not injective (two variables map to one)");
  for (std::size_t v = 0; v < key.size(); ++v)
    if (key[v] == v) key[v] = kNone;
  while (!key.empty() && key.back() == kNone) key.pop_back();
  auto it = m.perm_ids.find(key);
  std::uint32_t id;
  if (it != m.perm_ids.end()) {
    id = it->second;
  } else {
    id = std::uint32_t(m.perms.size());
    if (id >= kKeyMask) usage("too many distinct permutations");
    PermRec rec;
    rec.map = key;
    m.level_map(rec);
    m.perms.push_back(std::move(rec));
    m.perm_ids.emplace(key, id);
  }
  Permutation p;
  p.id_ = id;
  p.mgr_ = this;
  p.map_.resize(key.size());
  for (std::size_t v = 0; v < key.size(); ++v) p.map_[v] = key[v] == kNone ? Var(v) : key[v];
  return p;
}

namespace {
std::uint32_t perm_id(const Manager* self, std::uint32_t raw_id, const Manager* owner) {
  if (raw_id == 0 || owner == nullptr) usage("empty Permutation (use Manager::permutation)");
  if (owner != self) usage("Permutation of another manager");
  return raw_id;
}
}  // namespace

Bdd Manager::permute(const Bdd& f, const Permutation& p) {
  Impl& m = *impl_;
  const std::uint32_t a = m.bdd_arg(f);
  const std::uint32_t pid = perm_id(this, p.id_, p.mgr_);
  return Bdd(this, m.run([&] { return m.permute_rec(a, pid); }));
}

// ============================================================================ inspection

std::vector<Var> Manager::support(const Bdd& f) {
  Impl& m = *impl_;
  const std::uint32_t a = m.bdd_arg(f);
  std::vector<Var> out;
  m.visit(std::span<const std::uint32_t>(&a, 1), false, [&](std::uint32_t i) {
    const std::uint32_t l = m.node(i).var & kLevelMask;
    if (l != kTermLevel) out.push_back(m.level2var[l]);
  });
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::size_t Manager::node_count(const Bdd& f) {
  return node_count(std::span<const Bdd>(&f, 1));
}

std::size_t Manager::node_count(std::span<const Bdd> roots) {
  Impl& m = *impl_;
  std::vector<std::uint32_t> edges;
  for (const Bdd& r : roots) edges.push_back(m.bdd_arg(r));
  std::size_t n = 0;
  m.visit(edges, false, [&](std::uint32_t i) { n += i != 0; });
  return n;
}

double Manager::sat_count(const Bdd& f, std::size_t nvars) {
  Impl& m = *impl_;
  const std::uint32_t a = m.bdd_arg(f);
  if (a <= 1u) return a == kTrue ? std::ldexp(1.0, int(nvars)) : 0.0;
  // Density (fraction of satisfying assignments), independent of the variable count. Each
  // node keeps the densities of itself and of its complement, both computed as averages:
  // 1 - d would cancel catastrophically for sparse functions. long double widens the
  // exponent range (densities down to 2^-16382).
  using D = long double;
  struct Pair {
    D pos, neg;
  };
  std::unordered_map<std::uint32_t, Pair> memo;
  memo.reserve(64);
  auto rec = [&](auto&& self, std::uint32_t i) -> Pair {
    if (i == 0) return {1.0L, 0.0L};
    auto it = memo.find(i);
    if (it != memo.end()) return it->second;
    const Node& n = m.node(i);
    const std::uint32_t lo = n.lo, hi = n.hi;
    Pair pl = self(self, lo >> 1);
    if (lo & 1u) std::swap(pl.pos, pl.neg);
    Pair ph = self(self, hi >> 1);
    if (hi & 1u) std::swap(ph.pos, ph.neg);
    const Pair r{0.5L * (pl.pos + ph.pos), 0.5L * (pl.neg + ph.neg)};
    memo.emplace(i, r);
    return r;
  };
  const Pair p = rec(rec, a >> 1);
  const D d = (a & 1u) ? p.neg : p.pos;
  return double(std::ldexp(d, int(nvars)));
}

std::optional<std::vector<std::pair<Var, bool>>> Manager::pick_cube(const Bdd& f) {
  Impl& m = *impl_;
  std::uint32_t e = m.bdd_arg(f);
  if (e == kFalse) return std::nullopt;
  std::vector<std::pair<Var, bool>> out;
  while (e > 1u) {
    const std::uint32_t l = m.level(e);
    std::uint32_t e0, e1;
    m.cof(e, l, e0, e1);
    if (e0 != kFalse) {
      out.emplace_back(m.level2var[l], false);
      e = e0;
    } else {
      out.emplace_back(m.level2var[l], true);
      e = e1;
    }
  }
  return out;
}

namespace {
// Position of each variable in `vars` (-1 = absent); checks that f's support is inside.
std::vector<int> positions(Manager& mgr, const Bdd& f, std::span<const Var> vars) {
  std::vector<int> pos(mgr.num_vars(), -1);
  for (std::size_t i = 0; i < vars.size(); ++i) {
    if (vars[i] >= mgr.num_vars()) usage("variable " + std::to_string(vars[i]) + " out of range");
    pos[vars[i]] = int(i);
  }
  for (Var v : mgr.support(f))
    if (pos[v] < 0) usage("variable " + std::to_string(v) + " of the support is not in vars");
  return pos;
}
}  // namespace

std::optional<std::vector<bool>> Manager::pick_minterm(const Bdd& f, std::span<const Var> vars) {
  const std::vector<int> pos = positions(*this, f, vars);
  auto c = pick_cube(f);
  if (!c) return std::nullopt;
  std::vector<bool> out(vars.size(), false);
  for (auto [v, b] : *c) out[std::size_t(pos[v])] = b;
  return out;
}

void Manager::for_each_cube(const Bdd& f, std::span<const Var> vars,
                            const std::function<void(std::span<const std::int8_t>)>& fn) {
  Impl& m = *impl_;
  const std::uint32_t root = m.bdd_arg(f);
  const std::vector<int> pos = positions(*this, f, vars);
  std::vector<std::int8_t> vals(vars.size(), -1);
  // f is held by the caller's handle, so every node below it survives any GC that fn's own
  // operations may trigger (nodes never move... but the array may: re-read through m).
  auto rec = [&](auto&& self, std::uint32_t e) -> void {
    if (e == kFalse) return;
    if (e == kTrue) {
      fn(std::span<const std::int8_t>(vals));
      return;
    }
    const std::uint32_t l = m.level(e);
    std::uint32_t e0, e1;
    m.cof(e, l, e0, e1);
    const std::size_t p = std::size_t(pos[m.level2var[l]]);
    vals[p] = 0;
    self(self, e0);
    vals[p] = 1;
    self(self, e1);
    vals[p] = -1;
  };
  rec(rec, root);
}

void Manager::for_each_minterm(const Bdd& f, std::span<const Var> vars,
                               const std::function<void(std::span<const bool>)>& fn) {
  std::vector<bool> bits(vars.size());
  std::unique_ptr<bool[]> buf(new bool[vars.size() + 1]);
  for_each_cube(f, vars, [&](std::span<const std::int8_t> cube) {
    std::vector<std::size_t> free;
    for (std::size_t i = 0; i < cube.size(); ++i) {
      if (cube[i] < 0)
        free.push_back(i);
      else
        buf[i] = cube[i] == 1;
    }
    if (free.size() >= 63) usage("for_each_minterm: too many don't-care variables");
    const std::uint64_t n = std::uint64_t{1} << free.size();
    for (std::uint64_t k = 0; k < n; ++k) {
      for (std::size_t j = 0; j < free.size(); ++j) buf[free[j]] = (k >> j) & 1u;
      fn(std::span<const bool>(buf.get(), vars.size()));
    }
  });
}

bool Manager::eval(const Bdd& f, std::span<const bool> assignment) {
  Impl& m = *impl_;
  std::uint32_t e = m.bdd_arg(f);
  if (assignment.size() < m.num_vars) usage("eval: assignment shorter than num_vars()");
  while (e > 1u) {
    const std::uint32_t l = m.level(e);
    std::uint32_t e0, e1;
    m.cof(e, l, e0, e1);
    e = assignment[m.level2var[l]] ? e1 : e0;
  }
  return e == kTrue;
}

bool Manager::eval(const Bdd& f, const std::vector<bool>& assignment) {
  std::unique_ptr<bool[]> buf(new bool[assignment.size() + 1]);
  for (std::size_t i = 0; i < assignment.size(); ++i) buf[i] = assignment[i];
  return eval(f, std::span<const bool>(buf.get(), assignment.size()));
}

std::string Manager::to_dot(std::span<const Bdd> roots, std::span<const std::string> names) {
  Impl& m = *impl_;
  std::vector<std::uint32_t> edges;
  for (const Bdd& r : roots) edges.push_back(m.bdd_arg(r));
  std::vector<std::uint32_t> inner;
  m.visit(edges, false, [&](std::uint32_t i) {
    if (i != 0) inner.push_back(i);
  });
  std::sort(inner.begin(), inner.end());
  std::ostringstream os;
  os << "digraph bdd {\n  node [shape=circle];\n  n0 [shape=box,label=\"1\"];\n";
  auto label = [&](std::uint32_t v) {
    return v < names.size() ? names[v] : "x" + std::to_string(v);
  };
  for (std::uint32_t i : inner) {
    const Node& n = m.node(i);
    os << "  n" << i << " [label=\"" << label(m.level2var[n.var]) << "\"];\n";
    os << "  n" << i << " -> n" << (n.hi >> 1) << ";\n";
    os << "  n" << i << " -> n" << (n.lo >> 1) << " [style=dashed"
       << ((n.lo & 1u) ? ",arrowhead=odot" : "") << "];\n";
  }
  for (std::size_t r = 0; r < edges.size(); ++r) {
    os << "  r" << r << " [shape=plaintext,label=\"f" << r << "\"];\n";
    os << "  r" << r << " -> n" << (edges[r] >> 1) << ((edges[r] & 1u) ? " [arrowhead=odot]" : "")
       << ";\n";
  }
  os << "}\n";
  return os.str();
}

// ============================================================================ ADD

Add Manager::add_const(Value v) {
  Impl& m = *impl_;
  return Add(this, m.run([&] { return m.aconst(v); }));
}

Add Manager::add_from_bdd(const Bdd& f, Value then_value, Value else_value) {
  Impl& m = *impl_;
  const std::uint32_t a = m.bdd_arg(f);
  return Add(this,
             m.run([&] { return m.add_ite_rec(a, m.aconst(then_value), m.aconst(else_value)); }));
}

Add Manager::apply(AddOp op, const Add& f, const Add& g) {
  Impl& m = *impl_;
  const std::uint32_t a = m.add_arg(f), b = m.add_arg(g);
  return Add(this, m.run([&] { return m.add_apply_rec(op, a, b); }));
}

Add Manager::ite(const Bdd& c, const Add& t, const Add& e) {
  Impl& m = *impl_;
  const std::uint32_t a = m.bdd_arg(c), b = m.add_arg(t), d = m.add_arg(e);
  return Add(this, m.run([&] { return m.add_ite_rec(a, b, d); }));
}

Add Manager::abstract(AddOp op, const Add& f, const VarSet& vs) {
  Impl& m = *impl_;
  if (op != AddOp::min && op != AddOp::max && op != AddOp::plus)
    usage("abstract: the operator must be min, max or plus");
  const std::uint32_t a = m.add_arg(f), c = m.cube_arg(vs.cube_);
  return Add(this, m.run([&] { return m.add_abstract_rec(op, a, c); }));
}

Bdd Manager::threshold(const Add& f, Cmp cmp, Value k) {
  Impl& m = *impl_;
  const std::uint32_t a = m.add_arg(f);
  return Bdd(this, m.run([&] { return m.threshold_rec(a, cmp, k, m.aconst(k)); }));
}

Add Manager::restrict(const Add& f, Var v, bool value) {
  Impl& m = *impl_;
  const std::uint32_t a = m.add_arg(f);
  m.check_var(v);
  return Add(this, m.run([&] { return m.add_restrict_rec(a, m.var2level[v], value ? 1u : 0u); }));
}

Add Manager::and_abstract(AddOp op, const Bdd& c, const Add& f, const VarSet& vs) {
  Impl& m = *impl_;
  if (op != AddOp::min && op != AddOp::max) usage("and_abstract: the operator must be min or max");
  const std::uint32_t b = m.bdd_arg(c), a = m.add_arg(f), cube = m.cube_arg(vs.cube_);
  return Add(this, m.run([&] {
    return m.add_and_abstract_rec(op, b, a, cube, m.aconst(op == AddOp::min ? kInf : 0));
  }));
}

Add Manager::simplify(const Add& f, const Bdd& care) {
  Impl& m = *impl_;
  const std::uint32_t a = m.add_arg(f), c = m.bdd_arg(care);
  return Add(this, m.run([&] { return m.add_simplify_rec(a, c); }));
}

Add Manager::vector_compose(const Add& f, const Substitution& s) {
  Impl& m = *impl_;
  const std::uint32_t a = m.add_arg(f);
  const std::uint32_t sid = subst_id(this, s.id_, s.mgr_);
  return Add(this, m.run([&] { return m.add_vcompose_rec(a, sid); }));
}

Add Manager::permute(const Add& f, const Permutation& p) {
  Impl& m = *impl_;
  const std::uint32_t a = m.add_arg(f);
  const std::uint32_t pid = perm_id(this, p.id_, p.mgr_);
  return Add(this, m.run([&] { return m.add_permute_rec(a, pid); }));
}

std::vector<Value> Manager::leaves(const Add& f) {
  Impl& m = *impl_;
  const std::uint32_t a = m.add_arg(f);
  std::vector<Value> out;
  m.visit(std::span<const std::uint32_t>(&a, 1), true, [&](std::uint32_t i) {
    if ((m.node(i).var & ~kMarkFlag) == kAddTermVar) out.push_back(m.aval(i));
  });
  std::sort(out.begin(), out.end());
  return out;
}

Value Manager::eval(const Add& f, std::span<const bool> assignment) {
  Impl& m = *impl_;
  std::uint32_t a = m.add_arg(f);
  if (assignment.size() < m.num_vars) usage("eval: assignment shorter than num_vars()");
  while (!m.is_aterm(a)) a = assignment[m.level2var[m.alevel(a)]] ? m.node(a).hi : m.node(a).lo;
  return m.aval(a);
}

Value Manager::eval(const Add& f, const std::vector<bool>& assignment) {
  std::unique_ptr<bool[]> buf(new bool[assignment.size() + 1]);
  for (std::size_t i = 0; i < assignment.size(); ++i) buf[i] = assignment[i];
  return eval(f, std::span<const bool>(buf.get(), assignment.size()));
}

std::size_t Manager::node_count(const Add& f) {
  Impl& m = *impl_;
  const std::uint32_t a = m.add_arg(f);
  std::size_t n = 0;
  m.visit(std::span<const std::uint32_t>(&a, 1), true, [&](std::uint32_t) { ++n; });
  return n;
}

// ============================================================================ memory

void Manager::gc() {
  impl_->gc();
}

void Manager::set_node_limit(std::uint64_t limit) {
  impl_->node_limit = limit;
  impl_->fast_budget = 0;  // recomputed under the new limit
}

void Manager::set_deadline(Deadline d) {
  impl_->deadline = d;
  impl_->fast_budget = 0;
}

// ============================================================================ order

std::uint32_t Manager::level_of(Var v) const {
  impl_->check_var(v);
  return impl_->var2level[v];
}

Var Manager::var_at_level(std::uint32_t level) const {
  if (level >= impl_->num_vars)
    usage("level " + std::to_string(level) + " out of range (the manager has " +
          std::to_string(impl_->num_vars) + " variables)");
  return impl_->level2var[level];
}

std::vector<Var> Manager::order() const {
  return impl_->level2var;
}

void Manager::reorder() {
  impl_->sift();
}

void Manager::set_order(std::span<const Var> order) {
  Impl& m = *impl_;
  if (order.size() != m.num_vars)
    usage("set_order: " + std::to_string(order.size()) + " variables given, the manager has " +
          std::to_string(m.num_vars));
  std::vector<bool> seen(m.num_vars, false);
  for (Var v : order) {
    m.check_var(v);
    if (seen[v]) usage("set_order: variable " + std::to_string(v) + " given twice");
    seen[v] = true;
  }
  m.set_order(std::vector<Var>(order.begin(), order.end()));
}

void Manager::set_auto_reorder(bool on, std::uint64_t threshold) {
  Impl& m = *impl_;
  m.auto_reorder = on;
  if (threshold != 0) m.reorder_next = threshold;
  m.reorder_check_at = m.reorder_next;
  m.fast_budget = 0;
}

void Manager::set_max_growth(double growth) {
  if (!(growth >= 1.0)) usage("max_growth must be at least 1");
  impl_->max_growth = growth;
}

Stats Manager::stats() const {
  const Impl& m = *impl_;
  Stats s;
  s.reorder_count = m.reorder_count;
  s.reorder_auto_count = m.reorder_auto_count;
  s.reorder_swaps = m.reorder_swaps;
  s.reorder_seconds = m.reorder_seconds;
  s.reorder_last_before = m.reorder_last_before;
  s.reorder_last_after = m.reorder_last_after;
  s.nodes_created = m.nodes_created;
  s.live_nodes = m.allocated;
  s.peak_live_nodes = std::max(m.peak_allocated, m.allocated);
  s.allocated_nodes = m.allocated;
  s.gc_count = m.gc_count;
  s.gc_seconds = m.gc_seconds;
  s.cache_lookups = m.cache_lookups;
  s.cache_hits = m.cache_hits;
  const std::size_t cap = std::max<std::size_t>(m.nodes.size(), 1);
  s.bytes_per_node = sizeof(Node) + (m.table.size() * sizeof(std::uint64_t)) / cap +
                     (m.cache.size() * sizeof(CacheEntry)) / cap;
  s.node_limit = m.node_limit;
  return s;
}

}  // namespace quasar::dd
