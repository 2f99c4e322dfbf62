// Small synthetic domains, one feature each: conditional effects (also inside forall),
// quantified and disjunctive preconditions, type predicates, either, constants, equality,
// negative preconditions, costs with overrides, relaxed reachability, no-op removal,
// mutex groups with and without a "none" value. A tiny interpreter of the finite-domain
// task checks behaviour, and the reachable state space with invariant synthesis on must
// equal the one with one Boolean variable per atom.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <queue>
#include <set>
#include <string>

#include "pddl/pddl.hpp"

namespace {

using quasar::pddl::Operator;
using quasar::pddl::Task;
using quasar::pddl::TranslateOptions;
using State = std::vector<std::uint32_t>;

Task tr(const std::string& dom, const std::string& prob, TranslateOptions o = {}) {
  return quasar::pddl::translate_text(dom, prob, o, "d.pddl", "p.pddl");
}

const Operator* find_op(const Task& t, const std::string& s) {
  for (const auto& op : t.operators)
    if (op.str() == s) return &op;
  return nullptr;
}

int atom_index(const Task& t, const std::string& a) {
  for (std::size_t i = 0; i < t.atoms.size(); ++i)
    if (t.atoms[i].str() == a) return static_cast<int>(i);
  return -1;
}

bool holds(const Task& t, const State& s, const std::string& a) {
  int i = atom_index(t, a);
  if (i < 0) return false;
  return s[t.atom_var[i]] == t.atom_value[i];
}

bool sat(const std::vector<quasar::pddl::Literal>& c, const State& s) {
  for (const auto& l : c)
    if ((s[l.var] == l.value) != l.positive) return false;
  return true;
}

bool applicable(const Operator& op, const State& s) {
  return sat(op.precondition, s);
}

State apply_op(const Operator& op, const State& s) {
  State n = s;
  for (const auto& e : op.effects)
    if (sat(e.condition, s)) n[e.var] = e.value;
  return n;
}

std::set<std::string> true_atoms(const Task& t, const State& s) {
  std::set<std::string> out;
  for (std::size_t i = 0; i < t.atoms.size(); ++i)
    if (s[t.atom_var[i]] == t.atom_value[i]) out.insert(t.atoms[i].str());
  return out;
}

/// Reachable states as sets of true atoms, and the number of (state, operator) transitions.
std::pair<std::set<std::set<std::string>>, std::size_t> explore(const Task& t) {
  std::set<State> seen{t.initial};
  std::queue<State> q;
  q.push(t.initial);
  std::size_t edges = 0;
  std::set<std::set<std::string>> out;
  while (!q.empty()) {
    State s = q.front();
    q.pop();
    out.insert(true_atoms(t, s));
    for (const auto& op : t.operators) {
      if (!applicable(op, s)) continue;
      ++edges;
      State n = apply_op(op, s);
      // Effects on one variable must agree (the encoding never has conflicting effects).
      std::map<std::uint32_t, std::uint32_t> set;
      for (const auto& e : op.effects)
        if (sat(e.condition, s)) {
          auto [it, fresh] = set.emplace(e.var, e.value);
          EXPECT_TRUE(fresh || it->second == e.value) << op.str();
        }
      if (seen.insert(n).second) q.push(n);
    }
  }
  return {out, edges};
}

void expect_same_semantics(const std::string& dom, const std::string& prob) {
  TranslateOptions boolean;
  boolean.invariant_synthesis = false;
  Task a = tr(dom, prob), b = tr(dom, prob, boolean);
  auto [sa, ea] = explore(a);
  auto [sb, eb] = explore(b);
  EXPECT_EQ(sa, sb);
  EXPECT_EQ(ea, eb);
  // (The encoding with invariants may have fewer operators: those whose precondition needs
  // two atoms of one mutex group can never apply.)
  EXPECT_LE(a.operators.size(), b.operators.size());
}

// A franka-like domain using every feature the game's domain needs.
const char* kFranka = R"(
; comments are ignored
(define (domain Franka-Like)
 (:requirements :strips :typing :negative-preconditions :equality :disjunctive-preconditions
   :quantified-preconditions :conditional-effects :action-costs)
 (:types box - object location - object general_loc ee_loc - location box_loc - general_loc
         hbox_loc - box_loc)
 (:constants else - general_loc ee - ee_loc)
 (:predicates (holding ?l - general_loc) (ready ?l - general_loc) (to-obj ?b - box)
              (on ?b - box ?l - location))
 (:functions (total-cost) - number (weight) - number)
 (:action transit
  :parameters (?b - box ?l1 - general_loc ?l2 - general_loc)
  :precondition (and (ready ?l1) (on ?b ?l2))
  :effect (and (to-obj ?b) (not (ready ?l1))
               (when (hbox_loc ?l2) (increase (total-cost) 1))
               (when (not (hbox_loc ?l2)) (increase (total-cost) (weight)))))
 (:action grasp
  :parameters (?b - box ?l - (either box_loc general_loc))
  :precondition (and (to-obj ?b) (on ?b ?l))
  :effect (and (holding ?l) (on ?b ee) (not (to-obj ?b)) (not (on ?b ?l))
               (increase (total-cost) (* 2 (weight)))))
 (:action transfer
  :parameters (?b - box ?l1 - general_loc ?l2 - box_loc)
  :precondition (and (holding ?l1) (on ?b ee) (not (= ?l1 ?l2))
                     (not (exists (?o - box) (on ?o ?l2))))
  :effect (and (holding ?l2) (not (holding ?l1))))
 (:action release
  :parameters (?b - box ?l - box_loc)
  :precondition (and (holding ?l) (on ?b ee) (forall (?o - box) (not (on ?o ?l))))
  :effect (and (ready ?l) (on ?b ?l) (not (holding ?l)) (not (on ?b ee))))
 (:action HUMAN-MOVE
  :parameters (?b - box ?l1 - hbox_loc ?l2 - hbox_loc)
  :precondition (and (on ?b ?l1) (not (= ?l1 ?l2)) (forall (?o - box) (not (on ?o ?l2))))
  :effect (and (on ?b ?l2) (not (on ?b ?l1))
               (forall (?l - general_loc)
                 (when (and (to-obj ?b) (= ?l ?l1)) (and (not (to-obj ?b)) (ready ?l)))))))
)";
const char* kFrankaProblem = R"(
(define (problem p) (:domain dynamic_franka_box_world)
 (:objects l0 L1 - box_loc l6 l7 - hbox_loc b0 b1 - box)
 (:init (ready else) (on b0 l0) (on B1 l6) (= (weight) 3))
 (:goal (and (on b0 l1))))
)";

