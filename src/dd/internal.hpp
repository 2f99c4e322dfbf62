// Private to src/dd: the node store, unique table, operation cache and the recursive
// operations of quasar::dd. Nothing outside src/dd includes this header.
//
// Layout (one array of 16-byte nodes, Sylvan style):
//
//   struct Node { u32 lo; u32 hi; u32 var; u32 ref; }
//
//   var: bit 31 = ADD node, bit 30 = mark (GC / traversals only; clear between operations),
//        bits 0..29 = level (the variable's position in the current order, not its index:
//        the recursions compare levels with no indirection, and the public API maps
//        Var <-> level through var2level / level2var; kTermLevel for terminals, kFreeLevel
//        for a slot on the free list).
//   BDD internal node: lo/hi are BDD *edges* (index << 1 | complement). The high edge is
//        never complemented (canonical form); the complement of a function is the same
//        node reached through a complemented edge. Node 0 is the only BDD terminal:
//        edge 0 = true, edge 1 = false.
//   ADD internal node: var has bit 31 set; lo/hi are plain node indices (no complement).
//   ADD terminal: var = kAddFlag | kTermLevel; the 64-bit leaf value is hi:lo.
//   Free slot: var = kFreeLevel, lo = next free slot (0 ends the list).
//   ref: number of external handles (Bdd, Add, VarSet cubes, interned substitutions).
//
// Unique table: one power-of-two open-addressing (linear probing) array of u64 slots shared
// by BDD and ADD nodes: slot = hash_tag << 32 | node index (0 = empty; node 0 is never
// hashed). It doubles past load 0.7 (sized by the nodes in use, not by the store's
// capacity). It is rebuilt on GC and on growth, so there are no tombstones.
//
// Operation cache: direct mapped, lossy, 20-byte entries {a, b, c, op, result}; the op tag
// says which fields are BDD edges / ADD nodes / raw data (so GC can drop entries that
// mention a freed node). Commutative operands are sorted before lookup.
//
// Memory management: mark-and-sweep from the nodes with ref > 0. GC never runs inside an
// operation, so intermediate results need no protection: a public operation first
// collects if the store is ≥ 7/8 full (and grows if that freed less than a quarter); when the store
// fills up mid-operation it grows (doubling); only when growth would pass the node limit does the
// operation unwind (NeedGc), the manager collects and retries once, and then reports node_limit.
// Dead nodes stay in the unique table until the next GC and are resurrected when found again.
#pragma once

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <map>
#include <type_traits>
#include <vector>

#include "common/cpu_time.hpp"
#include "dd/dd.hpp"

