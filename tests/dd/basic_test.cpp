// Basic behaviour of the quasar::dd kernel: constants, literals, Boolean algebra,
// quantification, composition, ADD arithmetic, errors.
#include <gtest/gtest.h>

#include "dd/dd.hpp"

namespace quasar::dd {
namespace {

TEST(DdBasic, ConstantsAndLiterals) {
  Manager m;
  auto v = m.new_vars(3);
  Bdd t = m.bdd_true(), f = m.bdd_false();
  EXPECT_TRUE(t.is_true());
  EXPECT_TRUE(f.is_false());
  EXPECT_EQ(!t, f);
  Bdd x = m.var(v[0]);
  EXPECT_FALSE(x.is_const());
  EXPECT_EQ(x.top_var(), v[0]);
  EXPECT_TRUE(x.high().is_true());
  EXPECT_TRUE(x.low().is_false());
  EXPECT_EQ(m.nvar(v[1]), !m.var(v[1]));
  EXPECT_EQ(x & !x, f);
  EXPECT_EQ(x | !x, t);
  EXPECT_EQ(x ^ x, f);
  EXPECT_EQ(m.node_count(x), 1u);
  EXPECT_EQ(m.sat_count(x, 3), 4.0);
}

TEST(DdBasic, AlgebraIsCanonical) {
  Manager m;
  auto v = m.new_vars(4);
  Bdd a = m.var(v[0]), b = m.var(v[1]), c = m.var(v[2]);
  EXPECT_EQ((a & b) | c, (a | c) & (b | c));
  EXPECT_EQ(!(a & b), ~a | ~b);
  EXPECT_EQ(a ^ b, (a & ~b) | (~a & b));
  EXPECT_EQ(m.ite(a, b, c), (a & b) | (~a & c));
  EXPECT_EQ(a.implies(b), ~a | b);
  EXPECT_EQ(a.xnor(b), !(a ^ b));
  EXPECT_EQ(m.sat_count(a & b, 4), 4.0);
  EXPECT_EQ(m.sat_count((a & b) | c, 3), 5.0);
}

TEST(DdBasic, Quantification) {
  Manager m;
  auto v = m.new_vars(4);
  Bdd a = m.var(v[0]), b = m.var(v[1]), c = m.var(v[2]);
  VarSet sb = m.var_set(std::vector<Var>{v[1]});
  EXPECT_EQ(m.exists(a & b, sb), a);
  EXPECT_EQ(m.forall(a | b, sb), a);
  EXPECT_EQ(m.and_exists(a | b, ~b | c, sb), a | c);
  EXPECT_EQ(m.restrict(a & b, v[0], true), b);
  EXPECT_EQ(m.restrict(a & b, v[0], false), m.bdd_false());
  EXPECT_EQ(m.compose(a & b, v[0], c), c & b);
  Bdd cube = m.cube(std::vector<Var>{v[0], v[2]}, std::vector<bool>{true, false});
  EXPECT_EQ(m.cofactor((a & b) | c, cube), b);
  std::vector<std::pair<Var, Var>> ren = {{v[0], v[3]}};
  Permutation p = m.permutation(ren);
  EXPECT_EQ(m.permute(a & b, p), m.var(v[3]) & b);
  std::vector<std::pair<Var, Bdd>> sub = {{v[0], b}, {v[1], a}};
  Substitution s = m.substitution(sub);
  EXPECT_EQ(m.vector_compose(a & !b, s), b & !a);
  EXPECT_EQ(m.support((a & b) | c), (std::vector<Var>{v[0], v[1], v[2]}));
}

TEST(DdBasic, AddArithmetic) {
  Manager m;
  auto v = m.new_vars(2);
  Bdd a = m.var(v[0]);
  Add f = m.add_from_bdd(a, 3, kInf);  // a ? 3 : inf
  Add g = m.add_from_bdd(m.var(v[1]), 1, 0);
  Add s = f + g;
  EXPECT_EQ(m.leaves(s), (std::vector<Value>{3, 4, kInf}));
  EXPECT_EQ(m.eval(s, std::vector<bool>{true, true}), 4);
  EXPECT_EQ(m.eval(s, std::vector<bool>{false, true}), kInf);
  EXPECT_EQ(m.threshold(s, Cmp::lt, kInf), a);
  EXPECT_EQ(m.finite(s), a);
  EXPECT_EQ(m.threshold(s, Cmp::le, 3), a & !m.var(v[1]));
  VarSet all = m.var_set(v);
  EXPECT_EQ(m.abstract(AddOp::min, s, all).value(), 3);
  EXPECT_EQ(m.abstract(AddOp::max, s, all).value(), kInf);
  EXPECT_EQ(m.abstract(AddOp::plus, g, all).value(), 2);
  EXPECT_EQ((f * m.add_const(0)).value(), 0);
  EXPECT_EQ(min(f, m.add_const(5)), m.add_from_bdd(a, 3, 5));
  EXPECT_THROW(m.add_const(1) - m.add_inf(), Error);
}

TEST(DdBasic, Misuse) {
  Manager m1, m2;
  m1.new_vars(2);
  m2.new_vars(2);
  Bdd a = m1.var(0), b = m2.var(0), empty;
  try {
    (void)(a & b);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::usage);
  }
  EXPECT_THROW((void)(a & empty), Error);
  EXPECT_THROW((void)(empty & a), Error);
  EXPECT_THROW(m1.var(2), Error);
  EXPECT_THROW(m1.exists(a, VarSet{}), Error);
}

}  // namespace
}  // namespace quasar::dd
