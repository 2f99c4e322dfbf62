// quasar::Rational — an exact rational number over checked 128-bit integers, for the
// stochastic human's probabilities and the values computed from them. Always normalized
// (gcd(num, den) = 1, den > 0). Every operation that would leave the 128-bit range throws
// Error(memory_limit) naming the operation: a value is exact or it is an error, never a
// silently wrapped or rounded number.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "common/error.hpp"

namespace quasar {

class Rational {
 public:
  using Int = __int128;

  constexpr Rational() = default;
  constexpr Rational(std::int64_t n) : num_(n) {}  // NOLINT: integers convert exactly
  /// n / d; Error(usage) for d = 0.
  Rational(Int n, Int d) {
    if (d == 0) throw Error(ErrorKind::usage, "rational with denominator 0");
    if (d < 0) {
      n = neg(n);
      d = neg(d);
    }
    const Int g = gcd(n, d);
    num_ = n / g;
    den_ = d / g;
  }

  Int num() const { return num_; }
  Int den() const { return den_; }
  bool is_zero() const { return num_ == 0; }
  bool is_integer() const { return den_ == 1; }

  friend Rational operator+(const Rational& a, const Rational& b) {
    if (a.den_ == b.den_) return Rational(add(a.num_, b.num_), a.den_);
    const Int g = gcd(a.den_, b.den_);
    const Int bd = b.den_ / g, ad = a.den_ / g;
    return Rational(add(mul(a.num_, bd), mul(b.num_, ad)), mul(a.den_, bd));
  }
  friend Rational operator-(const Rational& a) { return raw(neg(a.num_), a.den_); }
  friend Rational operator-(const Rational& a, const Rational& b) { return a + (-b); }
  friend Rational operator*(const Rational& a, const Rational& b) {
    if (a.num_ == 0 || b.num_ == 0) return Rational();
    const Int g1 = gcd(a.num_, b.den_), g2 = gcd(b.num_, a.den_);
    return raw(mul(a.num_ / g1, b.num_ / g2), mul(a.den_ / g2, b.den_ / g1));
  }
  friend Rational operator/(const Rational& a, const Rational& b) {
    if (b.num_ == 0) throw Error(ErrorKind::usage, "rational division by 0");
    return a * Rational(b.den_, b.num_);
  }
  Rational& operator+=(const Rational& b) { return *this = *this + b; }
  Rational& operator-=(const Rational& b) { return *this = *this - b; }
  Rational& operator*=(const Rational& b) { return *this = *this * b; }

  /// Exact three-way comparison without any product (continued-fraction expansion of both
  /// numbers until they differ), so comparing never overflows.
  friend int compare(const Rational& a, const Rational& b) { return cmp(a.num_, a.den_, b.num_, b.den_); }
  friend bool operator==(const Rational& a, const Rational& b) {
    return a.num_ == b.num_ && a.den_ == b.den_;
  }
  friend bool operator<(const Rational& a, const Rational& b) { return compare(a, b) < 0; }
  friend bool operator>(const Rational& a, const Rational& b) { return compare(a, b) > 0; }
  friend bool operator<=(const Rational& a, const Rational& b) { return compare(a, b) <= 0; }
  friend bool operator>=(const Rational& a, const Rational& b) { return compare(a, b) >= 0; }

  /// The nearest double (num and den converted separately when they do not fit 2^53: the
  /// result is then within a few ulps, which is all a report needs).
  double to_double() const {
    return static_cast<double>(static_cast<long double>(num_) / static_cast<long double>(den_));
  }
  /// "n" or "n/d" in decimal digits.
  std::string to_string() const {
    return den_ == 1 ? int_string(num_) : int_string(num_) + "/" + int_string(den_);
  }
  /// A decimal "0.125", "3", "-2.5" or a fraction "1/3", read exactly; Error(usage) naming
  /// `what` when the text is neither (or too long for 128 bits).
  static Rational parse(std::string_view text, const std::string& what);

  static std::string int_string(Int v) {
    if (v == 0) return "0";
    const bool negative = v < 0;
    unsigned __int128 u = negative ? static_cast<unsigned __int128>(-(v + 1)) + 1
                                   : static_cast<unsigned __int128>(v);
    std::string s;
    while (u) {
      s.insert(s.begin(), char('0' + int(u % 10)));
      u /= 10;
    }
    return negative ? "-" + s : s;
  }