TEST(PddlFeatures, FrankaLikeDomain) {
  Task t = tr(kFranka, kFrankaProblem);
  EXPECT_EQ(t.domain_name, "franka-like");
  ASSERT_EQ(t.warnings.size(), 1u);  // the problem names another domain
  ASSERT_EQ(t.variables.size(), 3u);
  EXPECT_EQ(t.variables[0].name, "holding(*)|ready(*)|to-obj(*)");
  EXPECT_EQ(t.variables[1].name, "on(b0,*)");
  // Costs: static when conditions resolve per operator; functions from :init.
  EXPECT_EQ(find_op(t, "transit(b0,else,l0)")->cost, 3);
  EXPECT_EQ(find_op(t, "transit(b1,else,l6)")->cost, 1);
  EXPECT_EQ(find_op(t, "grasp(b0,l0)")->cost, 6);
  EXPECT_EQ(find_op(t, "transfer(b0,l0,l1)")->cost, 0);    // no increase: 0 under :action-costs
  ASSERT_NE(find_op(t, "human-move(b1,l6,l7)"), nullptr);  // names are lower-cased
  EXPECT_EQ(find_op(t, "human-move(b1,l6,l6)"), nullptr);  // (not (= ?l1 ?l2))
  EXPECT_EQ(find_op(t, "transfer(b0,l0,l0)"), nullptr);
  EXPECT_TRUE(t.has_costs);
  // Behaviour: the conditional effect inside forall.
  State s = t.initial;
  s = apply_op(*find_op(t, "transit(b1,else,l6)"), s);
  EXPECT_TRUE(holds(t, s, "to-obj(b1)"));
  const Operator* hm = find_op(t, "human-move(b1,l6,l7)");
  ASSERT_TRUE(applicable(*hm, s));
  State s2 = apply_op(*hm, s);
  EXPECT_TRUE(holds(t, s2, "ready(l6)"));
  EXPECT_FALSE(holds(t, s2, "to-obj(b1)"));
  EXPECT_TRUE(holds(t, s2, "on(b1,l7)"));
  // Without to-obj(b1), the robot configuration is untouched.
  State s3 = apply_op(*hm, t.initial);
  EXPECT_TRUE(holds(t, s3, "ready(else)"));
  // Destination occupied: human may not move b1 onto b0's spot; release needs a free spot.
  EXPECT_EQ(find_op(t, "human-move(b0,l0,l6)"), nullptr);  // l0 is not hbox_loc
  expect_same_semantics(kFranka, kFrankaProblem);
}

