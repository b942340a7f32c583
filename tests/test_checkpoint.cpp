// Checkpoints (core/world_io.cpp): a world saved after N steps and restored
// into a new World continues bit for bit like the original, on the
// plain-disc path, the clump path, with every rolling law, bonds, hand
// exclusions, a disabled wall, hooks and energy tracking; bad files are
// rejected with an InputError saying what is wrong.
#include "core/world.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>

using namespace sb;

namespace {

template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}
bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// Everything the step moves, compared bit for bit; the contacts through
// the records of the last step (which read the contact histories).
void expect_same_state(const World& a, const World& b) {
  EXPECT_EQ(a.step_index(), b.step_index());
  EXPECT_TRUE(same_bits(a.time(), b.time()));
  EXPECT_TRUE(same_bits(a.dt(), b.dt()));
  EXPECT_TRUE(same_bits(a.critical_dt(), b.critical_dt()));
  EXPECT_TRUE(same_bits(a.bodies().pos, b.bodies().pos));
  EXPECT_TRUE(same_bits(a.bodies().vel, b.bodies().vel));
  EXPECT_TRUE(same_bits(a.bodies().angle, b.bodies().angle));
  EXPECT_TRUE(same_bits(a.bodies().omega, b.bodies().omega));
  EXPECT_TRUE(same_bits(a.bodies().force, b.bodies().force));
  EXPECT_TRUE(same_bits(a.bodies().moment, b.bodies().moment));
  EXPECT_TRUE(same_bits(a.walls().p0, b.walls().p0));
  EXPECT_TRUE(same_bits(a.walls().vel, b.walls().vel));
  EXPECT_TRUE(same_bits(a.walls().force, b.walls().force));
  EXPECT_TRUE(same_bits(a.bonds().fs, b.bonds().fs));
  EXPECT_TRUE(same_bits(a.bonds().fn, b.bonds().fn));
  EXPECT_EQ(a.candidate_pairs(), b.candidate_pairs());
  const auto& ra = a.recorded_contacts();
  const auto& rb = b.recorded_contacts();
  ASSERT_EQ(ra.size(), rb.size());
  for (std::size_t k = 0; k < ra.size(); ++k) {
    EXPECT_EQ(ra[k].a, rb[k].a);
    EXPECT_EQ(ra[k].b, rb[k].b);
    EXPECT_TRUE(same_bits(ra[k].fn, rb[k].fn) && same_bits(ra[k].ft, rb[k].ft) && same_bits(ra[k].m, rb[k].m))
        << "contact " << k << " (" << ra[k].a << ", " << ra[k].b << ")";
  }
}

// Run both worlds `steps` steps (recording the last), comparing the energy
// of every tracked step; then the whole state.
void run_both(World& a, World& b, int steps) {
  for (int i = 0; i < steps; ++i) {
    if (i + 1 == steps) {
      a.record_contacts_next_step();
      b.record_contacts_next_step();
    }
    a.step();
    b.step();
    const StepWork& wa = a.step_work();
    const StepWork& wb = b.step_work();
    ASSERT_TRUE(same_bits(wa.slip, wb.slip) && same_bits(wa.roll, wb.roll) && same_bits(wa.damp, wb.damp) &&
                same_bits(wa.boundary, wb.boundary) && same_bits(wa.kinetic, wb.kinetic) &&
                same_bits(wa.elastic, wb.elastic) && wa.first == wb.first)
        << "energy of step " << a.step_index();
  }
  expect_same_state(a, b);
}

std::string saved(World& w, std::string_view owner = {}) {
  std::ostringstream s;
  w.save(s, owner);
  return s.str();
}

std::unique_ptr<World> restored(const std::string& bytes, std::string* owner = nullptr) {
  auto w = std::make_unique<World>();
  std::istringstream s(bytes);
  const std::string o = w->restore(s, "test state");
  if (owner) *owner = o;
  return w;
}

LinearLaw::Params linear(double kn, double ks, double mu, double beta_n) {
  LinearLaw::Params p;
  p.normal = {kn, beta_n, 0.0, true};
  p.tangential = {ks, 0.0, 0.0, mu};
  return p;
}

