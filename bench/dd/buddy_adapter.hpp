// BuDDy side of the template constructions (see queens.hpp, milner.hpp).
#pragma once

#include <bdd.h>

#include <utility>
#include <vector>

#include "buddy_session.hpp"

namespace quasar::bench {

/// Owns a bddPair (freed before the session's bdd_done by scoping).
class BuddyPairs {
 public:
  explicit BuddyPairs(const std::vector<std::pair<int, int>>& map) : p_(bdd_newpair()) {
    std::vector<int> from, to;
    for (auto [f, t] : map) {
      from.push_back(f);
      to.push_back(t);
    }
    bdd_setpairs(p_, from.data(), to.data(), int(from.size()));
  }
  ~BuddyPairs() { bdd_freepair(p_); }
  BuddyPairs(const BuddyPairs&) = delete;
  BuddyPairs& operator=(const BuddyPairs&) = delete;
  bddPair* get() const { return p_; }

 private:
  bddPair* p_;
};

struct BuddyAdapter {
  bdd var(int i) const { return bdd_ithvar(i); }
  bdd nvar(int i) const { return bdd_nithvar(i); }
  bdd tru() const { return bddtrue; }
  bdd fal() const { return bddfalse; }
  bdd biimp(const bdd& f, const bdd& g) const { return bdd_biimp(f, g); }
  bdd make_set(const std::vector<int>& vars) const {
    std::vector<int> v(vars);
    return bdd_makesetpp(v.data(), int(v.size()));
  }
  BuddyPairs make_pairs(const std::vector<std::pair<int, int>>& map) const {
    return BuddyPairs(map);
  }
  bdd relprod(const bdd& f, const bdd& g, const bdd& set) const {
    return bdd_appex(f, g, bddop_and, set);
  }
  bdd replace(const bdd& f, const BuddyPairs& p) const { return bdd_replace(f, p.get()); }
};

}  // namespace quasar::bench
