// The engine's step against analytic solutions and conservation laws.
#include "core/world.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <utility>
#include <vector>

using namespace sb;

namespace {

LinearLaw::Params linear(double kn, double ks, double mu, double beta_n = 0.0, double beta_s = 0.0) {
  LinearLaw::Params p;
  p.normal = {kn, beta_n, 0.0, true};
  p.tangential = {ks, beta_s, 0.0, mu};
  return p;
}

}  // namespace

// Two equal discs collide head on. For a linear spring-dashpot with
// damping ratio beta and effective mass m* = m/2 the overlap obeys
// m* x'' + c x' + k x = 0 while x > 0, so (textbook, e.g. Schwager & Poschel
// 2007 for the case without the no-tension cap)
//   contact duration  t_c = pi / (w0 sqrt(1 - beta^2)),  w0 = sqrt(k/m*)
//   restitution       e   = exp(-beta pi / sqrt(1 - beta^2)).
TEST(World, TwoDiscImpactMatchesLinearSpringDashpot) {
  for (double beta : {0.0, 0.05, 0.3}) {
    WorldSettings s;
    s.dt = 0.0;
    s.dt_safety = 0.02;  // ~300 steps per contact
    World w(s);
    const double r = 1e-3, v0 = 0.1;
    DiscDef d;
    d.radius = r;
    d.position = Vec2(-r - 1e-5, 0.0);
    d.velocity = Vec2(v0, 0.0);
    w.add_disc(d);
    d.position = Vec2(r + 1e-5, 0.0);
    d.velocity = Vec2(-v0, 0.0);
    w.add_disc(d);
    auto p = linear(1e6, 1e6, 0.0, beta);
    p.normal.no_tension = false;
    w.set_law(LawTable<LinearLaw>(1, p));
    const double m = w.bodies().mass[0];
    const double w0 = std::sqrt(1e6 / (0.5 * m));
    const double tc = kPi / (w0 * std::sqrt(1.0 - beta * beta));
    const double e = std::exp(-beta * kPi / std::sqrt(1.0 - beta * beta));

    // Time in contact: first and last step with overlap, interpolated.
    double t_in = -1.0, t_out = -1.0;
    double gap_prev = (w.bodies().pos[1] - w.bodies().pos[0]).norm() - 2 * r;
    double t_prev = 0.0;
    for (int i = 0; i < 200000 && t_out < 0.0; ++i) {
      w.step();
      const double gap = (w.bodies().pos[1] - w.bodies().pos[0]).norm() - 2 * r;
      if (gap_prev >= 0.0 && gap < 0.0) t_in = t_prev + (w.time() - t_prev) * gap_prev / (gap_prev - gap);
      if (gap_prev < 0.0 && gap >= 0.0) t_out = t_prev + (w.time() - t_prev) * (-gap_prev) / (gap - gap_prev);
      gap_prev = gap;
      t_prev = w.time();
    }
    ASSERT_GT(t_in, 0.0);
    ASSERT_GT(t_out, 0.0);
    EXPECT_NEAR((t_out - t_in) / tc, 1.0, 0.01) << "beta " << beta;
    const double v_rel = w.bodies().vel[1].x() - w.bodies().vel[0].x();
    EXPECT_NEAR(v_rel / (2 * v0), e, 0.01 * e) << "beta " << beta;
  }
}

// A disc launched sliding without spin on a rough floor: friction slows it
// and spins it up until v = omega r. With I = m r^2 / 2, momentum about the
// contact point is conserved: m v0 = m v + I v / r, so v = 2 v0 / 3.
TEST(World, SlidingDiscReachesRollingAtTwoThirdsSpeed) {
  WorldSettings s;
  s.gravity = Vec2(0.0, -9.81);
  s.dt_safety = 0.2;
  World w(s);
  const double r = 5e-3, v0 = 0.5, kn = 1e6;
  DiscDef d;
  d.radius = r;
  d.velocity = Vec2(v0, 0.0);
  d.density = 2600.0;
  const double m = disc_mass(r, d.density, 1.0);
  d.position = Vec2(0.0, r - m * 9.81 / kn);  // resting overlap
  w.add_disc(d);
  w.add_wall({Vec2(-1.0, 0.0), Vec2(10.0, 0.0), Vec2(0.0, 0.0), 0});
  w.set_law(LawTable<LinearLaw>(1, linear(kn, kn, 0.3, 0.3, 0.0)));
  // Sliding lasts v0 / (3 mu g) ~ 57 ms; run well past it.
  while (w.time() < 0.3) w.step();
  const double v = w.bodies().vel[0].x();
  EXPECT_NEAR(v / v0, 2.0 / 3.0, 0.01 * 2.0 / 3.0);
  EXPECT_NEAR(-w.bodies().omega[0] * r / v, 1.0, 0.01);  // rolling: v = -omega r (CCW+)
}