constexpr double kBox = 0.03;  // m, side of the square box of walls

void add_box(World& w, int material) {
  w.add_wall({Vec2(0, 0), Vec2(kBox, 0), Vec2(0, 0), material});
  w.add_wall({Vec2(kBox, 0), Vec2(kBox, kBox), Vec2(0, 0), material});
  w.add_wall({Vec2(kBox, kBox), Vec2(0, kBox), Vec2(0, 0), material});
  w.add_wall({Vec2(0, kBox), Vec2(0, 0), Vec2(0, 0), material});
}

// 144 polydisperse discs, packed so that neighbours touch, pushing apart
// and rattling under gravity in a box: proxies leave their fat boxes,
// pairs are added between compactions, contacts form and break.
void fill_discs(World& w) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < 12; ++i)
    for (int j = 0; j < 12; ++j) {
      DiscDef d;
      d.radius = (1.0 + 0.3 * u(rng)) * 1e-3;
      d.position = Vec2((i + 0.5) * kBox / 12, (j + 0.5) * kBox / 12);
      d.velocity = Vec2(0.2 * (u(rng) - 0.5), 0.2 * (u(rng) - 0.5));
      d.omega = 10.0 * (u(rng) - 0.5);
      w.add_disc(d);
    }
  add_box(w, 0);
}

// Clumps of two and three pebbles (the multi-shape path), a chain of
// bonded discs held against the left side by a load hook (a membrane), a
// servo on the top wall (a controller), one pair excluded by hand, and
// the left wall taken out once the chain is in place.
template <class Law>
void fill_clumps(World& w, const LawTable<Law>& table) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double r = 1.0e-3, rho = 2600.0;
  for (int i = 0; i < 8; ++i)
    for (int j = 0; j < 8; ++j) {
      const int n = (i + j) % 2 ? 2 : 3;
      BodyDef b;
      b.position = Vec2(3e-3 + (i + 0.5) * (kBox - 3e-3) / 8, (j + 0.5) * kBox / 8);
      b.angle = 2.0 * kPi * u(rng);
      b.velocity = Vec2(0.6 * (u(rng) - 0.5), 0.6 * (u(rng) - 0.5));
      b.omega = 5.0 * (u(rng) - 0.5);
      b.mass = n * disc_mass(r, rho, 1.0);  // a stand-in: any positive mass properties will do here
      b.inertia = n * disc_inertia(disc_mass(r, rho, 1.0), r) * 2.0;
      const Index body = w.add_body(b);
      for (int k = 0; k < n; ++k) {
        const double a = 2.0 * kPi * k / n;
        w.add_shape({body, Vec2(0.6 * r * std::cos(a), 0.6 * r * std::sin(a)), r, 0});
      }
    }
  std::vector<Index> chain;
  for (int k = 0; k < 36; ++k) {
    DiscDef d;
    d.radius = 0.4e-3;
    d.position = Vec2(1.2e-3, 0.4e-3 + k * 0.8e-3);
    d.material = 1;
    chain.push_back(w.add_disc(d));
  }
  for (std::size_t k = 1; k < chain.size(); ++k) {
    const Index a = w.bodies().first_shape[static_cast<std::size_t>(chain[k - 1])];
    const Index b = w.bodies().first_shape[static_cast<std::size_t>(chain[k])];
    w.add_bond({a, b, 1e5, 1e5, 1e50, 1e50});
  }
  w.exclude_pair(0, 3);  // shapes of the first and second clump
  add_box(w, 1);
  w.set_law(table);
  w.set_loads([chain](World& world) {
    for (const Index b : chain) world.loads().force[static_cast<std::size_t>(b)] += Vec2(0.02, 0.0);
  });
  w.set_controller([](World& world) {
    // Hold the top wall (2) at 0.5 N of contact force, servo-like.
    Walls& walls = world.walls();
    const double err = 0.5 - walls.force[2].y();
    walls.vel[2] = Vec2(0.0, std::clamp(-1e-3 * err, -0.02, 0.02));
  });
}

