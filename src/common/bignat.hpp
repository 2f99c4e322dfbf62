// quasar::BigNat — an arbitrary-precision natural number (32-bit limbs, little endian, no
// leading zero limbs), the slow path of Rational when 128 bits do not suffice. Only what
// Rational needs: comparison, +, -, x, division with remainder (Knuth's algorithm D),
// gcd, and conversions.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace quasar {

class BigNat {
 public:
  using U128 = unsigned __int128;

  BigNat() = default;
  explicit BigNat(U128 v) {
    while (v) {
      limbs_.push_back(std::uint32_t(v));
      v >>= 32;
    }
  }

  bool is_zero() const { return limbs_.empty(); }
  std::size_t bits() const {
    if (limbs_.empty()) return 0;
    return 32 * (limbs_.size() - 1) + (32 - std::size_t(__builtin_clz(limbs_.back())));
  }
  /// The value when it has at most `max_bits` bits.
  bool fits(std::size_t max_bits) const { return bits() <= max_bits; }
  U128 to_u128() const {
    U128 v = 0;
    for (std::size_t i = limbs_.size(); i-- > 0;) v = (v << 32) | limbs_[i];
    return v;
  }
  /// m x 2^e with m the leading 64 bits (for conversions to floating point).
  long double to_long_double() const {
    const std::size_t b = bits();
    if (b <= 64) return static_cast<long double>(to_u128());
    const BigNat top = shifted_right(b - 64);
    return std::ldexp(static_cast<long double>(top.to_u128()), int(b - 64));
  }

  friend int compare(const BigNat& a, const BigNat& b) { return cmp(a, b); }
  static int cmp(const BigNat& a, const BigNat& b) {
    if (a.limbs_.size() != b.limbs_.size()) return a.limbs_.size() < b.limbs_.size() ? -1 : 1;
    for (std::size_t i = a.limbs_.size(); i-- > 0;)
      if (a.limbs_[i] != b.limbs_[i]) return a.limbs_[i] < b.limbs_[i] ? -1 : 1;
    return 0;
  }
  friend bool operator==(const BigNat& a, const BigNat& b) { return a.limbs_ == b.limbs_; }

