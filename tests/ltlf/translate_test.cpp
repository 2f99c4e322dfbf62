#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include "common/error.hpp"
#include "ltlf/dfa.hpp"
#include "ltlf/mona.hpp"
#include "ltlf/parser.hpp"
#include "ltlf/translate.hpp"
#include "ltlf/writers.hpp"
#include "random_formula.hpp"
#include "tests/common/workload.hpp"

namespace quasar::ltlf {
namespace {

[[maybe_unused]] bool mona_available() {
  return std::system("mona > /dev/null 2>&1 < /dev/null; test $? -ne 127") == 0;
}

// Both translations of one formula into one manager over the same variables.
struct Pair {
  Dfa native;
  Dfa mona;
};

Pair both(dd::Manager& mgr, const FormulaStore& s, Formula f) {
  TranslateOptions o;
  Dfa n = translate(s, f, mgr, o);
  o.backend = Backend::mona;
  o.prop_vars = n.prop_vars();
  Dfa m = translate(s, f, mgr, o);
  return Pair{std::move(n), std::move(m)};
}

void expect_same_language(const Dfa& a, const Dfa& b, const std::string& what) {
  auto w = distinguishing_word(a, b);
  EXPECT_FALSE(w.has_value()) << what << ": distinguished by a word of length "
                              << (w ? w->size() : 0);
  EXPECT_TRUE(intersection_empty(a, complement(b))) << what;
  EXPECT_TRUE(intersection_empty(complement(a), b)) << what;
}

TEST(LtlfMona, ParsesMonaOutput) {
  const char* text =
      "\nDFA for formula with free variables: P0 P1 \nInitial state: 0\nAccepting states: 2 \n"
      "Rejecting states: 0 1 \n\nAutomaton has 3 states and 4 BDD-nodes\nTransitions:\n"
      "State 0: XX -> state 1\nState 1: 0X -> state 1\nState 1: 10 -> state 1\n"
      "State 1: 11 -> state 2\nState 2: XX -> state 2\nA counter-example of least length (1) is:\n";
  MonaDfa m = parse_mona_output(text);
  EXPECT_EQ(m.free_vars, (std::vector<std::string>{"P0", "P1"}));
  EXPECT_EQ(m.num_states, 3u);
  EXPECT_EQ(m.accepting, (std::vector<std::uint32_t>{2}));
  ASSERT_EQ(m.transitions.size(), 5u);
  EXPECT_EQ(m.transitions[3].guard, "11");
  EXPECT_EQ(m.transitions[3].to, 2u);
  dd::Manager mgr;
  auto vars = mgr.new_vars(2);
  Dfa d = mona_to_dfa(m, mgr, {"a", "b"}, vars, {"P0", "P1"});
  check_dfa(d);
  EXPECT_EQ(d.num_states(), 2u);
  EXPECT_EQ(d.initial(), 0u);
  EXPECT_FALSE(d.accepting(0));
  EXPECT_TRUE(d.accepting(1));
  const bool l11[2] = {true, true}, l10[2] = {true, false};
  EXPECT_EQ(d.successor(0, std::span<const bool>(l11, 2)), 1u);
  EXPECT_EQ(d.successor(0, std::span<const bool>(l10, 2)), 0u);
  EXPECT_EQ(d.successor(0, mgr.var(vars[0]) & mgr.var(vars[1])), 1u);
  EXPECT_EQ(d.successor(0, mgr.nvar(vars[0])), 0u);
  EXPECT_THROW(d.successor(0, mgr.var(vars[0])), Error);  // {a,b} and {a} lead apart
  // No free variables, and MONA's one-state answer for an unsatisfiable formula.
  MonaDfa u = parse_mona_output(
      "DFA for formula with free variables: \nInitial state: 0\nAccepting states: \n"
      "Automaton has 1 state and 1 BDD-node\nTransitions:\nState 0:  -> state 0\nFormula is "
      "unsatisfiable\n");
  EXPECT_TRUE(u.free_vars.empty());
  Dfa du = mona_to_dfa(u, mgr, {}, {}, {});
  check_dfa(du);
  EXPECT_EQ(du.num_states(), 1u);
  EXPECT_FALSE(du.accepting(0));
  EXPECT_THROW(parse_mona_output("garbage"), Error);
  EXPECT_THROW(parse_mona_output("DFA for formula with free variables: A\nAutomaton has 2 "
                                 "states\nState 0: 01 -> state 1\n"),
               Error);
}

constexpr int kRandomFormulas = quasar::test::workload(500, 150);  // MONA runs dominate

struct RefCase {
  const char* formula;
  std::uint32_t states;
  std::uint32_t accepting;
};

// REFERENCE-SEMANTICS §4.1 and §8 (state counts exclude MONA's dummy state 0; they match
// the asserted DFA-variable counts: 2 states = 1 variable, 3-4 states = 2 variables).
const RefCase kReference[] = {
    {"F(p01)", 2, 1},
    {"F(p01 & p22)", 2, 1},
    {"F(p01 & p22 & p43)", 2, 1},
    {"F(p01) | F(p17)", 2, 1},
    {"F(p00)", 2, 1},
    {"F(p00 & p11)", 2, 1},
    {"F(p01 | p11)", 2, 1},
    {"F(p01 & XF(p17))", 3, 1},
    {"F(p11 & p06 & F(p07 & F(p06)))", 4, 1},
    {"F(p01 & p16 & F(p17 & F(p16)))", 4, 1},
    {"F(p00 & p12 & p21) & G(~(p00 & p21) -> ~(p12))", 3, 1},
    {"(F((((p00 & p21) | (p01 & p20)) & p12)) & G((!(((p00 & p21) | (p01 & p20))) -> !(p12))))", 3,
     1},
    {"F(p00 & p11 & free)", 2, 1},
    {"F((p42 & p21 & p10) | (p03 & p18 & p27 & p36 & p42))", 2, 1},
};

TEST(LtlfTranslate, ReferenceFormulas) {
  for (const auto& c : kReference) {
    dd::Manager mgr;
    FormulaStore s;
    Formula f = parse(s, c.formula);
    Pair p = both(mgr, s, f);
    TranslateOptions direct;
    direct.compositional = false;
    direct.prop_vars = p.native.prop_vars();
    Dfa d = translate(s, f, mgr, direct);
    TranslateOptions plain;
    plain.backend = Backend::mona;
    plain.mona_plain_ltlf2dfa = true;
    plain.prop_vars = p.native.prop_vars();
    Dfa l2d = translate(s, f, mgr, plain);
    for (const Dfa* x : {&p.native, &p.mona, &d, &l2d}) {
      check_dfa(*x);
      EXPECT_EQ(x->num_states(), c.states) << c.formula;
      EXPECT_EQ(x->num_accepting(), c.accepting) << c.formula;
      EXPECT_FALSE(x->accepting(x->initial())) << c.formula;
      EXPECT_EQ(x->initial(), 0u);
    }
    expect_same_language(p.native, p.mona, c.formula);
    expect_same_language(p.native, d, c.formula);
    expect_same_language(p.native, l2d, c.formula);
  }
}

TEST(LtlfTranslate, ReferenceDfaShape) {
  // F(p01 & XF(p17)): wait for p01, then for p17 strictly later; accepting sink.
  dd::Manager mgr;
  Dfa d = translate("F(p01 & XF(p17))", mgr);
  ASSERT_EQ(d.propositions(), (std::vector<std::string>{"p01", "p17"}));
  const bool none[2] = {false, false}, a[2] = {true, false}, b[2] = {false, true},
             ab[2] = {true, true};
  auto L = [](const bool* x) { return std::span<const bool>(x, 2); };
  const std::uint32_t s0 = d.initial();
  EXPECT_EQ(d.successor(s0, L(none)), s0);
  EXPECT_EQ(d.successor(s0, L(b)), s0);
  const std::uint32_t s1 = d.successor(s0, L(a));
  EXPECT_NE(s1, s0);
  EXPECT_EQ(d.successor(s0, L(ab)), s1);  // p17 at the same position does not count
  EXPECT_FALSE(d.accepting(s1));
  const std::uint32_t s2 = d.successor(s1, L(b));
  EXPECT_TRUE(d.accepting(s2));
  for (const bool* x : {none, a, b, ab}) EXPECT_EQ(d.successor(s2, L(x)), s2);
}

TEST(LtlfTranslate, EmptyTraceConvention) {
  // quasar rejects the empty trace for every formula; MONA's plain LTLf2DFA encoding
  // accepts it for some (true, !p), where its minimal DFA can then be smaller.
  for (const char* text : {"true", "!p", "G !p", "N false", "p W q", "!F p"}) {
    dd::Manager mgr;
    FormulaStore s;
    Formula f = parse(s, text);
    Pair p = both(mgr, s, f);
    EXPECT_FALSE(p.native.accepting(p.native.initial())) << text;
    EXPECT_EQ(p.native.num_states(), p.mona.num_states()) << text;
    expect_same_language(p.native, p.mona, text);
  }
  dd::Manager mgr;
  TranslateOptions plain;
  plain.backend = Backend::mona;
  plain.mona_plain_ltlf2dfa = true;
  Dfa t = translate("true", mgr, plain);
  EXPECT_EQ(t.num_states(), 1u);  // MONA: state 1 accepts the empty string and loops
  EXPECT_TRUE(t.accepting(t.initial()));
  EXPECT_EQ(translate("true", mgr).num_states(), 2u);
  EXPECT_EQ(translate("false", mgr).num_states(), 1u);
}

// Native (compositional and direct) against MONA: valid DFAs, the same minimal state
// count, the same language.
void expect_both_translations_equal_mona(dd::Manager& mgr, const FormulaStore& s, Formula f) {
  const std::string text = s.to_string(f);
  Pair p = both(mgr, s, f);
  TranslateOptions direct;
  direct.compositional = false;
  direct.prop_vars = p.native.prop_vars();
  Dfa d = translate(s, f, mgr, direct);
  check_dfa(p.native);
  check_dfa(p.mona);
  check_dfa(d);
  EXPECT_EQ(p.native.num_states(), p.mona.num_states()) << text;
  EXPECT_EQ(d.num_states(), p.mona.num_states()) << text;
  expect_same_language(p.native, p.mona, text);
  expect_same_language(d, p.mona, text);
}

TEST(LtlfTranslate, RandomFormulasAgreeWithMona) {
  std::mt19937 rng(20260613);
  int checked = 0;
  for (int i = 0; i < kRandomFormulas; ++i) {
    const int props = 1 + static_cast<int>(rng() % 5);
    const int depth = 1 + static_cast<int>(rng() % 6);
    dd::Manager mgr;
    FormulaStore s;
    Formula f = testing::random_formula(s, rng, props, depth);
    expect_both_translations_equal_mona(mgr, s, f);
    ++checked;
  }
  EXPECT_EQ(checked, kRandomFormulas);
}

TEST(LtlfTranslate, TracesAgreeWithDirectSemantics) {
  std::mt19937 rng(99);
  for (int i = 0; i < 400; ++i) {
    const int props = 1 + static_cast<int>(rng() % 4);
    dd::Manager mgr;
    FormulaStore s;
    Formula f = testing::random_formula(s, rng, props, 1 + static_cast<int>(rng() % 6));
    TranslateOptions o;
    o.compositional = (i % 2) == 0;
    // Full alphabet p0..p{props-1}, so letters can be built by store index.
    for (int a = 0; a < props; ++a) {
      std::string name = "p";
      name += std::to_string(a);
      o.propositions.push_back(name);
    }
    std::sort(o.propositions.begin(), o.propositions.end());
    for (const auto& name : o.propositions) s.ap(name);
    Dfa d = translate(s, f, mgr, o);
    EXPECT_FALSE(d.accepts(std::vector<std::vector<bool>>{}));
    for (int t = 0; t < 25; ++t) {
      const int len = 1 + static_cast<int>(rng() % 7);
      Trace trace(len, std::vector<bool>(s.props().size(), false));
      std::vector<std::vector<bool>> word(len, std::vector<bool>(d.propositions().size()));
      for (int j = 0; j < len; ++j)
        for (std::size_t a = 0; a < d.propositions().size(); ++a) {
          const bool v = rng() % 2;
          word[j][a] = v;
          for (std::size_t k = 0; k < s.props().size(); ++k)
            if (s.props()[k] == d.propositions()[a]) trace[j][k] = v;
        }
      EXPECT_EQ(d.accepts(word), evaluate(s, f, trace)) << s.to_string(f) << " length " << len;
    }
  }
}

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(LtlfTranslate, SyntcompSampleAgreesWithMona) {
  const std::filesystem::path root =
      std::filesystem::path(QUASAR_SHARED_DIR) / "reference" / "ltlf-synthesis";
  const char* files[] = {
      "Patterns/GFand/gfand03.ltlf",
      "Patterns/GFand/gfand05.ltlf",
      "Patterns/Uright/uright03.ltlf",
      "Patterns/Uright/uright06.ltlf",
      "Random/Syft/syft_1/002.ltlf",
      "Random/Syft/syft_1/004.ltlf",
      "Random/Lydia/case_03_50/01.ltlf",
      "Random/Lydia/case_03_50/06.ltlf",
      "Random/Syft/syft_2/003.ltlf",
      "Random/Lydia/case_03_50/05.ltlf",
      "Random/Lydia/case_04_50/01.ltlf",
      "Random/Lydia/case_08_50/01.ltlf",
      "Two-player-Game/Single-Counter/System-first/counter_02.ltlf",
      "Two-player-Game/Single-Counter/System-first/counter_03.ltlf",
      "Two-player-Game/Double-Counter/System-first/counters_02.ltlf",
      // Slow natively before the care set and the absorbing operands (issue 11): nested
      // untils (2^n raw progression states for n + 1 minimal ones) and assumptions that
      // are unsatisfiable, so "A -> B" is true whatever B's automaton is.
      "Patterns/Uright/uright09.ltlf",
      "Patterns/Uright/uright10.ltlf",
      "Patterns/Uright/uright12.ltlf",
      "Random/Syft/syft_1/010.ltlf",
      "Random/Syft/syft_1/061.ltlf",
      "Random/Syft/syft_1/093.ltlf",
      "Random/Syft/syft_1/199.ltlf",
  };
  int done = 0;
  for (const char* name : files) {
    const auto path = root / name;
    ASSERT_TRUE(std::filesystem::exists(path)) << path;
    FormulaStore s;
    ParseOptions po;
    po.source_name = name;
    Formula f = parse(s, slurp(path), po);
    dd::Manager mgr;
    Pair p = both(mgr, s, f);
    check_dfa(p.native);
    EXPECT_EQ(p.native.num_states(), p.mona.num_states()) << name;
    EXPECT_EQ(p.native.num_accepting(), p.mona.num_accepting()) << name;
    expect_same_language(p.native, p.mona, name);
    ++done;
  }
  EXPECT_EQ(done, 22);
}

// Formulas whose progression atoms imply each other (chains of the same and of mixed
// binary operators over shared operands, F/G/X/N around them): the care set merges states
// that differ only on impossible atom valuations; the minimal DFA must stay MONA's.
TEST(LtlfTranslate, ImplicationRichFormulasAgreeWithMona) {
  std::mt19937 rng(20261219);
  int checked = 0;
  for (int i = 0; i < 150; ++i) {
    dd::Manager mgr;
    FormulaStore s;
    auto pick = [&](int n) { return static_cast<int>(rng() % static_cast<unsigned>(n)); };
    const int props = 2 + pick(3);
    std::vector<Formula> pool;
    for (int a = 0; a < props; ++a) {
      pool.push_back(s.ap("p" + std::to_string(a)));
      pool.push_back(s.not_(pool.back()));
    }
    Formula f = pool[static_cast<std::size_t>(pick(static_cast<int>(pool.size())))];
    const int length = 2 + pick(5);
    for (int j = 0; j < length; ++j) {
      const Formula x = pool[static_cast<std::size_t>(pick(static_cast<int>(pool.size())))];
      switch (pick(10)) {
        case 0:
          f = s.until(x, f);
          break;
        case 1:
          f = s.weak_until(x, f);
          break;
        case 2:
          f = s.release(x, f);
          break;
        case 3:
          f = s.strong_release(x, f);
          break;
        case 4:
          f = s.finally(s.and_(x, f));
          break;
        case 5:
          f = s.globally(s.or_(x, f));
          break;
        case 6:
          f = s.next(f);
          break;
        case 7:
          f = s.weak_next(f);
          break;
        case 8:
          f = s.or_(f, s.until(x, f));
          break;
        default:
          f = s.and_(f, s.finally(f));
          break;
      }
      pool.push_back(f);  // later steps may reuse any intermediate formula
    }
    expect_both_translations_equal_mona(mgr, s, f);
    ++checked;
  }
  EXPECT_EQ(checked, 150);
}

// An unsatisfiable operand absorbs a conjunction and a valid one a disjunction, before
// the other operands are translated; the result is the same minimal DFA as MONA's.
TEST(LtlfTranslate, AbsorbingOperands) {
  dd::Manager mgr;
  FormulaStore s;
  // G(X p) is false on every finite trace (no next position at the end).
  const std::string big = "G(a -> X b) & G(b -> X c) & G(c -> X d) & G(d -> X a) & F(a & b)";
  for (const std::string& text :
       {"G(X p) -> (" + big + ")", "(" + big + ") & G(X p)", "!(G(X p)) | (" + big + ")"}) {
    Formula f = parse(s, text);
    Pair p = both(mgr, s, f);
    EXPECT_EQ(p.native.num_states(), p.mona.num_states()) << text;
    expect_same_language(p.native, p.mona, text);
  }
  EXPECT_EQ(translate("G(X p) -> (" + big + ")", mgr).num_states(), 2u);
  EXPECT_EQ(translate("(" + big + ") & G(X p)", mgr).num_states(), 1u);
}

TEST(LtlfTranslate, AlphabetAndVariables) {
  dd::Manager mgr;
  std::vector<dd::Var> mine = mgr.new_vars(3);
  TranslateOptions o;
  o.propositions = {"c", "a", "b"};
  o.prop_vars = {mine[2], mine[0], mine[1]};
  Dfa d = translate("F(a & X b)", mgr, o);
  EXPECT_EQ(d.propositions(), o.propositions);
  EXPECT_EQ(d.prop_vars(), o.prop_vars);
  EXPECT_EQ(mgr.num_vars(), 3u);  // no variable created
  check_dfa(d);
  o.propositions = {"a"};
  o.prop_vars = {mine[0]};
  EXPECT_THROW(translate("F(a & X b)", mgr, o), Error);  // b missing from the alphabet
  o.prop_vars = {};
  o.propositions = {"a", "a", "b"};
  EXPECT_THROW(translate("F(a & X b)", mgr, o), Error);
  EXPECT_THROW(parse_backend("spot"), Error);
  EXPECT_EQ(parse_backend("mona"), Backend::mona);
}

TEST(LtlfDfa, MinimizeMergesEquivalentStates) {
  dd::Manager mgr;
  auto v = mgr.new_vars(1);
  Dfa d(mgr, {"p"}, v);
  // Two copies of "wait for p" that alternate, plus an unreachable state.
  for (int i = 0; i < 4; ++i) d.add_state(i == 2);
  d.add_edge(0, 1, mgr.nvar(v[0]));
  d.add_edge(0, 2, mgr.var(v[0]));
  d.add_edge(1, 0, mgr.nvar(v[0]));
  d.add_edge(1, 2, mgr.var(v[0]));
  d.add_edge(2, 2, mgr.bdd_true());
  d.add_edge(3, 0, mgr.bdd_true());
  d.set_initial(0);
  check_dfa(d);
  Dfa m = minimize(d);
  check_dfa(m);
  EXPECT_EQ(m.num_states(), 2u);
  expect_same_language(d, m, "minimize");
  TranslateOptions o;
  o.propositions = {"p"};
  o.prop_vars = v;
  Dfa f = translate("F p", mgr, o);
  expect_same_language(m, f, "F p");
}

TEST(LtlfWriters, HoaAndDot) {
  dd::Manager mgr;
  Dfa d = translate("F(a & X b)", mgr);
  const std::string hoa = to_hoa(d, "F(a & X b)");
  EXPECT_EQ(
      hoa,
      "HOA: v1\nname: \"F(a & X b)\"\nStates: 3\nStart: 0\nAP: 2 \"a\" \"b\"\nacc-name: Buchi\n"
      "Acceptance: 1 Inf(0)\nproperties: trans-labels explicit-labels state-acc deterministic "
      "complete\n"
      "--BODY--\nState: 0\n[!0] 0\n[0] 1\nState: 1\n[!0&!1] 0\n[0&!1] 1\n[1] 2\nState: 2 {0}\n[t] "
      "2\n--END--\n");
  const std::string dot = to_dot(d);
  EXPECT_NE(dot.find("2 [label=\"2\", shape=doublecircle];"), std::string::npos) << dot;
  EXPECT_NE(dot.find("init -> 0;"), std::string::npos);
  EXPECT_NE(dot.find("1 -> 2 [label=\"b\"];"), std::string::npos) << dot;
}

}  // namespace
}  // namespace quasar::ltlf

