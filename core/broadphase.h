// The broadphase: Box2D 2.4's b2DynamicTree, used for its tree only and
// wrapped here (broadphase.cpp is the one file that includes Box2D).
//
// Skin. Box2D fattens every proxy by b2_aabbExtension = 0.1 tree units
// (compiled into libbox2d, not settable). The wrapper maps world lengths to
// tree units with scale = 0.1 / skin, so the fat box is the tight box grown
// by exactly `skin` metres on every side. A proxy is moved in the tree only
// when its tight box leaves its fat box; two shapes can touch only if their
// fat boxes overlap, so a pair list built from fat-box overlaps (kept while
// the boxes overlap, like a Verlet list) holds every touching pair.
//
// Precision. Box2D stores floats. Tight boxes are converted to tree units
// in double and rounded outward to float (one ulp), so the float box always
// contains the double one. The per-step test that decides a move compares
// the tight box (double) with a cached copy of the tree's fat box, converted
// back to world units and shrunk by 1e-9 of the skin (far above the double
// rounding of the conversion), so it never misses a box the tree would see
// as left.
#pragma once

#include "core/types.h"

#include <memory>
#include <vector>

namespace sb {

struct Aabb {
  Vec2 lo, hi;  // m, world frame
};

class Broadphase {
 public:
  // skin: m, > 0. origin: m, subtracted before scaling (keeps tree
  // coordinates small, where floats are fine).
  Broadphase(double skin, Vec2 origin);
  ~Broadphase();
  Broadphase(const Broadphase&) = delete;
  Broadphase& operator=(const Broadphase&) = delete;

  // Insert a proxy for user id `user` (an index the caller chooses);
  // returns the proxy's handle, dense from 0 in insertion order.
  Index add(const Aabb& tight, Index user);

  // True if the tight box may have left the proxy's fat box. Compares in
  // double against the cached fat box (world units, shrunk by a margin far
  // above double rounding), so it may report a move a hair early, never late.
  bool left_fat_box(Index proxy, const Aabb& tight) const {
    const Aabb& f = fat_[static_cast<std::size_t>(proxy)];
    return tight.lo.x() < f.lo.x() || tight.lo.y() < f.lo.y() || tight.hi.x() > f.hi.x() || tight.hi.y() > f.hi.y();
  }

  // Re-insert the proxy around its new tight box.
  void move(Index proxy, const Aabb& tight);
  // Take the proxy out of the tree for good (its handle stays, inert: its
  // cached box is emptied so it overlaps nothing).
  void remove(Index proxy);

  // Append to `out` the user ids of all proxies whose fat box overlaps the
  // fat box of `proxy` (itself included).
  void query(Index proxy, std::vector<Index>& out) const;

  // Do the (cached, slightly shrunk) fat boxes of two proxies overlap? A
  // false answer means the shapes cannot touch until one of them moves in
  // the tree.
  bool fat_overlap(Index a, Index b) const {
    const Aabb& p = fat_[static_cast<std::size_t>(a)];
    const Aabb& q = fat_[static_cast<std::size_t>(b)];
    return !(q.lo.x() > p.hi.x() || q.lo.y() > p.hi.y() || p.lo.x() > q.hi.x() || p.lo.y() > q.hi.y());
  }

  // The fat box of a proxy, in world units (for tests and drawing).
  Aabb fat_box(Index proxy) const;

  double skin() const { return skin_; }
  const Vec2& origin() const { return origin_; }
  Index size() const { return static_cast<Index>(fat_.size()); }
  // The tight box the proxy's fat box was last made from (add, or a move
  // the tree carried out), and whether it is in the tree (not removed).
  // Adding proxies with these boxes, in handle order, to a broadphase of
  // the same skin and origin gives every proxy the same fat box, to the
  // bit: a checkpoint's broadphase (core/world_io.cpp) reports the same
  // overlaps as the one it was saved from, whatever the trees' shapes.
  const Aabb& tight_box(Index proxy) const { return tight_[static_cast<std::size_t>(proxy)]; }
  bool in_tree(Index proxy) const { return tree_id_[static_cast<std::size_t>(proxy)] >= 0; }

 private:
  struct Box {
    float lx, ly, hx, hy;  // tree units
  };
  Box to_tree_outward(const Aabb& b) const;
  void cache_fat_box(Index handle, int tree_id);

  double skin_;     // m
  double scale_;    // tree units per metre = 0.1 / skin
  Vec2 origin_;     // m
  std::vector<Aabb> fat_;         // the tree's fat boxes in world units, shrunk by shrink_, by handle
  double shrink_;                 // m, 1e-9 of the skin
  std::vector<int> tree_id_;      // Box2D proxy id, by handle
  std::vector<Index> user_;       // user id, by handle
  std::vector<Aabb> tight_;       // m, the tight box of the fat box in the tree, by handle
  struct Tree;
  std::unique_ptr<Tree> tree_;
};

}  // namespace sb
