// Determinism you can rely on (issue 16, deliverable 5).
//
//   1. The same case run twice gives bit-identical outputs at a fixed
//      thread count (1 and 2): every series.csv column but wall_s, and
//      summary.json but its wall-clock fields; and 3 threads give the
//      2-thread outputs.
//   2. Between 1 and 2 threads every series.csv column agrees within a
//      stated round-off bound.
//   3. The physics does not depend on the order the bodies are stored in,
//      on one thread and on two.
//
// What existed before this file, and is not repeated here:
//   tests/test_runs.cpp   Runs.SameCaseTwiceGivesBitIdenticalSeries: the
//                         compression case (120 discs, one thread) twice,
//                         series.csv without wall_s and the state hash.
//   tests/test_world.cpp  World.ThreadedStepsRepeatAndMatchOneThread: a
//                         bare world of 4,900 discs, 300 steps; two threads
//                         repeat bit for bit, positions within 1e-12 m of
//                         one thread's.
//   tests/test_order.cpp  Order.*: 50 discs (or 48 and 3 clumps) between
//                         fixed walls added in a shuffled order, one
//                         thread, 400 steps: positions, velocities, spins,
//                         forces and moments within 1e-10.
// Here: the biaxial case through its output files; the bound between
// thread counts column by column; and the storage order with what
// test_order leaves out: the angles, the forces on the walls (one of them
// moving), bonds, and the contact pass split over two threads.
#include "biaxial_fixture.h"
#include "cases/outputs/outputs_csv.h"
#include "cases/protocols/biaxial_run.h"
#include "core/world.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <numeric>
#include <random>
#include <string>
#include <utility>
#include <vector>

namespace fs = std::filesystem;
using namespace sb;
using namespace sb::cases;