// Undamped, frictionless discs in a box of walls: E_kin + E_elastic is
// conserved by the symplectic leapfrog to O(dt^2) while contacts form and
// break; the bound asserted is 1e-3 of the initial energy over 1e5 steps.
// The step is fixed (a leapfrog whose step changes is not symplectic):
// 0.02 sqrt(m/k) for the lightest disc: a contact starting between steps
// costs up to ~(k dt^2/m) of the energy of a collision, with random sign.
TEST(World, UndampedFrictionlessAssemblyConservesEnergy) {
  WorldSettings s;
  s.dt = 0.02 * std::sqrt(disc_mass(0.7e-3, 2600.0, 1.0) / 1e5);
  World w(s);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double L = 0.02;
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j) {
      DiscDef d;
      d.radius = 0.7e-3 + 0.2e-3 * u(rng);
      d.position = Vec2((i + 0.5) * L / 10, (j + 0.5) * L / 10);
      d.velocity = Vec2(u(rng) - 0.5, u(rng) - 0.5);
      w.add_disc(d);
    }
  w.add_wall({Vec2(0, 0), Vec2(L, 0), Vec2(0, 0), 0});
  w.add_wall({Vec2(L, 0), Vec2(L, L), Vec2(0, 0), 0});
  w.add_wall({Vec2(L, L), Vec2(0, L), Vec2(0, 0), 0});
  w.add_wall({Vec2(0, L), Vec2(0, 0), Vec2(0, 0), 0});
  w.set_law(LawTable<LinearLaw>(1, linear(1e5, 1e5, 0.0)));
  auto energy_of_step = [&]() {
    // E at time t_n: springs at x_n, kinetic at v_n = (v_{n-1/2} + v_{n+1/2}) / 2.
    const double pe = w.elastic_energy();
    const std::vector<Vec2> v0 = w.bodies().vel;
    w.step();
    double ke = 0.0;
    for (std::size_t i = 0; i < v0.size(); ++i)
      ke += 0.5 * w.bodies().mass[i] * (0.5 * (v0[i] + w.bodies().vel[i])).squaredNorm();
    return pe + ke;
  };
  const double e0 = energy_of_step();
  double worst = 0.0;
  int contacts_seen = 0;
  for (int i = 1; i < 100000; ++i) {
    const double e = energy_of_step();
    worst = std::max(worst, std::fabs(e - e0));
    if (i % 1000 == 0) contacts_seen += w.count_contacts().particle_particle;
  }
  EXPECT_GT(contacts_seen, 0);
  EXPECT_LT(worst / e0, 1e-3);
  RecordProperty("worst_relative_energy_error", std::to_string(worst / e0));
}

// Objectivity: a contacting pair turned rigidly (prescribed velocities of a
// rigid rotation, re-set every step) keeps its tangential force; the force
// vector turns with the pair.
TEST(World, RigidRotationOfAPairKeepsTheTangentialForce) {
  WorldSettings s;
  s.dt = 1e-7;
  World w(s);
  const double r = 1e-3, ov = 1e-5;
  DiscDef d;
  d.radius = r;
  d.fixed = kDofAll;  // kinematic: velocities prescribed
  d.position = Vec2(-(r - ov / 2), 0.0);
  w.add_disc(d);
  d.position = Vec2(r - ov / 2, 0.0);
  w.add_disc(d);
  w.set_law(LawTable<LinearLaw>(1, linear(1e6, 1e6, 0.5)));
  // Build up a tangential spring force by shearing B along +y.
  w.bodies().vel[1] = Vec2(0.0, 0.01);
  for (int i = 0; i < 20; ++i) w.step();
  w.bodies().vel[1] = Vec2(0.0, 0.0);
  w.record_contacts_next_step();
  w.step();
  ASSERT_EQ(w.recorded_contacts().size(), 1u);
  const double ft0 = w.recorded_contacts()[0].ft;
  ASSERT_LT(ft0, -1e-3);  // resists B's motion along +y = +t
  // Rigid rotation about the midpoint at Omega, through a quarter turn.
  const double omega = 50.0;
  const int steps = static_cast<int>(0.5 * kPi / omega / s.dt);
  for (int i = 0; i < steps; ++i) {
    const Vec2 mid = 0.5 * (w.bodies().pos[0] + w.bodies().pos[1]);
    for (int b = 0; b < 2; ++b) {
      w.bodies().vel[b] = cross(omega, Vec2(w.bodies().pos[b] - mid));
      w.bodies().omega[b] = omega;
    }
    if (i == steps - 1) w.record_contacts_next_step();
    w.step();
  }
  ASSERT_EQ(w.recorded_contacts().size(), 1u);
  const ContactRecord& c = w.recorded_contacts()[0];
  EXPECT_NEAR(c.ft / ft0, 1.0, 1e-9);
  EXPECT_NEAR(std::fabs(c.normal.y()), 1.0, 1e-3);  // the pair now stands vertical
}