  friend BigNat operator+(const BigNat& a, const BigNat& b) {
    BigNat r;
    const std::size_t n = std::max(a.limbs_.size(), b.limbs_.size());
    r.limbs_.resize(n + 1);
    std::uint64_t carry = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const std::uint64_t s = std::uint64_t(a.limb(i)) + b.limb(i) + carry;
      r.limbs_[i] = std::uint32_t(s);
      carry = s >> 32;
    }
    r.limbs_[n] = std::uint32_t(carry);
    r.trim();
    return r;
  }
  /// a - b for a >= b.
  friend BigNat operator-(const BigNat& a, const BigNat& b) {
    BigNat r;
    r.limbs_.resize(a.limbs_.size());
    std::int64_t borrow = 0;
    for (std::size_t i = 0; i < a.limbs_.size(); ++i) {
      std::int64_t d = std::int64_t(a.limbs_[i]) - b.limb(i) - borrow;
      borrow = d < 0;
      if (d < 0) d += std::int64_t(1) << 32;
      r.limbs_[i] = std::uint32_t(d);
    }
    r.trim();
    return r;
  }
  friend BigNat operator*(const BigNat& a, const BigNat& b) {
    BigNat r;
    if (a.is_zero() || b.is_zero()) return r;
    r.limbs_.assign(a.limbs_.size() + b.limbs_.size(), 0);
    for (std::size_t i = 0; i < a.limbs_.size(); ++i) {
      std::uint64_t carry = 0;
      for (std::size_t j = 0; j < b.limbs_.size(); ++j) {
        const std::uint64_t t = std::uint64_t(a.limbs_[i]) * b.limbs_[j] + r.limbs_[i + j] + carry;
        r.limbs_[i + j] = std::uint32_t(t);
        carry = t >> 32;
      }
      r.limbs_[i + b.limbs_.size()] = std::uint32_t(carry);
    }
    r.trim();
    return r;
  }

  /// q = a / b, rem = a % b (b != 0): Knuth, TAOCP vol. 2, 4.3.1, algorithm D.
  static void divmod(const BigNat& a, const BigNat& b, BigNat& q, BigNat& rem) {
    if (cmp(a, b) < 0) {
      q = BigNat();
      rem = a;
      return;
    }
    if (b.limbs_.size() == 1) {
      q = a;
      rem = BigNat(q.div_small(b.limbs_[0]));
      return;
    }
    const int s = __builtin_clz(b.limbs_.back());
    const BigNat v = b.shifted_left(std::size_t(s));
    BigNat u = a.shifted_left(std::size_t(s));
    const std::size_t n = v.limbs_.size(), m = a.limbs_.size() - b.limbs_.size();
    u.limbs_.resize(a.limbs_.size() + 1, 0);
    q.limbs_.assign(m + 1, 0);
    constexpr std::uint64_t kBase = std::uint64_t(1) << 32;
    for (std::size_t j = m + 1; j-- > 0;) {
      const std::uint64_t top = (std::uint64_t(u.limbs_[j + n]) << 32) | u.limbs_[j + n - 1];
      std::uint64_t qhat = top / v.limbs_[n - 1], rhat = top % v.limbs_[n - 1];
      while (qhat >= kBase || qhat * v.limbs_[n - 2] > ((rhat << 32) | u.limbs_[j + n - 2])) {
        --qhat;
        rhat += v.limbs_[n - 1];
        if (rhat >= kBase) break;
      }
      std::int64_t borrow = 0;
      for (std::size_t i = 0; i < n; ++i) {
        const std::uint64_t p = qhat * v.limbs_[i];
        const std::int64_t t =
            std::int64_t(u.limbs_[i + j]) - borrow - std::int64_t(p & 0xFFFFFFFFu);
        u.limbs_[i + j] = std::uint32_t(t);
        borrow = std::int64_t(p >> 32) - (t >> 32);
      }
      const std::int64_t t = std::int64_t(u.limbs_[j + n]) - borrow;
      u.limbs_[j + n] = std::uint32_t(t);
      if (t < 0) {  // qhat was one too large: add v back
        --qhat;
        std::uint64_t carry = 0;
        for (std::size_t i = 0; i < n; ++i) {
          const std::uint64_t w = std::uint64_t(u.limbs_[i + j]) + v.limbs_[i] + carry;
          u.limbs_[i + j] = std::uint32_t(w);
          carry = w >> 32;
        }
        u.limbs_[j + n] = std::uint32_t(u.limbs_[j + n] + carry);
      }
      q.limbs_[j] = std::uint32_t(qhat);
    }
    q.trim();
    u.limbs_.resize(n);
    u.trim();
    rem = u.shifted_right(std::size_t(s));
  }
  friend BigNat operator/(const BigNat& a, const BigNat& b) {
    BigNat q, r;
    divmod(a, b, q, r);
    return q;
  }
  static BigNat gcd(BigNat a, BigNat b) {
    while (!b.is_zero()) {
      BigNat q, r;
      divmod(a, b, q, r);
      a = std::move(b);
      b = std::move(r);
    }
    return a;
  }

  std::string to_string() const {
    if (is_zero()) return "0";
    BigNat v = *this;
    std::string out;
    while (!v.is_zero()) {
      std::uint32_t chunk = v.div_small(1000000000u);
      for (int i = 0; i < 9; ++i) {
        out.push_back(char('0' + chunk % 10));
        chunk /= 10;
        if (v.is_zero() && chunk == 0) break;
      }
    }
    while (out.size() > 1 && out.back() == '0') out.pop_back();
    std::reverse(out.begin(), out.end());
    return out;
  }

 private:
  std::vector<std::uint32_t> limbs_;

  std::uint32_t limb(std::size_t i) const { return i < limbs_.size() ? limbs_[i] : 0; }
  void trim() {
    while (!limbs_.empty() && limbs_.back() == 0) limbs_.pop_back();
  }
  /// In place: this /= d; returns the remainder.
  std::uint32_t div_small(std::uint32_t d) {
    std::uint64_t r = 0;
    for (std::size_t i = limbs_.size(); i-- > 0;) {
      const std::uint64_t cur = (r << 32) | limbs_[i];
      limbs_[i] = std::uint32_t(cur / d);
      r = cur % d;
    }
    trim();
    return std::uint32_t(r);
  }
  BigNat shifted_left(std::size_t k) const {
    BigNat r;
    if (is_zero()) return r;
    const std::size_t words = k / 32, bitsk = k % 32;
    r.limbs_.assign(limbs_.size() + words + 1, 0);
    for (std::size_t i = 0; i < limbs_.size(); ++i) {
      const std::uint64_t w = std::uint64_t(limbs_[i]) << bitsk;
      r.limbs_[i + words] |= std::uint32_t(w);
      r.limbs_[i + words + 1] |= std::uint32_t(w >> 32);
    }
    r.trim();
    return r;
  }
  BigNat shifted_right(std::size_t k) const {
    BigNat r;
    const std::size_t words = k / 32, bitsk = k % 32;
    if (words >= limbs_.size()) return r;
    r.limbs_.assign(limbs_.size() - words, 0);
    for (std::size_t i = 0; i < r.limbs_.size(); ++i) {
      std::uint64_t w = limbs_[i + words] >> bitsk;
      if (bitsk && i + words + 1 < limbs_.size())
        w |= std::uint64_t(limbs_[i + words + 1]) << (32 - bitsk);
      r.limbs_[i] = std::uint32_t(w);
    }
    r.trim();
    return r;
  }
};

}  // namespace quasar
