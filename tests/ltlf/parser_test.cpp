#include <gtest/gtest.h>

#include <random>
#include <string>

#include "common/error.hpp"
#include "ltlf/formula.hpp"
#include "ltlf/parser.hpp"
#include "random_formula.hpp"

namespace quasar::ltlf {
namespace {

TEST(LtlfParser, Precedences) {
  FormulaStore s;
  auto P = [&](const char* t) { return parse(s, t); };
  Formula a = s.ap("a"), b = s.ap("b"), c = s.ap("c");
  EXPECT_EQ(P("a | b & c"), s.or_(a, s.and_(b, c)));
  EXPECT_EQ(P("a & b | c"), s.or_(s.and_(a, b), c));
  EXPECT_EQ(P("a -> b -> c"), s.implies(a, s.implies(b, c)));
  EXPECT_EQ(P("a <-> b <-> c"), s.equiv(a, s.equiv(b, c)));
  EXPECT_EQ(P("a <-> b -> c"), s.equiv(a, s.implies(b, c)));
  EXPECT_EQ(P("a -> b | c"), s.implies(a, s.or_(b, c)));
  EXPECT_EQ(P("a U b U c"), s.until(a, s.until(b, c)));
  EXPECT_EQ(P("a U b R c"), s.until(a, s.release(b, c)));
  EXPECT_EQ(P("!a U b"), s.until(s.not_(a), b));
  EXPECT_EQ(P("F a U b"), s.until(s.finally(a), b));
  EXPECT_EQ(P("X a W b"), s.weak_until(s.next(a), b));
  EXPECT_EQ(P("a & b U c"), s.and_(a, s.until(b, c)));
  EXPECT_EQ(P("a ^ b | c"), s.or_(s.xor_(a, b), c));
  EXPECT_EQ(P("a xor b & c"), s.xor_(a, s.and_(b, c)));
  EXPECT_EQ(P("a ^ b ^ c"), s.xor_(s.xor_(a, b), c));
  EXPECT_EQ(P("a M b V c"), s.strong_release(a, s.release(b, c)));
  EXPECT_EQ(P("GF a"), s.globally(s.finally(a)));
  EXPECT_EQ(P("G F a"), s.globally(s.finally(a)));
  EXPECT_EQ(P("[] <> a"), s.globally(s.finally(a)));
  EXPECT_EQ(P("XX a"), s.next(s.next(a)));
  EXPECT_EQ(P("X[!] a"), s.next(a));
  EXPECT_EQ(P("X[!]a"), s.next(a));
  EXPECT_EQ(P("X[] a"), s.weak_next(a));
  EXPECT_EQ(P("WX a"), s.weak_next(a));
  EXPECT_EQ(P("N a"), s.weak_next(a));
  EXPECT_EQ(P("~a && b || c => a <=> c"), s.equiv(s.implies(s.or_(s.and_(s.not_(a), b), c), a), c));
  EXPECT_EQ(P("a /\\ b \\/ c --> a <--> c"), s.equiv(s.implies(s.or_(s.and_(a, b), c), a), c));
  EXPECT_EQ(P("((a))"), a);
  EXPECT_EQ(P("true"), s.tt());
  EXPECT_EQ(P("tt"), s.tt());
  EXPECT_EQ(P("1"), s.tt());
  EXPECT_EQ(P("false | ff | 0"), s.ff());
  ParseOptions weak;
  weak.weak_x = true;
  EXPECT_EQ(parse(s, "X a", weak), s.weak_next(a));
  EXPECT_EQ(parse(s, "X[!] a", weak), s.next(a));
}

TEST(LtlfParser, Propositions) {
  FormulaStore s;
  Formula f = parse(s, "\"on(b0,l1)\" & x.y_1 & Fa & \"say \\\"hi\\\"\" & p01");
  EXPECT_EQ(s.propositions(f),
            (std::vector<std::string>{"Fa", "on(b0,l1)", "p01", "say \"hi\"", "x.y_1"}));
  // Printing quotes what the lexer would not read back as a name.
  Formula g = parse(s, "\"F\" U \"a b\"");
  EXPECT_EQ(s.to_string(g), "\"F\" U \"a b\"");
  EXPECT_EQ(parse(s, s.to_string(g)), g);
}

TEST(LtlfParser, CanonicalForm) {
  FormulaStore s;
  auto P = [&](const char* t) { return parse(s, t); };
  EXPECT_EQ(P("p & !p"), s.ff());
  EXPECT_EQ(P("p | q | !p"), s.tt());
  EXPECT_EQ(P("!!p"), P("p"));
  EXPECT_EQ(P("p & q"), P("q & p"));
  EXPECT_EQ(P("(p & q) & r"), P("p & (q & r)"));
  EXPECT_EQ(P("p & p & true"), P("p"));
  EXPECT_EQ(P("F F p"), P("F p"));
  EXPECT_EQ(P("G G p"), P("G p"));
  EXPECT_EQ(P("true U p"), P("F p"));
  EXPECT_EQ(P("false R p"), P("G p"));
  EXPECT_EQ(P("p W false"), P("G p"));
  EXPECT_EQ(P("p M true"), P("F p"));
  EXPECT_EQ(P("p U p"), P("p"));
  EXPECT_EQ(P("X false"), s.ff());
  EXPECT_EQ(P("N true"), s.tt());
  EXPECT_NE(P("X true"), s.tt());  // strong next: not the last position
  EXPECT_EQ(P("p ^ p"), s.ff());
  EXPECT_EQ(P("p <-> true"), P("p"));
  EXPECT_EQ(P("p -> q"), P("!p | q"));
  EXPECT_EQ(s.to_string(P("F(p01 & X F p17)")), "F (p01 & X F p17)");
}

TEST(LtlfParser, PrintParseRoundTrip) {
  FormulaStore s;
  std::mt19937 rng(7);
  for (int i = 0; i < 2000; ++i) {
    Formula f = testing::random_formula(s, rng, 4, 6);
    std::string text = s.to_string(f);
    EXPECT_EQ(parse(s, text), f) << text;
  }
}

struct BadCase {
  const char* text;
  int line;
  int column;
  const char* fragment;  // must occur in the message
};

TEST(LtlfParser, SyntaxErrorsNameTheColumn) {
  const BadCase cases[] = {
      {"", 1, 1, "end of input"},
      {"p &", 1, 4, "end of input"},
      {"(p", 1, 3, "expected ')'"},
      {"p)", 1, 2, "')'"},
      {"F", 1, 2, "expected a formula"},
      {"p U", 1, 4, "expected a formula"},
      {"p # q", 1, 3, "'#'"},
      {"\"abc", 1, 1, "unterminated"},
      {"()", 1, 2, "empty parentheses"},
      {"p q", 1, 3, "'q'"},
      {"G(p -> )", 1, 8, "')'"},
      {"p <> q", 1, 3, "'<>'"},
      {"&p", 1, 1, "'&'"},
      {"X[!", 1, 2, "'['"},
      {"p & \"\"", 1, 5, "empty quoted"},
      {"a\n& (b", 2, 5, "expected ')'"},
      {"F(p01 & XF(p17)", 1, 16, "expected ')' to close the '(' at column 2"},
      {"p \x01", 1, 3, "\\x01"},
  };
  for (const auto& c : cases) {
    FormulaStore s;
    ParseOptions opt;
    opt.source_name = "task.ltlf";
    try {
      parse(s, c.text, opt);
      ADD_FAILURE() << "no error for '" << c.text << "'";
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::input) << c.text;
      ASSERT_TRUE(e.location().has_value()) << c.text;
      EXPECT_EQ(e.location()->file, "task.ltlf");
      EXPECT_EQ(e.location()->line, c.line) << c.text;
      EXPECT_EQ(e.location()->column, c.column) << c.text << ": " << e.what();
      EXPECT_NE(e.message().find(c.fragment), std::string::npos) << c.text << ": " << e.message();
    }
  }
}

TEST(LtlfParser, DeepNestingIsAnErrorNotACrash) {
  FormulaStore s;
  std::string deep(200000, '(');
  deep += "p";
  EXPECT_THROW(parse(s, deep), Error);
  std::string bangs(200000, '!');
  bangs += "p";
  EXPECT_THROW(parse(s, bangs), Error);
  std::string chain = "p";
  for (int i = 0; i < 200000; ++i) chain += " U p";
  EXPECT_THROW(parse(s, chain), Error);
  // Wide but flat inputs are fine.
  std::string wide = "p0";
  for (int i = 1; i < 20000; ++i) wide += " & p" + std::to_string(i);
  EXPECT_EQ(s.propositions(parse(s, wide)).size(), 20000u);
}

TEST(LtlfParser, FuzzRandomBytesNeverCrash) {
  std::mt19937 rng(12345);
  const std::string alphabet = "()!~&|^-<>=[]\"\\ pqXFGNUWRMV01tfx_.\n\t";
  int ok = 0, errors = 0;
  for (int i = 0; i < 20000; ++i) {
    const int len = std::uniform_int_distribution<int>(0, 24)(rng);
    std::string text;
    for (int j = 0; j < len; ++j) {
      if (rng() % 8 == 0)
        text += static_cast<char>(rng() % 256);
      else
        text += alphabet[rng() % alphabet.size()];
    }
    FormulaStore s;
    try {
      Formula f = parse(s, text);
      EXPECT_EQ(parse(s, s.to_string(f)), f) << text;
      ++ok;
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::input);
      ASSERT_TRUE(e.location().has_value());
      EXPECT_GE(e.location()->column, 1);
      ++errors;
    }
  }
  EXPECT_GT(ok, 100);
  EXPECT_GT(errors, 100);
}

