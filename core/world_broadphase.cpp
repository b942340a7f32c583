// The broadphase side of the step: initialisation, the Box2D tree built
// from the state, the update_shapes and update_broadphase phases, and the
// candidate pair lists (added, de-duplicated, compacted).
#include "core/threads.h"
#include "core/world.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace sb {

namespace {

// Compaction (compact_pairs) drops the pairs that can no longer touch and
// merges the pairs added since the last one into the list's memory order;
// until it runs, those pairs are visited out of order (a cache miss each
// once the bodies outgrow the cache) and the stale ones are still tested.
// It runs when the pairs added since the last one exceed P /
// kCompactFraction + kCompactMinAdded for P listed pairs. Its cost is one
// pass over the list (O(P), compact_pairs), spread over P/128 additions;
// the minimum keeps a small scene (P of a few hundred) from compacting
// every few steps for a handful of new pairs. Measured on the benchmark at
// 10^5 discs: at P/8 (when each compaction sorted the whole list) the
// unsorted additions cost the contact pass 10-15%.
constexpr std::size_t kCompactFraction = 128;
constexpr std::size_t kCompactMinAdded = 64;
// A moved proxy's query and the adding of its candidates cost about 2 us
// (the benchmark at 10^4 discs: 0.036 s for 18,600 moves), some 64 of the
// contact loop's iterations (threads_for's unit): a few dozen moves in a
// step are where a second thread's queries start to pay.
constexpr std::size_t kQueryCostInLoopItems = 64;
// The pair key set is sized, when the tree is built, for four keys per
// proxy, above the two to three candidate pairs per disc of a dense 2D
// packing (five or six neighbours, each pair shared by two discs), so the
// first queries do not grow it (PairSet keeps its load <= 1/2 and doubles
// past it).
constexpr std::size_t kKeysPerProxyAtBuild = 4;
// The skin's default, WorldSettings::skin_ratio = 0.2 of the smallest
// radius (it was 0.1): a wider skin moves fewer proxies (each move is a
// re-insertion and a query of the tree) and lists more pairs that do not
// touch. On the benchmark (one thread, plain law, README.md "Cost against
// size"): at 10^4 discs 0.2 moved 7,552 proxies in 4,000 steps against
// 17,272 at 0.1, for 2.75 candidate pairs per disc against 2.65, at the
// same speed (2.64e7 against 2.65e7 particle-steps/s; 0.3 was 1.5% slower,
// 0.5 8%); at 10^6, where a move costs eight times more (~17 us: the tree
// no longer fits the caches), 239 moves a step against 548 and the
// broadphase 9.3 ns per disc and step against 13.4.
//
// The skin when the world has no shapes (nothing to take a radius from):
// any positive length serves, no shape is ever tested against it.
constexpr double kSkinRadiusWithoutShapes = 1e-3;  // m

}  // namespace

// --- geometry helpers ----------------------------------------------------

Aabb World::shape_box(Index s) const {
  const auto i = static_cast<std::size_t>(s);
  const Vec2 r(shapes_.radius[i], shapes_.radius[i]);
  return {shapes_.world_pos[i] - r, shapes_.world_pos[i] + r};
}

Aabb World::wall_box(Index w) const {
  const auto i = static_cast<std::size_t>(w);
  return {walls_.p0[i].cwiseMin(walls_.p1[i]), walls_.p0[i].cwiseMax(walls_.p1[i])};
}

// --- initialisation --------------------------------------------------------

void World::initialize() {
  std::visit(
      [this](const auto& t) {
        for (std::size_t s = 0; s < shapes_.material.size(); ++s)
          if (shapes_.material[s] >= t.n_materials)
            throw InputError("shape " + std::to_string(s) + ": material " + std::to_string(shapes_.material[s]) +
                             " has no entry in the contact table (" + std::to_string(t.n_materials) + " materials)");
        for (std::size_t w = 0; w < walls_.material.size(); ++w)
          if (walls_.material[w] >= t.n_materials)
            throw InputError("wall " + std::to_string(w) + ": material has no entry in the contact table");
      },
      law_);
  for (Index b = 0; b < bodies_.size(); ++b)
    if (bodies_.shape_count[static_cast<std::size_t>(b)] == 0)
      throw InputError("body " + std::to_string(b) + " has no shape");

  plain_ = plain_ && bodies_.size() == shapes_.size();
  update_shapes();

  double r_min = std::numeric_limits<double>::infinity();
  for (Index s = 0; s < shapes_.size(); ++s) r_min = std::min(r_min, shapes_.radius[static_cast<std::size_t>(s)]);
  const double skin = settings_.skin > 0.0 ? settings_.skin : settings_.skin_ratio * (std::isfinite(r_min) ? r_min : kSkinRadiusWithoutShapes);
  build_broadphase(skin);
  check_start_overlaps();
  initialized_ = true;
  moved_.clear();

  if (settings_.dt > 0.0) dt_ = settings_.dt;
  check_time_step();
}