template <class Law>
LawTable<Law> two_materials(const typename Law::Params& p) {
  LawTable<Law> t(2, p);
  auto q = p;
  q.tangential.mu = 0.0;  // frictionless chain, like a membrane
  t.set(0, 1, q);
  t.set(1, 1, q);
  return t;
}

}  // namespace

// The plain-disc fast path, with local damping and the energy ledger on.
TEST(Checkpoint, PlainDiscsContinueBitForBit) {
  WorldSettings s;
  s.gravity = Vec2(0.0, -200.0);  // m/s^2: a pile in a few thousand steps
  s.local_damping = 0.05;
  World a(s);
  fill_discs(a);
  a.set_law(LawTable<LinearLaw>(1, linear(1e6, 1e6, 0.5, 0.1)));
  a.track_work(true);
  a.run(1500);
  ASSERT_GT(a.count_contacts().particle_particle, 100);
  ASSERT_GT(a.profile().proxies_moved, 100);  // the tree had a history of its own
  std::string owner;
  auto b = restored(saved(a, "owner bytes"), &owner);
  EXPECT_EQ(owner, "owner bytes");
  EXPECT_EQ(b->recorded_step(), -1);
  run_both(a, *b, 900);
  EXPECT_GT(a.recorded_contacts().size(), 100u);
}

// Clumps, bonds, a hand exclusion, a disabled wall and hooks, with each
// contact law (their histories hold one or two fields).
TEST(Checkpoint, ClumpsBondsAndEveryLawContinueBitForBit) {
  auto check = [](const auto& table, const char* name) {
    SCOPED_TRACE(name);
    WorldSettings s;
    s.gravity = Vec2(0.0, -200.0);  // m/s^2: a pile in a few thousand steps
    s.local_damping = 0.02;
    World a(s);
    fill_clumps(a, table);
    a.run(1600);
    a.disable_wall(3);  // the left wall: the bonded chain holds the side now
    a.track_work(true);
    a.run(800);
    ASSERT_GT(a.count_contacts().particle_particle, 40);
    ASSERT_FALSE(a.walls().active[3]);
    auto b = restored(saved(a));
    // The hooks are code: the owner installs them again (same as fill_clumps).
    std::vector<Index> chain;
    for (Index k = 64; k < 100; ++k) chain.push_back(k);
    b->set_loads([chain](World& world) {
      for (const Index i : chain) world.loads().force[static_cast<std::size_t>(i)] += Vec2(0.02, 0.0);
    });
    b->set_controller([](World& world) {
      Walls& walls = world.walls();
      const double err = 0.5 - walls.force[2].y();
      walls.vel[2] = Vec2(0.0, std::clamp(-1e-3 * err, -0.02, 0.02));
    });
    EXPECT_FALSE(b->walls().active[3]);
    EXPECT_EQ(b->bonds().size(), 35);
    run_both(a, *b, 800);
  };
  auto p = linear(1e6, 1e6, 0.4, 0.1);
  check(two_materials<LinearLaw>(p), "linear");
  IwashitaOdaLaw::Params io;
  io.normal = p.normal;
  io.tangential = p.tangential;
  io.rolling.eta = 2e-5;
  check(two_materials<IwashitaOdaLaw>(io), "iwashita_oda");
  RRLinearLaw::Params rr;
  rr.normal = p.normal;
  rr.tangential = p.tangential;
  rr.rolling.ks = 1e6;
  rr.rolling.mu_r = 0.1;
  rr.rolling.eta_r = 0.2;
  check(two_materials<RRLinearLaw>(rr), "rrlinear");
  RollingFrictionLaw::Params rf;
  rf.normal = p.normal;
  rf.tangential = p.tangential;
  rf.rolling = {2e5, 0.5, 0.05, 0.05, 1e-5, 0.02};
  check(two_materials<RollingFrictionLaw>(rf), "rolling_friction");
}

