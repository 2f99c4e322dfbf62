// quasar::ltlf::parse — Spot-style LTLf syntax (as LTLf2DFA and SYNTCOMP-style .ltlf files
// write it).
//
// Grammar, from the loosest to the tightest binding (all binary operators are
// right-associative except ^/xor, which is left-associative; equal-precedence binary temporal
// operators associate to the right, e.g. a U b R c = a U (b R c)):
//   1. <->  <=>  <-->                     equivalence
//   2. ->   =>   -->                      implication
//   3. |    ||   \/                       disjunction
//   4. ^    xor                           exclusive or
//   5. &    &&   /\                       conjunction
//   6. U  R  V(=R)  W  M                  binary temporal operators
//   7. prefix operators: !  ~  X  X[!]  N  WX  X[]  F  <>  G  []
//      (X and X[!] are the strong next; N, WX and X[] the weak next)
//   8. true tt 1, false ff 0, propositions, ( formula )
// Propositions: a maximal run of letters, digits, '_' and '.' that is not a keyword
// (true false tt ff 0 1 xor U R V W M WX and any run made only of the letters F G X N, which
// reads as a chain of prefix operators: "GF p" = G(F(p))), or a double-quoted string with
// \" and \\ escapes for arbitrary names such as "on(b0,l1)". Operators must therefore be
// separated from propositions: "Fp" is the proposition Fp, "F p" and "F(p)" are F applied
// to p. Whitespace is ignored.
//
// Errors: quasar::Error(ErrorKind::input) with SourceLoc{file, 1, column} (1-based byte
// column) and a message quoting the offending text. Any byte string is accepted as input
// without crashing; nesting deeper than ParseOptions::max_depth is an error, not a stack
// overflow.
#pragma once

#include <string>
#include <string_view>

#include "ltlf/formula.hpp"

namespace quasar::ltlf {

struct ParseOptions {
  /// Reported as SourceLoc::file (e.g. the .ltlf file the text came from).
  std::string source_name;
  /// Read plain X as the weak next (Spot's LTLf convention, where only X[!] is strong).
  /// Default: X is strong, as in LTLf2DFA, which the reference tool uses.
  bool weak_x = false;
  std::size_t max_depth = 1000;
};

Formula parse(FormulaStore& store, std::string_view text, const ParseOptions& options = {});

}  // namespace quasar::ltlf
