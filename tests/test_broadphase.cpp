// The Box2D wrapper and the world's pair lists find exactly the pairs that
// brute force finds.
#include "core/broadphase.h"
#include "core/world.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>
#include <utility>

using namespace sb;

TEST(Broadphase, FatBoxIsTightBoxPlusSkin) {
  Broadphase bp(1e-4, Vec2(0.0, 0.0));
  const Index h = bp.add({Vec2(0.01, 0.02), Vec2(0.012, 0.021)}, 7);
  const Aabb f = bp.fat_box(h);
  // Floats in tree units (0.1 unit = 1e-4 m): about 2e-9 m of rounding here.
  EXPECT_NEAR(f.lo.x(), 0.01 - 1e-4, 1e-8);
  EXPECT_NEAR(f.hi.y(), 0.021 + 1e-4, 1e-8);
  EXPECT_LE(f.lo.x(), 0.01 - 1e-4 * (1 - 1e-4));  // never less than the skin
  EXPECT_GE(f.hi.y(), 0.021 + 1e-4 * (1 - 1e-4));
  EXPECT_FALSE(bp.left_fat_box(h, {Vec2(0.01 + 5e-5, 0.02), Vec2(0.012 + 5e-5, 0.021)}));
  EXPECT_TRUE(bp.left_fat_box(h, {Vec2(0.01 + 2e-4, 0.02), Vec2(0.012 + 2e-4, 0.021)}));
}

TEST(Broadphase, QueryMatchesBruteForceFatOverlaps) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double skin = 0.002;
  Broadphase bp(skin, Vec2(-0.1, -0.1));
  std::vector<Aabb> tight;
  for (int i = 0; i < 400; ++i) {
    const Vec2 c(u(rng) * 0.3, u(rng) * 0.3);
    const double r = 0.004 + 0.006 * u(rng);
    tight.push_back({c - Vec2(r, r), c + Vec2(r, r)});
    bp.add(tight.back(), i);
  }
  for (int round = 0; round < 20; ++round) {
    for (int i = 0; i < 400; ++i) {
      const Vec2 d((u(rng) - 0.5) * 0.004, (u(rng) - 0.5) * 0.004);
      tight[i].lo += d;
      tight[i].hi += d;
      if (bp.left_fat_box(i, tight[i])) bp.move(i, tight[i]);
      // Invariant: the fat box always contains the tight box.
      const Aabb f = bp.fat_box(i);
      ASSERT_LE(f.lo.x(), tight[i].lo.x());
      ASSERT_GE(f.hi.y(), tight[i].hi.y());
    }
    for (int i = 0; i < 400; i += 37) {
      std::vector<Index> got;
      bp.query(i, got);
      std::sort(got.begin(), got.end());
      std::vector<Index> want;
      for (int j = 0; j < 400; ++j)
        if (bp.fat_overlap(i, j)) want.push_back(j);
      EXPECT_EQ(got, want);
    }
  }
}

// Random polydisperse discs and a few walls, jittered by hand many times:
// after every move the contacts the world evaluates are exactly the
// overlapping pairs of an O(N^2) search. At `threads` threads; with two,
// a round's queries (most of the 300 proxies move, far above the few
// dozen at which they are split, world_broadphase.cpp) run on both.
static void expect_contacts_equal_brute_force_after_many_moves(int threads) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  WorldSettings s;
  s.threads = threads;
  s.max_overlap_ratio = 3.0;  // the jitter makes deep overlaps; they are fine here
  s.max_move_ratio = 1e9;
  s.dt = 1e-9;                // forces must not move anything between checks
  World w(s);
  const int n = 300;
  for (int i = 0; i < n; ++i) {
    DiscDef d;
    d.radius = 0.62e-3 + 0.36e-3 * u(rng);
    d.position = Vec2(u(rng) * 0.03, u(rng) * 0.03);
    w.add_disc(d);
  }
  w.add_wall({Vec2(0.0, 0.0), Vec2(0.03, 0.0), Vec2(0.0, 0.0), 0});
  w.add_wall({Vec2(0.0, 0.0), Vec2(0.0, 0.03), Vec2(0.0, 0.0), 0});
  w.add_wall({Vec2(0.01, 0.015), Vec2(0.02, 0.025), Vec2(0.0, 0.0), 0});
  LinearLaw::Params p{{1e-3, 0.0, 0.0, true}, {1e-3, 0.0, 0.0, 0.5}, {}};
  w.set_law(LawTable<LinearLaw>(1, p));

  for (int round = 0; round < 60; ++round) {
    auto& pos = w.bodies().pos;
    for (int i = 0; i < n; ++i) pos[i] += Vec2((u(rng) - 0.5) * 6e-4, (u(rng) - 0.5) * 6e-4);
    if (round % 10 == 5)  // now and then a large jump
      for (int i = 0; i < n; i += 7) pos[i] = Vec2(u(rng) * 0.03, u(rng) * 0.03);
    w.sync_shapes();
    w.walls().p0[2] += Vec2(1e-4, 0.0);  // a wall moves too
    w.walls().p1[2] += Vec2(1e-4, 0.0);

    std::set<std::pair<Index, Index>> want;
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j) {
        const double rs = w.shapes().radius[i] + w.shapes().radius[j];
        if ((pos[j] - pos[i]).squaredNorm() < rs * rs) want.insert({i, j});
      }
    for (int k = 0; k < 3; ++k)
      for (int i = 0; i < n; ++i) {
        const Vec2 q = closest_point_on_segment(w.walls().p0[k], w.walls().p1[k], pos[i]);
        if ((pos[i] - q).squaredNorm() < w.shapes().radius[i] * w.shapes().radius[i]) want.insert({-k - 1, i});
      }
    w.record_contacts_next_step();
    w.step();
    std::set<std::pair<Index, Index>> got;
    for (const ContactRecord& c : w.recorded_contacts()) got.insert({c.a, c.b});
    ASSERT_EQ(got, want) << "round " << round;
  }
  EXPECT_GT(w.profile().proxies_moved, 60 * 64);  // rounds x the moves at which the queries are split
}

TEST(Broadphase, WorldContactsEqualBruteForceAfterManyMoves) { expect_contacts_equal_brute_force_after_many_moves(1); }

TEST(Broadphase, WorldContactsEqualBruteForceAfterManyMovesQueriedOnTwoThreads) {
  expect_contacts_equal_brute_force_after_many_moves(2);
}

// A wall disabled before the first step is out of the tree from the start:
// nothing touches it, and the rest pairs as usual.
TEST(Broadphase, WallDisabledBeforeTheFirstStepTouchesNothing) {
  World w;
  DiscDef d;
  d.radius = 1e-3;
  d.position = Vec2(0.0, 0.9e-3);  // overlaps both walls below
  w.add_disc(d);
  const Index off = w.add_wall({Vec2(-0.01, 0.0), Vec2(0.01, 0.0), Vec2(0, 0), 0});
  w.add_wall({Vec2(-0.01, 0.0), Vec2(0.01, 0.0), Vec2(0, 0), 0});
  LinearLaw::Params p{{1e6, 0.0, 0.0, true}, {1e6, 0.0, 0.0, 0.5}, {}};
  w.set_law(LawTable<LinearLaw>(1, p));
  w.disable_wall(off);
  w.record_contacts_next_step();
  w.step();
  ASSERT_EQ(w.recorded_contacts().size(), 1u);
  EXPECT_EQ(w.recorded_contacts()[0].a, -2);  // the active wall (index 1)
  EXPECT_EQ(w.walls().force[static_cast<std::size_t>(off)], Vec2(0.0, 0.0));
}