namespace quasar::dd {
namespace detail {

constexpr std::uint32_t kAddFlag = 1u << 31;
constexpr std::uint32_t kMarkFlag = 1u << 30;
constexpr std::uint32_t kLevelMask = kMarkFlag - 1;
constexpr std::uint32_t kTermLevel = kLevelMask;      // terminals sit below every variable
constexpr std::uint32_t kFreeLevel = kLevelMask - 1;  // slot on the free list
constexpr std::uint32_t kMaxVars = (1u << 28) - 2;    // cache keys keep 4 spare bits
constexpr std::uint32_t kAddTermVar = kAddFlag | kTermLevel;
constexpr std::uint32_t kTrue = 0;
constexpr std::uint32_t kFalse = 1;
constexpr std::uint32_t kNone = 0xFFFFFFFFu;  // "identity" in substitution maps
// Edges (index << 1 | c) stay below 2^28 so that cache keys have 4 spare bits each in
// their first two words for the operation tag.
constexpr std::uint64_t kMaxNodes = (std::uint64_t{1} << 27) - 1;
constexpr std::uint32_t kKeyMask = (1u << 28) - 1;

struct Node {
  std::uint32_t lo;
  std::uint32_t hi;
  std::uint32_t var;
  std::uint32_t ref;
};
static_assert(sizeof(Node) == 16);

/// 16 bytes, four to a cache line: a and b carry the op tag in their top 4 bits each.
struct CacheEntry {
  std::uint32_t a, b, c, res;
};
inline std::uint32_t entry_op(const CacheEntry& e) {
  return (e.a >> 28) | (e.b >> 28) << 4;
}

// Operation tags. Ranges follow the enum order of AddOp / Cmp.
enum Op : std::uint32_t {
  op_none = 0,
  op_and,
  op_xor,
  op_ite,
  op_exists,
  op_and_exists,
  op_cofactor,
  op_compose,                          // a = f, b = g, c = var (raw)
  op_vcompose,                         // a = f, b = substitution id (raw)
  op_permute,                          // a = f, b = permutation id (raw)
  op_add_apply,                        // + AddOp
  op_add_ite = op_add_apply + 6,       // a = BDD cond, b/c = ADD
  op_add_abstract,                     // + AddOp; a = ADD, b = cube
  op_threshold = op_add_abstract + 5,  // + Cmp; a = ADD, b = ADD terminal of k
  op_add_restrict = op_threshold + 6,  // a = ADD, b = var (raw), c = value (raw)
  op_add_vcompose,                     // a = ADD, b = id (raw)
  op_add_permute,                      // a = ADD, b = id (raw)
  op_simplify,                         // a = BDD, b = BDD care set
  op_add_simplify,                     // a = ADD, b = BDD care set
  op_add_and_abstract,                 // + AddOp (min, max); a = BDD, b = ADD, c = cube
  op_count = op_add_and_abstract + 5
};

// Field kinds for the GC cache sweep: 0 raw, 1 BDD edge, 2 ADD node; fields a, b, c, res.
struct FieldKinds {
  std::uint8_t k[4];
};

/// Thrown inside an operation when the store is full at the node limit; caught by the
/// public entry point, which collects and retries once.
struct NeedGc {};
/// Thrown inside an operation when automatic reordering is due; the entry point reorders
/// and retries (without a second mid-operation reordering).
struct NeedReorder {};

// One multiply-xorshift round after the multiplicative combine: table positions use the
// low bits, so the high product bits are folded down.
inline std::uint64_t mix64(std::uint64_t x) {
  x ^= x >> 32;
  x *= 0xD6E8FEB86659FD93ull;
  x ^= x >> 32;
  return x;
}
inline std::uint64_t hash3(std::uint32_t a, std::uint32_t b, std::uint32_t c) {
  std::uint64_t x = (std::uint64_t(b) << 32 | a) * 0x9E3779B97F4A7C15ull;
  x += std::uint64_t(c) * 0xC2B2AE3D27D4EB4Full;
  return mix64(x);
}
inline std::uint64_t hash4(std::uint32_t op, std::uint32_t a, std::uint32_t b, std::uint32_t c) {
  std::uint64_t x = (std::uint64_t(b) << 32 | a) * 0x9E3779B97F4A7C15ull;
  x += (std::uint64_t(op) << 32 | c) * 0xC2B2AE3D27D4EB4Full;
  return mix64(x);
}

/// A zero-initialized array of trivially copyable T in anonymous memory, 2 MiB aligned and
/// advised to use transparent huge pages: the unique table and the cache are accessed at
/// random, and with 4 KiB pages nearly every probe would also miss the TLB. Fresh pages
/// come zeroed from the kernel, so no initialization pass is needed.
template <class T>
class HugeArray {
 public:
  HugeArray() = default;
  explicit HugeArray(std::size_t n) { allocate(n); }
  ~HugeArray() { release(); }
  HugeArray(const HugeArray&) = delete;
  HugeArray& operator=(const HugeArray&) = delete;
  HugeArray(HugeArray&& o) noexcept { swap(o); }
  HugeArray& operator=(HugeArray&& o) noexcept {
    swap(o);
    return *this;
  }
  void swap(HugeArray& o) noexcept {
    std::swap(p_, o.p_);
    std::swap(n_, o.n_);
    std::swap(map_, o.map_);
    std::swap(map_bytes_, o.map_bytes_);
  }
  T& operator[](std::size_t i) { return p_[i]; }
  const T& operator[](std::size_t i) const { return p_[i]; }
  std::size_t size() const { return n_; }
  T* begin() { return p_; }
  T* end() { return p_ + n_; }
  const T* begin() const { return p_; }
  const T* end() const { return p_ + n_; }
  /// Reallocates to n elements: the first min(n, size()) are kept, the rest are zero.
  void resize(std::size_t n) {
    HugeArray fresh(n);
    if (n_ != 0) std::memcpy(fresh.p_, p_, std::min(n, n_) * sizeof(T));
    swap(fresh);
  }
  void zero() {
    if (n_ != 0) std::memset(static_cast<void*>(p_), 0, n_ * sizeof(T));
  }

