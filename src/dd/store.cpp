// Node store, unique table, cache sizing and garbage collection (layout: internal.hpp).
#include <sys/mman.h>

#include <chrono>
#include <ctime>
#include <new>

#include "dd/internal.hpp"

namespace quasar::dd {

using namespace detail;

namespace {

std::uint64_t pow2_at_least(std::uint64_t x) {
  std::uint64_t p = 1;
  while (p < x) p <<= 1;
  return p;
}

// Which fields of a cache entry name nodes (for the GC sweep).
FieldKinds field_kinds(std::uint32_t op) {
  if (op >= op_add_apply && op < op_add_ite) return {{2, 2, 0, 2}};  // every AddOp
  if (op == op_add_ite) return {{1, 2, 2, 2}};
  if (op >= op_add_abstract && op < op_add_abstract + 5) return {{2, 1, 0, 2}};
  if (op >= op_threshold && op < op_threshold + 6) return {{2, 2, 0, 1}};
  if (op >= op_add_and_abstract && op < op_add_and_abstract + 5) return {{1, 2, 1, 2}};
  if (op == op_add_restrict || op == op_add_vcompose || op == op_add_permute) return {{2, 0, 0, 2}};
  switch (op) {
    case op_and:
    case op_xor:
    case op_exists:
    case op_cofactor:
      return {{1, 1, 0, 1}};
    case op_simplify:
      return {{1, 1, 0, 1}};
    case op_add_simplify:
      return {{2, 1, 0, 2}};
    case op_ite:
    case op_and_exists:
      return {{1, 1, 1, 1}};
    case op_compose:
      return {{1, 1, 0, 1}};
    case op_vcompose:
    case op_permute:
      return {{1, 0, 0, 1}};
    default:
      return {{0, 0, 0, 0}};
  }
}

}  // namespace

namespace detail {

void* huge_map(std::size_t bytes, void** map, std::size_t* map_bytes) {
  constexpr std::size_t kHuge = std::size_t{2} << 20;
  // Small arrays: plain pages. Large: over-map by 2 MiB to align the start.
  const bool huge = bytes >= kHuge;
  const std::size_t total = huge ? bytes + kHuge : bytes;
  void* p = mmap(nullptr, total, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (p == MAP_FAILED) throw std::bad_alloc();
  *map = p;
  *map_bytes = total;
  if (!huge) return p;
  const std::uintptr_t a = (reinterpret_cast<std::uintptr_t>(p) + kHuge - 1) & ~(kHuge - 1);
  void* aligned = reinterpret_cast<void*>(a);
  madvise(aligned, bytes, MADV_HUGEPAGE);  // advisory: ignore failure
  // Fault the pages in now (they are zero anyway) rather than one by one inside the
  // first operations.
  std::memset(aligned, 0, bytes);
  return aligned;
}

void huge_unmap(void* map, std::size_t map_bytes) {
  munmap(map, map_bytes);
}

}  // namespace detail

Manager::Impl::Impl(Manager* m, Options o) : owner(m), options(o), node_limit(o.node_limit) {
  std::uint64_t cap = std::max<std::uint64_t>(o.initial_nodes, 1024);
  if (node_limit != 0) cap = std::min<std::uint64_t>(cap, std::max<std::uint64_t>(node_limit, 2));
  cap = std::min(cap, kMaxNodes);
  nodes = HugeArray<Node>(cap);
  nodes[0] = Node{0, 0, kTermLevel, 0};  // the BDD terminal (edge 0 = true, 1 = false)
  // The unique table starts at one slot per initial node (load 0.7 when 70 % of the store is
  // used: a caller who asks for a big store expects that many nodes, and rehashing millions
  // of nodes mid-operation is costly) and then follows the nodes in use (it doubles past
  // load 0.7), not the store's capacity.
  table = HugeArray<std::uint64_t>(pow2_at_least(cap));
  table_mask = table.size() - 1;
  cache = HugeArray<CacheEntry>(pow2_at_least(std::max<std::uint64_t>(o.cache_entries, 1024)));
  cache_mask = cache.size() - 1;
  substs.emplace_back();
  perms.emplace_back();
  if (!(o.max_growth >= 1.0)) throw Error(ErrorKind::usage, "dd: max_growth must be at least 1");
  max_growth = o.max_growth;
  reorder_next = std::max<std::uint64_t>(o.reorder_threshold, 1);
  reorder_check_at = reorder_next;
  auto_reorder = o.auto_reorder;
}

bool Manager::Impl::can_grow() const {
  const std::uint64_t cap = capacity();
  if (cap >= kMaxNodes) return false;
  return node_limit == 0 || cap < node_limit;
}

std::uint32_t Manager::Impl::add_node(std::uint32_t var, std::uint32_t lo, std::uint32_t hi,
                                      std::uint64_t h, std::uint64_t pos) {
  // Reached at least every kDeadlineStride allocations (the budget never exceeds it).
  deadline.check("a decision-diagram operation");
  if (node_limit != 0 && allocated >= node_limit) throw NeedGc{};
  std::uint32_t i;
  if (free_head != 0) {
    i = free_head;
    free_head = nodes[i].lo;
  } else {
    if (next_unused >= capacity()) {
      if (!can_grow()) throw NeedGc{};
      // Automatic sifting instead of growing, as BuDDy does it when its table is full
      // (unwinding earlier cost Milner 80 five times its run in restarted operations).
      if (reorder_armed && allocated >= reorder_next) throw NeedReorder{};
      grow();  // the unique table is untouched: pos stays valid
    }
    i = next_unused++;
  }
  nodes[i] = Node{lo, hi, var, 0};
  if (allocated + 1 > table_max_nodes()) {
    grow_table();
    table_insert(i, h);
  } else {
    table[pos] = (h >> 32) << 32 | i;
  }
  ++allocated;
  ++nodes_created;
  refresh_budget();
  return i;
}

void Manager::Impl::refresh_budget() {
  std::uint64_t b = kDeadlineStride;
  b = std::min<std::uint64_t>(b, capacity() - next_unused);
  if (node_limit != 0) b = node_limit > allocated ? std::min(b, node_limit - allocated) : 0;
  const std::uint64_t table_room =
      table_max_nodes() > allocated + 1 ? table_max_nodes() - allocated - 1 : 0;
  fast_budget = std::min(b, table_room);
}

void Manager::Impl::rebuild_table() {
  table.zero();
  // Every insert is a random write into a table far larger than the caches: hashing a
  // window ahead and prefetching its slots lets the misses overlap instead of queueing
  // (the rebuild after a table doubling at 8.9M nodes was ~1 s of Milner 160).
  constexpr std::uint32_t kAhead = 16;
  std::uint64_t ring[kAhead];
  std::uint32_t idx[kAhead];
  std::uint32_t head = 0, count = 0;
  auto flush_one = [&] {
    const std::uint32_t k = head;
    head = (head + 1) % kAhead;
    --count;
    table_insert(idx[k], ring[k]);
  };
  for (std::uint32_t i = 1; i < next_unused; ++i) {
    const Node& n = nodes[i];
    if (n.var == kFreeLevel) continue;
    const std::uint64_t h = hash3(n.var, n.lo, n.hi);
    __builtin_prefetch(&table[h & table_mask], 1);
    if (count == kAhead) flush_one();
    const std::uint32_t k = (head + count) % kAhead;
    ring[k] = h;
    idx[k] = i;
    ++count;
  }
  while (count != 0) flush_one();
}

void Manager::Impl::grow_table() {
  try {
    HugeArray<std::uint64_t> fresh(table.size() * 2);
    table.swap(fresh);
  } catch (const std::bad_alloc&) {
    throw Error(ErrorKind::memory_limit, "an allocation failed growing the unique table");
  }
  table_mask = table.size() - 1;
  rebuild_table();
}

void Manager::Impl::resize_cache(std::uint64_t entries) {
  HugeArray<CacheEntry> fresh;
  try {
    fresh = HugeArray<CacheEntry>(entries);
  } catch (const std::bad_alloc&) {
    return;  // keep the smaller cache: it is only a cache
  }
  const std::uint64_t mask = entries - 1;
  for (const CacheEntry& e : cache) {
    const std::uint32_t op = entry_op(e);
    if (op != op_none) fresh[hash4(op, e.a & kKeyMask, e.b & kKeyMask, e.c) & mask] = e;
  }
  cache.swap(fresh);
  cache_mask = mask;
}

void Manager::Impl::grow() {
  std::uint64_t cap = capacity();
  std::uint64_t want = std::min(cap * 2, kMaxNodes);
  if (node_limit != 0) want = std::min(want, node_limit);
  if (want <= cap) throw NeedGc{};
  try {
    nodes.resize(want);
  } catch (const std::bad_alloc&) {
    throw Error(ErrorKind::memory_limit, "an allocation failed growing the decision-diagram store");
  }
  // Keep the cache about as large as the node store (results stay reusable longer).
  const std::uint64_t want_cache = pow2_at_least(want);
  if (want_cache > cache.size()) resize_cache(want_cache);
}

void Manager::Impl::maybe_gc() {
  // Collect when the store is mostly used; then make sure at least half is free for the
  // coming operations (grow otherwise) so that a collection frees a fair share next time.
  const std::uint64_t cap = capacity();
  if (free_head == 0 && next_unused >= cap - cap / 8) {
    gc();
    if (allocated > cap - cap / 4 && can_grow()) grow();  // freed < 1/4: grow (BuDDy: 20 %)
  }
}

void Manager::Impl::gc() {
  const double t0 = process_cpu_seconds();
  // Mark from externally referenced nodes.
  std::vector<std::uint32_t>& stack = scratch;
  stack.clear();
  for (std::uint32_t i = 1; i < next_unused; ++i) {
    Node& n = nodes[i];
    if (n.ref == 0 || n.var == kFreeLevel || (n.var & kMarkFlag)) continue;
    stack.push_back(i);
    while (!stack.empty()) {
      const std::uint32_t j = stack.back();
      stack.pop_back();
      Node& m = nodes[j];
      if (j == 0 || (m.var & kMarkFlag)) continue;
      m.var |= kMarkFlag;
      const std::uint32_t lvl = m.var & kLevelMask;
      if (lvl == kTermLevel) continue;
      if (m.var & kAddFlag) {
        stack.push_back(m.lo);
        stack.push_back(m.hi);
      } else {
        stack.push_back(m.lo >> 1);
        stack.push_back(m.hi >> 1);
      }
    }
  }
  peak_allocated = std::max(peak_allocated, allocated);
  // Sweep: unmarked slots go to the free list (lowest index first, for locality).
  free_head = 0;
  std::uint64_t live = 1;
  for (std::uint32_t i = next_unused; i-- > 1;) {
    Node& n = nodes[i];
    if (n.var & kMarkFlag) {
      n.var &= ~kMarkFlag;
      ++live;
    } else {
      n = Node{free_head, 0, kFreeLevel, 0};
      free_head = i;
    }
  }
  // Trim the bump pointer back over a free tail so fresh allocation stays compact.
  allocated = live;
  rebuild_table();
  // Drop cache entries that mention a freed node.
  for (CacheEntry& e : cache) {
    const std::uint32_t op = entry_op(e);
    if (op == op_none) continue;
    const FieldKinds fk = field_kinds(op);
    const std::uint32_t vals[4] = {e.a & kKeyMask, e.b & kKeyMask, e.c, e.res};
    bool dead = false;
    for (int k = 0; k < 4 && !dead; ++k) {
      if (fk.k[k] == 1)
        dead = nodes[vals[k] >> 1].var == kFreeLevel;
      else if (fk.k[k] == 2)
        dead = nodes[vals[k]].var == kFreeLevel;
    }
    if (dead) e = CacheEntry{};
  }
  fast_budget = 0;
  ++gc_count;
  gc_seconds += process_cpu_seconds() - t0;
}

}  // namespace quasar::dd
