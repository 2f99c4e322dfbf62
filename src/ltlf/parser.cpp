#include "ltlf/parser.hpp"

#include <algorithm>
#include <vector>

#include "common/error.hpp"

namespace quasar::ltlf {

namespace {

enum class Tok {
  end,
  lparen,
  rparen,
  constant,  // value in `kind` (tt/ff)
  prop,      // name in `text`
  prefix,    // kind: not_, next, weak_next, finally, globally
  equiv,
  implies,
  or_,
  xor_,
  and_,
  temporal,  // kind: until, release, weak_until, strong_release
};

struct Token {
  Tok tok = Tok::end;
  Kind kind = Kind::ff;
  std::string text;  // the source text (for messages) or the proposition name
  int line = 1;
  int column = 1;
};

bool ident_char(unsigned char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
         c == '.';
}

// Printable rendering of arbitrary bytes for error messages.
std::string show(std::string_view s) {
  std::string out;
  for (unsigned char c : s) {
    if (c >= 0x20 && c < 0x7f) {
      out += static_cast<char>(c);
    } else {
      static const char* hex = "0123456789abcdef";
      out += "\\x";
      out += hex[c >> 4];
      out += hex[c & 15];
    }
  }
  return out;
}

class Parser {
 public:
  Parser(FormulaStore& store, std::string_view text, const ParseOptions& opt)
      : store_(store), text_(text), opt_(opt) {}

  Formula run() {
    lex();
    Formula f = parse_equiv();
    if (cur().tok != Tok::end)
      fail(cur(), "unexpected '" + show(cur().text) + "' after a complete formula");
    return f;
  }

 private:
  [[noreturn]] void fail(int line, int column, const std::string& msg) const {
    throw Error(ErrorKind::input, SourceLoc{opt_.source_name, line, column},
                "LTLf syntax error: " + msg);
  }
  [[noreturn]] void fail(const Token& t, const std::string& msg) const {
    fail(t.line, t.column, msg);
  }

  void push(Tok tok, Kind kind, std::string text, int line, int col) {
    toks_.push_back(Token{tok, kind, std::move(text), line, col});
  }

  /// For a ',' inside "name(a,b)": the atom with arguments is one proposition, written
  /// quoted ("on(cup,shelf1)"); say so instead of only "unexpected character ','".
  std::string atom_hint(std::size_t at) const {
    if (text_[at] != ',') return "";
    const std::size_t open = text_.rfind('(', at);
    if (open == std::string_view::npos || open == 0) return "";
    std::size_t start = open;
    while (start > 0 && ident_char(static_cast<unsigned char>(text_[start - 1]))) --start;
    const std::size_t close = text_.find(')', at);
    if (start == open || close == std::string_view::npos) return "";
    const std::string_view inner = text_.substr(open + 1, close - open - 1);
    if (inner.find_first_of("()") != std::string_view::npos) return "";
    return " (an atom with arguments is one proposition: quote it, \"" +
           std::string(text_.substr(start, close + 1 - start)) + "\")";
  }

  /// The operator symbols, longest match first where one is a prefix of another.
  struct Symbol {
    std::string_view text;
    Tok tok;
    Kind kind;
  };
  static constexpr Symbol kSymbols[] = {
      {"(", Tok::lparen, Kind::ff},        {")", Tok::rparen, Kind::ff},
      {"<->", Tok::equiv, Kind::ff},       {"<=>", Tok::equiv, Kind::ff},
      {"<-->", Tok::equiv, Kind::ff},      {"<>", Tok::prefix, Kind::finally},
      {"[]", Tok::prefix, Kind::globally}, {"-->", Tok::implies, Kind::ff},
      {"->", Tok::implies, Kind::ff},      {"=>", Tok::implies, Kind::ff},
      {"||", Tok::or_, Kind::ff},          {"\\/", Tok::or_, Kind::ff},
      {"|", Tok::or_, Kind::ff},           {"&&", Tok::and_, Kind::ff},
      {"/\\", Tok::and_, Kind::ff},        {"&", Tok::and_, Kind::ff},
      {"^", Tok::xor_, Kind::ff},          {"!", Tok::prefix, Kind::not_},
      {"~", Tok::prefix, Kind::not_},
  };