TEST(PddlFeatures, CostOverridesAndErrors) {
  TranslateOptions o;
  o.numeric_overrides["weight"] = 5;
  Task t = tr(kFranka, kFrankaProblem, o);
  EXPECT_EQ(find_op(t, "transit(b0,else,l0)")->cost, 5);
  EXPECT_EQ(find_op(t, "grasp(b0,l0)")->cost, 10);
  // Unset function: error naming it, unless overridden.
  std::string unset = kFrankaProblem;
  unset.replace(unset.find("(= (weight) 3)"), 14, "");
  try {
    tr(kFranka, unset);
    FAIL() << "expected an error";
  } catch (const quasar::Error& e) {
    EXPECT_NE(e.message().find("function 'weight' has no value"), std::string::npos) << e.what();
    EXPECT_NE(e.message().find("--set weight=VALUE"), std::string::npos) << e.what();
    ASSERT_TRUE(e.location());
    EXPECT_EQ(e.location()->file, "d.pddl");
  }
  Task t2 = tr(kFranka, unset, o);
  EXPECT_EQ(find_op(t2, "transit(b0,else,l0)")->cost, 5);
  // Unknown override.
  TranslateOptions bad;
  bad.numeric_overrides["wieght"] = 1;
  try {
    tr(kFranka, kFrankaProblem, bad);
    FAIL();
  } catch (const quasar::Error& e) {
    EXPECT_EQ(e.kind(), quasar::ErrorKind::usage);
    EXPECT_NE(e.message().find("'wieght' (did you mean 'weight'?)"), std::string::npos) << e.what();
  }
  auto [k, v] = quasar::pddl::parse_numeric_assignment("Cost(l0, l1)=2.5");
  EXPECT_EQ(k, "cost(l0,l1)");
  EXPECT_DOUBLE_EQ(v, 2.5);
  EXPECT_THROW(quasar::pddl::parse_numeric_assignment("weight"), quasar::Error);
  EXPECT_THROW(quasar::pddl::parse_numeric_assignment("weight=x"), quasar::Error);
}

const char* kCostArgs = R"(
(define (domain c) (:requirements :typing :action-costs)
 (:types loc)
 (:predicates (at ?l - loc))
 (:functions (total-cost) (dist ?a ?b - loc))
 (:action go :parameters (?a ?b - loc) :precondition (at ?a)
  :effect (and (not (at ?a)) (at ?b) (increase (total-cost) (+ (dist ?a ?b) 1)))))
)";

TEST(PddlFeatures, CostFunctionsWithArguments) {
  const char* prob = R"((define (problem q) (:domain c) (:objects x y - loc)
    (:init (at x) (= (dist x y) 4) (= (dist y x) 2) (= (dist x x) 0) (= (dist y y) 0))))";
  Task t = tr(kCostArgs, prob);
  EXPECT_EQ(find_op(t, "go(x,y)")->cost, 5);
  EXPECT_EQ(find_op(t, "go(y,x)")->cost, 3);
  EXPECT_EQ(find_op(t, "go(x,x)"), nullptr);  // deletes and adds at(x): no-op
  TranslateOptions o;
  o.numeric_overrides["dist(x,y)"] = 10;
  EXPECT_EQ(find_op(tr(kCostArgs, prob, o), "go(x,y)")->cost, 11);
  // One group at(*), never empty.
  ASSERT_EQ(t.variables.size(), 1u);
  EXPECT_EQ(t.variables[0].values, (std::vector<std::string>{"at(x)", "at(y)"}));
}

