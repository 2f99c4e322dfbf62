// Seeded random LTLf formulas for the tests (every operator; depth-bounded).
#pragma once

#include <random>
#include <string>
#include <vector>

#include "ltlf/formula.hpp"

namespace quasar::ltlf::testing {

inline Formula random_formula(FormulaStore& s, std::mt19937& rng, int num_props, int depth) {
  auto pick = [&](int n) {
    return static_cast<int>(std::uniform_int_distribution<int>(0, n - 1)(rng));
  };
  if (depth <= 0 || pick(5) == 0) {
    int r = pick(num_props + 1);
    if (r == num_props) return pick(2) ? s.tt() : s.ff();
    return s.ap("p" + std::to_string(r));
  }
  auto sub = [&] { return random_formula(s, rng, num_props, depth - 1); };
  const int op = pick(16);
  // Operands in a fixed order (argument evaluation order is unspecified in C++).
  const Formula a = sub();
  const Formula b = (op >= 1 && op <= 5) || (op >= 10 && op <= 14) ? sub() : s.tt();
  const Formula c = op == 14 ? sub() : s.tt();
  switch (op) {
    case 0:
      return s.not_(a);
    case 1:
      return s.and_(a, b);
    case 2:
      return s.or_(a, b);
    case 3:
      return s.xor_(a, b);
    case 4:
      return s.equiv(a, b);
    case 5:
      return s.implies(a, b);
    case 6:
      return s.next(a);
    case 7:
      return s.weak_next(a);
    case 8:
      return s.finally(a);
    case 9:
      return s.globally(a);
    case 10:
      return s.until(a, b);
    case 11:
      return s.release(a, b);
    case 12:
      return s.weak_until(a, b);
    case 13:
      return s.strong_release(a, b);
    case 14:
      return s.and_({a, b, c});
    default:
      return s.or_(a, s.ap("p" + std::to_string(pick(num_props))));
  }
}

}  // namespace quasar::ltlf::testing