  /// The operator symbol at i, pushed; its length (0: none).
  std::size_t lex_symbol(std::size_t i, int line, int col) {
    for (const Symbol& s : kSymbols)
      if (text_.substr(i, s.text.size()) == s.text) {
        push(s.tok, s.kind, std::string(s.text), line, col);
        return s.text.size();
      }
    return 0;
  }

  /// A quoted proposition starting at the '"' at i; returns the index after it.
  std::size_t lex_quoted(std::size_t i, int line, int col) {
    const std::size_t n = text_.size();
    std::string name;
    std::size_t j = i + 1;
    bool closed = false;
    while (j < n) {
      char d = text_[j];
      if (d == '\\' && j + 1 < n) {
        name += text_[j + 1];
        j += 2;
        continue;
      }
      if (d == '"') {
        closed = true;
        break;
      }
      if (d == '\n') break;
      name += d;
      ++j;
    }
    if (!closed)
      fail(line, col, "unterminated quoted proposition '" + show(text_.substr(i, 20)) + "'");
    if (name.empty()) fail(line, col, "empty quoted proposition '\"\"'");
    push(Tok::prop, Kind::ap, std::move(name), line, col);
    return j + 1;
  }

  /// A run of F/G/X/N prefix letters ("GF", "XX"); X[!] / X[] after the last letter.
  /// Returns the index after it.
  std::size_t lex_prefix_run(const std::string& word, std::size_t i, int line, int col) {
    for (std::size_t k = 0; k < word.size(); ++k) {
      const char d = word[k];
      Kind kind = d == 'F' ? Kind::finally : d == 'G' ? Kind::globally : Kind::weak_next;
      std::string t(1, d);
      if (d == 'X') {
        kind = opt_.weak_x ? Kind::weak_next : Kind::next;
        if (k + 1 == word.size()) {
          if (text_.substr(i, 3) == "[!]") {
            kind = Kind::next;
            t = "X[!]";
            i += 3;
          } else if (text_.substr(i, 2) == "[]") {
            kind = Kind::weak_next;
            t = "X[]";
            i += 2;
          }
        }
      }
      push(Tok::prefix, kind, t, line, col + static_cast<int>(k));
    }
    return i;
  }

  /// A word (identifier characters) starting at i: a constant, a keyword operator, a run of
  /// prefix letters, or a proposition. Returns the index after it.
  std::size_t lex_word(std::size_t i, int line, int col) {
    std::size_t j = i;
    while (j < text_.size() && ident_char(static_cast<unsigned char>(text_[j]))) ++j;
    std::string word(text_.substr(i, j - i));
    if (word == "true" || word == "tt" || word == "1") {
      push(Tok::constant, Kind::tt, word, line, col);
    } else if (word == "false" || word == "ff" || word == "0") {
      push(Tok::constant, Kind::ff, word, line, col);
    } else if (word == "xor") {
      push(Tok::xor_, Kind::ff, word, line, col);
    } else if (word == "U") {
      push(Tok::temporal, Kind::until, word, line, col);
    } else if (word == "R" || word == "V") {
      push(Tok::temporal, Kind::release, word, line, col);
    } else if (word == "W") {
      push(Tok::temporal, Kind::weak_until, word, line, col);
    } else if (word == "M") {
      push(Tok::temporal, Kind::strong_release, word, line, col);
    } else if (word == "WX") {
      push(Tok::prefix, Kind::weak_next, word, line, col);
    } else if (std::all_of(word.begin(), word.end(),
                           [](char d) { return d == 'F' || d == 'G' || d == 'X' || d == 'N'; })) {
      return lex_prefix_run(word, j, line, col);
    } else {
      push(Tok::prop, Kind::ap, word, line, col);
    }
    return j;
  }