// Build the broadphase at the first step: proxies for every shape and
// active wall, every fat-box overlap added, then compacted and sorted. (A
// restored world re-makes the saved one instead: restore_broadphase.)
void World::build_broadphase(double skin) {
  World& w = *this;
  const double inf = std::numeric_limits<double>::infinity();
  Vec2 lo(inf, inf);
  for (Index s = 0; s < w.shapes_.size(); ++s) lo = lo.cwiseMin(w.shape_box(s).lo);
  for (Index k = 0; k < w.walls_.size(); ++k) lo = lo.cwiseMin(w.wall_box(k).lo);
  if (!std::isfinite(lo.x())) lo.setZero();
  w.bp_ = std::make_unique<Broadphase>(skin, lo);
  w.shape_proxy_.clear();
  w.wall_proxy_.clear();
  w.proxy_owner_.clear();
  w.moved_.clear();
  for (Index s = 0; s < w.shapes_.size(); ++s) {
    w.shape_proxy_.push_back(w.bp_->add(w.shape_box(s), w.bp_->size()));
    w.proxy_owner_.push_back(s);
  }
  for (Index k = 0; k < w.walls_.size(); ++k) {
    w.wall_proxy_.push_back(w.bp_->add(w.wall_box(k), w.bp_->size()));
    w.proxy_owner_.push_back(-(k + 1));
    if (!w.walls_.active[static_cast<std::size_t>(k)]) w.bp_->remove(w.wall_proxy_.back());
  }
  w.rebuild_pair_keys(kKeysPerProxyAtBuild * static_cast<std::size_t>(w.bp_->size()));
  for (Index h = 0; h < w.bp_->size(); ++h) {
    const Index owner = w.proxy_owner_[static_cast<std::size_t>(h)];
    if (owner < 0 && !w.walls_.active[static_cast<std::size_t>(-owner - 1)]) continue;  // not in the tree
    w.query_buf_.clear();
    w.bp_->query(h, w.query_buf_);
    for (const Index o : w.query_buf_)
      if (o > h) w.add_candidate(h, o);
  }
  w.compact_pairs();
}

void World::restore_broadphase(double skin, const Vec2& origin, const std::vector<Vec2>& lo, const std::vector<Vec2>& hi,
                               const std::vector<std::uint8_t>& in_tree) {
  bp_ = std::make_unique<Broadphase>(skin, origin);
  for (std::size_t h = 0; h < lo.size(); ++h) {
    bp_->add({lo[h], hi[h]}, static_cast<Index>(h));
    if (!in_tree[h]) bp_->remove(static_cast<Index>(h));
  }
  rebuild_pair_keys(kKeysPerProxyAtBuild * lo.size());
  // The restored lists' order is the saved world's; the next compaction
  // sorts them whole, as it would have merged them (one sorted order).
  pp_sorted_ = 0;
  pw_sorted_ = 0;
}

void World::rebuild_pair_keys(std::size_t spare) {
  pair_set_.reset(2 * (pp_.size() + pw_.size()) + spare);
  for (const Pair& p : pp_)
    pair_set_.insert(pair_key(shape_proxy_[static_cast<std::size_t>(p.a)], shape_proxy_[static_cast<std::size_t>(p.b)]));
  for (const Pair& p : pw_)
    pair_set_.insert(pair_key(wall_proxy_[static_cast<std::size_t>(p.a)], shape_proxy_[static_cast<std::size_t>(p.b)]));
}

// --- phases --------------------------------------------------------------

void World::update_shapes() { update_shapes(0, bodies_.pos.size()); }

void World::update_shapes(std::size_t b0, std::size_t b1) {
  if (plain_ && bodies_.pos.size() == shapes_.body.size()) {
    std::copy(bodies_.pos.begin() + b0, bodies_.pos.begin() + b1, shapes_.world_pos.begin() + b0);
    return;
  }
  // One rotation per body (its shapes are consecutive), not per shape.
  for (std::size_t b = b0; b < b1; ++b) {
    const auto s0 = static_cast<std::size_t>(bodies_.first_shape[b]);
    const auto n = static_cast<std::size_t>(bodies_.shape_count[b]);
    const Vec2& x = bodies_.pos[b];
    if (n == 1 && shapes_.offset[s0].isZero()) {
      shapes_.world_pos[s0] = x;
      continue;
    }
    const double c = std::cos(bodies_.angle[b]), sn = std::sin(bodies_.angle[b]);
    for (std::size_t s = s0; s < s0 + n; ++s) {
      const Vec2& o = shapes_.offset[s];
      shapes_.world_pos[s] = x + Vec2(c * o.x() - sn * o.y(), sn * o.x() + c * o.y());
    }
  }
}

