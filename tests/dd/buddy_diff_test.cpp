// Differential test against BuDDy: the same random operation sequence runs in both
// kernels; every result is translated from our graph into BuDDy (which is canonical)
// and must be the very same BuDDy node, must have the same sat count, and equal
// functions in the pool must be equal handles in both kernels (canonicity). The reordering
// variants reorder our manager (sifting, random orders, automatic sifting) and BuDDy's
// (its own sifting) in the middle of the run: functions must still agree; node counts
// with and without sifting are reported as statistics.
#include <bdd.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <unordered_map>

#include "dd/dd.hpp"
#include "tests/common/workload.hpp"

namespace quasar::dd {
namespace {

constexpr int kVars = 16;
constexpr int kPool = 48;
constexpr int kBuddyVars = 4 * kVars;

std::uint64_t op_count() {
  if (const char* s = std::getenv("QUASAR_DD_DIFF_OPS")) return std::strtoull(s, nullptr, 10);
  return quasar::test::workload(120000, 30000);  // still a substantial run under the sanitizers
}

// Rebuilds our BDD inside BuDDy, bottom-up (memoized on our node, with complement).
class ToBuddy {
 public:
  explicit ToBuddy(Manager& m) : m_(m) {}
  bdd operator()(const Bdd& f) {
    memo_.clear();
    return rec(f);
  }