TEST(PddlFeatures, CostUnderFluentConditionIsAnError) {
  const char* dom = R"((define (domain c) (:requirements :conditional-effects :action-costs)
   (:predicates (p) (q)) (:functions (total-cost))
   (:action a :parameters () :precondition (p)
     :effect (and (q) (when (q) (increase (total-cost) 2))))))";
  try {
    tr(dom, "(define (problem x) (:domain c) (:init (p)))");
    FAIL();
  } catch (const quasar::Error& e) {
    EXPECT_NE(e.message().find("depends on a fluent condition"), std::string::npos) << e.what();
    EXPECT_EQ(e.location()->line, 4);
    EXPECT_EQ(e.location()->column, 33);
  }
}

TEST(PddlFeatures, NoCostsMeansUnitCost) {
  Task t = tr(R"((define (domain u) (:predicates (p) (q))
     (:action a :parameters () :precondition (p) :effect (and (not (p)) (q)))))",
              "(define (problem x) (:domain u) (:init (p)))");
  ASSERT_EQ(t.operators.size(), 1u);
  EXPECT_EQ(t.operators[0].cost, 1);
  EXPECT_FALSE(t.has_costs);
  // {p, q}: mutex (a deletes p when adding q), never empty -> one variable, no none.
  ASSERT_EQ(t.variables.size(), 1u);
  EXPECT_EQ(t.variables[0].name, "p()|q()");
  EXPECT_EQ(t.variables[0].values.size(), 2u);
}

const char* kDisj = R"(
(define (domain dj) (:requirements :disjunctive-preconditions :negative-preconditions)
 (:predicates (p) (q) (r) (done) (z))
 (:action a :parameters () :precondition (or (p) (q) (imply (r) (done))) :effect (z))
 (:action setq :parameters () :precondition (not (q)) :effect (q))
 (:action setr :parameters () :precondition () :effect (r))
 (:action clearp :parameters () :precondition (p) :effect (not (p)))
 (:action setdone :parameters () :precondition () :effect (done)))
)";

TEST(PddlFeatures, DisjunctionsSplitIntoExclusiveOperators) {
  Task t = tr(kDisj, "(define (problem x) (:domain dj) (:init (p)))");
  std::vector<const Operator*> as;
  for (const auto& op : t.operators)
    if (op.name == "a") as.push_back(&op);
  ASSERT_GE(as.size(), 2u);
  for (const auto* op : as) {
    EXPECT_EQ(op->disjuncts, as.size());
    EXPECT_EQ(op->str(), "a()[" + std::to_string(op->disjunct) + "]");
  }
  // In every one of the 2^4 states exactly as many `a` operators apply as the formula says.
  for (unsigned m = 0; m < 16; ++m) {
    State s(t.variables.size());
    std::map<std::string, bool> val{
        {"p()", m & 1}, {"q()", m & 2}, {"r()", m & 4}, {"done()", m & 8}, {"z()", false}};
    for (std::size_t i = 0; i < t.atoms.size(); ++i) {
      // Boolean variables here (no mutexes): value 1 = true.
      ASSERT_EQ(t.variables[t.atom_var[i]].values.size(), 2u);
      s[t.atom_var[i]] = val[t.atoms[i].str()] ? t.atom_value[i] : 1 - t.atom_value[i];
    }
    bool formula = val["p()"] || val["q()"] || !val["r()"] || val["done()"];
    int n = 0;
    for (const auto* op : as) n += applicable(*op, s);
    EXPECT_EQ(n, formula ? 1 : 0) << m;
  }
}

