// Input errors name file:line:column of the offending token and the offending name, with a
// "did you mean" suggestion when a known name is close.
#include <gtest/gtest.h>

#include <string>

#include "pddl/pddl.hpp"

namespace {

const char* kDomain = R"((define (domain err)
 (:requirements :strips :typing :negative-preconditions :action-costs)
 (:types box location - object)
 (:constants ee - location)
 (:predicates (on ?b - box ?l - location) (free ?l - location))
 (:functions (total-cost) - number (weight) - number)
 (:action move
  :parameters (?b - box ?from ?to - location)
  :precondition (and (on ?b ?from) (free ?to))
  :effect (and (on ?b ?to) (not (on ?b ?from)) (free ?from) (not (free ?to))
               (increase (total-cost) (weight)))))
)";
const char* kProblem = R"((define (problem p) (:domain err)
 (:objects b0 b1 - box l0 l1 - location)
 (:init (on b0 l0) (free l1) (= (weight) 2)))
)";

struct Pos {
  int line, column;
};

/// Line and column (1-based) of the n-th occurrence of `needle` in `text`.
Pos pos_of(const std::string& text, const std::string& needle, int nth = 0) {
  std::size_t at = text.find(needle);
  for (int i = 0; i < nth; ++i) at = text.find(needle, at + 1);
  EXPECT_NE(at, std::string::npos) << needle;
  int line = 1, column = 1;
  for (std::size_t i = 0; i < at; ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return {line, column};
}

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

/// Translating must fail with an input error at `where` in `file` whose message contains `msg`.
void expect_error(const std::string& dom, const std::string& prob, const std::string& file,
                  Pos where, const std::string& msg) {
  try {
    quasar::pddl::translate_text(dom, prob, {}, "d.pddl", "p.pddl");
    ADD_FAILURE() << "no error; expected: " << msg;
  } catch (const quasar::Error& e) {
    EXPECT_EQ(e.kind(), quasar::ErrorKind::input) << e.what();
    EXPECT_NE(e.message().find(msg), std::string::npos) << e.what();
    ASSERT_TRUE(e.location().has_value()) << e.what();
    EXPECT_EQ(e.location()->file, file) << e.what();
    EXPECT_EQ(e.location()->line, where.line) << e.what();
    EXPECT_EQ(e.location()->column, where.column) << e.what();
    EXPECT_EQ(
        std::string(e.what()).rfind(
            file + ":" + std::to_string(where.line) + ":" + std::to_string(where.column) + ": ", 0),
        0u)
        << e.what();
  }
}

TEST(PddlErrors, TheBaseInputsAreValid) {
  auto t = quasar::pddl::translate_text(kDomain, kProblem, {}, "d.pddl", "p.pddl");
  EXPECT_EQ(t.operators.size(), 2u);  // move b0 l0->l1 and back
}

TEST(PddlErrors, UndefinedType) {
  std::string d = replaced(kDomain, "(free ?l - location)", "(free ?l - locaton)");
  expect_error(d, kProblem, "d.pddl", pos_of(d, "locaton"),
               "undefined type 'locaton' (did you mean 'location'?)");
  std::string p = replaced(kProblem, "b0 b1 - box", "b0 b1 - bx");
  expect_error(kDomain, p, "p.pddl", pos_of(p, "bx"), "undefined type 'bx' (did you mean 'box'?)");
}

TEST(PddlErrors, UndefinedPredicate) {
  std::string d = replaced(kDomain, "(free ?to))\n  :effect", "(fre ?to))\n  :effect");
  expect_error(d, kProblem, "d.pddl", pos_of(d, "fre ?to"),
               "undefined predicate 'fre' (did you mean 'free'?)");
  std::string p = replaced(kProblem, "(free l1)", "(fee l1)");
  expect_error(kDomain, p, "p.pddl", pos_of(p, "fee"),
               "undefined predicate 'fee' (did you mean 'free'?)");
}

TEST(PddlErrors, UndefinedObjectAndConstant) {
  std::string p = replaced(kProblem, "(on b0 l0)", "(on b0 l9)");
  expect_error(kDomain, p, "p.pddl", pos_of(p, "l9"), "undefined object 'l9' (did you mean 'l0'?)");
  std::string d = replaced(kDomain, "(free ?from) (not", "(free eee) (not");
  expect_error(d, kProblem, "d.pddl", pos_of(d, "eee"),
               "undefined constant 'eee' (did you mean 'ee'?)");
}

TEST(PddlErrors, ArityMismatch) {
  std::string d = replaced(kDomain, "(and (on ?b ?from) (free", "(and (on ?b) (free");
  expect_error(d, kProblem, "d.pddl", pos_of(d, "(on ?b)"),
               "arity mismatch: predicate 'on' takes 2 arguments, got 1");
  std::string p = replaced(kProblem, "(free l1)", "(free l1 l0)");
  expect_error(kDomain, p, "p.pddl", pos_of(p, "(free l1 l0)"),
               "arity mismatch: predicate 'free' takes 1 argument, got 2");
}

TEST(PddlErrors, UnsupportedRequirement) {
  std::string d = replaced(kDomain, ":action-costs)", ":action-costs :durative-actions)");
  expect_error(d, kProblem, "d.pddl", pos_of(d, ":durative-actions"),
               "unsupported requirement ':durative-actions'");
  std::string d2 = replaced(kDomain, ":action-costs)", ":action-cost)");
  expect_error(d2, kProblem, "d.pddl", pos_of(d2, ":action-cost)"),
               "unsupported requirement ':action-cost' (did you mean ':action-costs'?)");
}

TEST(PddlErrors, DuplicateDefinitions) {
  std::string d = replaced(kDomain, "(free ?l - location))", "(free ?l - location) (on ?x - box))");
  expect_error(d, kProblem, "d.pddl", pos_of(d, "on ?x"), "duplicate definition of predicate 'on'");
  std::string p = replaced(kProblem, "l0 l1 - location", "l0 b1 - location");
  expect_error(kDomain, p, "p.pddl", pos_of(p, "b1", 1), "duplicate definition of object 'b1'");
  std::string p2 = replaced(kProblem, "l0 l1 - location", "l0 ee - location");
  expect_error(kDomain, p2, "p.pddl", pos_of(p2, "ee"), "duplicate definition of constant 'ee'");
  std::string d2 =
      replaced(kDomain, "(:action move", "(:action move :parameters ())\n (:action move");
  expect_error(d2, kProblem, "d.pddl", pos_of(d2, "move", 1),
               "duplicate definition of action 'move'");
}

TEST(PddlErrors, MalformedSyntax) {
  std::string d = replaced(kDomain, "(domain err)", "(domian err)");
  expect_error(d, kProblem, "d.pddl", pos_of(d, "(domian"), "expected (domain NAME) after define");
  std::string d2 = replaced(kDomain, "(:predicates", "(:predicate");
  expect_error(d2, kProblem, "d.pddl", pos_of(d2, ":predicate"),
               "unknown domain section ':predicate' (did you mean ':predicates'?)");
  std::string d3 = replaced(kDomain, "  :precondition", "  :precondtion");
  expect_error(d3, kProblem, "d.pddl", pos_of(d3, ":precondtion"),
               "unknown action field ':precondtion' (did you mean ':precondition'?)");
  expect_error(kDomain, "", "p.pddl", {1, 1}, "empty file");
}

TEST(PddlErrors, UnbalancedParentheses) {
  std::string d =
      replaced(kDomain, "(:types box location - object)", "(:types box location - object");
  // The (define ...) is then never closed: the error points at its opening parenthesis.
  expect_error(d, kProblem, "d.pddl", {1, 1}, "unbalanced parentheses: '(' is never closed");
  std::string p = std::string(kProblem) + ")";
  expect_error(kDomain, p, "p.pddl", {4, 1}, "unbalanced parentheses: unexpected ')'");
  std::string p2 = std::string(kProblem) + "\n  )";
  expect_error(kDomain, p2, "p.pddl", {5, 3}, "unbalanced parentheses: unexpected ')'");
}

TEST(PddlErrors, UnknownActionParameter) {
  std::string d = replaced(kDomain, "(free ?to))\n  :effect", "(free ?too))\n  :effect");
  expect_error(d, kProblem, "d.pddl", pos_of(d, "?too"),
               "unknown variable '?too' (did you mean '?to'?)");
}

TEST(PddlErrors, FunctionsAndNumbers) {
  std::string d =
      replaced(kDomain, "(increase (total-cost) (weight))", "(increase (total-cost) (wieght))");
  expect_error(d, kProblem, "d.pddl", pos_of(d, "wieght"),
               "undefined function 'wieght' (did you mean 'weight'?)");
  std::string d2 =
      replaced(kDomain, "(free ?to))\n  :effect", "(free ?to) (> (weight) 1))\n  :effect");
  expect_error(d2, kProblem, "d.pddl", pos_of(d2, ">"), "numeric comparison '>' is not supported");
  std::string d3 =
      replaced(kDomain, "(increase (total-cost) (weight))", "(decrease (total-cost) 1)");
  expect_error(d3, kProblem, "d.pddl", pos_of(d3, "decrease"),
               "numeric effect 'decrease' is not supported");
  std::string p = replaced(kProblem, " (= (weight) 2)", "");
  expect_error(kDomain, p, "d.pddl", pos_of(kDomain, "(weight))))"),
               "function 'weight' has no value");
}

TEST(PddlErrors, GoalIsCheckedButOptional) {
  std::string p =
      replaced(kProblem, "(= (weight) 2))", "(= (weight) 2))\n (:goal (and (on b0 l2)))");
  expect_error(kDomain, p, "p.pddl", pos_of(p, "l2"), "undefined object 'l2' (did you mean 'l0'?)");
  std::string ok = replaced(kProblem, "(= (weight) 2))",
                            "(= (weight) 2))\n (:goal (exists (?l - location) (on b0 ?l)))");
  EXPECT_NO_THROW(quasar::pddl::translate_text(kDomain, ok, {}, "d.pddl", "p.pddl"));
}

TEST(PddlErrors, TypesAreNotEffects) {
  std::string d = replaced(kDomain, "(free ?from) (not", "(box ?b) (not");
  expect_error(d, kProblem, "d.pddl", pos_of(d, "box ?b)"), "type 'box' cannot be used here");
}

TEST(PddlErrors, SizeLimitsNameTheAction) {
  quasar::pddl::TranslateOptions o;
  o.max_operators = 1;
  try {
    quasar::pddl::translate_text(kDomain, kProblem, o, "d.pddl", "p.pddl");
    FAIL();
  } catch (const quasar::Error& e) {
    EXPECT_NE(e.message().find("action 'move': more than 1 ground operators"), std::string::npos)
        << e.what();
    ASSERT_TRUE(e.location());
    EXPECT_EQ(e.location()->line, pos_of(kDomain, "(:action move").line);
  }
}

TEST(PddlErrors, MissingFileIsAnIoError) {
  try {
    quasar::pddl::translate("/nonexistent/d.pddl", "/nonexistent/p.pddl");
    FAIL();
  } catch (const quasar::Error& e) {
    EXPECT_EQ(e.kind(), quasar::ErrorKind::io);
    // The file is the error's location (what() leads with it), not part of the message.
    ASSERT_TRUE(e.location());
    EXPECT_EQ(e.location()->file, "/nonexistent/d.pddl");
    EXPECT_NE(std::string(e.what()).find("/nonexistent/d.pddl"), std::string::npos);
    EXPECT_NE(e.message().find("cannot read"), std::string::npos);
  }
}

}  // namespace
