// Hostile inputs, as a table: each row is a domain/problem/facts triple, the error kind it
// must raise, a fragment of the message and the location (file:line:column, or none for
// option values such as facts). None may crash: deep nesting is a located error, not a
// stack overflow.
#include <gtest/gtest.h>

#include <optional>
#include <string>
#include <vector>

#include "common/text.hpp"
#include "pddl/pddl.hpp"

namespace {

using quasar::Error;
using quasar::ErrorKind;

const std::string kDomain = R"((define (domain h)
 (:requirements :strips :typing :action-costs)
 (:types box location - object)
 (:constants ee - location)
 (:predicates (on ?b - box ?l - location) (near ?a - location ?b - location))
 (:functions (total-cost) - number (weight) - number (dist ?a ?b - location) - number)
 (:action move
  :parameters (?b - box ?from ?to - location)
  :precondition (and (on ?b ?from) (near ?from ?to))
  :effect (and (on ?b ?to) (not (on ?b ?from)) (increase (total-cost) (weight)))))
)";
const std::string kObjects = "(:objects b0 b1 - box l0 l1 - location)";
const std::string kInit = "(:init (on b0 l0) (near l0 l1) (= (weight) 2))";

std::string problem(const std::string& objects = kObjects, const std::string& init = kInit,
                    const std::string& rest = "") {
  return "(define (problem p) (:domain h)\n " + objects + "\n " + init + "\n " + rest + ")\n";
}

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? s : s.replace(at, from.size(), to);
}

struct Where {
  int line = 0, column = 0;
};

/// 1-based line:column of byte `at` of `text`.
Where where_at(const std::string& text, std::size_t at) {
  Where w{1, 1};
  for (std::size_t i = 0; i < at && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++w.line;
      w.column = 1;
    } else {
      ++w.column;
    }
  }
  return w;
}
Where where_of(const std::string& text, const std::string& needle) {
  auto at = text.find(needle);
  EXPECT_NE(at, std::string::npos) << needle;
  return where_at(text, at);
}
/// The '(' that opens nesting level `depth` for the first time.
Where where_depth(const std::string& text, int depth) {
  int d = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == ';')
      while (i < text.size() && text[i] != '\n') ++i;
    if (text[i] == '(' && ++d == depth) return where_at(text, i);
    if (text[i] == ')') --d;
  }
  ADD_FAILURE() << "nesting never reaches " << depth;
  return {};
}

std::string nested(const std::string& open, const std::string& close, int n) {
  std::string s;
  s.reserve((open.size() + close.size()) * n);
  for (int i = 0; i < n; ++i) s += open;
  for (int i = 0; i < n; ++i) s += close;
  return s;
}

struct Case {
  std::string name;
  std::string domain, problem;
  std::vector<std::string> facts;
  ErrorKind kind;
  std::string fragment;
  std::string file;  ///< "" = no location (an option value)
  Where at;
};