 private:
  void allocate(std::size_t n);
  void release();
  T* p_ = nullptr;
  std::size_t n_ = 0;
  void* map_ = nullptr;
  std::size_t map_bytes_ = 0;
};

void* huge_map(std::size_t bytes, void** map, std::size_t* map_bytes);  // throws bad_alloc
void huge_unmap(void* map, std::size_t map_bytes);

template <class T>
void HugeArray<T>::allocate(std::size_t n) {
  static_assert(std::is_trivially_copyable_v<T>);
  if (n == 0) return;
  p_ = static_cast<T*>(huge_map(n * sizeof(T), &map_, &map_bytes_));
  n_ = n;
}
template <class T>
void HugeArray<T>::release() {
  if (map_ != nullptr) huge_unmap(map_, map_bytes_);
  p_ = nullptr;
  n_ = 0;
  map_ = nullptr;
  map_bytes_ = 0;
}

// Interned maps are keyed by Var; the recursions read `at`, the same map indexed by level
// (rebuilt after every reordering).
struct SubstRec {
  std::vector<std::uint32_t> map;  // var -> BDD edge, kNone = identity
  std::vector<std::uint32_t> at;   // level -> BDD edge, kNone = identity
  std::uint32_t max_var = 0;       // largest level with a non-identity entry (+1; 0 = none)
};
struct PermRec {
  std::vector<std::uint32_t> map;  // var -> var, kNone = identity
  std::vector<std::uint32_t> at;   // level -> target level, kNone = identity
  std::uint32_t max_var = 0;       // largest mapped level + 1 (0 = none)
};

}  // namespace detail

struct Manager::Impl {
  using Node = detail::Node;
  using CacheEntry = detail::CacheEntry;

  Manager* owner;
  Options options;

  // --- node store
  detail::HugeArray<Node> nodes;  // capacity = nodes.size(); slots >= next_unused are zero
  std::uint32_t next_unused = 1;  // bump pointer
  std::uint32_t free_head = 0;    // free list through Node::lo
  std::uint64_t allocated = 1;    // slots in use (incl. node 0)
  std::uint64_t node_limit = 0;   // 0 = none

  // --- unique table
  detail::HugeArray<std::uint64_t> table;
  std::uint64_t table_mask = 0;

  // --- operation cache
  detail::HugeArray<CacheEntry> cache;
  std::uint64_t cache_mask = 0;

  /// Allocations that may skip add_node's checks: min(deadline stride, free capacity,
  /// room under the node limit, room under the table's load bound). 0 forces the checks.
  std::uint64_t fast_budget = 0;
  void refresh_budget();

  std::uint32_t num_vars = 0;
  std::vector<std::uint32_t> var2level;  // Var -> level
  std::vector<std::uint32_t> level2var;  // level -> Var
  Deadline deadline;
  static constexpr std::uint32_t kDeadlineStride = 4096;

  // --- statistics
  std::uint64_t nodes_created = 0;
  std::uint64_t peak_allocated = 1;
  std::uint64_t gc_count = 0;
  double gc_seconds = 0.0;
  std::uint64_t cache_lookups = 0;
  std::uint64_t cache_hits = 0;

  // --- dynamic reordering (reorder.cpp)
  bool auto_reorder = false;
  bool reorder_armed = false;          // an operation may unwind with NeedReorder
  std::uint64_t reorder_next = 0;      // live nodes that trigger the next automatic sifting
  std::uint64_t reorder_check_at = 0;  // allocated slots at which to look (collect, compare)
  double max_growth = 1.2;
  std::uint64_t reorder_count = 0;
  std::uint64_t reorder_auto_count = 0;
  std::uint64_t reorder_swaps = 0;
  double reorder_seconds = 0.0;
  std::uint64_t reorder_last_before = 0;
  std::uint64_t reorder_last_after = 0;
  // State of a reordering in progress (empty otherwise).
  std::vector<std::uint32_t> rc;                     // all references: handles + parents
  std::vector<std::vector<std::uint32_t>> by_level;  // node indices per level (may hold dead)
  std::vector<std::uint32_t> rfreed;                 // killed during reordering
  std::uint64_t rlive = 0;                           // internal nodes alive
  std::uint64_t rfree_len = 0;                       // length of the free list
  std::vector<std::uint32_t> rtab;                   // one swap's level-(l+1) lookup table
  std::uint64_t rtab_mask = 0;

