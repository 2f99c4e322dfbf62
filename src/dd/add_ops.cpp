// ADD operations (integer leaves, kInf = +infinity). Same skeleton as bdd_ops.cpp.
#include "dd/internal.hpp"

namespace quasar::dd {

using namespace detail;

namespace {

[[noreturn]] void arith_error(const char* what) {
  throw Error(ErrorKind::usage, std::string("ADD arithmetic: ") + what);
}

Value checked(bool overflow, const Value& r) {
  // A finite result equal to kInf would silently become +infinity: report it instead. The
  // leaves are data (costs), so an overflow is an input error, not a misuse of the API.
  if (overflow || r == kInf) throw Error(ErrorKind::input, "ADD arithmetic: 64-bit overflow");
  return r;
}

Value apply_values(AddOp op, Value a, Value b) {
  Value r = 0;
  switch (op) {
    case AddOp::plus:
      if (a == kInf || b == kInf) return kInf;
      {
        const bool o = __builtin_add_overflow(a, b, &r);
        return checked(o, r);
      }
    case AddOp::minus:
      if (b == kInf) arith_error("x - inf is undefined");
      if (a == kInf) return kInf;
      {
        const bool o = __builtin_sub_overflow(a, b, &r);
        return checked(o, r);
      }
    case AddOp::times:
      if (a == 0 || b == 0) return 0;
      if (a == kInf || b == kInf) {
        if (a < 0 || b < 0) arith_error("inf * negative is undefined");
        return kInf;
      }
      {
        const bool o = __builtin_mul_overflow(a, b, &r);
        return checked(o, r);
      }
    case AddOp::min:
      return std::min(a, b);
    case AddOp::max:
      return std::max(a, b);
    case AddOp::div:
      if (b <= 0 || b == kInf) arith_error("x / y needs a finite y > 0");
      if (a == kInf) return kInf;
      return a / b - ((a % b != 0 && a < 0) ? 1 : 0);  // floor
  }
  return 0;
}

bool compare(Value x, Cmp cmp, Value k) {
  // kInf is INT64_MAX, so plain integer comparison puts +infinity above every finite k.
  switch (cmp) {
    case Cmp::lt:
      return x < k;
    case Cmp::le:
      return x <= k;
    case Cmp::eq:
      return x == k;
    case Cmp::ne:
      return x != k;
    case Cmp::ge:
      return x >= k;
    case Cmp::gt:
      return x > k;
  }
  return false;
}

}  // namespace

std::uint32_t Manager::Impl::add_apply_rec(AddOp op, std::uint32_t f, std::uint32_t g) {
  const bool tf = is_aterm(f), tg = is_aterm(g);
  if (tf && tg) return aconst(apply_values(op, aval(f), aval(g)));
  switch (op) {
    case AddOp::plus:
      if ((tf && aval(f) == kInf) || (tg && aval(g) == kInf)) return tf ? f : g;
      if (tf && aval(f) == 0) return g;
      if (tg && aval(g) == 0) return f;
      break;
    case AddOp::minus:
      if (tg && aval(g) == 0) return f;
      break;
    case AddOp::times:
      if (tf && aval(f) == 0) return f;
      if (tg && aval(g) == 0) return g;
      if (tf && aval(f) == 1) return g;
      if (tg && aval(g) == 1) return f;
      break;
    case AddOp::min:
      if (f == g) return f;
      if (tf && aval(f) == kInf) return g;
      if (tg && aval(g) == kInf) return f;
      break;
    case AddOp::max:
      if (f == g) return f;
      if (tf && aval(f) == kInf) return f;
      if (tg && aval(g) == kInf) return g;
      break;
    case AddOp::div:
      if (tg && aval(g) == 1) return f;
      break;
  }
  if (op != AddOp::minus && op != AddOp::div && f > g) std::swap(f, g);
  const std::uint32_t tag = op_add_apply + std::uint32_t(op);
  std::uint32_t r;
  if (cache_get(tag, f, g, 0, r)) return r;
  const std::uint32_t v = std::min(alevel(f), alevel(g));
  std::uint32_t f0, f1, g0, g1;
  acof(f, v, f0, f1);
  acof(g, v, g0, g1);
  const std::uint32_t lo = add_apply_rec(op, f0, g0);
  const std::uint32_t hi = add_apply_rec(op, f1, g1);
  r = make_add(v, lo, hi);
  cache_put(tag, f, g, 0, r);
  return r;
}

std::uint32_t Manager::Impl::add_ite_rec(std::uint32_t c, std::uint32_t t, std::uint32_t e) {
  if (c == kTrue || t == e) return t;
  if (c == kFalse) return e;
  if (c & 1u) {
    c ^= 1u;
    std::swap(t, e);
  }
  std::uint32_t r;
  if (cache_get(op_add_ite, c, t, e, r)) return r;
  const std::uint32_t v = std::min({level(c), alevel(t), alevel(e)});
  std::uint32_t c0, c1, t0, t1, e0, e1;
  cof(c, v, c0, c1);
  acof(t, v, t0, t1);
  acof(e, v, e0, e1);
  const std::uint32_t lo = add_ite_rec(c0, t0, e0);
  const std::uint32_t hi = add_ite_rec(c1, t1, e1);
  r = make_add(v, lo, hi);
  cache_put(op_add_ite, c, t, e, r);
  return r;
}

std::uint32_t Manager::Impl::add_abstract_rec(AddOp op, std::uint32_t f, std::uint32_t cube) {
  if (cube == kTrue) return f;
  if (is_aterm(f)) {
    if (op != AddOp::plus) return f;
    // Sum over 2^k assignments of a constant.
    Value x = aval(f);
    for (std::uint32_t c = cube; c != kTrue && x != 0 && x != kInf; c = nodes[c >> 1].hi)
      x = apply_values(AddOp::plus, x, x);
    return aconst(x);
  }
  const std::uint32_t lf = alevel(f);
  if (op != AddOp::plus) {
    // A variable f does not depend on changes nothing under min/max.
    while (level(cube) < lf) cube = nodes[cube >> 1].hi;
    if (cube == kTrue) return f;
  }
  const std::uint32_t tag = op_add_abstract + std::uint32_t(op);
  std::uint32_t r;
  if (cache_get(tag, f, cube, 0, r)) return r;
  const std::uint32_t lc = level(cube);
  const std::uint32_t rest = nodes[cube >> 1].hi;
  if (lc < lf) {  // plus over a variable f does not depend on: doubles
    const std::uint32_t t = add_abstract_rec(op, f, rest);
    r = add_apply_rec(AddOp::plus, t, t);
  } else if (lc == lf) {
    const std::uint32_t f0 = nodes[f].lo, f1 = nodes[f].hi;
    const std::uint32_t lo = add_abstract_rec(op, f0, rest);
    const std::uint32_t hi = add_abstract_rec(op, f1, rest);
    r = add_apply_rec(op, lo, hi);
  } else {
    const std::uint32_t f0 = nodes[f].lo, f1 = nodes[f].hi;
    const std::uint32_t lo = add_abstract_rec(op, f0, cube);
    const std::uint32_t hi = add_abstract_rec(op, f1, cube);
    r = make_add(lf, lo, hi);
  }
  cache_put(tag, f, cube, 0, r);
  return r;
}

std::uint32_t Manager::Impl::threshold_rec(std::uint32_t f, Cmp cmp, Value k,
                                           std::uint32_t k_node) {
  if (is_aterm(f)) return compare(aval(f), cmp, k) ? kTrue : kFalse;
  const std::uint32_t tag = op_threshold + std::uint32_t(cmp);
  std::uint32_t r;
  if (cache_get(tag, f, k_node, 0, r)) return r;
  const std::uint32_t v = alevel(f);
  const std::uint32_t f0 = nodes[f].lo, f1 = nodes[f].hi;
  const std::uint32_t lo = threshold_rec(f0, cmp, k, k_node);
  const std::uint32_t hi = threshold_rec(f1, cmp, k, k_node);
  r = make_bdd(v, lo, hi);
  cache_put(tag, f, k_node, 0, r);
  return r;
}

std::uint32_t Manager::Impl::add_restrict_rec(std::uint32_t f, std::uint32_t v, std::uint32_t val) {
  const std::uint32_t lf = alevel(f);
  if (lf > v) return f;
  if (lf == v) return val ? nodes[f].hi : nodes[f].lo;
  std::uint32_t r;
  if (cache_get(op_add_restrict, f, v, val, r)) return r;
  const std::uint32_t f0 = nodes[f].lo, f1 = nodes[f].hi;
  const std::uint32_t lo = add_restrict_rec(f0, v, val);
  const std::uint32_t hi = add_restrict_rec(f1, v, val);
  r = make_add(lf, lo, hi);
  cache_put(op_add_restrict, f, v, val, r);
  return r;
}

// abstract(op, ite(c, f, none), cube) for op = min / max without building the ite (the
// relational product of ADDs): none is the constant (inf for min, 0 for max) fixed by op,
// so (op, c, f, cube) is the cache key.
std::uint32_t Manager::Impl::add_and_abstract_rec(AddOp op, std::uint32_t c, std::uint32_t f,
                                                  std::uint32_t cube, std::uint32_t none) {
  if (c == kFalse || f == none) return none;
  if (c == kTrue) return add_abstract_rec(op, f, cube);
  const std::uint32_t lf = is_aterm(f) ? kTermLevel : alevel(f);
  const std::uint32_t v = std::min(level(c), lf);
  while (level(cube) < v) cube = nodes[cube >> 1].hi;  // min / max over an unused variable
  if (cube == kTrue) return add_ite_rec(c, f, none);
  const std::uint32_t tag = op_add_and_abstract + std::uint32_t(op);
  std::uint32_t r;
  if (cache_get(tag, c, f, cube, r)) return r;
  std::uint32_t c0, c1, f0, f1;
  cof(c, v, c0, c1);
  acof(f, v, f0, f1);
  if (level(cube) == v) {
    const std::uint32_t rest = nodes[cube >> 1].hi;
    const std::uint32_t lo = add_and_abstract_rec(op, c0, f0, rest, none);
    const std::uint32_t hi = add_and_abstract_rec(op, c1, f1, rest, none);
    r = add_apply_rec(op, lo, hi);
  } else {
    const std::uint32_t lo = add_and_abstract_rec(op, c0, f0, cube, none);
    const std::uint32_t hi = add_and_abstract_rec(op, c1, f1, cube, none);
    r = make_add(v, lo, hi);
  }
  cache_put(tag, c, f, cube, r);
  return r;
}

// restrict (see simplify_rec) for an ADD under a BDD care set.
std::uint32_t Manager::Impl::add_simplify_rec(std::uint32_t f, std::uint32_t care) {
  if (care == kTrue || care == kFalse || is_aterm(f)) return f;
  std::uint32_t r;
  if (cache_get(op_add_simplify, f, care, 0, r)) return r;
  const std::uint32_t lf = alevel(f), lc = level(care);
  std::uint32_t c0, c1;
  if (lc < lf) {
    cof(care, lc, c0, c1);
    r = add_simplify_rec(f, or_rec(c0, c1));
  } else {
    const std::uint32_t f0 = nodes[f].lo, f1 = nodes[f].hi;
    cof(care, lf, c0, c1);
    if (c0 == kFalse) {
      r = add_simplify_rec(f1, c1);
    } else if (c1 == kFalse) {
      r = add_simplify_rec(f0, c0);
    } else {
      const std::uint32_t lo = add_simplify_rec(f0, c0);
      const std::uint32_t hi = add_simplify_rec(f1, c1);
      r = make_add(lf, lo, hi);
    }
  }
  cache_put(op_add_simplify, f, care, 0, r);
  return r;
}

std::uint32_t Manager::Impl::add_vcompose_rec(std::uint32_t f, std::uint32_t sid) {
  const std::uint32_t lf = alevel(f);
  if (lf >= substs[sid].max_var) return f;  // terminals too
  std::uint32_t r;
  if (cache_get(op_add_vcompose, f, sid, 0, r)) return r;
  const std::uint32_t f0 = nodes[f].lo, f1 = nodes[f].hi;
  const std::uint32_t lo = add_vcompose_rec(f0, sid);
  const std::uint32_t hi = add_vcompose_rec(f1, sid);
  const std::uint32_t g = substs[sid].at[lf];
  if (g == kNone && alevel(lo) > lf && alevel(hi) > lf)
    r = make_add(lf, lo, hi);
  else
    r = add_ite_rec(g == kNone ? literal(lf) : g, hi, lo);
  cache_put(op_add_vcompose, f, sid, 0, r);
  return r;
}

std::uint32_t Manager::Impl::add_permute_rec(std::uint32_t f, std::uint32_t pid) {
  const std::uint32_t lf = alevel(f);
  if (lf >= perms[pid].max_var) return f;
  std::uint32_t r;
  if (cache_get(op_add_permute, f, pid, 0, r)) return r;
  const std::uint32_t f0 = nodes[f].lo, f1 = nodes[f].hi;
  const std::uint32_t lo = add_permute_rec(f0, pid);
  const std::uint32_t hi = add_permute_rec(f1, pid);
  std::uint32_t w = perms[pid].at[lf];
  if (w == kNone) w = lf;
  if (alevel(lo) > w && alevel(hi) > w)
    r = make_add(w, lo, hi);
  else
    r = add_ite_rec(literal(w), hi, lo);
  cache_put(op_add_permute, f, pid, 0, r);
  return r;
}

}  // namespace quasar::dd