namespace {

// core/threads.h, kMinItemsPerThreadedLoop: a loop over fewer
// items (contact pass: grain-grain candidate pairs; integrator: bodies)
// runs on one thread whatever WorldSettings::threads says.
constexpr Index kThreadedLoopItems = 4096;

// The sanitizer build (asan preset: SHEARBAND_SANITIZED=1) is slow, and
// slower still at the threaded steps when other work shares the two cores
// (up to ~15 ms a step, against ~2 ms on one thread): there the order
// scenes run 200 steps instead of 400, and the comparison between thread
// counts (a check of the numbers, not of memory) is skipped. Fewer steps
// only shrink the differences the bounds are about; the numbers quoted
// below are the release build's.
bool sanitized() {
  const char* v = std::getenv("SHEARBAND_SANITIZED");
  return v && std::string(v) == "1";
}

// ---- the biaxial case ------------------------------------------------------
//
// The fixture's random specimen of 001's grading (tests/biaxial_fixture.h)
// with Iwashita-Oda rolling resistance (the quick case's law), at 1,560
// grains. Sized around the contact pass's threshold on purpose: while the
// grains are expanded and consolidated they have about 3,600 grain-grain
// candidate pairs (2.3 a grain), below 4,096, so that pass runs on one
// thread whatever the setting; the membranes installed for the lateral
// stage (714 discs of 0.25 mm) bring about 800 grain-membrane pairs, and
// from then on (4,503 candidate pairs at the end) the pass runs on two
// threads when asked to. So a 2-thread run is the 1-thread run bit for bit
// through expansion and consolidation (the stages' reports are asserted
// equal), and the two can part only over the last 357 of the 1,159 steps
// (the lateral stage and the shear): that is the short run whose round-off
// the bound between thread counts is about. The bodies (2,274 with the
// membranes) stay below 4,096, so the integrator runs on one thread
// throughout, and a 2-thread series that differs at all from the 1-thread
// one shows that the contact pass ran on two threads (asserted). The same
// runs serve the bit-for-bit repeats at 2 threads: they repeat with the
// threaded pass in them. A specimen that splits the pass from the start
// (1,600 grains at the fixture's density and with its preparation do, over
// ~7,500 steps) ends with the threads' round-off amplified to the physics'
// own noise: measured, 1e-4 to 1e-1 of the columns' scales.
//
// To keep it to a fraction of a second per run: a generation box 3% wider
// and taller than the fixture's density (the expansion ends close to the
// confining stress, and consolidation takes 301 steps), 500 expansion
// steps, loose preparation tolerances checked every 25 steps, and shearing
// to 0.01% axial strain only. Not a specimen to read physics from; a run of
// the whole protocol, every stage and every output column, to check that
// it repeats.
constexpr int kGrains = 1560;

test::CaseText case_text() {
  // The fixture's density: 200 grains in 0.0155 m x 0.031 m.
  const double width = 1.03 * std::sqrt(0.0155 * 0.031 / 200.0 * kGrains / 2.0);
  return {.name = "determinism",
          .seed = 7,
          .count = kGrains,
          .width = width,
          .height = 2.0 * width,
          .law = "iwashita_oda",
          .contact = {"eta = 1e-5", "rolling_stiffness = \"bardet_huang\""},
          .membrane = {"eta = 0.0"},
          .expansion_steps = 500,
          .tolerance = 0.9,
          .unbalanced = 0.9,
          .axial_strain = 1e-4,
          .inertial_number = 1e-3,
          .record_every = 20,
          .energy = true,
          // Every statistics column of series.csv (z_mech, sliding, 000's
          // rolling and sliding counts, anisotropy), no per-state fields.
          .more = "[fields]\nnames = []\npeak = false\nend = false\nstatistics = true\n"};
}

const std::vector<std::string> kSets = {"preparation.check_every=25", "membrane.diameter=0.25e-3"};

struct CaseRun {
  CsvTable series;            // series.csv as written
  nlohmann::json summary;     // summary.json as written
  Index bodies = 0;           // at the end
  Index candidate_pairs = 0;  // at the end, grain-grain and grain-wall
};

// The case at `threads` threads; `copy` tells two runs of the same count
// apart. Runs are kept for the other tests of this process.
const CaseRun& run_at(int threads, int copy) {
  static std::map<std::pair<int, int>, CaseRun> runs;
  const auto key = std::make_pair(threads, copy);
  if (auto it = runs.find(key); it != runs.end()) return it->second;
  BiaxialCase c = test::load_case(test::biaxial_text(case_text()), kSets);
  // No case key sets the thread count (cases/input/case_common.cpp,
  // read_world): it is set on the loaded case, the way `shearband bench
  // --threads` sets it on its world. The expansion's world of its own
  // (DiscPreparation) takes the same settings.
  c.world.threads = threads;
  const fs::path dir = test::fresh_dir("determinism", std::to_string(threads) + "_" + std::to_string(copy));
  CaseRun r;
  {
    BiaxialRun run(c, {dir, true});
    run.run(nlohmann::json::object());
    r.bodies = run.world().bodies().size();
    r.candidate_pairs = run.world().candidate_pairs();
  }
  r.series = read_csv(dir / "series.csv");
  std::ifstream in(dir / "summary.json");
  r.summary = nlohmann::json::parse(in);
  fs::remove_all(dir);
  return runs[key] = std::move(r);
}

// summary.json without its wall-clock fields: "wall_s" (the run's time,
// cases/protocols/biaxial_run.cpp) and "seconds" (implicit_dashpots' solve
// time, biaxial_shear.cpp; absent here), wherever they are.
nlohmann::json without_wall_time(nlohmann::json j) {
  if (j.is_object()) {
    j.erase("wall_s");
    j.erase("seconds");
    for (auto& [k, v] : j.items()) v = without_wall_time(v);
  } else if (j.is_array()) {
    for (auto& v : j) v = without_wall_time(v);
  }
  return j;
}

constexpr const char* kWallTimeColumn = "wall_s";

// Two runs' outputs compared bit for bit.
void expect_same(const CaseRun& a, const CaseRun& b) {
  ASSERT_EQ(a.series.columns, b.series.columns);
  ASSERT_EQ(a.series.rows.size(), b.series.rows.size());
  ASSERT_GE(a.series.rows.size(), 10u);        // the shear, recorded every 20 steps
  ASSERT_GE(a.series.columns.size(), 40u);     // state, energy, *_pp, anisotropy, statistics
  ASSERT_TRUE(a.series.has(kWallTimeColumn));  // the one column skipped
  int compared = 0;
  for (std::size_t j = 0; j < a.series.columns.size(); ++j) {
    if (a.series.columns[j] == kWallTimeColumn) continue;
    ++compared;
    for (std::size_t i = 0; i < a.series.rows.size(); ++i) {
      // Bit patterns, not ==: a NaN must repeat too, and -0 is not 0.
      const auto x = std::bit_cast<std::uint64_t>(a.series.rows[i][j]);
      const auto y = std::bit_cast<std::uint64_t>(b.series.rows[i][j]);
      if (x != y) {
        ADD_FAILURE() << a.series.columns[j] << " differs first at row " << i << ": " << a.series.rows[i][j]
                      << " against " << b.series.rows[i][j];
        break;
      }
    }
  }
  EXPECT_EQ(compared + 1, static_cast<int>(a.series.columns.size()));
  // Every number of the summary (the peak, the stages' reports, the
  // energy ledger, the state hash of the final state...): JSON equality
  // compares the doubles with ==, and the file holds them exactly.
  const nlohmann::json sa = without_wall_time(a.summary), sb = without_wall_time(b.summary);
  EXPECT_TRUE(a.summary.contains("wall_s"));
  EXPECT_TRUE(sa.contains("state_hash"));
  EXPECT_TRUE(sa.contains("peak"));
  EXPECT_TRUE(sa == sb) << "summary.json differs (JSON patch from the first run to the second): "
                        << nlohmann::json::diff(sa, sb).dump(1);
}

// Runs twice at `threads` and compares the outputs bit for bit.
void expect_repeats(int threads) { expect_same(run_at(threads, 0), run_at(threads, 1)); }

// ---- storage order ---------------------------------------------------------

// One item of the scene: a disc, or a clump of two pebbles.
struct Item {
  Vec2 pos{0.0, 0.0};   // m
  Vec2 vel{0.0, 0.0};   // m/s
  double omega = 0.0;   // rad/s
  double radius = 0.0;  // m, of the disc or of each pebble
  bool clump = false;
};

constexpr double kPitch = 2.3e-3;  // m, grid of the items

// side x side items on a grid of 2.3 mm: discs of 1.15 to 1.25 mm radius
// (up to 0.2 mm of overlap with a neighbour at the start), one item in 11
// a clump of two 0.7 mm pebbles 0.9 mm apart; random velocities and spins.
std::vector<Item> grid_scene(int side) {
  std::mt19937_64 rng(31);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Item> items;
  for (int k = 0; k < side * side; ++k) {
    Item it;
    it.pos = Vec2((k % side + 0.5) * kPitch, (k / side + 0.5) * kPitch);
    it.vel = Vec2(u(rng) - 0.5, u(rng) - 0.5) * 0.1;
    it.omega = (u(rng) - 0.5) * 20.0;
    it.clump = k % 11 == 5;
    it.radius = it.clump ? 0.7e-3 : 1.15e-3 + 0.1e-3 * u(rng);
    items.push_back(it);
  }
  return items;
}

// Pairs of neighbouring discs (items) bonded together: a few short chains.
std::vector<std::pair<std::size_t, std::size_t>> bonded_items(const std::vector<Item>& items, int side) {
  std::vector<std::pair<std::size_t, std::size_t>> b;
  for (std::size_t k = 0; k + 1 < items.size(); ++k)
    if (k % 13 < 3 && static_cast<int>(k % static_cast<std::size_t>(side)) + 1 < side && !items[k].clump &&
        !items[k + 1].clump)
      b.emplace_back(k, k + 1);
  return b;
}

struct OrderedWorld {
  std::unique_ptr<World> world;
  std::vector<Index> body_of;  // item -> body
};

// The scene with its items added in `order`, the bonds added in item
// order with the shape indices that order gave them: a box of four walls,
// the top one moving down at 0.1 m/s, gravity, a linear law.
OrderedWorld build(const std::vector<Item>& items, int side, const std::vector<std::size_t>& order, int threads) {
  WorldSettings s;
  s.gravity = Vec2(0.0, -9.81);
  s.local_damping = 0.1;
  s.threads = threads;
  // Fixed, sqrt(m / k_n) / 16 for the lightest disc: the automatic step's
  // estimate sums per body in pair order, which the order changes too.
  s.dt = 2e-5;
  OrderedWorld o;
  o.world = std::make_unique<World>(s);
  World& w = *o.world;
  o.body_of.assign(items.size(), -1);
  for (const std::size_t i : order) {
    const Item& it = items[i];
    if (!it.clump) {
      DiscDef d;
      d.position = it.pos;
      d.velocity = it.vel;
      d.omega = it.omega;
      d.radius = it.radius;
      o.body_of[i] = w.add_disc(d);
    } else {
      BodyDef b;
      b.position = it.pos;
      b.velocity = it.vel;
      b.omega = it.omega;
      b.mass = 2.0 * disc_mass(it.radius, 2600.0, 1.0);
      b.inertia = b.mass * (0.45e-3 * 0.45e-3 + 0.5 * it.radius * it.radius);  // kg m^2, two pebbles 0.45 mm out
      o.body_of[i] = w.add_body(b);
      w.add_shape({o.body_of[i], Vec2(-0.45e-3, 0.0), it.radius, 0});
      w.add_shape({o.body_of[i], Vec2(0.45e-3, 0.0), it.radius, 0});
    }
  }
  const double l = side * kPitch;
  w.add_wall({Vec2(0, 0), Vec2(l, 0), Vec2(0, 0), 0});
  w.add_wall({Vec2(l, 0), Vec2(l, l), Vec2(0, 0), 0});
  w.add_wall({Vec2(l, l), Vec2(0, l), Vec2(0.0, -0.1), 0});  // m/s, pressing down
  w.add_wall({Vec2(0, l), Vec2(0, 0), Vec2(0, 0), 0});
  LinearLaw::Params p;
  p.normal = {1e5, 0.1, 0.0, true};
  p.tangential = {1e5, 0.0, 0.0, 0.5};
  w.set_law(LawTable<LinearLaw>(1, p));
  for (const auto& [i, j] : bonded_items(items, side)) {
    BondDef b;
    b.a = w.bodies().first_shape[static_cast<std::size_t>(o.body_of[i])];
    b.b = w.bodies().first_shape[static_cast<std::size_t>(o.body_of[j])];
    b.kn = 1e5;
    b.ks = 1e5;
    w.add_bond(b);
  }
  return o;
}

// Largest differences item for item between two runs of the scene,
// relative to the scale of each quantity in run a: positions to the box
// side, angles, spins and the walls' forces to their largest magnitude.
struct Worst {
  double pos = 0.0, angle = 0.0, omega = 0.0, wall_force = 0.0;
};

Worst compare(const OrderedWorld& a, const OrderedWorld& b, double box) {
  const Bodies& A = a.world->bodies();
  const Bodies& B = b.world->bodies();
  double amax = 0.0, wmax = 0.0, fmax = 0.0;
  for (Index i = 0; i < A.size(); ++i) {
    amax = std::max(amax, std::fabs(A.angle[i]));
    wmax = std::max(wmax, std::fabs(A.omega[i]));
  }
  const Walls& WA = a.world->walls();
  const Walls& WB = b.world->walls();
  for (Index k = 0; k < WA.size(); ++k) fmax = std::max(fmax, WA.force[k].norm());
  Worst w;
  for (std::size_t i = 0; i < a.body_of.size(); ++i) {
    const auto ia = static_cast<std::size_t>(a.body_of[i]), ib = static_cast<std::size_t>(b.body_of[i]);
    w.pos = std::max(w.pos, (A.pos[ia] - B.pos[ib]).norm() / box);
    w.angle = std::max(w.angle, std::fabs(A.angle[ia] - B.angle[ib]) / amax);
    w.omega = std::max(w.omega, std::fabs(A.omega[ia] - B.omega[ib]) / wmax);
  }
  for (Index k = 0; k < WA.size(); ++k)
    w.wall_force = std::max(w.wall_force, (WA.force[k] - WB.force[k]).norm() / fmax);
  return w;
}

// 40 x 40 items (1,600 bodies, 1,746 shapes, 295 bonds): about 6,000
// candidate pairs (5,329 after the 400 steps), so the contact pass runs on two threads when
// asked; 1,600 bodies keep the integrator on one.
//
// 400 steps of 20 us (8 ms): the discs have collided with their
// neighbours, spun, and the top wall has pressed 0.8 mm into the packing.
// The bound: the runs start from the same state and differ only in the
// order of each body's force and moment sums (pairs are sorted by shape
// index, World::compact_pairs, and the shape indices follow the storage
// order) and, on two threads, in which thread's buffer a pair is summed:
// round-off of ~1e-16 a step, which the collisions amplify. Measured
// (g++ 12, release), worst over the bodies and walls, either thread count,
// reversed or shuffled: positions 8e-15 of the box side, angles 7e-13 and
// spins 4e-12 of their largest, wall forces 1e-13 of the largest. 1e-10,
// as in test_order.cpp, leaves 25 times that for other compilers; a
// pairing that depends on the order (a contact missed or counted twice, a
// bond on the wrong shape, a wall's force summed from the wrong pairs)
// differs at order 1e-3 and more.
constexpr int kSide = 40;
int order_steps() {
  return sanitized() ? 200 : 400;
}
constexpr double kOrderBound = 1e-10;

void expect_same(const Worst& w) {
  EXPECT_LT(w.pos, kOrderBound);
  EXPECT_LT(w.angle, kOrderBound);
  EXPECT_LT(w.omega, kOrderBound);
  EXPECT_LT(w.wall_force, kOrderBound);
}

void print(const char* what, const Worst& w) {
  std::printf("%s: worst relative difference: position %.3g angle %.3g spin %.3g wall force %.3g\n", what, w.pos,
              w.angle, w.omega, w.wall_force);
}

// The scene in storage order and in the `others` orders, `threads`
// threads each: the same run body for body.
void expect_order_free(int threads, const std::vector<std::vector<std::size_t>>& others,
                       OrderedWorld* storage_order = nullptr) {
  const std::vector<Item> items = grid_scene(kSide);
  std::vector<std::size_t> order(items.size());
  std::iota(order.begin(), order.end(), 0);
  OrderedWorld a = build(items, kSide, order, threads);
  a.world->run(order_steps());
  const World::ContactCounts n = a.world->count_contacts();
  // Grain-wall candidates: only the outer items reach a wall, at most two
  // shapes each.
  EXPECT_GT(a.world->candidate_pairs(), kThreadedLoopItems + 4 * kSide * 2);
  EXPECT_LT(a.world->bodies().size(), kThreadedLoopItems);
  EXPECT_GT(n.particle_particle, 2000);
  EXPECT_GT(n.particle_wall, 4 * kSide / 2);
  EXPECT_GT(a.world->bonds().size(), 250);
  std::printf("%d thread(s): %lld candidate pairs, %lld grain-grain and %lld grain-wall contacts after %d steps\n",
              threads, static_cast<long long>(a.world->candidate_pairs()), static_cast<long long>(n.particle_particle),
              static_cast<long long>(n.particle_wall), order_steps());
  const double box = kSide * kPitch;
  for (const auto& other : others) {
    ASSERT_EQ(other.size(), order.size());
    EXPECT_NE(other, order);
    OrderedWorld b = build(items, kSide, other, threads);
    b.world->run(order_steps());
    const Worst w = compare(a, b, box);
    print((std::to_string(threads) + " thread(s), another order").c_str(), w);
    expect_same(w);
  }
  if (storage_order) *storage_order = std::move(a);
}

std::vector<std::size_t> reversed_order(std::size_t n) {
  std::vector<std::size_t> o(n);
  std::iota(o.rbegin(), o.rend(), 0);
  return o;
}

std::vector<std::size_t> shuffled_order(std::size_t n) {
  std::vector<std::size_t> o(n);
  std::iota(o.begin(), o.end(), 0);
  std::shuffle(o.begin(), o.end(), std::mt19937_64(17));
  return o;
}

}  // namespace