TEST(World, BadInputIsRejectedWithANamedError) {
  World w;
  DiscDef d;
  d.radius = -1.0;
  try {
    w.add_disc(d);
    FAIL() << "negative radius accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("radius must be > 0"), std::string::npos) << e.what();
  }
  BodyDef b;
  b.mass = 0.0;
  b.inertia = 1.0;
  EXPECT_THROW(w.add_body(b), InputError);
  EXPECT_THROW(w.set_law(LawTable<LinearLaw>(1, linear(-1.0, 1.0, 0.5))), InputError);
  try {
    w.set_law(LawTable<LinearLaw>(1, linear(1.0, 1.0, -0.1)));
    FAIL() << "negative friction accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("friction must be >= 0"), std::string::npos) << e.what();
  }
  EXPECT_THROW(World(WorldSettings{.thickness = 0.0}), InputError);
}

TEST(World, InstabilityStopsWithADiagnosis) {
  {  // a fixed step above the critical one
    WorldSettings s;
    s.dt = 1e-3;
    World w(s);
    DiscDef d;
    d.radius = 1e-3;
    w.add_disc(d);
    d.position = Vec2(1.9e-3, 0.0);
    w.add_disc(d);
    w.set_law(LawTable<LinearLaw>(1, linear(1e7, 1e7, 0.5)));
    try {
      w.step();
      FAIL() << "dt above the critical step accepted";
    } catch (const InstabilityError& e) {
      EXPECT_NE(std::string(e.what()).find("exceeds the critical time step"), std::string::npos) << e.what();
    }
  }
  {  // a NaN in the state names the body
    World w;
    DiscDef d;
    d.radius = 1e-3;
    w.add_disc(d);
    d.position = Vec2(0.1, 0.0);
    w.add_disc(d);
    w.set_law(LawTable<LinearLaw>(1, linear(1e7, 1e7, 0.5)));
    w.step();
    w.bodies().vel[1].x() = std::nan("");
    try {
      w.step();
      FAIL() << "NaN accepted";
    } catch (const InstabilityError& e) {
      EXPECT_NE(std::string(e.what()).find("body 1"), std::string::npos) << e.what();
    }
  }
  {  // an explosion (a disc thrown at 1 km/s into another) is caught
    World w;
    DiscDef d;
    d.radius = 1e-3;
    d.velocity = Vec2(1000.0, 0.0);
    w.add_disc(d);
    d.velocity = Vec2(0.0, 0.0);
    d.position = Vec2(2.5e-3, 0.0);
    w.add_disc(d);
    w.set_law(LawTable<LinearLaw>(1, linear(1e7, 1e7, 0.5)));
    EXPECT_THROW(w.run(1000), InstabilityError);
  }
}