  // --- interned objects (ids start at 1; index 0 unused)
  std::map<std::vector<Var>, std::uint32_t> varset_ids;
  std::vector<detail::SubstRec> substs;
  std::map<std::vector<std::uint32_t>, std::uint32_t> subst_ids;
  std::vector<detail::PermRec> perms;
  std::map<std::vector<std::uint32_t>, std::uint32_t> perm_ids;

  std::vector<std::uint32_t> scratch;  // traversal stack

  // ---------------------------------------------------------------- reordering
  void reorder_begin();
  void reorder_end();
  /// Exchanges the variables at levels l and l+1 in place (every node keeps its function).
  void swap_levels(std::uint32_t l);
  /// Whether swap_levels(l) stays under the node limit (and the store can hold it).
  bool swap_fits(std::uint32_t l);
  void sift();
  void set_order(const std::vector<Var>& order);
  void auto_reorder_step();
  void rebuild_level_maps();
  void level_map(detail::SubstRec& r) const;
  void level_map(detail::PermRec& r) const;
  std::uint32_t r_node(std::uint32_t var, std::uint32_t lo, std::uint32_t hi);
  std::uint32_t r_bdd(std::uint32_t l, std::uint32_t lo, std::uint32_t hi);
  std::uint32_t r_add(std::uint32_t l, std::uint32_t lo, std::uint32_t hi);
  void r_kill(std::uint32_t i);

  Impl(Manager* m, Options o);

  // ---------------------------------------------------------------- node accessors
  const Node& node(std::uint32_t i) const { return nodes[i]; }
  /// Level of a BDD edge (kTermLevel for constants).
  std::uint32_t level(std::uint32_t e) const { return nodes[e >> 1].var; }
  /// Level of an ADD node.
  std::uint32_t alevel(std::uint32_t n) const { return nodes[n].var & detail::kLevelMask; }
  bool is_aterm(std::uint32_t n) const { return nodes[n].var == detail::kAddTermVar; }
  Value aval(std::uint32_t n) const {
    return Value(std::uint64_t(nodes[n].hi) << 32 | nodes[n].lo);
  }
  /// Cofactors of BDD edge e with respect to level v.
  void cof(std::uint32_t e, std::uint32_t v, std::uint32_t& e0, std::uint32_t& e1) const {
    const Node& n = nodes[e >> 1];
    if (n.var == v) {
      std::uint32_t c = e & 1u;
      e0 = n.lo ^ c;
      e1 = n.hi ^ c;
    } else {
      e0 = e1 = e;
    }
  }
  void acof(std::uint32_t f, std::uint32_t v, std::uint32_t& f0, std::uint32_t& f1) const {
    const Node& n = nodes[f];
    if ((n.var & detail::kLevelMask) == v && !is_aterm(f)) {
      f0 = n.lo;
      f1 = n.hi;
    } else {
      f0 = f1 = f;
    }
  }

  // ---------------------------------------------------------------- unique table
  std::uint32_t find_or_add(std::uint32_t var, std::uint32_t lo, std::uint32_t hi) {
    const std::uint64_t h = detail::hash3(var, lo, hi);
    const std::uint32_t tag = std::uint32_t(h >> 32);
    std::uint64_t pos = h & table_mask;
    for (;; pos = (pos + 1) & table_mask) {
      const std::uint64_t s = table[pos];
      if (s == 0) break;
      if (std::uint32_t(s >> 32) == tag) {
        const std::uint32_t i = std::uint32_t(s);
        const Node& n = nodes[i];
        if (n.lo == lo && n.hi == hi && n.var == var) return i;
      }
    }
    if (fast_budget != 0) {  // common case: no limit, growth or deadline check due
      --fast_budget;
      std::uint32_t i;
      if (free_head != 0) {
        i = free_head;
        free_head = nodes[i].lo;
      } else {
        i = next_unused++;
      }
      nodes[i] = Node{lo, hi, var, 0};
      table[pos] = (h >> 32) << 32 | i;
      ++allocated;
      ++nodes_created;
      return i;
    }
    return add_node(var, lo, hi, h, pos);
  }
  /// Stores a new node; `pos` is the empty slot the lookup ended on.
  std::uint32_t add_node(std::uint32_t var, std::uint32_t lo, std::uint32_t hi, std::uint64_t h,
                         std::uint64_t pos);
  /// Most nodes the unique table takes before it doubles: load 0.7 (linear probing with
  /// 32-bit tags: an unsuccessful probe reads ~6 slots, one or two cache lines). At 1/2
  /// Milner 160 doubled a 16M-slot table mid-run, and zeroing + rebuilding 32M slots
  /// cost ~1 s of its 3.
  std::uint64_t table_max_nodes() const { return table.size() / 10 * 7; }
  void table_insert(std::uint32_t i, std::uint64_t h) {
    std::uint64_t pos = h & table_mask;
    while (table[pos] != 0) pos = (pos + 1) & table_mask;
    table[pos] = (h >> 32) << 32 | i;
  }