 private:
  Int num_ = 0;
  Int den_ = 1;

  static Rational raw(Int n, Int d) {  // already normalized
    Rational r;
    r.num_ = n;
    r.den_ = d;
    return r;
  }
  [[noreturn]] static void overflow(const char* op) {
    throw Error(ErrorKind::memory_limit,
                std::string("exact rational arithmetic overflowed 128-bit integers (") + op +
                    "): the probabilities' denominators multiply along the plays beyond "
                    "what quasar represents exactly; try a simpler intervention probability "
                    "(e.g. 1/2) or weights, or a smaller budget");
  }
  static Int neg(Int a) {
    Int r = 0;
    if (__builtin_sub_overflow(Int(0), a, &r)) overflow("negation");
    return r;
  }
  static Int add(Int a, Int b) {
    Int r = 0;
    if (__builtin_add_overflow(a, b, &r)) overflow("sum");
    return r;
  }
  static Int mul(Int a, Int b) {
    Int r = 0;
    if (__builtin_mul_overflow(a, b, &r)) overflow("product");
    return r;
  }
  static Int gcd(Int a, Int b) {
    if (a < 0) a = neg(a);
    if (b < 0) b = neg(b);
    while (b) {
      const Int t = a % b;
      a = b;
      b = t;
    }
    return a == 0 ? 1 : a;
  }
  /// floor(a / b) for b > 0.
  static Int floor_div(Int a, Int b) {
    Int q = a / b;
    if ((a % b != 0) && (a < 0)) --q;
    return q;
  }
  static int cmp(Int a, Int b, Int c, Int d) {  // a/b vs c/d, b, d > 0
    for (int sign = 1;; sign = -sign) {
      const Int qa = floor_div(a, b), qc = floor_div(c, d);
      if (qa != qc) return qa < qc ? -sign : sign;
      const Int ra = a - qa * b, rc = c - qc * d;  // 0 <= r < den: no overflow
      if (ra == 0 || rc == 0) {
        if (ra == rc) return 0;
        return ra == 0 ? -sign : sign;  // the one with no remainder is the smaller
      }
      // a/b = q + ra/b: compare b/ra vs d/rc, reversed.
      a = b;
      b = ra;
      c = d;
      d = rc;
    }
  }
};

inline Rational Rational::parse(std::string_view text, const std::string& what) {
  auto bad = [&](const std::string& why) -> Error {
    return Error(ErrorKind::usage,
                 what + ": '" + std::string(text) + "' is not " + why +
                     " (write a decimal such as 0.25 or a fraction such as 1/3)");
  };
  const auto slash = text.find('/');
  auto integer = [&](std::string_view digits, bool allow_sign) -> Int {
    bool negative = false;
    if (allow_sign && !digits.empty() && (digits[0] == '-' || digits[0] == '+')) {
      negative = digits[0] == '-';
      digits.remove_prefix(1);
    }
    if (digits.empty() || digits.size() > 36) throw bad("a number");
    Int v = 0;
    for (char ch : digits) {
      if (ch < '0' || ch > '9') throw bad("a number");
      v = v * 10 + (ch - '0');
    }
    return negative ? -v : v;
  };
  if (slash != std::string_view::npos) {
    const Int d = integer(text.substr(slash + 1), false);
    if (d == 0) throw bad("a number with a non-zero denominator");
    return Rational(integer(text.substr(0, slash), true), d);
  }
  const auto dot = text.find('.');
  if (dot == std::string_view::npos) return Rational(integer(text, true), 1);
  const std::string_view frac = text.substr(dot + 1);
  if (frac.empty() || frac.size() > 30) throw bad("a decimal");
  std::string digits(text.substr(0, dot));
  if (digits.empty() || digits == "-" || digits == "+") digits += "0";
  digits += frac;
  Int scale = 1;
  for (std::size_t i = 0; i < frac.size(); ++i) scale *= 10;
  return Rational(integer(digits, true), scale);
}

}  // namespace quasar