// Threads: a run with two threads repeats itself bit for bit, and agrees
// with the one-thread run to round-off (the force sums are added in
// another order).
TEST(World, ThreadedStepsRepeatAndMatchOneThread) {
  auto run = [](int threads) {
    WorldSettings s;
    s.threads = threads;
    s.local_damping = 0.3;
    auto w = std::make_unique<World>(s);
    std::mt19937_64 rng(9);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const int n = 70;  // 70 x 70 discs, ~4,900: enough pairs for the threaded loops
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        DiscDef d;
        d.radius = 1.0e-3 * (0.9 + 0.2 * u(rng));
        d.position = Vec2(i * 1.95e-3, j * 1.95e-3);
        d.velocity = Vec2(u(rng) - 0.5, u(rng) - 0.5) * 0.01;
        w->add_disc(d);
      }
    LinearLaw::Params p;
    p.normal = {1e6, 0.1, 0.0, true};
    p.tangential = {1e6, 0.0, 0.0, 0.5};
    w->set_law(LawTable<LinearLaw>(1, p));
    w->track_work(true);
    w->run(300);
    return w;
  };
  const auto one = run(1), two = run(2), again = run(2);
  ASSERT_GT(one->candidate_pairs(), 4096);
  double worst = 0.0;
  for (Index i = 0; i < one->bodies().size(); ++i) {
    EXPECT_EQ(two->bodies().pos[i], again->bodies().pos[i]);
    EXPECT_EQ(two->bodies().omega[i], again->bodies().omega[i]);
    worst = std::max(worst, (two->bodies().pos[i] - one->bodies().pos[i]).norm());
  }
  EXPECT_LT(worst, 1e-12);  // m: round-off over 300 steps, far below the 1e-3 m radii
  EXPECT_NEAR(two->step_work().kinetic, one->step_work().kinetic, 1e-9 * one->step_work().kinetic);
}

// A 70 x 70 grid of discs (~4,900, enough pairs for the threaded loops),
// each moving and turning at random, pressed on by four walls, each wall
// touching a whole row or column: the left column lies in the first
// chunk's bodies of a threaded contact pass, the right one in the last
// chunk's, the top and bottom rows in every chunk's.
constexpr int kGridSide = 70;
std::unique_ptr<World> pressed_grid(const WorldSettings& s) {
  constexpr double spacing = 1.95e-3;  // m
  constexpr double inset = 0.88e-3;    // m, wall to the centres of its row (radii 0.9-1.1 mm)
  auto w = std::make_unique<World>(s);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < kGridSide; ++i)
    for (int j = 0; j < kGridSide; ++j) {
      DiscDef d;
      d.radius = 1.0e-3 * (0.9 + 0.2 * u(rng));
      d.position = Vec2(i * spacing, j * spacing);
      d.velocity = Vec2(u(rng) - 0.5, u(rng) - 0.5) * 0.01;
      d.omega = (u(rng) - 0.5) * 10.0;  // rad/s
      w->add_disc(d);
    }
  const double lo = -inset, hi = (kGridSide - 1) * spacing + inset, far = 0.2;  // m
  w->add_wall({Vec2(lo, -far), Vec2(lo, far)});  // left: the first column (i = 0)
  w->add_wall({Vec2(hi, far), Vec2(hi, -far)});  // right: the last column
  w->add_wall({Vec2(far, lo), Vec2(-far, lo)});  // bottom: j = 0, every column
  w->add_wall({Vec2(-far, hi), Vec2(far, hi)});  // top
  return w;
}

// Prefetch (World::set_prefetch_from, world_contacts.cpp): the contact
// pass that asks for the second disc's lines ahead gives the same motion,
// bit for bit, as the one that does not, on one thread and on two (each
// chunk's look-ahead stops kPrefetchPairs short of its end). The
// benchmark's scenes below 10^5 discs never take that loop: this runs it.
TEST(World, PrefetchingContactPassMovesTheDiscsAsThePlainOne) {
  for (const int threads : {1, 2}) {
    auto run = [&](Index prefetch_from) {
      WorldSettings s;
      s.threads = threads;
      auto w = pressed_grid(s);
      LinearLaw::Params p;
      p.normal = {1e6, 0.1, 0.0, true};
      p.tangential = {1e6, 0.0, 0.0, 0.5};
      w->set_law(LawTable<LinearLaw>(1, p));
      w->set_prefetch_from(prefetch_from);
      w->run(20);
      return w;
    };
    const auto plain = run(-1), ahead = run(0);  // 4,900 discs: below the threshold, and above 0
    ASSERT_GT(plain->candidate_pairs(), 4096);
    for (Index i = 0; i < plain->bodies().size(); ++i) {
      EXPECT_EQ(ahead->bodies().pos[i], plain->bodies().pos[i]) << "body " << i << ", " << threads << " threads";
      EXPECT_EQ(ahead->bodies().omega[i], plain->bodies().omega[i]) << "body " << i << ", " << threads << " threads";
    }
  }
}