  /// The BDD node (v, lo, hi), reduced and in complement-edge canonical form.
  std::uint32_t make_bdd(std::uint32_t v, std::uint32_t lo, std::uint32_t hi) {
    if (lo == hi) return lo;
    const std::uint32_t c = hi & 1u;
    return find_or_add(v, lo ^ c, hi ^ c) << 1 | c;
  }
  std::uint32_t literal(std::uint32_t v) { return make_bdd(v, detail::kFalse, detail::kTrue); }
  std::uint32_t make_add(std::uint32_t v, std::uint32_t lo, std::uint32_t hi) {
    if (lo == hi) return lo;
    return find_or_add(v | detail::kAddFlag, lo, hi);
  }
  std::uint32_t aconst(Value x) {
    const std::uint64_t u = std::uint64_t(x);
    return find_or_add(detail::kAddTermVar, std::uint32_t(u), std::uint32_t(u >> 32));
  }

  // ---------------------------------------------------------------- cache
  bool cache_get(std::uint32_t op, std::uint32_t a, std::uint32_t b, std::uint32_t c,
                 std::uint32_t& res) {
    ++cache_lookups;
    const CacheEntry& e = cache[detail::hash4(op, a, b, c) & cache_mask];
    if (e.a == (a | op << 28) && e.b == (b | (op >> 4) << 28) && e.c == c) {
      ++cache_hits;
      res = e.res;
      return true;
    }
    return false;
  }
  void cache_put(std::uint32_t op, std::uint32_t a, std::uint32_t b, std::uint32_t c,
                 std::uint32_t res) {
    cache[detail::hash4(op, a, b, c) & cache_mask] =
        CacheEntry{a | op << 28, b | (op >> 4) << 28, c, res};
  }
  /// Starts loading the cache line of a lookup that comes later (hides a memory miss).
  void cache_prefetch(std::uint32_t op, std::uint32_t a, std::uint32_t b, std::uint32_t c) const {
    __builtin_prefetch(&cache[detail::hash4(op, a, b, c) & cache_mask]);
  }

  // ---------------------------------------------------------------- memory
  void grow();
  void grow_table();
  void resize_cache(std::uint64_t entries);
  void rebuild_table();
  void gc();
  bool can_grow() const;
  void maybe_gc();
  std::uint64_t capacity() const { return nodes.size(); }
  void ref(std::uint32_t i) { ++nodes[i].ref; }
  void deref(std::uint32_t i) { --nodes[i].ref; }

  /// Runs one public operation: collects first if due, reorders first if due (automatic
  /// reordering), retries once after a GC when the node limit is reached, then reports
  /// node_limit. An automatic reordering due mid-operation unwinds it (NeedReorder), sifts
  /// and runs it again from the start. f must compute levels inside (the order may change
  /// before a retry); its operands are handles' nodes, which keep their functions.
  template <class F>
  std::uint32_t run(F&& f) {
    maybe_gc();
    if (auto_reorder) {
      if (allocated >= reorder_check_at) auto_reorder_step();
      reorder_armed = true;  // add_node checks the trigger before growing the store
    }
    struct Disarm {
      bool& armed;
      ~Disarm() { armed = false; }
    } disarm{reorder_armed};
    try {
      return f();
    } catch (const detail::NeedGc&) {
    } catch (const detail::NeedReorder&) {
      reorder_armed = false;
      auto_reorder_step();
      try {
        return f();
      } catch (const detail::NeedGc&) {
      }
    }
    reorder_armed = false;
    gc();
    try {
      return f();
    } catch (const detail::NeedGc&) {
      throw Error(ErrorKind::node_limit,
                  "decision-diagram node limit reached (" + std::to_string(node_limit) + " nodes)");
    }
  }

