// quasar::Rational — an exact rational number for the stochastic human's probabilities
// and the values computed from them. Always normalized (gcd(num, den) = 1, den > 0).
// 128-bit integers with overflow checks on every operation; a result that does not fit
// is recomputed in arbitrary precision (common/bignat.hpp) and stays there until it fits
// again. Never a wrapped or rounded number.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

#include "common/bignat.hpp"
#include "common/error.hpp"

namespace quasar {

class Rational {
 public:
  using Int = __int128;

  Rational() = default;
  Rational(std::int64_t n) : num_(n) {}  // NOLINT: integers convert exactly
  /// n / d; Error(usage) for d = 0.
  Rational(Int n, Int d) {
    if (d == 0) throw Error(ErrorKind::usage, "rational with denominator 0");
    if (d < 0) {
      if (n == kMin || d == kMin) {
        *this = from_big(n > 0, BigNat(magnitude(n)), BigNat(magnitude(d)));
        return;
      }
      n = -n;
      d = -d;
    }
    const Int g = gcd(n, d);
    num_ = n / g;
    den_ = d / g;
  }

  bool is_zero() const { return !big_ && num_ == 0; }
  bool is_integer() const { return big_ ? big_->den == BigNat(1) : den_ == 1; }
  bool is_big() const { return big_ != nullptr; }

  friend Rational operator+(const Rational& a, const Rational& b) {
    if (!a.big_ && !b.big_) {
      Int r = 0;
      if (a.den_ == b.den_) {
        if (!__builtin_add_overflow(a.num_, b.num_, &r)) return Rational(r, a.den_);
      } else {
        const Int g = gcd(a.den_, b.den_);
        const Int bd = b.den_ / g, ad = a.den_ / g;
        Int x = 0, y = 0, d = 0;
        if (!__builtin_mul_overflow(a.num_, bd, &x) && !__builtin_mul_overflow(b.num_, ad, &y) &&
            !__builtin_add_overflow(x, y, &r) && !__builtin_mul_overflow(a.den_, bd, &d))
          return Rational(r, d);
      }
    }
    return big_add(a.to_big(), b.to_big());
  }
  friend Rational operator-(const Rational& a) {
    if (!a.big_ && a.num_ != kMin) return raw(-a.num_, a.den_);
    Big b = a.to_big();
    b.negative = !b.negative && !b.num.is_zero();
    return from_big(b.negative, std::move(b.num), std::move(b.den));
  }
  friend Rational operator-(const Rational& a, const Rational& b) { return a + (-b); }
  friend Rational operator*(const Rational& a, const Rational& b) {
    if (a.is_zero() || b.is_zero()) return Rational();
    if (!a.big_ && !b.big_) {
      const Int g1 = gcd(a.num_, b.den_), g2 = gcd(b.num_, a.den_);
      Int n = 0, d = 0;
      if (!__builtin_mul_overflow(a.num_ / g1, b.num_ / g2, &n) &&
          !__builtin_mul_overflow(a.den_ / g2, b.den_ / g1, &d) && n != kMin)
        return raw(n, d);
    }
    const Big x = a.to_big(), y = b.to_big();
    return from_big(x.negative != y.negative, x.num * y.num, x.den * y.den);
  }
  friend Rational operator/(const Rational& a, const Rational& b) {
    if (b.is_zero()) throw Error(ErrorKind::usage, "rational division by 0");
    return a * b.reciprocal();
  }
  Rational& operator+=(const Rational& b) { return *this = *this + b; }
  Rational& operator-=(const Rational& b) { return *this = *this - b; }
  Rational& operator*=(const Rational& b) { return *this = *this * b; }

  /// Exact three-way comparison. Small numbers: continued-fraction expansion of both until
  /// they differ (no product, so no overflow); otherwise cross products in big integers.
  friend int compare(const Rational& a, const Rational& b) {
    if (!a.big_ && !b.big_) return cmp(a.num_, a.den_, b.num_, b.den_);
    const Big x = a.to_big(), y = b.to_big();
    const int sx = x.num.is_zero() ? 0 : x.negative ? -1 : 1;
    const int sy = y.num.is_zero() ? 0 : y.negative ? -1 : 1;
    if (sx != sy) return sx < sy ? -1 : 1;
    const int c = BigNat::cmp(x.num * y.den, y.num * x.den);
    return sx < 0 ? -c : c;
  }
  friend bool operator==(const Rational& a, const Rational& b) {
    if (a.big_ || b.big_) return compare(a, b) == 0;
    return a.num_ == b.num_ && a.den_ == b.den_;
  }
  friend bool operator<(const Rational& a, const Rational& b) { return compare(a, b) < 0; }
  friend bool operator>(const Rational& a, const Rational& b) { return compare(a, b) > 0; }
  friend bool operator<=(const Rational& a, const Rational& b) { return compare(a, b) <= 0; }
  friend bool operator>=(const Rational& a, const Rational& b) { return compare(a, b) >= 0; }