// Any thread count from two on gives the same run, bit for bit: the
// threaded contact pass splits into chunks set by the pairs alone, and
// sums per chunk in chunk order, whichever thread ran a chunk
// (World::contact_pass, core/chunk_queue.h); the integration keeps its
// sums per chunk too. On pressed_grid (walls on every side, one moving,
// local damping, the energy ledger on), 200 steps at 2, 3 and 4 threads:
// the bodies, the walls' forces and the ledger's terms are equal. Three
// and four threads on this two-core machine also make the threads' speeds
// unequal, so chunks change hands from step to step. Against one thread
// the run differs (in round-off): asserted, or the comparison would be of
// one-thread runs.
TEST(World, ThreadedStepsAreTheSameForAnyThreadCountFromTwo) {
  auto run = [](int threads) {
    WorldSettings s;
    s.threads = threads;
    s.local_damping = 0.3;
    auto w = pressed_grid(s);
    LinearLaw::Params p;
    p.normal = {1e6, 0.1, 0.0, true};
    p.tangential = {1e6, 0.0, 0.0, 0.5};
    w->set_law(LawTable<LinearLaw>(1, p));
    w->walls().vel[3] = Vec2(0.0, -0.05);  // m/s: the top wall comes down
    w->track_work(true);
    w->run(200);
    return w;
  };
  const auto one = run(1), two = run(2);
  ASSERT_GT(two->candidate_pairs(), 2 * 4096);  // at least two chunks
  bool differs_from_one = false;
  for (Index i = 0; i < one->bodies().size(); ++i) differs_from_one |= one->bodies().pos[i] != two->bodies().pos[i];
  EXPECT_TRUE(differs_from_one) << "the contact pass never ran threaded";
  for (const int threads : {3, 4}) {
    const auto other = run(threads);
    for (Index i = 0; i < two->bodies().size(); ++i) {
      ASSERT_EQ(other->bodies().pos[i], two->bodies().pos[i]) << "body " << i << ", " << threads << " threads";
      ASSERT_EQ(other->bodies().vel[i], two->bodies().vel[i]) << "body " << i << ", " << threads << " threads";
      ASSERT_EQ(other->bodies().angle[i], two->bodies().angle[i]) << "body " << i << ", " << threads << " threads";
      ASSERT_EQ(other->bodies().omega[i], two->bodies().omega[i]) << "body " << i << ", " << threads << " threads";
    }
    for (std::size_t k = 0; k < 4; ++k) EXPECT_EQ(other->walls().force[k], two->walls().force[k]) << "wall " << k;
    const auto a = other->step_work(), b = two->step_work();
    EXPECT_EQ(a.kinetic, b.kinetic);
    EXPECT_EQ(a.damp, b.damp);
    EXPECT_EQ(a.slip, b.slip);
    EXPECT_EQ(a.boundary, b.boundary);
  }
}