std::vector<Case> cases() {
  std::vector<Case> c;
  const int deep = quasar::pddl::kMaxNesting;
  {  // 300k nested parentheses: was a stack overflow in the recursive destructor
    std::string p = nested("(", ")", 300'000);
    c.push_back({"parens_300k",
                 kDomain,
                 p,
                 {},
                 ErrorKind::input,
                 "lists nested deeper than " + std::to_string(deep),
                 "p.pddl",
                 where_depth(p, deep + 1)});
  }
  {  // 30k nested (and ...) in the goal: was a stack overflow in condition()
    std::string p = problem(kObjects, kInit, "(:goal " + nested("(and ", ")", 30'000) + ")");
    c.push_back({"goal_and_30k",
                 kDomain,
                 p,
                 {},
                 ErrorKind::input,
                 "nested deeper",
                 "p.pddl",
                 where_depth(p, deep + 1)});
  }
  {  // deep nesting in a domain's precondition
    std::string d = replaced(kDomain, "(near ?from ?to))",
                             "(near ?from ?to) " + nested("(not ", ")", 5'000) + ")");
    c.push_back({"precondition_not_5k",
                 d,
                 problem(),
                 {},
                 ErrorKind::input,
                 "nested deeper",
                 "d.pddl",
                 where_depth(d, deep + 1)});
  }
  {
    std::string p = problem(kObjects, "(:init (on l1 b0) (near l0 l1))");
    c.push_back({"ill_typed_init",
                 kDomain,
                 p,
                 {},
                 ErrorKind::input,
                 "ill-typed argument 1 of 'on': 'l1' is location, the parameter ?b is box",
                 "p.pddl",
                 where_of(p, "l1 b0")});
  }
  {
    std::string p = problem(kObjects, "(:init (on b0 l0) (= (dist b0 l1) 3))");
    c.push_back({"ill_typed_function_value",
                 kDomain,
                 p,
                 {},
                 ErrorKind::input,
                 "ill-typed argument 1 of function 'dist'",
                 "p.pddl",
                 where_of(p, "b0 l1)")});
  }
  {
    std::string p = problem("(:objects b0 b1 - box l0 l1 - location x)");
    c.push_back({"untyped_object",
                 kDomain,
                 p,
                 {},
                 ErrorKind::input,
                 "object 'x' has no type, but the domain declares types",
                 "p.pddl",
                 where_of(p, "x)")});
  }
  {
    std::string d = replaced(kDomain, "(:constants ee - location)", "(:constants ee)");
    c.push_back({"untyped_constant",
                 d,
                 problem(),
                 {},
                 ErrorKind::input,
                 "constant 'ee' has no type",
                 "d.pddl",
                 where_of(d, "ee)")});
  }
  {
    std::string p = problem(kObjects, kInit, "(:metric minimize (total-kost))");
    c.push_back({"metric_undefined_function",
                 kDomain,
                 p,
                 {},
                 ErrorKind::input,
                 ":metric uses undefined function 'total-kost' (did you mean 'total-cost'?)",
                 "p.pddl",
                 where_of(p, "total-kost")});
  }
  {
    std::string p = problem(kObjects, kInit, "(:metric minimize (+ (total-cost) (dist l0 b1)))");
    c.push_back({"metric_ill_typed",
                 kDomain,
                 p,
                 {},
                 ErrorKind::input,
                 "ill-typed argument 2 of function 'dist'",
                 "p.pddl",
                 where_of(p, "b1)))")});
  }
  {
    std::string p = problem(kObjects, kInit, "(:metric (total-cost))");
    c.push_back({"metric_malformed",
                 kDomain,
                 p,
                 {},
                 ErrorKind::input,
                 "expected (:metric minimize EXPRESSION)",
                 "p.pddl",
                 where_of(p, "(:metric")});
  }
  {
    std::string p =
        problem(kObjects, kInit, "(:metric minimize (total-cost)) (:metric maximize 1)");
    c.push_back({"metric_twice",
                 kDomain,
                 p,
                 {},
                 ErrorKind::input,
                 "duplicate section ':metric'",
                 "p.pddl",
                 where_of(p, ":metric maximize")});
  }
  {
    std::string d = replaced(kDomain, "(:action move", "(:human-actions mov)\n (:action move");
    c.push_back({"human_actions_undefined",
                 d,
                 problem(),
                 {},
                 ErrorKind::input,
                 "names undefined action 'mov' (did you mean 'move'?)",
                 "d.pddl",
                 where_of(d, "mov)")});
  }
  {
    std::string d =
        replaced(kDomain, "(:action move", "(:human-actions move move)\n (:action move");
    c.push_back({"human_actions_twice",
                 d,
                 problem(),
                 {},
                 ErrorKind::input,
                 "action 'move' is listed twice",
                 "d.pddl",
                 where_of(d, "move)\n")});
  }
  c.push_back({"fact_not_static",
               kDomain,
               problem(),
               {"on(b1,l1)"},
               ErrorKind::usage,
               "fact 'on(b1,l1)': predicate 'on' is changed by an action",
               "",
               {}});
  c.push_back({"fact_ill_typed",
               kDomain,
               problem(),
               {"near(l0, b1)"},
               ErrorKind::usage,
               "fact 'near(l0, b1)': ill-typed argument 2: 'b1' is box",
               "",
               {}});
  c.push_back({"fact_undefined_object",
               kDomain,
               problem(),
               {"(near l0 l9)"},
               ErrorKind::usage,
               "fact '(near l0 l9)': undefined object 'l9' (did you mean 'l0'?)",
               "",
               {}});
  c.push_back({"fact_undefined_predicate",
               kDomain,
               problem(),
               {"neer(l0,l1)"},
               ErrorKind::usage,
               "undefined predicate 'neer' (did you mean 'near'?)",
               "",
               {}});
  c.push_back({"fact_arity",
               kDomain,
               problem(),
               {"near(l0)"},
               ErrorKind::usage,
               "predicate 'near' takes 2 arguments, got 1",
               "",
               {}});
  c.push_back({"fact_malformed",
               kDomain,
               problem(),
               {"near(l0,l1"},
               ErrorKind::usage,
               "is not a ground atom",
               "",
               {}});
  // Names must be UTF-8 (issue 20: a Latin-1 byte ended `play` in a JSON type_error):
  // the error points at the offending byte.
  {
    const std::string p = problem("(:objects b0 b1 - box l0 caf\xe9 - location)");
    Where w = where_of(p, "caf\xe9");
    w.column += 3;
    c.push_back({"name_latin1",
                 kDomain,
                 p,
                 {},
                 ErrorKind::input,
                 "invalid UTF-8 in a name (byte 0xe9)",
                 "p.pddl",
                 w});
  }
  {
    const std::string p = problem("(:objects b0 b1 - box l0 l\xed\xa0\x80 - location)");
    Where w = where_of(p, "l\xed");
    w.column += 1;
    c.push_back({"name_surrogate",
                 kDomain,
                 p,
                 {},
                 ErrorKind::input,
                 "invalid UTF-8 in a name (byte 0xed)",
                 "p.pddl",
                 w});
  }
  c.push_back({"name_truncated",
               replaced(kDomain, "(domain h)", "(domain h\xc3)"),
               problem(),
               {},
               ErrorKind::input,
               "invalid UTF-8 in a name (byte 0xc3)",
               "d.pddl",
               where_of(kDomain, ")\n (:requirements")});
  c.push_back({"fact_variable",
               kDomain,
               problem(),
               {"near(?x,l1)"},
               ErrorKind::usage,
               "is not a ground atom",
               "",
               {}});
  return c;
}

TEST(PddlHostile, EveryRowFailsAsStated) {
  for (const Case& k : cases()) {
    SCOPED_TRACE(k.name);
    quasar::pddl::TranslateOptions o;
    o.facts = k.facts;
    try {
      quasar::pddl::translate_text(k.domain, k.problem, o, "d.pddl", "p.pddl");
      ADD_FAILURE() << "no error; expected: " << k.fragment;
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), k.kind) << e.what();
      EXPECT_NE(e.message().find(k.fragment), std::string::npos) << e.what();
      if (k.file.empty()) {
        EXPECT_FALSE(e.location().has_value()) << e.what();
      } else {
        ASSERT_TRUE(e.location().has_value()) << e.what();
        EXPECT_EQ(e.location()->file, k.file) << e.what();
        EXPECT_EQ(e.location()->line, k.at.line) << e.what();
        EXPECT_EQ(e.location()->column, k.at.column) << e.what();
      }
    }
  }
}

TEST(PddlHostile, Utf8NamesAreAccepted) {
  quasar::pddl::TranslateOptions o;
  // A two-byte name (U+00E9) translates; the validator accepts 3- and 4-byte forms and
  // rejects overlong, out-of-range and truncated ones.
  const auto t = quasar::pddl::translate_text(
      kDomain, problem("(:objects b0 b1 - box l0 l1 caf\xc3\xa9 - location)"), o, "d.pddl",
      "p.pddl");
  EXPECT_FALSE(t.operators.empty());
  EXPECT_EQ(quasar::utf8_error_offset("ok \xe2\x82\xac \xf0\x9f\x98\x80"), std::string::npos);
  EXPECT_EQ(quasar::utf8_error_offset("ab\xc0\xaf"), 2u);        // overlong
  EXPECT_EQ(quasar::utf8_error_offset("\xf4\x90\x80\x80"), 0u);  // above U+10FFFF
  EXPECT_EQ(quasar::utf8_error_offset("x\xe2\x82"), 1u);         // truncated
}

// The rows' valid neighbours translate: the checks reject only what they should.
TEST(PddlHostile, ValidNeighboursTranslate) {
  using quasar::pddl::translate_text;
  quasar::pddl::TranslateOptions o;
  o.facts = {"near(l1,l0)", "(NEAR L1 L1)"};
  auto t = translate_text(kDomain, problem(kObjects, kInit, "(:metric minimize (total-cost))"), o,
                          "d.pddl", "p.pddl");
  std::vector<std::string> ops;
  for (const auto& op : t.operators) ops.push_back(op.str());
  // near(l1,l0) from the facts lets b0 come back; near(l1,l1) adds no operator (a no-op).
  EXPECT_EQ(ops, (std::vector<std::string>{"move(b0,l0,l1)", "move(b0,l1,l0)"}));
  EXPECT_EQ(t.static_atoms.size(), 3u);
  // Nesting exactly at the limit is fine.
  const int deep = quasar::pddl::kMaxNesting;
  std::string goal = "(:goal " + nested("(and ", ")", deep - 2) + ")";  // define, :goal, ands
  auto g = translate_text(kDomain, problem(kObjects, kInit, goal), {}, "d.pddl", "p.pddl");
  EXPECT_TRUE(g.has_goal);
  // '- object' is how an untyped object is written when the domain has types.
  EXPECT_NO_THROW(translate_text(
      kDomain, problem("(:objects b0 - box l0 l1 - location x - object)"), {}, "d.pddl", "p.pddl"));
  // Without :types, untyped objects are the norm.
  const std::string untyped = R"((define (domain u) (:predicates (p ?x))
 (:action a :parameters (?x) :precondition (p ?x) :effect (not (p ?x)))))";
  auto u = translate_text(untyped, "(define (problem q) (:domain u) (:objects x y) (:init (p x)))",
                          {}, "d.pddl", "p.pddl");
  EXPECT_EQ(u.operators.size(), 1u);
}

// An action whose schema changes no atom is a deliberate wait and is kept with its cost;
// an instance that is a no-op only after simplification (here move b l l) is still dropped.
TEST(PddlHostile, CostOnlyActionsAreKept) {
  std::string d = replaced(kDomain, "(:action move", R"((:action wait
  :parameters ()
  :precondition ()
  :effect (increase (total-cost) 1))
 (:action stay
  :parameters (?b - box ?l - location)
  :precondition (on ?b ?l)
  :effect (and (on ?b ?l) (increase (total-cost) 1)))
 (:action move)");
  auto t = quasar::pddl::translate_text(
      d, problem(kObjects, "(:init (on b0 l0) (near l0 l1) (near l1 l1) (= (weight) 2))"), {},
      "d.pddl", "p.pddl");
  std::vector<std::string> ops;
  for (const auto& op : t.operators) ops.push_back(op.str() + "=" + std::to_string(op.cost));
  EXPECT_EQ(ops, (std::vector<std::string>{"wait()=1", "move(b0,l0,l1)=2"}));
  EXPECT_TRUE(t.operators[0].effects.empty());
}

}  // namespace