 private:
  bdd rec(const Bdd& f) {
    if (f.is_true()) return bddtrue;
    if (f.is_false()) return bddfalse;
    auto it = memo_.find(f.id());
    if (it != memo_.end()) return it->second;
    bdd r = bdd_ite(bdd_ithvar(int(f.top_var())), rec(f.high()), rec(f.low()));
    memo_.emplace(f.id(), r);
    return r;
  }
  Manager& m_;
  std::unordered_map<std::uint64_t, bdd> memo_;
};

class BuddySession {
 public:
  BuddySession() {
    bdd_init(1 << 22, 1 << 18);
    // BuDDy sizes its internal reference stack by the variable count (2n+4 entries) and
    // overruns it in deep compose/veccompose recursions over all n levels; spare unused
    // variables keep it in bounds (seen with valgrind). Sat counts are rescaled.
    bdd_setvarnum(kBuddyVars);
    bdd_setmaxincrease(1 << 22);
  }
  ~BuddySession() { bdd_done(); }
};

struct Slot {
  Bdd ours;
  bdd theirs;
};

/// How the run reorders (0 = never): every `every` operations ours sifts (and every other
/// time then moves to a random order), and BuDDy sifts when `buddy_sift`.
struct ReorderPlan {
  std::uint64_t every = 0;
  bool buddy_sift = false;
};

struct DiffCounts {
  std::uint64_t reorders = 0;
  std::uint64_t auto_reorders = 0;           ///< our automatic siftings
  std::uint64_t pool_nodes_ours_before = 0;  ///< pool node counts summed over reorderings
  std::uint64_t pool_nodes_ours_after = 0;
  std::uint64_t pool_nodes_buddy = 0;  ///< BuDDy's pool node counts at the same points
  std::uint64_t checked = 0;
  std::uint64_t limit_hits = 0;
  std::uint64_t checked_after_limit = 0;  ///< results checked after the first failed operation
};

void run_differential(Options opt, std::uint64_t seed, std::uint64_t ops, DiffCounts* out = nullptr,
                      ReorderPlan plan = {}) {
  BuddySession session;
  if (plan.buddy_sift) {
    bdd_varblockall();      // BuDDy sifts blocks: one per variable
    bdd_gbc_hook(nullptr);  // its collections during reordering would print
  }
  Manager m(opt);
  const std::vector<Var> vars = m.new_vars(kVars);
  std::mt19937_64 rng(seed);
  auto rnd = [&](std::uint64_t n) {
    return std::uniform_int_distribution<std::uint64_t>(0, n - 1)(rng);
  };
  ToBuddy to_buddy(m);

  auto fresh_slot = [&](Slot& s) {
    // A literal or a small random clause/cube keeps the pool's sizes moderate.
    const int v = int(rnd(kVars));
    const bool pos = rnd(2);
    s.ours = pos ? m.var(Var(v)) : m.nvar(Var(v));
    s.theirs = pos ? bdd_ithvar(v) : bdd_nithvar(v);
    const int extra = int(rnd(3));
    for (int k = 0; k < extra; ++k) {
      const int w = int(rnd(kVars));
      if (rnd(2)) {
        s.ours |= m.var(Var(w));
        s.theirs |= bdd_ithvar(w);
      } else {
        s.ours &= m.nvar(Var(w));
        s.theirs &= bdd_nithvar(w);
      }
    }
  };
  std::vector<Slot> pool(kPool);
  for (Slot& s : pool) fresh_slot(s);

  auto random_vars = [&](int max_k) {
    std::vector<Var> vs;
    const int k = 1 + int(rnd(std::uint64_t(max_k)));
    for (int i = 0; i < k; ++i) vs.push_back(Var(rnd(kVars)));
    return vs;
  };
  auto buddy_set = [&](const std::vector<Var>& vs) {
    bdd s = bddtrue;
    for (Var v : vs) s &= bdd_ithvar(int(v));
    return s;
  };

  std::uint64_t checked = 0, limit_hits = 0, checked_after_limit = 0;
  DiffCounts stats;
  auto pool_nodes = [&] {
    std::vector<Bdd> ours;
    std::vector<bdd> theirs;
    for (const Slot& s : pool) {
      ours.push_back(s.ours);
      theirs.push_back(s.theirs);
    }
    return std::pair<std::uint64_t, std::uint64_t>(
        m.node_count(ours), std::uint64_t(bdd_anodecount(theirs.data(), int(theirs.size()))));
  };
  std::vector<Var> order(kVars);
  for (int i = 0; i < kVars; ++i) order[std::size_t(i)] = Var(i);
  bool after_limit = false;
  for (std::uint64_t step = 0; step < ops; ++step) {
    Slot& a = pool[rnd(kPool)];
    Slot& b = pool[rnd(kPool)];
    Slot& c = pool[rnd(kPool)];
    Slot r;
    const int op = int(rnd(16));
    try {
      switch (op) {
        case 0:
          r = {a.ours & b.ours, a.theirs & b.theirs};
          break;
        case 1:
          r = {a.ours | b.ours, a.theirs | b.theirs};
          break;
        case 2:
          r = {a.ours ^ b.ours, a.theirs ^ b.theirs};
          break;
        case 3:
          r = {m.ite(a.ours, b.ours, c.ours), bdd_ite(a.theirs, b.theirs, c.theirs)};
          break;
        case 4:
          r = {!a.ours, !a.theirs};
          break;
        case 5: {
          auto vs = random_vars(5);
          r = {m.exists(a.ours, m.var_set(vs)), bdd_exist(a.theirs, buddy_set(vs))};
          break;
        }
        case 6: {
          auto vs = random_vars(5);
          r = {m.forall(a.ours, m.var_set(vs)), bdd_forall(a.theirs, buddy_set(vs))};
          break;
        }
        case 7:
        case 8: {
          auto vs = random_vars(6);
          r = {m.and_exists(a.ours, b.ours, m.var_set(vs)),
               bdd_appex(a.theirs, b.theirs, bddop_and, buddy_set(vs))};
          break;
        }
        case 9: {
          const Var v = Var(rnd(kVars));
          const bool val = rnd(2);
          r = {m.restrict(a.ours, v, val),
               bdd_restrict(a.theirs, val ? bdd_ithvar(int(v)) : bdd_nithvar(int(v)))};
          break;
        }
        case 10: {
          auto vs = random_vars(3);
          std::vector<bool> vals;
          bdd cube = bddtrue;
          bool consistent = true;
          for (Var v : vs) {
            bool val = rnd(2);
            for (std::size_t i = 0; i < vals.size(); ++i)
              if (vs[i] == v) val = vals[i];  // keep the cube satisfiable
            vals.push_back(val);
            cube &= val ? bdd_ithvar(int(v)) : bdd_nithvar(int(v));
          }
          (void)consistent;
          r = {m.cofactor(a.ours, m.cube(vs, vals)), bdd_restrict(a.theirs, cube)};
          break;
        }
        case 11: {
          const Var v = Var(rnd(kVars));
          r = {m.compose(a.ours, v, b.ours), bdd_compose(a.theirs, b.theirs, int(v))};
          break;
        }
        case 12: {
          std::vector<std::pair<Var, Bdd>> sub;
          bddPair* pair = bdd_newpair();
          std::vector<bool> used(kVars, false);
          const int k = 1 + int(rnd(4));
          for (int i = 0; i < k; ++i) {
            const Var v = Var(rnd(kVars));
            if (used[v]) continue;
            used[v] = true;
            const Slot& g = pool[rnd(kPool)];
            sub.emplace_back(v, g.ours);
            bdd_setbddpair(pair, int(v), g.theirs);
          }
          r = {m.vector_compose(a.ours, m.substitution(sub)), bdd_veccompose(a.theirs, pair)};
          bdd_freepair(pair);
          break;
        }
        case 13: {
          // A random renaming that permutes k variables among themselves (BuDDy's replace
          // rejects targets that stay in the support).
          std::vector<Var> src(kVars);
          for (int i = 0; i < kVars; ++i) src[i] = Var(i);
          std::shuffle(src.begin(), src.end(), rng);
          const int k = 1 + int(rnd(6));
          std::vector<Var> dst(src.begin(), src.begin() + k);
          std::shuffle(dst.begin(), dst.end(), rng);
          std::vector<std::pair<Var, Var>> map;
          bddPair* pair = bdd_newpair();
          for (int i = 0; i < k; ++i) {
            map.emplace_back(src[i], dst[i]);
            bdd_setpair(pair, int(src[i]), int(dst[i]));
          }
          r = {m.permute(a.ours, m.permutation(map)), bdd_replace(a.theirs, pair)};
          bdd_freepair(pair);
          break;
        }
        case 14:
          r = {a.ours.implies(b.ours), bdd_imp(a.theirs, b.theirs)};
          break;
        default:
          fresh_slot(r);
          break;
      }
    } catch (const Error& e) {
      if (e.kind() != ErrorKind::node_limit || opt.node_limit == 0) throw;
      ++limit_hits;
      // The failed operation must leave its operands intact (still BuDDy's functions).
      for (const Slot* s : {&a, &b, &c})
        ASSERT_EQ(to_buddy(s->ours).id(), s->theirs.id()) << "operand changed by a failed op";
      after_limit = true;
      continue;
    }
    // Exact comparison: our graph rebuilt in BuDDy is BuDDy's result node.
    ASSERT_EQ(to_buddy(r.ours).id(), r.theirs.id()) << "op " << op << " step " << step;
    ASSERT_EQ(m.sat_count(r.ours, kVars), std::ldexp(bdd_satcount(r.theirs), kVars - kBuddyVars))
        << "op " << op;
    ++checked;
    if (after_limit) ++checked_after_limit;
    // Keep the pool small-ish: big results are replaced by fresh ones.
    Slot& dst = pool[rnd(kPool)];
    if (m.node_count(r.ours) > 3000)
      fresh_slot(dst);
    else
      dst = std::move(r);
    // Canonicity across the pool: equal in BuDDy <=> equal handles here.
    if (step % 8 == 0) {
      std::unordered_map<int, std::uint64_t> fwd;
      std::unordered_map<std::uint64_t, int> bwd;
      for (const Slot& s : pool) {
        auto [it, fresh] = fwd.emplace(s.theirs.id(), s.ours.id());
        ASSERT_TRUE(fresh || it->second == s.ours.id()) << "same function, two handles";
        auto [jt, fresh2] = bwd.emplace(s.ours.id(), s.theirs.id());
        ASSERT_TRUE(fresh2 || jt->second == s.theirs.id()) << "one handle, two functions";
      }
    }
    if (step % 5000 == 4999) m.gc();  // explicit collections on top of the automatic ones
    if (plan.every != 0 && step % plan.every == plan.every - 1) {
      const auto [before, unused] = pool_nodes();
      (void)unused;
      m.reorder();
      if (plan.buddy_sift) bdd_reorder(BDD_REORDER_SIFT);
      const auto [after, theirs] = pool_nodes();
      ++stats.reorders;
      stats.pool_nodes_ours_before += before;
      stats.pool_nodes_ours_after += after;
      stats.pool_nodes_buddy += theirs;
      // The pool still holds BuDDy's functions, and canonicity holds in the new order.
      for (const Slot& s : pool) ASSERT_EQ(to_buddy(s.ours).id(), s.theirs.id()) << "sifting";
      if (stats.reorders % 2 == 0) {  // and every other time a random order on top
        std::shuffle(order.begin(), order.end(), rng);
        m.set_order(order);
        for (const Slot& s : pool) ASSERT_EQ(to_buddy(s.ours).id(), s.theirs.id()) << "order";
      }
    }
  }
  EXPECT_EQ(checked + limit_hits, ops);
  if (opt.node_limit != 0) {
    EXPECT_LE(m.stats().allocated_nodes, opt.node_limit);
  }
  const Stats st = m.stats();
  EXPECT_GT(st.cache_hits, 0u);
  EXPECT_GT(st.nodes_created, 0u);
  stats.auto_reorders = st.reorder_auto_count;
  stats.checked = checked;
  stats.limit_hits = limit_hits;
  stats.checked_after_limit = checked_after_limit;
  if (out) *out = stats;
}

TEST(DdBuddyDiff, RandomOperationsDefaultTables) {
  run_differential(Options{}, 20261213, op_count());
}

TEST(DdBuddyDiff, RandomOperationsTinyTablesManyGcs) {
  // Small store and cache: growth, automatic collections and cache losses all the time.
  Options o;
  o.initial_nodes = 1024;
  o.cache_entries = 1024;
  run_differential(o, 7, op_count() / 4);
}

TEST(DdBuddyDiff, RandomOperationsUnderNodeLimitPressure) {
  // A limit the workload brushes against: operations may fail with node_limit, the others
  // must stay exact.
  Options o;
  o.initial_nodes = 1024;
  o.node_limit = 20000;
  DiffCounts n;
  // The release workload in every build (the sanitizers' shorter default never reaches the
  // limit); 15,000 operations stay cheap under ASan.
  run_differential(o, 99, 15000, &n);
  // The limit must actually be hit, and operations after a failed one must still be exact
  // (every checked result is compared with BuDDy's).
  EXPECT_GT(n.limit_hits, 0u);
  EXPECT_GT(n.checked_after_limit, 0u);
  EXPECT_GT(n.checked, n.limit_hits);
}

TEST(DdBuddyDiff, RandomOperationsWithReordering) {
  // Ours sifts every 500 operations (every other time followed by a random order); BuDDy
  // sifts at the same points.
  DiffCounts n;
  run_differential(Options{}, 424242, op_count() / 8, &n, ReorderPlan{500, true});
  EXPECT_GT(n.reorders, 0u);
  // Statistics (sums over the reorderings of the pool's shared node counts).
  std::printf("reorders %llu: pool nodes ours before %llu after %llu, BuDDy (sifted) %llu\n",
              (unsigned long long)n.reorders, (unsigned long long)n.pool_nodes_ours_before,
              (unsigned long long)n.pool_nodes_ours_after, (unsigned long long)n.pool_nodes_buddy);
}

TEST(DdBuddyDiff, RandomOperationsAutomaticSiftingTinyTables) {
  // Automatic sifting at a low threshold, mid-operation restarts, small tables, many GCs.
  Options o;
  o.initial_nodes = 1024;
  o.cache_entries = 1024;
  o.auto_reorder = true;
  o.reorder_threshold = 2000;
  DiffCounts n;
  // The release workload in every build: the sanitizers' shorter run stays below the
  // threshold (like the node-limit run above).
  run_differential(o, 5150, 15000, &n);
  EXPECT_GT(n.auto_reorders, 0u);
  std::printf("automatic reorderings: %llu\n", (unsigned long long)n.auto_reorders);
}

}  // namespace
}  // namespace quasar::dd