// Threads and walls: with two threads the wall contacts of each chunk's
// bodies are computed by the thread that ran the chunk
// (World::contact_pass). On pressed_grid, from
// the same start, one step recorded:
//   - every wall contact's force is the same at 1 and 2 threads, bit for
//     bit (its inputs are the start state);
//   - each wall's total is the sum of its contacts' forces (the records,
//     summed here), and its stiffness k_n times its contact count;
//   - the wall records come in groups, one after each chunk's particle
//     records: the walls were split between the chunks;
//   - a wall overlapping too much inside the threaded pass stops the run
//     with the wall named (an exception must not leave the parallel region).
TEST(World, ThreadedWallContactsMatchOneThreadAndTheirRecords) {
  constexpr double kn = 1e6;  // N/m
  auto build = [&](int threads) {
    WorldSettings s;
    s.threads = threads;
    auto w = pressed_grid(s);
    LinearLaw::Params p;
    p.normal = {kn, 0.1, 0.0, true};
    p.tangential = {kn, 0.0, 0.0, 0.5};
    w->set_law(LawTable<LinearLaw>(1, p));
    w->record_contacts_next_step();
    w->step();
    return w;
  };
  const auto one = build(1), two = build(2);
  ASSERT_GT(two->candidate_pairs(), 4096);
  auto wall_records = [](const World& w) {
    std::map<std::pair<Index, Index>, std::pair<double, double>> m;  // (wall, shape) -> (fn, ft)
    for (const ContactRecord& r : w.recorded_contacts())
      if (r.a < 0) m[{r.a, r.b}] = {r.fn, r.ft};
    return m;
  };
  const auto r1 = wall_records(*one), r2 = wall_records(*two);
  ASSERT_EQ(r1.size(), r2.size());
  ASSERT_GE(r1.size(), 4u * kGridSide - 4u);  // every disc of the outer rows touches its wall (corner discs two)
  EXPECT_TRUE(r1 == r2);  // the same contacts with the same forces, bit for bit

  for (const World* w : {one.get(), two.get()}) {
    std::vector<Vec2> sum(4, Vec2(0.0, 0.0));
    std::vector<int> count(4, 0);
    for (const ContactRecord& r : w->recorded_contacts())
      if (r.a < 0) {
        const auto wall = static_cast<std::size_t>(-r.a - 1);
        sum[wall] -= r.fn * r.normal + r.ft * perp(r.normal);  // the disc pushes the wall back
        ++count[wall];
      }
    for (std::size_t k = 0; k < 4; ++k) {
      EXPECT_GT(count[k], kGridSide / 2) << "wall " << k;
      EXPECT_LT((w->walls().force[k] - sum[k]).norm(), 1e-12 * sum[k].norm()) << "wall " << k;
      EXPECT_DOUBLE_EQ(w->walls().stiffness[k], kn * count[k]) << "wall " << k;
    }
  }

  // Groups of wall records at two threads: a particle record after a
  // wall record. (On one thread they all come after the particle pairs.)
  auto particle_after_wall = [](const World& w) {
    bool wall_seen = false;
    for (const ContactRecord& r : w.recorded_contacts()) {
      if (r.a < 0) wall_seen = true;
      else if (wall_seen) return true;
    }
    return false;
  };
  EXPECT_FALSE(particle_after_wall(*one));
  EXPECT_TRUE(particle_after_wall(*two));

  // A wall pushed in past the limit stops the next step, on one thread
  // and on two, in the first chunk's bodies and in the last one's: the
  // left wall (0) and the right one (1). Half a radius and more.
  for (const auto& [threads, wall] : {std::pair{1, 0}, std::pair{2, 0}, std::pair{2, 1}}) {
    const auto w = build(threads);
    const double shift = wall == 0 ? 0.7e-3 : -0.7e-3;  // m, inwards
    w->walls().p0[wall].x() += shift;
    w->walls().p1[wall].x() += shift;
    const std::string expected = "contact between wall " + std::to_string(wall) + " and shape";
    try {
      w->step();
      ADD_FAILURE() << "no error at " << threads << " threads, wall " << wall;
    } catch (const InstabilityError& e) {
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
    }
  }
}

// The implicit moment dashpots' rows (World::implicit_dashpots) with two
// threads: each chunk lists its particle rows, then its wall rows, each
// pointing at its record in the chunk's own records, re-pointed when the
// lists are joined. With 003's rolling friction and a moment dashpot on
// pressed_grid's turning discs, every recorded contact carries its
// dashpot's moment: the same moment at one and two threads (to the
// solver's tolerance, relative residual 1e-6: its rows come in another
// order), wall contacts included. A row pointing at another contact's
// record would move that moment to it.
TEST(World, ThreadedImplicitDashpotRowsReachTheirRecords) {
  auto build = [](int threads) {
    WorldSettings s;
    s.threads = threads;
    s.implicit_dashpots = true;
    auto w = pressed_grid(s);
    RollingFrictionLaw::Params p;
    p.normal = {1e6, 0.1, 0.0, true};     // N/m
    p.tangential = {1e6, 0.0, 0.0, 0.5};  // N/m
    p.rolling = {0.0, 0.0, 0.0, 0.0, 1e-7, 1e6};  // a moment dashpot (N m s/rad), its cap out of reach
    w->set_law(LawTable<RollingFrictionLaw>(1, p));
    w->record_contacts_next_step();
    w->step();
    return w;
  };
  const auto one = build(1), two = build(2);
  auto moments = [](const World& w) {
    std::map<std::pair<Index, Index>, double> m;  // (a, b) -> N m
    for (const ContactRecord& r : w.recorded_contacts()) m[{r.a, r.b}] = r.m;
    return m;
  };
  const auto m1 = moments(*one), m2 = moments(*two);
  ASSERT_EQ(m1.size(), m2.size());
  double largest = 0.0;
  int wall_moments = 0;
  for (const auto& [key, m] : m1) {
    largest = std::max(largest, std::fabs(m));
    if (key.first < 0 && m != 0.0) ++wall_moments;
  }
  ASSERT_GT(largest, 0.0);
  EXPECT_GT(wall_moments, 2 * kGridSide);  // the wall contacts carry moments too
  for (const auto& [key, m] : m1) {
    ASSERT_TRUE(m2.count(key)) << key.first << " " << key.second;
    EXPECT_NEAR(m2.at(key), m, 1e-4 * largest) << "contact " << key.first << " " << key.second;
  }
}