TEST(Determinism, SameCaseTwiceIsBitIdenticalOnOneThread) {
  expect_repeats(1);
}

TEST(Determinism, SameCaseTwiceIsBitIdenticalOnTwoThreads) {
  expect_repeats(2);
}

// Three threads against two: the same outputs, bit for bit. The threaded
// contact pass and the dissipation binning cut their work in parts set by
// the data, not by the threads (core/world_contacts.cpp,
// analysis/dissipation_binning.h). That the two-thread run is not the
// one-thread one is asserted below (OneAndTwoThreads...).
TEST(Determinism, ThreeThreadsGiveTheTwoThreadRunBitForBit) {
  expect_same(run_at(3, 0), run_at(2, 0));
}

// One thread against two, every series.csv column but wall_s: the largest
// difference over the rows within kThreadBound of the column's largest
// magnitude in the one-thread run (a column of zeros: equal).
//
// The run: 1,159 steps, of which the contact pass can split only over the
// last 357 (the lateral stage's 76 and the shear's 281; before, fewer than
// 4,096 pairs, and the stages' reports are asserted equal). The two-thread
// pass sums each thread's force and moment buffers into the bodies in
// thread order, so a body's force differs from the one-thread sum by an ulp
// or so (1e-16 relative) a step, which the contacts then amplify (roughly
// tenfold every 200 steps in a dense packing, test_order.cpp): ~1e-14
// expected after 357 steps. Measured (g++ 12, release and asan builds
// alike), relative to each column's scale: 3.3e-12 a_t, 2.1e-12 sxy and
// sxy_pp, 5.8e-13 mobilisation_mean, 5.5e-13 a_n, 4e-13 q, stress_ratio
// and stress_ratio_sff, 2.9e-13 unbalanced_ratio, 1.8e-13 lateral_strain,
// 1.2e-13 volumetric_strain, 1e-13 D_roll; 4e-14 or less the other
// stresses, the energies, porosity, void ratio and inertial number; step,
// time, axial_strain, the side pressure and every count (coordination,
// z_mech, sliding_fraction, n_rolling, n_sliding, their ratio) equal. The
// columns that pass near zero (sxy, a_t, the strains) show the most
// relative to their own largest value. (Before the broadphase added new
// pairs in handle order, the same run gave up to 8e-13: the figures move
// by a few times with any change of the pair order.) The bound, 1e-9,
// leaves a factor of 300 over the worst column for other compilers, pair
// orders and a few more steps of amplification; a defect of the threaded
// pass (a pair skipped or summed twice at a chunk's edge, a buffer not
// cleared, a race) changes a contact force by its whole size: one
// contact of ~100 N among ~2,500 moves the average stress by ~4e-4 of its
// value at once. A count would differ by one contact (1/800 of n_sliding)
// only if round-off tipped a contact across a threshold: none did here,
// and such a contact would have to sit within ~1e-13 of it.
constexpr double kThreadBound = 1e-9;