  // ---------------------------------------------------------------- BDD recursion
  /// Terminal cases inline (no call, no register spills for them); the rest in and_inner.
  std::uint32_t and_rec(std::uint32_t f, std::uint32_t g) {
    if (f == g) return f;
    if (f == (g ^ 1u)) return detail::kFalse;
    if (f == detail::kTrue) return g;
    if (g == detail::kTrue) return f;
    if (f == detail::kFalse || g == detail::kFalse) return detail::kFalse;
    return and_inner(f, g);
  }
  std::uint32_t and_inner(std::uint32_t f, std::uint32_t g);
  std::uint32_t or_rec(std::uint32_t f, std::uint32_t g) { return and_rec(f ^ 1, g ^ 1) ^ 1; }
  std::uint32_t xor_rec(std::uint32_t f, std::uint32_t g);
  std::uint32_t ite_rec(std::uint32_t f, std::uint32_t g, std::uint32_t h);
  std::uint32_t exists_rec(std::uint32_t f, std::uint32_t cube);
  std::uint32_t and_exists_rec(std::uint32_t f, std::uint32_t g, std::uint32_t cube);
  std::uint32_t cofactor_rec(std::uint32_t f, std::uint32_t cube);
  std::uint32_t compose_rec(std::uint32_t f, std::uint32_t v, std::uint32_t g);
  std::uint32_t vcompose_rec(std::uint32_t f, std::uint32_t sid);
  std::uint32_t permute_rec(std::uint32_t f, std::uint32_t pid);
  std::uint32_t simplify_rec(std::uint32_t f, std::uint32_t care);
  /// ite(var v, hi, lo) for arbitrary hi/lo (makes the node directly when both are below v).
  std::uint32_t ite_var(std::uint32_t v, std::uint32_t hi, std::uint32_t lo) {
    if (level(hi) > v && level(lo) > v) return make_bdd(v, lo, hi);
    return ite_rec(literal(v), hi, lo);
  }

  // ---------------------------------------------------------------- ADD recursion
  std::uint32_t add_apply_rec(AddOp op, std::uint32_t f, std::uint32_t g);
  std::uint32_t add_ite_rec(std::uint32_t c, std::uint32_t t, std::uint32_t e);
  std::uint32_t add_abstract_rec(AddOp op, std::uint32_t f, std::uint32_t cube);
  std::uint32_t threshold_rec(std::uint32_t f, Cmp cmp, Value k, std::uint32_t k_node);
  std::uint32_t add_restrict_rec(std::uint32_t f, std::uint32_t v, std::uint32_t val);
  std::uint32_t add_vcompose_rec(std::uint32_t f, std::uint32_t sid);
  std::uint32_t add_permute_rec(std::uint32_t f, std::uint32_t pid);
  std::uint32_t add_simplify_rec(std::uint32_t f, std::uint32_t care);
  std::uint32_t add_and_abstract_rec(AddOp op, std::uint32_t c, std::uint32_t f, std::uint32_t cube,
                                     std::uint32_t none);

  // ---------------------------------------------------------------- helpers
  /// The conjunction of `vars` (any order; built along the current levels).
  std::uint32_t positive_cube(const std::vector<Var>& vars);
  void check_var(Var v) const;
  // Argument checks of the public API (empty handle, other manager -> usage error).
  std::uint32_t bdd_arg(const Bdd& g) const;
  std::uint32_t add_arg(const Add& g) const;
  std::uint32_t cube_arg(const Bdd& cube) const;
  /// Visits every node reachable from the given BDD edges / ADD nodes once (marks, then
  /// clears the marks). fn(index).
  template <class Fn>
  void visit(std::span<const std::uint32_t> roots, bool add, Fn&& fn);
};

template <class Fn>
void Manager::Impl::visit(std::span<const std::uint32_t> roots, bool add, Fn&& fn) {
  std::vector<std::uint32_t> seen;
  std::vector<std::uint32_t> stack;
  for (std::uint32_t r : roots) stack.push_back(add ? r : r >> 1);
  while (!stack.empty()) {
    const std::uint32_t i = stack.back();
    stack.pop_back();
    Node& n = nodes[i];
    if (n.var & detail::kMarkFlag) continue;
    n.var |= detail::kMarkFlag;
    seen.push_back(i);
    fn(i);
    const std::uint32_t lvl = n.var & detail::kLevelMask;
    if (lvl == detail::kTermLevel) continue;
    if (add) {
      stack.push_back(n.lo);
      stack.push_back(n.hi);
    } else {
      stack.push_back(n.lo >> 1);
      stack.push_back(n.hi >> 1);
    }
  }
  for (std::uint32_t i : seen) nodes[i].var &= ~detail::kMarkFlag;
}

}  // namespace quasar::dd