  void lex() {
    std::size_t i = 0;
    int line = 1;
    std::size_t line_start = 0;
    const std::size_t n = text_.size();
    while (i < n) {
      const unsigned char c = static_cast<unsigned char>(text_[i]);
      const int col = static_cast<int>(i - line_start) + 1;
      if (c == '\n') {
        ++i;
        ++line;
        line_start = i;
      } else if (c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v') {
        ++i;
      } else if (const std::size_t len = lex_symbol(i, line, col); len > 0) {
        i += len;
      } else if (c == '"') {
        i = lex_quoted(i, line, col);
      } else if (ident_char(c)) {
        i = lex_word(i, line, col);
      } else {
        fail(line, col, "unexpected character '" + show(text_.substr(i, 1)) + "'" + atom_hint(i));
      }
    }
    const int col = static_cast<int>(n - line_start) + 1;
    push(Tok::end, Kind::ff, "end of input", line, col);
  }

  const Token& cur() const { return toks_[pos_]; }
  void advance() {
    if (pos_ + 1 < toks_.size()) ++pos_;
  }

  void enter() {
    if (++depth_ > opt_.max_depth)
      fail(cur(), "formula nested deeper than " + std::to_string(opt_.max_depth) + " levels");
  }

  Formula parse_equiv() {
    enter();
    Formula lhs = parse_implies();
    if (cur().tok == Tok::equiv) {
      advance();
      Formula rhs = parse_equiv();
      lhs = store_.equiv(lhs, rhs);
    }
    --depth_;
    return lhs;
  }

  Formula parse_implies() {
    Formula lhs = parse_or();
    if (cur().tok == Tok::implies) {
      advance();
      enter();
      Formula rhs = parse_implies();
      --depth_;
      lhs = store_.implies(lhs, rhs);
    }
    return lhs;
  }

  Formula parse_or() {
    std::vector<Formula> ops{parse_xor()};
    while (cur().tok == Tok::or_) {
      advance();
      ops.push_back(parse_xor());
    }
    return ops.size() == 1 ? ops[0] : store_.or_(std::move(ops));
  }

  Formula parse_xor() {
    Formula lhs = parse_and();
    while (cur().tok == Tok::xor_) {
      advance();
      lhs = store_.xor_(lhs, parse_and());
    }
    return lhs;
  }

  Formula parse_and() {
    std::vector<Formula> ops{parse_temporal()};
    while (cur().tok == Tok::and_) {
      advance();
      ops.push_back(parse_temporal());
    }
    return ops.size() == 1 ? ops[0] : store_.and_(std::move(ops));
  }

  Formula parse_temporal() {
    Formula lhs = parse_prefix();
    if (cur().tok == Tok::temporal) {
      Kind k = cur().kind;
      advance();
      enter();
      Formula rhs = parse_temporal();
      --depth_;
      lhs = store_.make(k, {lhs, rhs});
    }
    return lhs;
  }

  Formula parse_prefix() {
    if (cur().tok == Tok::prefix) {
      Kind k = cur().kind;
      advance();
      enter();
      Formula a = parse_prefix();
      --depth_;
      return store_.make(k, {a});
    }
    return parse_primary();
  }

  Formula parse_primary() {
    const Token& t = cur();
    switch (t.tok) {
      case Tok::constant: {
        Formula f = t.kind == Kind::tt ? store_.tt() : store_.ff();
        advance();
        return f;
      }
      case Tok::prop: {
        Formula f = store_.ap(t.text);
        advance();
        return f;
      }
      case Tok::lparen: {
        const Token open = t;
        advance();
        if (cur().tok == Tok::rparen) fail(cur(), "empty parentheses '()'");
        Formula f = parse_equiv();
        if (cur().tok != Tok::rparen)
          fail(cur(), "expected ')' to close the '(' at column " + std::to_string(open.column) +
                          ", found '" + show(cur().text) + "'");
        advance();
        return f;
      }
      default:
        fail(t, "expected a formula, found '" + show(t.text) + "'");
    }
  }

  FormulaStore& store_;
  std::string_view text_;
  const ParseOptions& opt_;
  std::vector<Token> toks_;
  std::size_t pos_ = 0;
  std::size_t depth_ = 0;
};

}  // namespace

Formula parse(FormulaStore& store, std::string_view text, const ParseOptions& options) {
  Parser p(store, text, options);
  return p.run();
}

}  // namespace quasar::ltlf