TEST(Determinism, OneAndTwoThreadsAgreeToRoundOffOnEverySeriesColumn) {
  // A check of the numbers, not of memory: the sanitizer build runs the
  // threaded pass in SameCaseTwiceIsBitIdenticalOnTwoThreads.
  if (sanitized()) GTEST_SKIP() << "round-off between thread counts: checked in the release build";
  const CaseRun& one = run_at(1, 0);
  const CaseRun& two = run_at(2, 0);
  for (const char* stage : {"expansion", "consolidation"})
    EXPECT_EQ(one.summary["stages"][stage], two.summary["stages"][stage])
        << stage
        << ": more than 4,096 grain-grain pairs before the membranes? The thread counts part earlier "
           "than this test's bound assumes";
  ASSERT_EQ(one.series.columns, two.series.columns);
  ASSERT_EQ(one.series.rows.size(), two.series.rows.size());
  EXPECT_LT(one.bodies, kThreadedLoopItems);
  EXPECT_GT(one.candidate_pairs, kThreadedLoopItems);
  const auto steps = [](const CaseRun& r, const char* stage) {
    return r.summary["stages"][stage]["steps"].get<std::int64_t>();
  };
  std::printf(
      "steps: expansion %lld, consolidation %lld, lateral %lld, shear %lld, total %lld; at the end %lld bodies, "
      "%lld candidate pairs\n",
      static_cast<long long>(steps(one, "expansion")), static_cast<long long>(steps(one, "consolidation")),
      static_cast<long long>(steps(one, "lateral")),
      static_cast<long long>(one.summary["shear_steps"].get<std::int64_t>()),
      static_cast<long long>(one.summary["steps"].get<std::int64_t>()), static_cast<long long>(one.bodies),
      static_cast<long long>(one.candidate_pairs));
  bool differs = false;
  for (std::size_t j = 0; j < one.series.columns.size(); ++j) {
    const std::string& name = one.series.columns[j];
    if (name == kWallTimeColumn) continue;
    double scale = 0.0, diff = 0.0;
    for (std::size_t i = 0; i < one.series.rows.size(); ++i) {
      scale = std::max(scale, std::fabs(one.series.rows[i][j]));
      diff = std::max(diff, std::fabs(one.series.rows[i][j] - two.series.rows[i][j]));
    }
    differs = differs || diff > 0.0;
    std::printf("%-24s scale %-11.4g max |1 - 2 threads| %-11.4g relative %.3g\n", name.c_str(), scale, diff,
                scale > 0.0 ? diff / scale : 0.0);
    EXPECT_LE(diff, kThreadBound * scale) << name;
  }
  EXPECT_TRUE(differs)
      << "the 2-thread series is the 1-thread one bit for bit: the contact pass never ran on two threads";
}

// Reversed and shuffled, one thread.
TEST(Determinism, StorageOrderDoesNotChangeTheRunOnOneThread) {
  const std::size_t n = static_cast<std::size_t>(kSide * kSide);
  expect_order_free(1, {reversed_order(n), shuffled_order(n)});
}

// Shuffled, two threads: the permutation also moves pairs from one
// thread's chunk to the other's. The two-thread run differs from the
// one-thread run (by round-off): its contact pass was split.
TEST(Determinism, StorageOrderDoesNotChangeTheRunOnTwoThreads) {
  const std::size_t n = static_cast<std::size_t>(kSide * kSide);
  OrderedWorld two;
  expect_order_free(2, {shuffled_order(n)}, &two);
  OrderedWorld one;
  expect_order_free(1, {}, &one);
  const Worst w = compare(one, two, kSide * kPitch);
  print("2 threads against 1, storage order", w);
  EXPECT_GT(w.pos + w.angle + w.omega + w.wall_force, 0.0) << "the contact pass never ran on two threads";
  expect_same(w);
}