void World::add_candidate(Index ha, Index hb) {
  const Index oa = proxy_owner_[static_cast<std::size_t>(ha)];
  const Index ob = proxy_owner_[static_cast<std::size_t>(hb)];
  if (oa < 0 && ob < 0) return;  // wall-wall
  if (oa >= 0 && ob >= 0) {
    if (shapes_.body[static_cast<std::size_t>(oa)] == shapes_.body[static_cast<std::size_t>(ob)]) return;  // same clump
    if (excluded_.size() > 0 && excluded_.contains(pair_key(oa, ob))) return;
    if (!pair_set_.insert(pair_key(ha, hb))) return;
    pp_.push_back({std::min(oa, ob), std::max(oa, ob)});
    std::visit([](auto& h) { h.pp.emplace_back(); }, hist_);
  } else {
    if (!pair_set_.insert(pair_key(ha, hb))) return;
    const Index w = oa < 0 ? -oa - 1 : -ob - 1;
    const Index s = oa < 0 ? ob : oa;
    pw_.push_back({w, s});
    std::visit([](auto& h) { h.pw.emplace_back(); }, hist_);
  }
  ++added_since_compact_;
  ++profile_.pairs_added;
}

void World::update_broadphase() {
  // moved_ may already hold proxies created since the last step.
  const std::size_t ns = shapes_.body.size();
  const Vec2* c = shapes_.world_pos.data();
  const double* r = shapes_.radius.data();
  const Index* proxy = shape_proxy_.data();
  auto box_of = [c, r](std::size_t s) { return Aabb{c[s] - Vec2(r[s], r[s]), c[s] + Vec2(r[s], r[s])}; };
  const int nt = threads_for(ns);
  if (nt <= 1) {
    for (std::size_t s = 0; s < ns; ++s) {
      const Aabb box = box_of(s);
      if (bp_->left_fat_box(proxy[s], box)) [[unlikely]] {
        bp_->move(proxy[s], box);
        moved_.push_back(proxy[s]);
      }
    }
  } else {
    // The test (a read of the cached fat boxes) on every shape in ranges
    // run on the threads, the few moves after it in range order, which is
    // shape order: the same moves in the same order as on one thread. A
    // plain disc's shape is its body: the ranges are the bodies' of the
    // contact pass (body_ranges), each on the thread that moved them.
    const auto t_count = static_cast<std::size_t>(nt);
    if (plain_ && ns == bodies_.pos.size()) {
      scan_ranges_ = body_ranges(t_count);
    } else {
      even_ranges(ns, t_count, scan_ranges_);
    }
    range_moved_.resize(scan_ranges_.size());
#pragma omp parallel num_threads(nt)
    {
      const std::size_t t = thread_index();
      for (std::size_t i = 0; i < scan_ranges_.size(); ++i) {
        if (scan_ranges_[i].thread != t) continue;
        std::vector<std::size_t>& mine = range_moved_[i];
        mine.clear();
        for (std::size_t s = scan_ranges_[i].lo; s < scan_ranges_[i].hi; ++s)
          if (bp_->left_fat_box(proxy[s], box_of(s))) [[unlikely]]
            mine.push_back(s);
      }
    }
    for (std::size_t i = 0; i < scan_ranges_.size(); ++i)
      for (std::size_t s : range_moved_[i]) {
        bp_->move(proxy[s], box_of(s));
        moved_.push_back(proxy[s]);
      }
  }
  for (Index w = 0; w < walls_.size(); ++w) {
    if (!walls_.active[static_cast<std::size_t>(w)]) continue;
    const Index h = wall_proxy_[static_cast<std::size_t>(w)];
    const Aabb box = wall_box(w);
    if (bp_->left_fat_box(h, box)) {
      bp_->move(h, box);
      moved_.push_back(h);
    }
  }
  profile_.proxies_moved += static_cast<std::int64_t>(moved_.size());
  // Each moved proxy's overlaps, in handle order, not the tree's: the
  // tree's shape depends on its history, which a checkpoint does not keep
  // (World::save); the order of the pair list sets the round-off of the
  // force sums. With many moves (a sample's radius growth moves every
  // proxy each step) the queries, which only read the tree, run on one
  // range of moved_ per thread; the candidates are then added in moved_
  // order, as on one thread.
  const std::size_t m = moved_.size();
  const int nq = threads_for(m * kQueryCostInLoopItems);
  const auto t_count = static_cast<std::size_t>(nq);
  thread_found_.resize(t_count);
  thread_found_end_.resize(t_count);
  // Thread t's share, moved_[m t / t_count, m (t + 1) / t_count): each
  // proxy's overlaps, sorted, in found[end[i-1], end[i]).
  auto query_share = [&](std::size_t t) {
    std::vector<Index>& found = thread_found_[t];
    std::vector<std::size_t>& end = thread_found_end_[t];
    found.clear();
    end.clear();
    for (std::size_t i = m * t / t_count; i < m * (t + 1) / t_count; ++i) {
      const std::size_t begin = found.size();
      bp_->query(moved_[i], found);
      std::sort(found.begin() + static_cast<std::ptrdiff_t>(begin), found.end());
      end.push_back(found.size());
    }
  };
  if (nq <= 1) {
    query_share(0);
  } else {
#pragma omp parallel num_threads(nq)
    query_share(thread_index());
  }
  for (std::size_t t = 0; t < t_count; ++t) {
    std::size_t begin = 0, i = m * t / t_count;
    for (const std::size_t e : thread_found_end_[t]) {
      const Index h = moved_[i++];
      for (std::size_t k = begin; k < e; ++k)
        if (thread_found_[t][k] != h) add_candidate(h, thread_found_[t][k]);
      begin = e;
    }
  }
  moved_.clear();
  if (need_compact_ || added_since_compact_ > (pp_.size() + pw_.size()) / kCompactFraction + kCompactMinAdded)
    compact_pairs();
}