// Quantifiers and connectives under negation: the split operators of `act ?x` apply in
// exactly the states where the formula holds (all 16 states over p(a), p(b), q(a), q(b)).
TEST(PddlFeatures, NegatedQuantifiersMatchBruteForce) {
  struct Case {
    const char* pre;
    bool (*eval)(bool pa, bool pb, bool qa, bool qb, bool x_is_a);
  };
  const Case cases[] = {
      {"(not (imply (p ?x) (exists (?y - obj) (and (q ?y) (not (= ?x ?y))))))",
       [](bool pa, bool pb, bool qa, bool qb, bool xa) {
         bool px = xa ? pa : pb, q_other = xa ? qb : qa;
         return px && !q_other;
       }},
      {"(not (forall (?y - obj) (or (p ?y) (q ?y))))",
       [](bool pa, bool pb, bool qa, bool qb, bool) { return !((pa || qa) && (pb || qb)); }},
      {"(or (and (p ?x) (not (q ?x))) (exists (?y - obj) (and (q ?y) (p ?y))))",
       [](bool pa, bool pb, bool qa, bool qb, bool xa) {
         bool px = xa ? pa : pb, qx = xa ? qa : qb;
         return (px && !qx) || (qa && pa) || (qb && pb);
       }},
      {"(imply (exists (?y - obj) (p ?y)) (forall (?y - obj) (imply (p ?y) (q ?y))))",
       [](bool pa, bool pb, bool qa, bool qb, bool) {
         return !(pa || pb) || ((!pa || qa) && (!pb || qb));
       }},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.pre);
    std::string dom = std::string(R"((define (domain nq) (:requirements :adl) (:types obj)
      (:predicates (p ?x - obj) (q ?x - obj) (done ?x - obj))
      (:action flip-p :parameters (?x - obj) :precondition (p ?x) :effect (not (p ?x)))
      (:action flip-q :parameters (?x - obj) :precondition (q ?x) :effect (not (q ?x)))
      (:action act :parameters (?x - obj) :precondition )") +
                      c.pre + R"( :effect (done ?x))))";
    TranslateOptions o;
    o.reachability_pruning = false;
    o.invariant_synthesis = false;
    Task t = tr(dom, "(define (problem x) (:domain nq) (:objects a b - obj) (:init))", o);
    for (unsigned m = 0; m < 16; ++m) {
      bool pa = m & 1, pb = m & 2, qa = m & 4, qb = m & 8;
      std::map<std::string, bool> val{{"p(a)", pa}, {"p(b)", pb}, {"q(a)", qa}, {"q(b)", qb}};
      State s(t.variables.size(), 0);
      for (std::size_t i = 0; i < t.atoms.size(); ++i)
        s[t.atom_var[i]] = val[t.atoms[i].str()] ? t.atom_value[i] : 1 - t.atom_value[i];
      for (bool xa : {true, false}) {
        int n = 0;
        for (const auto& op : t.operators)
          if (op.name == "act" && op.args[0] == (xa ? "a" : "b")) n += applicable(op, s);
        EXPECT_EQ(n, c.eval(pa, pb, qa, qb, xa) ? 1 : 0)
            << "state " << m << " x=" << (xa ? "a" : "b");
      }
    }
  }
}

const char* kReach = R"(
(define (domain rr) (:requirements :typing :negative-preconditions)
 (:types node)
 (:predicates (at ?n - node) (edge ?a ?b - node) (visited ?n - node) (locked))
 (:action go :parameters (?a ?b - node) :precondition (and (at ?a) (edge ?a ?b) (not (locked)))
  :effect (and (not (at ?a)) (at ?b) (visited ?b)))
 (:action unlock :parameters () :precondition (locked) :effect (not (locked))))
)";
const char* kReachProblem = R"(
(define (problem r) (:domain rr) (:objects n1 n2 n3 n4 - node)
 (:init (at n1) (edge n1 n2) (edge n2 n1) (edge n3 n4) (edge n4 n3)))
)";

TEST(PddlFeatures, StaticPredicatesAndRelaxedReachability) {
  TranslateOptions off;
  off.reachability_pruning = false;
  Task all = tr(kReach, kReachProblem, off);
  Task some = tr(kReach, kReachProblem);
  // Static `edge` filters instantiations in both modes: 4 go operators.
  EXPECT_EQ(all.operators.size(), 5u);  // 4 go + unlock
  // From n1 only n1, n2 are reachable; (locked) is never true, unlock is dropped.
  EXPECT_EQ(some.operators.size(), 2u);
  EXPECT_NE(find_op(some, "go(n1,n2)"), nullptr);
  EXPECT_EQ(find_op(some, "go(n3,n4)"), nullptr);
  EXPECT_EQ(atom_index(some, "at(n3)"), -1);
  EXPECT_EQ(atom_index(some, "locked()"), -1);
  EXPECT_GE(atom_index(all, "at(n3)"), 0);
  // (not (locked)) on a never-true atom disappears from the precondition.
  EXPECT_EQ(find_op(some, "go(n1,n2)")->precondition.size(), 1u);
  EXPECT_EQ(some.static_atoms.size(), 4u);
  EXPECT_EQ(some.static_atoms[0].str(), "edge(n1,n2)");
  expect_same_semantics(kReach, kReachProblem);
}

