// Memory management, limits, several managers, enumeration and misuse errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>

#include "dd/dd.hpp"

namespace quasar::dd {
namespace {

Bdd parity(Manager& m, const std::vector<Var>& vs) {
  Bdd r = m.bdd_false();
  for (Var v : vs) r ^= m.var(v);
  return r;
}

// OR_i (x_i & y_i) with all x before all y: exponential in n under this order.
Bdd bad_order_or(Manager& m, int n) {
  Bdd r = m.bdd_false();
  for (int i = 0; i < n; ++i) r |= m.var(Var(i)) & m.var(Var(n + i));
  return r;
}

TEST(DdMemory, GcReturnsToBaselineAndKeepsResults) {
  Options o;
  o.initial_nodes = 1024;
  o.cache_entries = 1024;
  Manager m(o);
  const auto vs = m.new_vars(20);
  const Bdd p = parity(m, vs);  // kept alive across everything below
  m.gc();
  const std::uint64_t base = m.stats().live_nodes;
  std::mt19937_64 rng(1);
  for (int round = 0; round < 40; ++round) {
    std::vector<Bdd> keep;
    for (int k = 0; k < 60; ++k) {
      Bdd f = m.bdd_true();
      for (int j = 0; j < 6; ++j) {
        const Bdd lit = m.var(vs[rng() % vs.size()]);
        f = (rng() % 2) ? (f & lit) | m.var(vs[rng() % vs.size()]) : f ^ lit;
      }
      keep.push_back(f);
    }
    if (round % 4 == 0) m.gc();
  }
  m.gc();
  EXPECT_EQ(m.stats().live_nodes, base);
  EXPECT_GT(m.stats().gc_count, 10u);
  EXPECT_EQ(m.sat_count(p, 20), std::ldexp(1.0, 19));
  EXPECT_EQ(m.node_count(p), 20u);  // complement edges: one node per variable
  EXPECT_EQ(parity(m, vs), p);      // canonical after many collections
}

TEST(DdMemory, DeadNodesAreResurrected) {
  Manager m;
  const auto vs = m.new_vars(4);
  std::uint64_t id;
  {
    const Bdd f = (m.var(vs[0]) & m.var(vs[1])) | m.var(vs[2]);
    id = f.id();
  }
  const std::uint64_t created = m.stats().nodes_created;
  const Bdd g = (m.var(vs[0]) & m.var(vs[1])) | m.var(vs[2]);
  EXPECT_EQ(g.id(), id);
  EXPECT_EQ(m.stats().nodes_created, created);  // found in the unique table, not rebuilt
}

TEST(DdMemory, NodeLimitReportsAndManagerStaysUsable) {
  Options o;
  o.initial_nodes = 1024;
  o.node_limit = 3000;
  Manager m(o);
  m.new_vars(32);
  const Bdd small = m.var(0) & m.var(1);
  try {
    (void)bad_order_or(m, 16);  // needs ~2^17 nodes
    FAIL() << "expected node_limit";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::node_limit);
  }
  EXPECT_LE(m.stats().allocated_nodes, 3000u);
  EXPECT_EQ(m.stats().node_limit, 3000u);
  // Still usable and correct under the limit: garbage from the failed attempt is collected.
  for (int i = 0; i < 30; ++i) {
    const Bdd f = bad_order_or(m, 6);
    EXPECT_EQ(m.sat_count(f, 12), 4096.0 - 729.0);
  }
  EXPECT_EQ(small, m.var(0) & m.var(1));
  m.set_node_limit(0);
  const Bdd big = bad_order_or(m, 16);
  EXPECT_EQ(m.sat_count(big, 32), std::ldexp(1.0, 32) - std::pow(3.0, 16));
}

TEST(DdMemory, NodeLimitRetriesAfterCollecting) {
  Options o;
  o.initial_nodes = 1024;
  o.node_limit = 4000;
  Manager m(o);
  m.new_vars(24);
  // Each build needs well under the limit, but the garbage of the previous ones does not
  // fit beside it: operations must collect and retry instead of failing.
  std::mt19937_64 rng(5);
  std::vector<Var> p(8);
  for (int i = 0; i < 8; ++i) p[i] = Var(i);
  for (int i = 0; i < 50; ++i) {
    std::shuffle(p.begin(), p.end(), rng);  // a different function each time
    Bdd f = m.bdd_false();
    for (int j = 0; j < 8; ++j) f |= m.var(p[j]) & m.var(Var(8 + j));
    ASSERT_EQ(m.sat_count(f, 16), 65536.0 - 6561.0);
  }
  EXPECT_GT(m.stats().gc_count, 0u);
}

TEST(DdMemory, DeadlineStopsOperations) {
  Manager m;
  m.new_vars(32);
  m.set_deadline(Deadline::after_seconds(-1.0));
  try {
    (void)bad_order_or(m, 16);
    FAIL() << "expected time_limit";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::time_limit);
  }
  m.set_deadline(Deadline{});
  EXPECT_EQ(m.sat_count(bad_order_or(m, 10), 20), std::ldexp(1.0, 20) - std::pow(3.0, 10));
}