// Drop pairs whose fat boxes no longer overlap (they cannot touch: a fat box
// contains its shape), bring the rest into memory order, erase the dropped
// pairs' keys. The list's front, up to *_sorted_, is in order from the last
// compaction and stays so when filtered; only the pairs added since are
// sorted, then merged in from the back: O(P + A log A) for P listed and A
// added pairs, in place but for the added ones. (It sorted the whole list
// and rebuilt the key set, O(P log P) with P random writes: at 10^5 discs
// too dear to run often, and between runs the added pairs, out of memory
// order, cost the contact pass a cache miss each.) The order is the one a
// full sort gives: the pairs are distinct, so there is one sorted order.
void World::compact_pairs() {
  ++profile_.compactions;
  std::visit(
      [this](auto& h) {
        auto keep = [this](auto& pairs, auto& hist, std::size_t& sorted, bool particle_pairs, auto proxy_a) {
          auto drop = [&](const Pair& p) {
            const Index ha = proxy_a(p), hb = shape_proxy_[static_cast<std::size_t>(p.b)];
            if (bp_->fat_overlap(ha, hb) && !(particle_pairs && excluded_.size() > 0 && excluded_.contains(pair_key(p.a, p.b))))
              return false;
            pair_set_.erase(pair_key(ha, hb));
            return true;
          };
          auto less = [](const Pair& x, const Pair& y) { return x.a != y.a ? x.a < y.a : x.b < y.b; };
          const std::size_t n = pairs.size();
          sorted = std::min(sorted, n);
          std::size_t w = 0;  // the sorted front, filtered in place
          for (std::size_t k = 0; k < sorted; ++k) {
            if (drop(pairs[k])) continue;
            pairs[w] = pairs[k];
            hist[w] = hist[k];
            ++w;
          }
          std::vector<std::size_t> added;  // the pairs kept of those added since, in order
          for (std::size_t k = sorted; k < n; ++k)
            if (!drop(pairs[k])) added.push_back(k);
          std::sort(added.begin(), added.end(), [&](std::size_t x, std::size_t y) { return less(pairs[x], pairs[y]); });
          std::decay_t<decltype(pairs)> ap;
          std::decay_t<decltype(hist)> ah;
          ap.reserve(added.size());
          ah.reserve(added.size());
          for (std::size_t k : added) {
            ap.push_back(pairs[k]);
            ah.push_back(hist[k]);
          }
          // Merge from the back: slot `out` is never left of the front's
          // next unread entry i, so nothing unread is written over.
          const std::size_t m = w + ap.size();
          std::size_t i = w, j = ap.size(), out = m;
          while (j > 0) {
            --out;
            if (i > 0 && less(ap[j - 1], pairs[i - 1])) {
              --i;
              pairs[out] = pairs[i];
              hist[out] = hist[i];
            } else {
              --j;
              pairs[out] = ap[j];
              hist[out] = ah[j];
            }
          }
          pairs.resize(m);
          hist.resize(m);
          sorted = m;
        };
        keep(pp_, h.pp, pp_sorted_, true, [this](const Pair& p) { return shape_proxy_[static_cast<std::size_t>(p.a)]; });
        keep(pw_, h.pw, pw_sorted_, false, [this](const Pair& p) { return wall_proxy_[static_cast<std::size_t>(p.a)]; });
      },
      hist_);
  added_since_compact_ = 0;
  need_compact_ = false;
}

}  // namespace sb