TEST(PddlFeatures, DeleteThenAddKeepsTheAtom) {
  const char* dom = R"((define (domain da) (:predicates (p) (q) (r))
    (:action a :parameters () :precondition (q) :effect (and (not (p)) (p) (not (q)) (r)))
    (:action b :parameters () :precondition (p) :effect (and (not (p)) (p)))))";
  Task t = tr(dom, "(define (problem x) (:domain da) (:init (q)))");
  const Operator* a = find_op(t, "a()");
  ASSERT_NE(a, nullptr);
  State s = apply_op(*a, t.initial);
  EXPECT_TRUE(holds(t, s, "p()"));
  EXPECT_FALSE(holds(t, s, "q()"));
  EXPECT_TRUE(holds(t, s, "r()"));
  EXPECT_EQ(find_op(t, "b()"), nullptr);  // a no-op
  TranslateOptions keep;
  keep.keep_noop_operators = true;
  EXPECT_NE(find_op(tr(dom, "(define (problem x) (:domain da) (:init (q)))", keep), "b()"),
            nullptr);
}

const char* kNone = R"(
(define (domain nn) (:requirements :typing)
 (:types place)
 (:predicates (at ?p - place) (light ?p - place))
 (:action move :parameters (?a ?b - place) :precondition (at ?a) :effect (and (not (at ?a)) (at ?b)))
 (:action vanish :parameters (?a - place) :precondition (at ?a) :effect (not (at ?a)))
 (:action toggle-on :parameters (?a - place) :precondition () :effect (light ?a)))
)";

TEST(PddlFeatures, GroupsThatCanBeEmptyGetANoneValue) {
  Task t = tr(kNone, "(define (problem x) (:domain nn) (:objects u v - place) (:init (at u)))");
  int at = -1;
  for (std::size_t v = 0; v < t.variables.size(); ++v)
    if (t.variables[v].name == "at(*)") at = static_cast<int>(v);
  ASSERT_GE(at, 0);
  EXPECT_EQ(t.variables[at].values, (std::vector<std::string>{"at(u)", "at(v)", "none"}));
  EXPECT_EQ(t.variables[at].atom.back(), -1);
  // light(u), light(v) are in no group: Boolean variables, after the groups.
  ASSERT_EQ(t.variables.size(), 3u);
  EXPECT_EQ(t.variables[1].name, "light(u)");
  EXPECT_EQ(t.variables[1].values, (std::vector<std::string>{"not light(u)", "light(u)"}));
  State s = apply_op(*find_op(t, "vanish(u)"), t.initial);
  EXPECT_EQ(s[at], 2u);
  // Initially empty group: none initially.
  Task e = tr(kNone, "(define (problem x) (:domain nn) (:objects u v - place) (:init))");
  TranslateOptions off;
  off.reachability_pruning = false;
  Task e2 = tr(kNone, "(define (problem x) (:domain nn) (:objects u v - place) (:init))", off);
  ASSERT_EQ(e2.variables[0].name, "at(*)");
  EXPECT_EQ(e2.variables[0].values[e2.initial[0]], "none");
  EXPECT_EQ(e.operators.size(), 2u);  // only toggle-on is reachable
  expect_same_semantics(
      kNone, "(define (problem x) (:domain nn) (:objects u v w - place) (:init (at u)))");
}