  /// The nearest double (within a few ulps when num and den exceed 64 bits).
  double to_double() const {
    if (!big_)
      return static_cast<double>(static_cast<long double>(num_) / static_cast<long double>(den_));
    const long double v = big_->num.to_long_double() / big_->den.to_long_double();
    return static_cast<double>(big_->negative ? -v : v);
  }
  /// "n" or "n/d" in decimal digits.
  std::string to_string() const {
    if (big_) {
      const std::string n = (big_->negative ? "-" : "") + big_->num.to_string();
      return big_->den == BigNat(1) ? n : n + "/" + big_->den.to_string();
    }
    return den_ == 1 ? int_string(num_) : int_string(num_) + "/" + int_string(den_);
  }
  /// A decimal "0.125", "3", "-2.5" or a fraction "1/3", read exactly; Error(usage) naming
  /// `what` when the text is neither (or longer than 36 digits).
  static Rational parse(std::string_view text, const std::string& what);

  static std::string int_string(Int v) {
    if (v == 0) return "0";
    const bool negative = v < 0;
    return (negative ? "-" : "") + BigNat(magnitude(v)).to_string();
  }

 private:
  static constexpr Int kMin = Int(1) << 127;  // the one value whose negation overflows
  struct Big {
    bool negative = false;
    BigNat num, den;
  };
  // Small form (num_, den_) when big_ is null; big_ only for values that do not fit in
  // 126 bits (so the small form is unique and == can compare fields).
  Int num_ = 0;
  Int den_ = 1;
  std::shared_ptr<const Big> big_;

  static Rational raw(Int n, Int d) {  // already normalized
    Rational r;
    r.num_ = n;
    r.den_ = d;
    return r;
  }
  static BigNat::U128 magnitude(Int v) {
    return v < 0 ? BigNat::U128(-(v + 1)) + 1 : BigNat::U128(v);
  }
  Big to_big() const {
    if (big_) return *big_;
    return Big{num_ < 0, BigNat(magnitude(num_)), BigNat(magnitude(den_))};
  }
  Rational reciprocal() const {
    if (!big_) return num_ < 0 ? Rational(-den_, -num_) : Rational(den_, num_);
    return from_big(big_->negative, big_->den, big_->num);
  }
  /// Normalizes and demotes to the small form when both parts fit.
  static Rational from_big(bool negative, BigNat num, BigNat den) {
    if (num.is_zero()) return Rational();
    const BigNat g = BigNat::gcd(num, den);
    if (!(g == BigNat(1))) {
      num = num / g;
      den = den / g;
    }
    if (num.fits(126) && den.fits(126)) {
      const Int n = Int(num.to_u128());
      return raw(negative ? -n : n, Int(den.to_u128()));
    }
    Rational r;
    r.big_ = std::make_shared<const Big>(Big{negative, std::move(num), std::move(den)});
    return r;
  }
  static Rational big_add(const Big& a, const Big& b) {
    BigNat x = a.num * b.den, y = b.num * a.den, d = a.den * b.den;
    if (a.negative == b.negative) return from_big(a.negative, x + y, std::move(d));
    const int c = BigNat::cmp(x, y);
    if (c == 0) return Rational();
    return c > 0 ? from_big(a.negative, x - y, std::move(d))
                 : from_big(b.negative, y - x, std::move(d));
  }
  static Int gcd(Int a, Int b) {
    BigNat::U128 x = magnitude(a), y = magnitude(b);
    while (y) {
      const BigNat::U128 t = x % y;
      x = y;
      y = t;
    }
    return x == 0 ? 1 : Int(x);  // both operands nonzero here or x <= 2^127 - 1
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
    return Error(ErrorKind::usage, what + ": '" + std::string(text) + "' is not " + why +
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
