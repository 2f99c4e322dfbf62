// ADD operations against brute-force truth tables over 5 variables, including +infinity
// arithmetic, abstraction, thresholds, composition and renaming.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "dd/dd.hpp"

namespace quasar::dd {
namespace {

constexpr int kN = 5;
constexpr int kRows = 1 << kN;
using Table = std::vector<Value>;

std::vector<bool> assignment(int row) {
  std::vector<bool> a(kN);
  for (int v = 0; v < kN; ++v) a[v] = (row >> v) & 1;
  return a;
}

class AddTables : public ::testing::Test {
 protected:
  AddTables() : vars_(m_.new_vars(kN)), rng_(4242) {}

  Add build(const Table& t, int level = 0, int offset = 0) {
    if (level == kN) return m_.add_const(t[offset]);
    return m_.ite(m_.var(Var(level)), build(t, level + 1, offset | (1 << level)),
                  build(t, level + 1, offset));
  }
  Bdd build_bdd(const std::vector<bool>& t) {
    Bdd r = m_.bdd_false();
    for (int row = 0; row < kRows; ++row)
      if (t[row]) r |= m_.cube(vars_, assignment(row));
    return r;
  }
  Table random_table(bool with_inf, bool with_negative = true) {
    Table t(kRows);
    for (Value& x : t) {
      const int k = int(rng_() % 10);
      if (with_inf && k == 0)
        x = kInf;
      else
        x = Value(rng_() % 9) - (with_negative ? 3 : 0);
    }
    // Fewer distinct leaves make more sharing.
    if (rng_() % 2)
      for (int i = 0; i < kRows; i += 2) t[i + 1] = t[i];
    return t;
  }
  std::vector<bool> random_bools() {
    std::vector<bool> t(kRows);
    for (int i = 0; i < kRows; ++i) t[i] = rng_() % 2;
    return t;
  }
  void expect_table(const Add& f, const Table& t) {
    for (int row = 0; row < kRows; ++row) ASSERT_EQ(m_.eval(f, assignment(row)), t[row]) << row;
    // Canonicity: the same function built from its table is the same handle.
    ASSERT_EQ(f, build(t));
  }

