// Cost expressions are evaluated exactly: large weights keep their value, an overflow or a
// non-integer cost is an input error located at the expression and naming the action and
// the values it used; the translation polls its deadline.
#include <gtest/gtest.h>

#include <string>

#include "pddl/ast.hpp"
#include "pddl/ground.hpp"
#include "pddl/invariants.hpp"
#include "pddl/pddl.hpp"

namespace {

using quasar::Error;
using quasar::ErrorKind;
using quasar::pddl::Task;
using quasar::pddl::TranslateOptions;

const char* kDomain = R"((define (domain c) (:requirements :typing :action-costs)
 (:types loc)
 (:predicates (at ?l - loc))
 (:functions (total-cost) (weight))
 (:action go :parameters (?a ?b - loc) :precondition (at ?a)
  :effect (and (not (at ?a)) (at ?b)
    (increase (total-cost) (* 2 (weight)))))
 (:action half :parameters (?a - loc) :precondition (at ?a)
  :effect (and (not (at ?a)) (increase (total-cost) (/ (* 3 (weight)) 2)))))
)";
const char* kProblem = R"((define (problem q) (:domain c) (:objects x y - loc)
  (:init (at x) (= (weight) 2))))";

std::int64_t cost_of(const Task& t, const std::string& name) {
  for (const auto& op : t.operators)
    if (op.str() == name) return op.cost;
  ADD_FAILURE() << "no operator " << name;
  return -1;
}

Error translate_error(const TranslateOptions& o) {
  try {
    quasar::pddl::translate_text(kDomain, kProblem, o, "d.pddl", "p.pddl");
  } catch (const Error& e) {
    return e;
  }
  ADD_FAILURE() << "expected an error";
  return Error(ErrorKind::internal, "none");
}

TEST(PddlCheckedCosts, ExactFractionsAndLargeValues) {
  Task t = quasar::pddl::translate_text(kDomain, kProblem, {}, "d.pddl", "p.pddl");
  EXPECT_EQ(cost_of(t, "go(x,y)"), 4);
  EXPECT_EQ(cost_of(t, "half(x)"), 3);  // (3 * 2) / 2, exactly
  TranslateOptions o;
  o.numeric_overrides["weight"] = 5e18;  // exact as a double; 2 * 5e18 does not fit
  Error e = translate_error(o);
  EXPECT_EQ(e.kind(), ErrorKind::input);
  EXPECT_NE(e.message().find("overflows 64-bit integers"), std::string::npos) << e.what();
  EXPECT_NE(e.message().find("weight = 5000000000000000000"), std::string::npos) << e.what();
  ASSERT_TRUE(e.location());
  EXPECT_EQ(e.location()->file, "d.pddl");
  EXPECT_EQ(e.location()->line, 7);  // the (* 2 (weight)) expression
  o.numeric_overrides["weight"] = 1e18;
  t = quasar::pddl::translate_text(kDomain, kProblem, o, "d.pddl", "p.pddl");
  EXPECT_EQ(cost_of(t, "go(x,y)"), 2000000000000000000);
  EXPECT_EQ(cost_of(t, "half(x)"), 1500000000000000000);
}

TEST(PddlCheckedCosts, NonIntegerAndNegativeCostsAreRejected) {
  TranslateOptions o;
  o.numeric_overrides["weight"] = 3;  // half costs 9/2
  Error e = translate_error(o);
  EXPECT_EQ(e.kind(), ErrorKind::input);
  EXPECT_NE(e.message().find("half(x)' is 9/2"), std::string::npos) << e.what();
  o.numeric_overrides["weight"] = -2;
  e = translate_error(o);
  EXPECT_NE(e.message().find("is -4"), std::string::npos) << e.what();
  o.numeric_overrides["weight"] = 0.1;  // not a binary fraction: never silently rounded
  e = translate_error(o);
  EXPECT_EQ(e.kind(), ErrorKind::input) << e.what();
}

// A tiny deadline on a large problem stops inside the translation (the deadline is polled
// there), whatever the machine's speed: the message names a translation phase.
TEST(PddlCheckedCosts, DeadlineIsPolledDuringTranslation) {
  std::string prob = "(define (problem big) (:domain c) (:objects";
  for (int i = 0; i < 3000; ++i) prob += " l" + std::to_string(i);
  prob += " - loc) (:init (at l0) (= (weight) 1)))";
  TranslateOptions o;
  o.deadline = quasar::Deadline::after_seconds(0);
  try {
    quasar::pddl::translate_text(kDomain, prob, o, "d.pddl", "p.pddl");
    FAIL() << "expected a time limit";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::time_limit);
    EXPECT_NE(e.message().find("PDDL"), std::string::npos) << e.what();
  }
}

// Invariant synthesis polls the clock itself (it proves every candidate over every ground
// operator, seconds on a large world): an expired deadline stops it, naming the phase.
TEST(PddlCheckedCosts, DeadlineIsPolledDuringInvariantSynthesis) {
  namespace detail = quasar::pddl::detail;
  const detail::Domain d = detail::parse_domain(kDomain, "d.pddl");
  const detail::Problem p = detail::parse_problem(kProblem, "p.pddl", d, {});
  const detail::GroundTask gt = detail::ground(d, p, TranslateOptions{});
  EXPECT_FALSE(detail::synthesize_mutex_groups(d, p, gt).empty());  // the at(*) group
  try {
    detail::synthesize_mutex_groups(d, p, gt, quasar::Deadline::after_seconds(0));
    FAIL() << "expected a time limit";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::time_limit);
    EXPECT_NE(e.message().find("invariant synthesis"), std::string::npos) << e.what();
  }
}

}  // namespace