TEST(DdMemory, TwoManagersAreIndependent) {
  Manager a, b;
  a.new_vars(12);
  b.new_vars(12);
  Bdd fa = a.bdd_false(), fb = b.bdd_false();
  for (int i = 0; i < 6; ++i) {
    fa |= a.var(Var(i)) & a.var(Var(6 + i));
    fb = fb | (b.var(Var(i)) & b.var(Var(6 + i)));
    if (i == 3) b.gc();
  }
  EXPECT_EQ(a.sat_count(fa, 12), b.sat_count(fb, 12));
  EXPECT_EQ(a.node_count(fa), b.node_count(fb));
  EXPECT_NE(fa, fb);  // different managers are never equal
  EXPECT_THROW((void)(fa & fb), Error);
  EXPECT_THROW(a.exists(fa, b.var_set(std::vector<Var>{0})), Error);
  EXPECT_THROW(a.vector_compose(fa, b.substitution(std::vector<std::pair<Var, Bdd>>{})), Error);
  EXPECT_THROW(a.permute(fa, b.permutation(std::vector<std::pair<Var, Var>>{})), Error);
  EXPECT_THROW(a.add_from_bdd(fb), Error);
}

TEST(DdMisuse, ClearUsageErrors) {
  Manager m;
  m.new_vars(3);
  auto usage = [](auto&& fn) {
    try {
      fn();
    } catch (const Error& e) {
      return e.kind() == ErrorKind::usage;
    }
    return false;
  };
  const Bdd x = m.var(0);
  EXPECT_TRUE(usage([&] { (void)m.var(3); }));
  EXPECT_TRUE(usage([&] { (void)m.var_set(std::vector<Var>{0, 5}); }));
  EXPECT_TRUE(usage([&] { (void)m.restrict(x, 9, true); }));
  EXPECT_TRUE(usage([&] { (void)m.compose(x, 9, x); }));
  EXPECT_TRUE(usage([&] {
    (void)m.permutation(std::vector<std::pair<Var, Var>>{{0, 2}, {1, 2}});
  }));
  EXPECT_TRUE(usage([&] { (void)m.permute(x, Permutation{}); }));
  EXPECT_TRUE(usage([&] { (void)m.vector_compose(x, Substitution{}); }));
  EXPECT_TRUE(usage([&] { (void)m.cofactor(x, m.var(1) | m.var(2)); }));
  EXPECT_TRUE(usage([&] { (void)m.bdd_true().top_var(); }));
  EXPECT_TRUE(usage([&] { (void)m.bdd_false().high(); }));
  EXPECT_TRUE(usage([&] { (void)m.eval(x, std::vector<bool>{true}); }));
  EXPECT_TRUE(usage([&] { (void)m.pick_minterm(x & m.var(1), std::vector<Var>{0}); }));
  EXPECT_TRUE(usage([&] { (void)Bdd{}.is_true(); }));
  EXPECT_TRUE(usage([&] { (void)(!Bdd{}); }));
  EXPECT_TRUE(usage([&] { (void)(Add{} + m.add_const(1)); }));
  EXPECT_TRUE(usage([&] { (void)m.ite(Bdd{}, x, x); }));
  EXPECT_TRUE(usage([&] { (void)m.cube(std::vector<Var>{0, 1}, std::vector<bool>{true}); }));
}

TEST(DdInspect, EnumerationAgreesWithEvaluation) {
  Manager m;
  const auto vs = m.new_vars(8);
  std::mt19937_64 rng(3);
  for (int round = 0; round < 50; ++round) {
    Bdd f = m.bdd_false();
    for (int k = 0; k < 5; ++k) {
      Bdd c = m.bdd_true();
      for (int j = 0; j < 3; ++j) c &= (rng() % 2) ? m.var(vs[rng() % 8]) : m.nvar(vs[rng() % 8]);
      f |= c;
    }
    std::set<int> truth;
    for (int r = 0; r < 256; ++r) {
      std::vector<bool> a(8);
      for (int v = 0; v < 8; ++v) a[v] = (r >> v) & 1;
      if (m.eval(f, a)) truth.insert(r);
    }
    EXPECT_EQ(m.sat_count(f, 8), double(truth.size()));
    std::set<int> minterms;
    m.for_each_minterm(f, vs, [&](std::span<const bool> a) {
      int r = 0;
      for (int v = 0; v < 8; ++v) r |= int(a[v]) << v;
      EXPECT_TRUE(minterms.insert(r).second) << "minterm twice";
    });
    EXPECT_EQ(minterms, truth);
    double covered = 0;
    m.for_each_cube(f, vs, [&](std::span<const std::int8_t> c) {
      int free = 0;
      for (std::int8_t x : c) free += x < 0;
      covered += std::ldexp(1.0, free);
    });
    EXPECT_EQ(covered, double(truth.size()));  // disjoint cover
    const auto mt = m.pick_minterm(f, vs);
    EXPECT_EQ(mt.has_value(), !truth.empty());
    if (mt) {
      int r = 0;
      for (int v = 0; v < 8; ++v) r |= int((*mt)[v]) << v;
      EXPECT_TRUE(truth.count(r));
    }
    const auto cube = m.pick_cube(f);
    if (cube) {
      Bdd c = m.bdd_true();
      for (auto [v, b] : *cube) c &= b ? m.var(v) : m.nvar(v);
      EXPECT_EQ(c & ~f, m.bdd_false());  // the cube implies f
    }
  }
  const Bdd g = m.var(0) & ~m.var(3);
  const std::string dot = m.to_dot(std::vector<Bdd>{g});
  EXPECT_NE(dot.find("digraph"), std::string::npos);
  EXPECT_NE(dot.find("x3"), std::string::npos);
  EXPECT_EQ(m.node_count(std::vector<Bdd>{g, ~g, m.var(3)}), 2u);
}

}  // namespace
}  // namespace quasar::dd