TEST(PddlFeatures, TypePredicatesEitherConstantsAndGoal) {
  const char* dom =
      R"((define (domain tp) (:requirements :typing :equality :universal-preconditions)
    (:types room hall - place robot)
    (:constants home - hall r1 - robot)
    (:predicates (in ?r - robot ?p - place) (clean ?p - (either room hall)))
    (:action go :parameters (?p ?q - place) :precondition (and (in r1 ?p) (room ?q))
      :effect (and (not (in r1 ?p)) (in r1 ?q)))
    (:action back :parameters (?p - place) :precondition (and (in r1 ?p) (not (hall ?p)))
      :effect (and (not (in r1 ?p)) (in r1 home)))
    (:action sweep :parameters () :precondition (forall (?p - room) (in r1 ?p))
      :effect (clean home))))";
  Task t = tr(dom, R"((define (problem x) (:domain tp) (:objects k - room)
     (:init (in r1 home)) (:goal (clean home))))");
  EXPECT_NE(find_op(t, "go(home,k)"), nullptr);
  EXPECT_EQ(find_op(t, "go(k,home)"), nullptr);  // home is not a room
  EXPECT_NE(find_op(t, "back(k)"), nullptr);
  EXPECT_EQ(find_op(t, "back(home)"), nullptr);  // home is a hall
  ASSERT_NE(find_op(t, "sweep()"), nullptr);     // forall over the single room k
  EXPECT_EQ(find_op(t, "sweep()")->precondition.size(), 1u);
  ASSERT_EQ(t.objects.size(), 3u);
  EXPECT_EQ(t.objects[0].name, "home");
  EXPECT_EQ(t.objects[0].types, (std::vector<std::string>{"object", "hall", "place"}));
  EXPECT_EQ(t.objects[2].name, "k");
  // The goal, in DNF over the variables: (clean home).
  EXPECT_TRUE(t.has_goal);
  ASSERT_EQ(t.goal.size(), 1u);
  ASSERT_EQ(t.goal[0].size(), 1u);
  const auto& g = t.goal[0][0];
  EXPECT_EQ(t.variables[g.var].values[g.value], "clean(home)");
  EXPECT_TRUE(g.positive);
}

const char* kBlocks = R"(
(define (domain blocksworld) (:requirements :strips)
 (:predicates (clear ?x) (ontable ?x) (handempty) (holding ?x) (on ?x ?y))
 (:action pick-up :parameters (?x) :precondition (and (clear ?x) (ontable ?x) (handempty))
  :effect (and (not (ontable ?x)) (not (clear ?x)) (not (handempty)) (holding ?x)))
 (:action put-down :parameters (?x) :precondition (holding ?x)
  :effect (and (not (holding ?x)) (clear ?x) (handempty) (ontable ?x)))
 (:action stack :parameters (?x ?y) :precondition (and (holding ?x) (clear ?y))
  :effect (and (not (holding ?x)) (not (clear ?y)) (clear ?x) (handempty) (on ?x ?y)))
 (:action unstack :parameters (?x ?y) :precondition (and (on ?x ?y) (clear ?x) (handempty))
  :effect (and (holding ?x) (clear ?y) (not (clear ?x)) (not (handempty)) (not (on ?x ?y)))))
)";

TEST(PddlFeatures, BlocksworldMultiPredicateInvariants) {
  const char* prob = R"((define (problem bw3) (:domain blocksworld) (:objects a b c)
    (:init (clear a) (on a b) (on b c) (ontable c) (handempty)) (:goal (on c a))))";
  Task t = tr(kBlocks, prob);
  // Greedy cover: the three 5-atom groups "clear(x) | holding(x) | on(*,x)" first; what
  // remains of {on(x,*), ontable(x), holding(x)} and {handempty, holding(*)} is single atoms.
  ASSERT_EQ(t.variables.size(), 7u);
  EXPECT_EQ(t.variables[0].name, "clear(a)|holding(a)|on(*,a)");
  EXPECT_EQ(t.variables[0].values,
            (std::vector<std::string>{"clear(a)", "holding(a)", "on(a,a)", "on(b,a)", "on(c,a)"}));
  EXPECT_EQ(t.variables[1].values[t.initial[1]], "on(a,b)");
  EXPECT_EQ(t.variables[6].name, "handempty()");
  expect_same_semantics(kBlocks, prob);
}

TEST(PddlFeatures, IrosDomainSameSemanticsWithAndWithoutInvariants) {
  const std::string ref =
      std::string(QUASAR_SHARED_DIR) + "/reference/pddl/tests/test_regret_synthesis/";
  auto read = [](const std::string& p) {
    std::FILE* f = std::fopen(p.c_str(), "rb");
    std::string s;
    char buf[4096];
    std::size_t n;
    while (f && (n = std::fread(buf, 1, sizeof buf, f)) > 0) s.append(buf, n);
    if (f) std::fclose(f);
    return s;
  };
  expect_same_semantics(read(ref + "domain.pddl"), read(ref + "problem_1.pddl"));
}

}  // namespace