// The critical-step estimate (world_time_step.cpp) of a hand-built scene.
// A 70 x 70 square array of equal discs (4,900 bodies, ~19,000 candidate
// pairs: 9,660 touching, the diagonals listed but apart; enough for the
// threaded loops) overlapping by delta. One disc near the end (body 4,795),
// of a material whose contacts with the others are 4 k stiff, has 4
// contacts of K_r = 16 k l^2 with the lever l = r - delta / 2, so its
// rotation bounds the step: sqrt(I / K_r) = (r / l) sqrt(m / (32 k)). Its
// neighbours have 7 k l^2, the others 4 k r^2 (the stiff contact they
// could make), and each translation 4 k or more against m. The outer ring
// and the stiff disc's neighbours are held (the step that lists the pairs
// would push them out, and the levers of the discs they touch with them).
// On one thread and on two (the step before the estimate threaded).
TEST(World, CriticalStepOfASquareArrayIsItsStiffestDiscsRotation) {
  constexpr int n = 70;
  constexpr double r = 1e-3, delta = 1e-6, k = 1e6, density = 2600.0;  // m, m, N/m, kg/m^3
  auto estimate = [&](int threads) {
    WorldSettings s;
    s.threads = threads;
    World w(s);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        const bool stiff_disc = i == n - 2 && j == n / 2;
        const bool outer = i == 0 || j == 0 || i == n - 1 || j == n - 1;
        const bool held = outer || std::abs(i - (n - 2)) + std::abs(j - n / 2) == 1;
        DiscDef d;
        d.radius = r;
        d.density = density;
        d.position = Vec2(i * (2.0 * r - delta), j * (2.0 * r - delta));
        d.fixed = held ? kDofAll : kDofNone;
        d.material = stiff_disc ? 1 : 0;
        w.add_disc(d);
      }
    LinearLaw::Params p, stiff;
    p.normal = {k, 0.0, 0.0, true};
    p.tangential = {k, 0.0, 0.0, 0.5};
    stiff.normal = {4.0 * k, 0.0, 0.0, true};
    stiff.tangential = {4.0 * k, 0.0, 0.0, 0.5};
    LawTable<LinearLaw> table(2, p);
    table.set(0, 1, stiff);
    w.set_law(table);
    w.step();  // lists the pairs
    EXPECT_GT(w.candidate_pairs(), 4096);
    return w.estimate_critical_dt();
  };
  const double m = disc_mass(r, density, WorldSettings{}.thickness), l = r - 0.5 * delta;
  const double expected = (r / l) * std::sqrt(m / (32.0 * k));  // s
  EXPECT_NEAR(estimate(1), expected, 1e-12 * expected);
  EXPECT_NEAR(estimate(2), expected, 1e-12 * expected);
}

// Energy created from nothing is caught when the ledger is on: here a
// controller keeps speeding up a free disc (work no force did).
TEST(World, KineticEnergyWithoutInputStopsTheRun) {
  World w;
  DiscDef d;
  d.radius = 1e-3;
  d.velocity = Vec2(0.01, 0.0);
  w.add_disc(d);
  d.position = Vec2(0.1, 0.0);
  d.velocity = Vec2(0.0, 0.0);
  w.add_disc(d);
  LinearLaw::Params p;
  p.normal = {1e6, 0.0, 0.0, true};
  p.tangential = {1e6, 0.0, 0.0, 0.5};
  w.set_law(LawTable<LinearLaw>(1, p));
  w.set_controller([](World& world) { world.bodies().vel[0] *= 1.01; });
  w.track_work(true);
  try {
    w.run(1000);
    FAIL() << "created energy accepted";
  } catch (const InstabilityError& e) {
    EXPECT_NE(std::string(e.what()).find("energy is being created"), std::string::npos) << e.what();
  }
}
