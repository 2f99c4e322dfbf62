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

TEST(LtlfProbe, Print) {
  const char* fs[] = {
      "F(p00 & p11)",
      "F(p01 & XF(p17))",
      "F(p11 & p06 & F(p07 & F(p06)))",
      "F(p01 | p11)",
      "F(p00 & p12 & p21) & G(~(p00 & p21) -> ~(p12))",
      "F(p01 & p16 & F(p17 & F(p16)))",
      "(F((((p00 & p21) | (p01 & p20)) & p12)) & G((!(((p00 & p21) | (p01 & p20))) -> !(p12))))",
      "F(p01) | F(p17)",
      "F(p01)",
      "F(p01 & p22)",
      "F(p01 & p22 & p43)",
      "F(p00)",
      "F((p42 & p21 & p10) | (p03 & p18 & p27 & p36 & p42))",
      "F(p00 & p11 & free)",
      "G p",
      "!p",
      "true",
      "false",
      "X true",
      "p U q",
      "G(p -> X q)"};
  for (const char* f : fs) {
    dd::Manager mgr;
    FormulaStore s;
    Formula g = parse(s, f);
    Pair p = both(mgr, s, g);
    TranslateOptions o;
    o.backend = Backend::mona;
    o.mona_plain_ltlf2dfa = true;
    o.prop_vars = p.native.prop_vars();
    Dfa plain = translate(s, g, mgr, o);
    std::printf("%s | native %u acc %u | mona %u acc %u | plain %u acc %u init_acc %d\n", f,
                p.native.num_states(), p.native.num_accepting(), p.mona.num_states(),
                p.mona.num_accepting(), plain.num_states(), plain.num_accepting(),
                (int)plain.accepting(plain.initial()));
    expect_same_language(p.native, p.mona, f);
  }
}

}  // namespace
}  // namespace quasar::ltlf