// A state restored and saved again gives the same bytes (nothing of the
// state is lost on the way), and a world saved before its first step
// restores to one that starts exactly like it.
TEST(Checkpoint, RestoredWorldSavesTheSameBytesAndUnstartedWorldsWork) {
  World a;
  fill_discs(a);
  a.set_law(LawTable<LinearLaw>(1, linear(1e6, 1e6, 0.5, 0.1)));
  auto fresh = restored(saved(a));
  EXPECT_EQ(fresh->candidate_pairs(), 0);
  run_both(a, *fresh, 200);
  const std::string once = saved(a);
  EXPECT_EQ(saved(*restored(once)), once);
}

// Saving changes nothing: a world saved mid-run, a twin never saved and
// the world restored from the save go on bit for bit alike (the tree of
// the restored copy has another shape, its proxies the same fat boxes;
// pairs a query finds are added in handle order).
TEST(Checkpoint, SavingChangesNothingAndTheCopyFollowsTheTwin) {
  WorldSettings s;
  s.gravity = Vec2(0.0, -200.0);  // m/s^2: a pile in a few thousand steps
  s.skin_ratio = 0.1;             // a thin skin: the settling pile keeps moving proxies after the save
  World a(s), twin(s);
  for (World* w : {&a, &twin}) {
    fill_discs(*w);
    w->set_law(LawTable<LinearLaw>(1, linear(1e6, 1e6, 0.5, 0.1)));
    w->run(1500);
  }
  ASSERT_GT(a.profile().proxies_moved, 100);
  auto copy = restored(saved(a));
  const std::int64_t moved_before = twin.profile().proxies_moved;
  run_both(a, twin, 900);
  ASSERT_GT(twin.profile().proxies_moved - moved_before, 20);  // the broadphase worked after the save
  for (int i = 0; i < 900; ++i) copy->step();
  copy->record_contacts_next_step();
  twin.record_contacts_next_step();
  copy->step();
  twin.step();
  expect_same_state(*copy, twin);
  EXPECT_EQ(copy->profile().steps, twin.profile().steps);  // the counts came through (PROF)
}

// Bad files: each is an InputError naming the source and the problem.
TEST(Checkpoint, BadFilesAreRejectedWithANamedError) {
  World a;
  fill_discs(a);
  a.set_law(LawTable<LinearLaw>(1, linear(1e6, 1e6, 0.5, 0.1)));
  a.run(50);
  const std::string good = saved(a);
  auto expect_error = [](const std::string& bytes, const std::string& phrase) {
    World w;
    std::istringstream s(bytes);
    try {
      w.restore(s, "state.bin");
      ADD_FAILURE() << "accepted a file that should fail with '" << phrase << "'";
    } catch (const InputError& e) {
      const std::string m = e.what();
      EXPECT_EQ(m.rfind("state.bin: ", 0), 0u) << m;
      EXPECT_NE(m.find(phrase), std::string::npos) << m;
    }
  };
  expect_error("", "empty");
  expect_error("[case]\nname = \"not a state\"\n", "not a shearband world state");
  expect_error(good.substr(0, 20), "truncated");
  for (const std::size_t cut : {std::size_t{32}, std::size_t{100}, good.size() / 2, good.size() - 1})
    expect_error(good.substr(0, cut), "truncated");
  std::string flipped = good;
  flipped[good.size() / 2] ^= 0x10;
  expect_error(flipped, "corrupted");
  std::string version = good;
  version[8] = 1;  // the format before the raised-inertia factors (this build writes 3)
  expect_error(version, "format version 1");
  // A consistent header over a cut payload (a writer that stopped early):
  // the sections say what is missing.
  std::string cut = good.substr(0, good.size() / 2);
  const std::string payload = cut.substr(32);
  std::uint64_t h = 1469598103934665603ULL;
  for (const char c : payload) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ULL;
  for (int i = 0; i < 8; ++i) {
    cut[16 + i] = static_cast<char>((payload.size() >> (8 * i)) & 0xff);
    cut[24 + i] = static_cast<char>((h >> (8 * i)) & 0xff);
  }
  expect_error(cut, "section");
  // The good file still restores (the checks above changed only copies).
  EXPECT_NO_THROW(restored(good));
}
