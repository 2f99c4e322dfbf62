// BDD operations. Each follows one skeleton: terminal cases -> normalize (complement bits,
// operand order) -> cache lookup -> cofactor at the top level -> recurse -> make node ->
// cache store. Node references are never held across a recursive call (the store may
// grow and move).
#include "dd/internal.hpp"

namespace quasar::dd {

using namespace detail;

std::uint32_t Manager::Impl::and_inner(std::uint32_t f, std::uint32_t g) {
  if (f > g) std::swap(f, g);
  std::uint32_t r;
  if (cache_get(op_and, f, g, 0, r)) return r;
  const std::uint32_t lf = level(f), lg = level(g);
  const std::uint32_t v = std::min(lf, lg);
  std::uint32_t f0, f1, g0, g1;
  cof(f, v, f0, f1);
  cof(g, v, g0, g1);
  // The high call's cache line loads while the low subtree is computed.
  if (f1 > 1u && g1 > 1u) cache_prefetch(op_and, std::min(f1, g1), std::max(f1, g1), 0);
  const std::uint32_t lo = and_rec(f0, g0);
  const std::uint32_t hi = and_rec(f1, g1);
  r = make_bdd(v, lo, hi);
  cache_put(op_and, f, g, 0, r);
  return r;
}

std::uint32_t Manager::Impl::xor_rec(std::uint32_t f, std::uint32_t g) {
  if (f == g) return kFalse;
  if (f == (g ^ 1u)) return kTrue;
  if (f == kFalse) return g;
  if (g == kFalse) return f;
  if (f == kTrue) return g ^ 1u;
  if (g == kTrue) return f ^ 1u;
  // xor(!f, g) = !xor(f, g): strip complement bits into the result.
  const std::uint32_t c = (f ^ g) & 1u;
  f &= ~1u;
  g &= ~1u;
  if (f > g) std::swap(f, g);
  std::uint32_t r;
  if (cache_get(op_xor, f, g, 0, r)) return r ^ c;
  const std::uint32_t v = std::min(level(f), level(g));
  std::uint32_t f0, f1, g0, g1;
  cof(f, v, f0, f1);
  cof(g, v, g0, g1);
  const std::uint32_t lo = xor_rec(f0, g0);
  const std::uint32_t hi = xor_rec(f1, g1);
  r = make_bdd(v, lo, hi);
  cache_put(op_xor, f, g, 0, r);
  return r ^ c;
}

std::uint32_t Manager::Impl::ite_rec(std::uint32_t f, std::uint32_t g, std::uint32_t h) {
  if (f == kTrue) return g;
  if (f == kFalse) return h;
  if (g == f)
    g = kTrue;
  else if (g == (f ^ 1u))
    g = kFalse;
  if (h == f)
    h = kFalse;
  else if (h == (f ^ 1u))
    h = kTrue;
  if (g == h) return g;
  if (g == kTrue) {
    if (h == kFalse) return f;
    return or_rec(f, h);
  }
  if (g == kFalse) {
    if (h == kTrue) return f ^ 1u;
    return and_rec(f ^ 1u, h);
  }
  if (h == kFalse) return and_rec(f, g);
  if (h == kTrue) return or_rec(f ^ 1u, g);
  if (g == (h ^ 1u)) return xor_rec(f, h);
  // Normalize: f regular (swap branches), g regular (complement the result).
  if (f & 1u) {
    f ^= 1u;
    std::swap(g, h);
  }
  std::uint32_t c = 0;
  if (g & 1u) {
    g ^= 1u;
    h ^= 1u;
    c = 1;
  }
  std::uint32_t r;
  if (cache_get(op_ite, f, g, h, r)) return r ^ c;
  const std::uint32_t v = std::min({level(f), level(g), level(h)});
  std::uint32_t f0, f1, g0, g1, h0, h1;
  cof(f, v, f0, f1);
  cof(g, v, g0, g1);
  cof(h, v, h0, h1);
  const std::uint32_t lo = ite_rec(f0, g0, h0);
  const std::uint32_t hi = ite_rec(f1, g1, h1);
  r = make_bdd(v, lo, hi);
  cache_put(op_ite, f, g, h, r);
  return r ^ c;
}

// cube: a positive cube (conjunction of variables); its nodes are regular with lo = false.
std::uint32_t Manager::Impl::exists_rec(std::uint32_t f, std::uint32_t cube) {
  if (f <= 1u) return f;
  const std::uint32_t lf = level(f);
  while (level(cube) < lf) cube = nodes[cube >> 1].hi;
  if (cube == kTrue) return f;
  std::uint32_t r;
  if (cache_get(op_exists, f, cube, 0, r)) return r;
  std::uint32_t f0, f1;
  cof(f, lf, f0, f1);
  if (level(cube) == lf) {
    const std::uint32_t rest = nodes[cube >> 1].hi;
    const std::uint32_t lo = exists_rec(f0, rest);
    if (lo == kTrue) {
      r = kTrue;
    } else {
      const std::uint32_t hi = exists_rec(f1, rest);
      r = or_rec(lo, hi);
    }
  } else {
    const std::uint32_t lo = exists_rec(f0, cube);
    const std::uint32_t hi = exists_rec(f1, cube);
    r = make_bdd(lf, lo, hi);
  }
  cache_put(op_exists, f, cube, 0, r);
  return r;
}

std::uint32_t Manager::Impl::and_exists_rec(std::uint32_t f, std::uint32_t g, std::uint32_t cube) {
  if (f == kFalse || g == kFalse || f == (g ^ 1u)) return kFalse;
  if (f == kTrue || f == g) return exists_rec(g, cube);
  if (g == kTrue) return exists_rec(f, cube);
  if (f > g) std::swap(f, g);
  const std::uint32_t v = std::min(level(f), level(g));
  while (level(cube) < v) cube = nodes[cube >> 1].hi;
  if (cube == kTrue) return and_rec(f, g);
  std::uint32_t r;
  if (cache_get(op_and_exists, f, g, cube, r)) return r;
  std::uint32_t f0, f1, g0, g1;
  cof(f, v, f0, f1);
  cof(g, v, g0, g1);
  if (f1 > 1u && g1 > 1u) {
    const std::uint32_t next = level(cube) == v ? nodes[cube >> 1].hi : cube;
    cache_prefetch(op_and_exists, std::min(f1, g1), std::max(f1, g1), next);
  }
  if (level(cube) == v) {
    const std::uint32_t rest = nodes[cube >> 1].hi;
    const std::uint32_t lo = and_exists_rec(f0, g0, rest);
    if (lo == kTrue) {
      r = kTrue;
    } else {
      const std::uint32_t hi = and_exists_rec(f1, g1, rest);
      r = or_rec(lo, hi);
    }
  } else {
    const std::uint32_t lo = and_exists_rec(f0, g0, cube);
    const std::uint32_t hi = and_exists_rec(f1, g1, cube);
    r = make_bdd(v, lo, hi);
  }
  cache_put(op_and_exists, f, g, cube, r);
  return r;
}

// cube: a conjunction of literals (each node has exactly one false child).
std::uint32_t Manager::Impl::cofactor_rec(std::uint32_t f, std::uint32_t cube) {
  if (f <= 1u) return f;
  const std::uint32_t lf = level(f);
  std::uint32_t c0, c1;
  while (level(cube) < lf) {
    cof(cube, level(cube), c0, c1);
    cube = c0 == kFalse ? c1 : c0;
  }
  if (cube == kTrue) return f;
  const std::uint32_t cf = f & 1u;  // cofactor commutes with negation
  f ^= cf;
  std::uint32_t r;
  if (cache_get(op_cofactor, f, cube, 0, r)) return r ^ cf;
  std::uint32_t f0, f1;
  cof(f, lf, f0, f1);
  if (level(cube) == lf) {
    cof(cube, lf, c0, c1);
    r = c0 == kFalse ? cofactor_rec(f1, c1) : cofactor_rec(f0, c0);
  } else {
    const std::uint32_t lo = cofactor_rec(f0, cube);
    const std::uint32_t hi = cofactor_rec(f1, cube);
    r = make_bdd(lf, lo, hi);
  }
  cache_put(op_cofactor, f, cube, 0, r);
  return r ^ cf;
}

std::uint32_t Manager::Impl::compose_rec(std::uint32_t f, std::uint32_t v, std::uint32_t g) {
  const std::uint32_t lf = level(f);
  if (lf > v) return f;  // constants too (kTermLevel is the largest level)
  const std::uint32_t cf = f & 1u;
  f ^= cf;
  std::uint32_t r;
  if (cache_get(op_compose, f, g, v, r)) return r ^ cf;
  std::uint32_t f0, f1;
  cof(f, lf, f0, f1);
  if (lf == v) {
    r = ite_rec(g, f1, f0);
  } else {
    const std::uint32_t lo = compose_rec(f0, v, g);
    const std::uint32_t hi = compose_rec(f1, v, g);
    r = ite_var(lf, hi, lo);
  }
  cache_put(op_compose, f, g, v, r);
  return r ^ cf;
}

std::uint32_t Manager::Impl::vcompose_rec(std::uint32_t f, std::uint32_t sid) {
  const std::uint32_t lf = level(f);
  if (lf >= substs[sid].max_var) return f;
  const std::uint32_t cf = f & 1u;
  f ^= cf;
  std::uint32_t r;
  if (cache_get(op_vcompose, f, sid, 0, r)) return r ^ cf;
  std::uint32_t f0, f1;
  cof(f, lf, f0, f1);
  const std::uint32_t lo = vcompose_rec(f0, sid);
  const std::uint32_t hi = vcompose_rec(f1, sid);
  const std::uint32_t g = substs[sid].at[lf];
  r = g == kNone ? ite_var(lf, hi, lo) : ite_rec(g, hi, lo);
  cache_put(op_vcompose, f, sid, 0, r);
  return r ^ cf;
}

std::uint32_t Manager::Impl::permute_rec(std::uint32_t f, std::uint32_t pid) {
  const std::uint32_t lf = level(f);
  if (lf >= perms[pid].max_var) return f;
  const std::uint32_t cf = f & 1u;
  f ^= cf;
  std::uint32_t r;
  if (cache_get(op_permute, f, pid, 0, r)) return r ^ cf;
  std::uint32_t f0, f1;
  cof(f, lf, f0, f1);
  const std::uint32_t lo = permute_rec(f0, pid);
  const std::uint32_t hi = permute_rec(f1, pid);
  const std::uint32_t w = perms[pid].at[lf];
  r = ite_var(w == kNone ? lf : w, hi, lo);
  cache_put(op_permute, f, pid, 0, r);
  return r ^ cf;
}

// Coudert and Madre's restrict: a function equal to f on `care`, chosen freely elsewhere —
// where care does not depend on f's top variable the two cofactors of care are merged, and a
// branch that care excludes is replaced by the other one, so the result is never larger in
// support than f and usually smaller in nodes.
std::uint32_t Manager::Impl::simplify_rec(std::uint32_t f, std::uint32_t care) {
  if (care == kTrue || f <= 1u) return f;
  if (care == kFalse) return kFalse;
  if (f == care) return kTrue;
  if (f == (care ^ 1u)) return kFalse;
  const std::uint32_t cf = f & 1u;  // restrict commutes with negation
  f ^= cf;
  std::uint32_t r;
  if (cache_get(op_simplify, f, care, 0, r)) return r ^ cf;
  const std::uint32_t lf = level(f), lc = level(care);
  std::uint32_t c0, c1;
  if (lc < lf) {
    cof(care, lc, c0, c1);
    r = simplify_rec(f, or_rec(c0, c1));
  } else {
    std::uint32_t f0, f1;
    cof(f, lf, f0, f1);
    cof(care, lf, c0, c1);
    if (c0 == kFalse) {
      r = simplify_rec(f1, c1);
    } else if (c1 == kFalse) {
      r = simplify_rec(f0, c0);
    } else {
      const std::uint32_t lo = simplify_rec(f0, c0);
      const std::uint32_t hi = simplify_rec(f1, c1);
      r = make_bdd(lf, lo, hi);
    }
  }
  cache_put(op_simplify, f, care, 0, r);
  return r ^ cf;
}

std::uint32_t Manager::Impl::positive_cube(const std::vector<Var>& vars) {
  std::vector<std::uint32_t> levels;
  levels.reserve(vars.size());
  for (Var v : vars) levels.push_back(var2level[v]);
  std::sort(levels.begin(), levels.end());
  std::uint32_t r = kTrue;
  for (std::size_t i = levels.size(); i-- > 0;) r = make_bdd(levels[i], kFalse, r);
  return r;
}

}  // namespace quasar::dd