  Manager m_;
  std::vector<Var> vars_;
  std::mt19937_64 rng_;
};

Value ref_apply(AddOp op, Value a, Value b, bool& bad) {
  switch (op) {
    case AddOp::plus:
      return (a == kInf || b == kInf) ? kInf : a + b;
    case AddOp::minus:
      if (b == kInf) {
        bad = true;
        return 0;
      }
      return a == kInf ? kInf : a - b;
    case AddOp::times:
      if (a == 0 || b == 0) return 0;
      if (a == kInf || b == kInf) {
        if (a < 0 || b < 0) bad = true;
        return kInf;
      }
      return a * b;
    case AddOp::min:
      return std::min(a, b);
    case AddOp::max:
      return std::max(a, b);
    case AddOp::div:
      if (b <= 0 || b == kInf) {
        bad = true;
        return 0;
      }
      if (a == kInf) return kInf;
      return Value(std::floor(double(a) / double(b)));  // the leaves here are small
  }
  return 0;
}

TEST_F(AddTables, ApplyMatchesTruthTables) {
  const AddOp ops[] = {AddOp::plus, AddOp::minus, AddOp::times, AddOp::min, AddOp::max, AddOp::div};
  int throws = 0;
  for (int round = 0; round < 300; ++round) {
    for (AddOp op : ops) {
      const Table a = random_table(true), b = random_table(round % 3 != 0);
      Table want(kRows);
      bool bad = false;
      for (int r = 0; r < kRows; ++r) want[r] = ref_apply(op, a[r], b[r], bad);
      const Add fa = build(a), fb = build(b);
      if (bad) {
        try {
          (void)m_.apply(op, fa, fb);
          FAIL() << "expected an arithmetic error";
        } catch (const Error& e) {
          EXPECT_EQ(e.kind(), ErrorKind::usage);
          ++throws;
        }
        continue;
      }
      expect_table(m_.apply(op, fa, fb), want);
    }
  }
  EXPECT_GT(throws, 0);
}

TEST_F(AddTables, IteFromBddRestrictLeaves) {
  for (int round = 0; round < 200; ++round) {
    const Table t = random_table(true), e = random_table(true);
    const std::vector<bool> c = random_bools();
    const Bdd bc = build_bdd(c);
    Table want(kRows), w01(kRows), w0inf(kRows);
    for (int r = 0; r < kRows; ++r) {
      want[r] = c[r] ? t[r] : e[r];
      w01[r] = c[r] ? 1 : 0;
      w0inf[r] = c[r] ? 0 : kInf;
    }
    expect_table(m_.ite(bc, build(t), build(e)), want);
    expect_table(m_.add_from_bdd(bc), w01);
    expect_table(m_.add_from_bdd(bc, 0, kInf), w0inf);
    const Var v = Var(rng_() % kN);
    const bool val = rng_() % 2;
    Table rt(kRows);
    for (int r = 0; r < kRows; ++r) rt[r] = t[val ? (r | (1 << v)) : (r & ~(1 << v))];
    expect_table(m_.restrict(build(t), v, val), rt);
    Table sorted = t;
    std::sort(sorted.begin(), sorted.end());
    sorted.erase(std::unique(sorted.begin(), sorted.end()), sorted.end());
    EXPECT_EQ(m_.leaves(build(t)), sorted);
  }
}

TEST_F(AddTables, AbstractMinMaxPlus) {
  for (int round = 0; round < 300; ++round) {
    const Table t = random_table(round % 2 == 0);
    std::vector<Var> qs;
    int mask = 0;
    for (int v = 0; v < kN; ++v)
      if (rng_() % 2) {
        qs.push_back(Var(v));
        mask |= 1 << v;
      }
    const VarSet vs = m_.var_set(qs);
    for (AddOp op : {AddOp::min, AddOp::max, AddOp::plus}) {
      Table want(kRows);
      for (int r = 0; r < kRows; ++r) {
        const int base = r & ~mask;
        bool first = true;
        Value acc = 0;
        for (int s = 0; s < kRows; ++s) {
          if ((s & ~mask) != base) continue;
          bool bad = false;
          acc = first ? t[s] : ref_apply(op, acc, t[s], bad);
          first = false;
        }
        want[r] = acc;
      }
      expect_table(m_.abstract(op, build(t), vs), want);
    }
  }
  EXPECT_THROW(m_.abstract(AddOp::minus, build(random_table(false)), m_.var_set(vars_)), Error);
}

// and_abstract(op, c, f, vs) = abstract(op, ite(c, f, none), vs), none = inf (min) / 0 (max),
// by truth table; simplify(f, care) agrees with f on care (ADD and BDD).
TEST_F(AddTables, AndAbstractAndSimplify) {
  for (int round = 0; round < 300; ++round) {
    const Table t = random_table(round % 3 == 0);
    const std::vector<bool> c = random_bools();
    const Bdd bc = round % 7 == 0 ? m_.bdd_true() : round % 11 == 0 ? m_.bdd_false() : build_bdd(c);
    std::vector<Var> qs;
    int mask = 0;
    for (int v = 0; v < kN; ++v)
      if (rng_() % 2) {
        qs.push_back(Var(v));
        mask |= 1 << v;
      }
    const VarSet vs = m_.var_set(qs);
    for (AddOp op : {AddOp::min, AddOp::max}) {
      const Value none = op == AddOp::min ? kInf : 0;
      Table want(kRows);
      for (int r = 0; r < kRows; ++r) {
        bool first = true;
        Value acc = 0;
        for (int s = 0; s < kRows; ++s) {
          if ((s & ~mask) != (r & ~mask)) continue;
          const bool in = round % 7 == 0 || (round % 11 != 0 && c[s]);
          const Value x = in ? t[s] : none;
          acc = first ? x : op == AddOp::min ? std::min(acc, x) : std::max(acc, x);
          first = false;
        }
        want[r] = acc;
      }
      expect_table(m_.and_abstract(op, bc, build(t), vs), want);
      expect_table(m_.and_abstract(op, bc, build(t), vs), [&] {
        Table w(kRows);
        const Add a = m_.abstract(op, m_.ite(bc, build(t), m_.add_const(none)), vs);
        for (int r = 0; r < kRows; ++r) w[r] = m_.eval(a, assignment(r));
        return w;
      }());
    }
    const Add simple = m_.simplify(build(t), bc);
    const std::vector<bool> f = random_bools();
    const Bdd bsimple = m_.simplify(build_bdd(f), bc);
    for (int r = 0; r < kRows; ++r) {
      const bool in = round % 7 == 0 || (round % 11 != 0 && c[r]);
      if (!in) continue;
      ASSERT_EQ(m_.eval(simple, assignment(r)), t[r]) << r;
      ASSERT_EQ(m_.eval(bsimple, assignment(r)), bool(f[r])) << r;
    }
  }
  EXPECT_THROW(
      m_.and_abstract(AddOp::plus, m_.bdd_true(), build(random_table(false)), m_.var_set(vars_)),
      Error);
}

TEST_F(AddTables, ThresholdIncludingInfinity) {
  const Cmp cmps[] = {Cmp::lt, Cmp::le, Cmp::eq, Cmp::ne, Cmp::ge, Cmp::gt};
  const Value ks[] = {-2, 0, 1, 3, kInf};
  for (int round = 0; round < 100; ++round) {
    const Table t = random_table(true);
    const Add f = build(t);
    for (Cmp c : cmps)
      for (Value k : ks) {
        std::vector<bool> want(kRows);
        for (int r = 0; r < kRows; ++r) {
          const Value x = t[r];
          switch (c) {
            case Cmp::lt:
              want[r] = x < k;
              break;
            case Cmp::le:
              want[r] = x <= k;
              break;
            case Cmp::eq:
              want[r] = x == k;
              break;
            case Cmp::ne:
              want[r] = x != k;
              break;
            case Cmp::ge:
              want[r] = x >= k;
              break;
            case Cmp::gt:
              want[r] = x > k;
              break;
          }
        }
        ASSERT_EQ(m_.threshold(f, c, k), build_bdd(want));
      }
    std::vector<bool> fin(kRows);
    for (int r = 0; r < kRows; ++r) fin[r] = t[r] != kInf;
    ASSERT_EQ(m_.finite(f), build_bdd(fin));
  }
}

TEST_F(AddTables, VectorComposeAndPermute) {
  for (int round = 0; round < 200; ++round) {
    const Table t = random_table(true);
    // Substitute random BDDs for a random subset of variables.
    std::vector<std::pair<Var, Bdd>> sub;
    std::vector<std::vector<bool>> tabs(kN);
    std::vector<bool> substituted(kN, false);
    for (int v = 0; v < kN; ++v)
      if (rng_() % 2) {
        tabs[v] = random_bools();
        substituted[v] = true;
        sub.emplace_back(Var(v), build_bdd(tabs[v]));
      }
    Table want(kRows);
    for (int r = 0; r < kRows; ++r) {
      int s = 0;
      for (int v = 0; v < kN; ++v) {
        const bool bit = substituted[v] ? bool(tabs[v][r]) : bool((r >> v) & 1);
        s |= int(bit) << v;
      }
      want[r] = t[s];
    }
    expect_table(m_.vector_compose(build(t), m_.substitution(sub)), want);

    std::vector<Var> perm(kN);
    for (int v = 0; v < kN; ++v) perm[v] = Var(v);
    std::shuffle(perm.begin(), perm.end(), rng_);
    std::vector<std::pair<Var, Var>> map;
    for (int v = 0; v < kN; ++v) map.emplace_back(Var(v), perm[v]);
    Table pw(kRows);
    for (int r = 0; r < kRows; ++r) {
      int s = 0;  // result(a) = f(a') with a'[v] = a[perm[v]]
      for (int v = 0; v < kN; ++v) s |= ((r >> perm[v]) & 1) << v;
      pw[r] = t[s];
    }
    expect_table(m_.permute(build(t), m_.permutation(map)), pw);
  }
}

TEST(AddInfinity, ArithmeticRules) {
  Manager m;
  const Add inf = m.add_inf();
  auto c = [&](Value v) { return m.add_const(v); };
  EXPECT_EQ((inf + c(-5)).value(), kInf);
  EXPECT_EQ((inf + inf).value(), kInf);
  EXPECT_EQ((inf - c(3)).value(), kInf);
  EXPECT_THROW(c(3) - inf, Error);
  EXPECT_THROW(inf - inf, Error);
  EXPECT_EQ((inf * c(0)).value(), 0);
  EXPECT_EQ((c(0) * inf).value(), 0);
  EXPECT_EQ((inf * c(2)).value(), kInf);
  EXPECT_THROW(inf * c(-1), Error);
  EXPECT_EQ(min(inf, c(7)).value(), 7);
  EXPECT_EQ(max(inf, c(7)).value(), kInf);
  EXPECT_THROW(c(kInf - 1) + c(1), Error);  // a finite sum must not become +infinity
  EXPECT_THROW(c(std::numeric_limits<Value>::min()) - c(1), Error);
  EXPECT_TRUE(m.threshold(inf, Cmp::le, kInf).is_true());
  EXPECT_TRUE(m.threshold(inf, Cmp::lt, kInf).is_false());
  EXPECT_TRUE(m.threshold(inf, Cmp::gt, 1000000).is_true());
  EXPECT_TRUE(m.finite(c(-4)).is_true());
  EXPECT_EQ(m.node_count(inf), 1u);
  EXPECT_EQ(m.leaves(inf), std::vector<Value>{kInf});
  // Constants are canonical.
  EXPECT_EQ(c(12), c(12));
  EXPECT_NE(c(12), c(13));
  EXPECT_THROW(m.add_const(1).top_var(), Error);
  m.new_var();
  EXPECT_THROW(m.add_from_bdd(m.var(0)).value(), Error);
}

TEST(AddDivision, FloorAndItsCacheSurviveCollection) {
  Manager m;
  auto c = [&](Value v) { return m.add_const(v); };
  auto div = [&](const Add& f, const Add& g) { return m.apply(AddOp::div, f, g); };
  EXPECT_EQ(div(c(7), c(2)).value(), 3);
  EXPECT_EQ(div(c(-7), c(2)).value(), -4);  // floor, not truncation
  EXPECT_EQ(div(c(6), c(3)).value(), 2);
  EXPECT_EQ(div(m.add_inf(), c(3)).value(), kInf);
  EXPECT_THROW(div(c(1), c(0)), Error);
  EXPECT_THROW(div(c(1), m.add_inf()), Error);
  // Not commutative: the operands are not swapped for the cache.
  const Var x = m.new_var();
  const Add f = m.ite(m.var(x), c(10), c(20));
  const Add g = m.ite(m.var(x), c(3), c(7));
  const Add q = div(f, g);  // x: 10/3 = 3, !x: 20/7 = 2
  EXPECT_EQ(m.leaves(q), (std::vector<Value>{2, 3}));
  EXPECT_EQ(m.leaves(div(g, f)), std::vector<Value>{0});
  // A collection keeps the cached result consistent (the cache entry's fields are ADDs).
  m.gc();
  EXPECT_EQ(div(f, g), q);
}

}  // namespace
}  // namespace quasar::dd