namespace quasar::ltlf {
namespace {

// --empty-trace accept: the initial state accepts iff the formula holds on the empty trace.
Dfa translate_empty(dd::Manager& mgr, const FormulaStore& s, Formula f, Backend b, EmptyTrace e,
                    const std::vector<dd::Var>& vars) {
  TranslateOptions o;
  o.backend = b;
  o.empty_trace = e;
  o.prop_vars = vars;
  return translate(s, f, mgr, o);
}

TEST(LtlfEmptyTrace, HoldsOnTheEmptyTraceByHand) {
  const std::pair<const char*, bool> cases[] = {
      {"p", false},         {"!p", true},        {"F p", false},         {"!F p", true},
      {"G p", true},        {"X p", false},      {"N p", true},          {"WX p", true},
      {"p U q", false},     {"p R q", true},     {"p W q", true},        {"p M q", false},
      {"G p & F q", false}, {"G p | F q", true}, {"G p <-> F q", false}, {"G p xor F q", true},
      {"true", true},       {"false", false}};
  for (const auto& [text, want] : cases) {
    FormulaStore s;
    EXPECT_EQ(holds_on_empty_trace(s, parse(s, text)), want) << text;
  }
  EXPECT_EQ(parse_empty_trace("accept"), EmptyTrace::accept);
  EXPECT_THROW(parse_empty_trace("maybe"), Error);
}

TEST(LtlfEmptyTrace, SizesOfTheIssueExamples) {
  const struct {
    const char* formula;
    std::uint32_t states, accepting;
  } cases[] = {{"G(a)", 2, 1}, {"a R b", 3, 2}, {"WX(a)", 4, 3}, {"F(a)", 2, 1}};
  for (const auto& c : cases) {
    dd::Manager mgr;
    FormulaStore s;
    const Formula f = parse(s, c.formula);
    const Dfa d = translate_empty(mgr, s, f, Backend::native, EmptyTrace::accept, {});
    EXPECT_EQ(d.num_states(), c.states) << c.formula;
    EXPECT_EQ(d.num_accepting(), c.accepting) << c.formula;
    EXPECT_EQ(d.accepting(d.initial()), holds_on_empty_trace(s, f)) << c.formula;
  }
}

// accept differs from reject by the empty word alone, and MONA's minimal automaton has the
// same size and language, on the reference formulas and a random sample.
TEST(LtlfEmptyTrace, AcceptModeMatchesMonaAndDiffersOnlyOnTheEmptyWord) {
  if (!mona_available()) GTEST_SKIP() << "mona is not installed";
  std::vector<std::string> texts;
  for (const auto& c : kReference) texts.push_back(c.formula);
  for (const char* t : {"G(a)", "a R b", "WX(a)", "!F(a)", "G(a) | F(b)", "a W X(b)"})
    texts.push_back(t);
  std::mt19937 rng(20261215);
  const int random = kRandomFormulas / 10;
  for (int i = 0; i < random; ++i) {
    FormulaStore s;
    texts.push_back(
        s.to_string(testing::random_formula(s, rng, 1 + int(rng() % 4), 1 + int(rng() % 5))));
  }
  int with_empty = 0;
  for (const auto& text : texts) {
    dd::Manager mgr;
    FormulaStore s;
    const Formula f = parse(s, text);
    const Dfa rej = translate_empty(mgr, s, f, Backend::native, EmptyTrace::reject, {});
    const Dfa acc =
        translate_empty(mgr, s, f, Backend::native, EmptyTrace::accept, rej.prop_vars());
    const Dfa mona = translate_empty(mgr, s, f, Backend::mona, EmptyTrace::accept, rej.prop_vars());
    check_dfa(acc);
    EXPECT_EQ(acc.num_states(), mona.num_states()) << text;
    expect_same_language(acc, mona, text);
    const bool emp = holds_on_empty_trace(s, f);
    EXPECT_EQ(acc.accepting(acc.initial()), emp) << text;
    EXPECT_FALSE(rej.accepting(rej.initial())) << text;
    const auto w = distinguishing_word(acc, rej);
    if (emp) {
      ++with_empty;
      ASSERT_TRUE(w.has_value()) << text;
      EXPECT_TRUE(w->empty()) << text;
      // Apart from the empty word the languages agree: accept ∩ ¬reject accepts only it.
      const Dfa diff = product(acc, complement(rej), BoolOp::and_);
      const Dfa diff2 = product(rej, complement(acc), BoolOp::and_);
      EXPECT_TRUE(intersection_empty(diff2, diff2)) << text;
      EXPECT_EQ(minimize(diff).num_states(), 2u) << text;  // {ε}: accepting start + sink
    } else {
      EXPECT_FALSE(w.has_value()) << text;
    }
  }
  EXPECT_GT(with_empty, 3);
}

}  // namespace

}  // namespace quasar::ltlf