TEST(LtlfSemantics, DirectEvaluation) {
  FormulaStore s;
  Formula p = s.ap("p"), q = s.ap("q");
  // letters: {p}, {}, {q}
  Trace t{{true, false}, {false, false}, {false, true}};
  EXPECT_TRUE(evaluate(s, parse(s, "p"), t));
  EXPECT_TRUE(evaluate(s, parse(s, "X !p"), t));
  EXPECT_TRUE(evaluate(s, parse(s, "F q"), t));
  EXPECT_FALSE(evaluate(s, parse(s, "G p"), t));
  EXPECT_TRUE(evaluate(s, parse(s, "!q U q"), t));
  EXPECT_FALSE(evaluate(s, parse(s, "p U q"), t));
  EXPECT_FALSE(evaluate(s, parse(s, "X X X true"), t));  // strong next past the end
  EXPECT_TRUE(evaluate(s, parse(s, "X X N false"), t));  // weak next at the last position
  EXPECT_TRUE(evaluate(s, parse(s, "F(q & N false)"), t));
  EXPECT_TRUE(evaluate(s, parse(s, "G !q R !p"), t) ==
              evaluate(s, s.release(s.globally(s.not_(q)), s.not_(p)), t));
  EXPECT_TRUE(evaluate(s, parse(s, "(!q) W false"), Trace{{true, false}}));
  EXPECT_FALSE(evaluate(s, parse(s, "q M true"), Trace{{true, false}}));
  (void)p;
  EXPECT_THROW(evaluate(s, p, Trace{}), Error);
}

}  // namespace
}  // namespace quasar::ltlf
