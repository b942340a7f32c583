// The scenes of `shearband stability` (issue 14), in its order. Each is
// small (about a hundred bodies with --fast) and starts from a packing
// whose contacts touch without force, except where the scene is the
// trouble itself. Values are the seeds' (cited per scene, with
// /work/shared/PARAMETERS.md) or the baseline below.
#include "cases/app/stability_scenes.h"

#include "cases/app/run.h"
#include "cases/input/case_reader.h"
#include "cases/specimens/sample_hex.h"
#include "cases/specimens/sample_random.h"
#include "clumps/clump_world.h"
#include "clumps/templates.h"
#include "core/errors.h"
#include "core/membrane.h"

#include <cmath>
#include <filesystem>
#include <iomanip>
#include <random>
#include <sstream>
#include <string>
#include <unistd.h>

namespace sb::cases {

namespace {

// Materials of the scenes' contact tables: the grains, the walls, and a
// second kind of body (membrane discs, or a second grain material).
enum SceneMaterial : int { kGrains = 0, kWalls = 1, kOther = 2, kSceneMaterials = 3 };

// The baseline: 001's grains and contacts.
constexpr double kRadius = 1e-3;     // m, grain radius (001: d50 = 1.59 mm)
constexpr double kDensity = 2600.0;  // kg/m^3 (001, 003 Table 1)
constexpr double kStiffness = 8e7;   // N/m, k_n = k_s (001 Table 2)
constexpr double kFriction = 0.5;    // - (001 §3, 003 Table 1)
constexpr double kDamping = 0.5;     // -, local damping (001 Table 2)
constexpr std::uint64_t kSeed = 14;  // every random choice (issue 14)

// The top platen's speed: an impact at it on the scene's softest grain
// contact overlaps it by this share of the radius, a gentle load whatever
// the stiffness.
constexpr double kImpactOverlap = 1e-3;  // -

template <class Law>
typename Law::Params contact(double kn, double ks, double mu) {
  typename Law::Params p{};
  p.normal.kn = kn;
  p.tangential.ks = ks;
  p.tangential.mu = mu;
  return p;
}

// grain-grain, grain-wall and the other kind's contacts (with grains and
// among themselves); the other kind meets walls as grains do.
template <class Law>
AnyLawTable table_of(typename Law::Params grain, typename Law::Params wall, typename Law::Params other) {
  for (auto* p : {&grain, &wall, &other}) Law::complete(*p);
  LawTable<Law> t(kSceneMaterials, grain);
  t.set(kGrains, kWalls, wall);
  t.set(kWalls, kWalls, wall);
  t.set(kOther, kWalls, wall);
  t.set(kGrains, kOther, other);
  t.set(kOther, kOther, other);
  return t;
}

struct Packing {
  std::unique_ptr<World> world;
  BoxWalls box;
  std::vector<Index> grains;
  Vec2 lo, hi;  // m, the box
};

// Equal discs of radius r on a hexagonal lattice (sample_hex.h), touching
// without force, in the box of scene.h's walls; `edit` may change the
// discs first.
Packing hex_packing(const WorldSettings& ws, AnyLawTable law, const SceneSize& n, double r,
                    const std::function<void(std::vector<DiscDef>&)>& edit = {}) {
  HexSpec h;
  h.radius = r;
  h.n_long = n.columns;
  h.rows = n.rows;
  h.density = kDensity;
  h.material = kGrains;
  HexSample s = hex_specimen(h);
  if (edit) edit(s.discs);
  Packing p;
  p.world = std::make_unique<World>(ws);
  p.world->set_law(std::move(law));
  for (const DiscDef& d : s.discs) p.grains.push_back(p.world->add_disc(d));
  p.lo = s.report.box.lo;
  p.hi = s.report.box.hi;
  p.box = add_box(*p.world, p.lo, p.hi, {2.0 * r, 2.0 * r, kWalls, kWalls});
  return p;
}

// The top platen moves down at kImpactOverlap r sqrt(kn / m): kn (N/m) the
// softest grain contact, m (kg) a grain's mass, r (m) its radius.
void press(World& w, const BoxWalls& b, double r, double mass, double kn) {
  w.walls().vel[static_cast<std::size_t>(b.top)] = Vec2(0.0, -kImpactOverlap * r * std::sqrt(kn / mass));
}

// Random spins up to omega_max (rad/s), so that the rolling springs and
// dashpots work from the first step.
void spin(World& w, const std::vector<Index>& grains, double omega_max) {
  std::mt19937_64 rng(kSeed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (Index g : grains) w.bodies().omega[static_cast<std::size_t>(g)] = omega_max * u(rng);
}

// The grain's mass at the baseline density (kg).
double grain_mass(double r, const WorldSettings& ws) { return disc_mass(r, kDensity, ws.thickness); }

// A plain pressed packing of one law: the frame most scenes share.
template <class Law>
SceneWorld pressed(const WorldSettings& ws, const typename Law::Params& grain, const typename Law::Params& wall,
                   const SceneSize& n, double r, double omega_max = 0.0) {
  Packing p = hex_packing(ws, table_of<Law>(grain, wall, grain), n, r);
  press(*p.world, p.box, r, grain_mass(r, ws), std::min(grain.normal.kn, wall.normal.kn));
  if (omega_max > 0.0) spin(*p.world, p.grains, omega_max);
  return {std::move(p.world), {}};
}

// The spin that turns a grain's surface at the platen's speed (rad/s).
double platen_spin(double r, double kn, const WorldSettings& ws) {
  return kImpactOverlap * std::sqrt(kn / grain_mass(r, ws));
}

// --- the scenes --------------------------------------------------------------

// 1. 002's walls (PARAMETERS.md: 1e10 kN/m, frictionless) against grains
// of 1e5 N/m: the estimate bounds every grain by the wall contact it could
// make (core/world_time_step.cpp), so the step is the walls'.
void stiff_walls(SceneOutcome& o, const SceneSize& n) {
  run_tracked(o, n, [&] {
    WorldSettings ws;
    ws.local_damping = 0.7;  // 002
    return pressed<LinearLaw>(ws, contact<LinearLaw>(1e5, 1e5, kFriction), contact<LinearLaw>(1e13, 1e13, 0.0), n,
                              kRadius);
  });
}

// 2. Membranes (core/membrane.h) of discs 1e-3 of a grain's mass (001's
// 0.5 mm discs, the density lowered to make the ratio), 001's membrane
// stiffnesses (Table 2: 8e6 N/m bonds and grain contacts, frictionless),
// pushed in by 100 kPa (001 §3) between fixed platens.
void light_membranes(SceneOutcome& o, const SceneSize& n) {
  run_tracked(o, n, [&] {
    WorldSettings ws;
    ws.local_damping = kDamping;
    const auto grain = contact<LinearLaw>(kStiffness, kStiffness, kFriction);
    Packing p = hex_packing(ws, table_of<LinearLaw>(grain, contact<LinearLaw>(kStiffness, kStiffness, 0.0),
                                                    contact<LinearLaw>(8e6, 8e6, 0.0)),
                            n, kRadius);
    World& w = *p.world;
    w.disable_wall(p.box.left);
    w.disable_wall(p.box.right);
    MembraneSpec m;
    m.diameter = 0.5e-3;
    m.kn = m.ks = 8e6;
    const double rm = 0.5 * m.diameter;                              // m
    m.density = 1e-3 * kDensity * (kRadius / rm) * (kRadius / rm);  // kg/m^3: m_disc / m_grain = 1e-3
    m.material = kOther;
    const Membrane left = build_membrane(w, p.lo.x(), p.lo.y(), p.hi.y(), -1.0, m);
    const Membrane right = build_membrane(w, p.hi.x(), p.lo.y(), p.hi.y(), 1.0, m);
    const double pressure = 1e5;  // Pa
    w.set_loads([left, right, pressure](World& world) {
      apply_membrane_pressure(world, left, pressure);
      apply_membrane_pressure(world, right, pressure);
    });
    return SceneWorld{std::move(p.world), {}};
  });
}

// 3. Two grain materials, half the grains each at random: k_n = 1e8 N/m
// between stiff grains and with the walls, 1e4 N/m wherever a soft grain
// takes part, a contrast of 1e4.
void stiffness_contrast(SceneOutcome& o, const SceneSize& n) {
  run_tracked(o, n, [&] {
    WorldSettings ws;
    ws.local_damping = kDamping;
    const auto stiff = contact<LinearLaw>(1e8, 1e8, kFriction), soft = contact<LinearLaw>(1e4, 1e4, kFriction);
    std::mt19937_64 rng(kSeed);
    Packing p = hex_packing(ws, table_of<LinearLaw>(stiff, stiff, soft), n, kRadius, [&](std::vector<DiscDef>& d) {
      std::bernoulli_distribution half(0.5);
      for (DiscDef& x : d) x.material = half(rng) ? kOther : kGrains;
    });
    press(*p.world, p.box, kRadius, grain_mass(kRadius, ws), 1e4);
    return SceneWorld{std::move(p.world), {}};
  });
}

// 4. 001's largest rolling coefficient, eta = 1e-3 m (Iwashita-Oda, M <=
// eta N, Bardet-Huang k_r, J_n = 0.5; 001 Eqs. 4-6), on discs of radius
// 0.6-1 mm (001's grading: d = 1.24-1.96 mm): an arm longer than every
// radius. A random packing (sample_random.h) at 0.75 of its size, grown in
// place (scene.h's radius expansion) before the ledger starts.
//
// Bardet-Huang's k_r = 2 r N J_n follows the normal force, so the rolling
// springs' stored energy 0.5 k_r theta^2 changes as N does, with no work
// done: energy the ledger cannot book (core/energy_ledger.h). Where the
// residual is above kStableResidual the same scene runs again with a
// constant k_r (Bardet-Huang's at an overlap of kTwinOverlap of the mean
// radius); if that one balances, the residual is the law's bookkeeping,
// not an instability, and the row says so with both figures.
constexpr double kTwinOverlap = 0.05;  // -

SceneWorld rolling_arm_scene(const SceneSize& n, bool bardet_huang) {
  WorldSettings ws;
  ws.local_damping = kDamping;
  auto grain = contact<IwashitaOdaLaw>(kStiffness, kStiffness, kFriction);
  grain.rolling.eta = 1e-3;  // m
  auto wall = contact<IwashitaOdaLaw>(kStiffness, kStiffness, 0.0);
  RandomSampleSpec s;
  s.count = n.columns * n.rows;
  s.sizes.d_min = 1.2e-3;
  s.sizes.d_max = 2.0e-3;
  s.radius_scale = 0.75;
  s.density = kDensity;
  s.material = kGrains;
  const double r_mean = 0.25 * (s.sizes.d_min + s.sizes.d_max);  // m
  if (!bardet_huang) {
    grain.rolling.bardet_huang = wall.rolling.bardet_huang = false;
    // N m/rad: 2 r N J_n at N = k_n kTwinOverlap r
    grain.rolling.kr = wall.rolling.kr = 2.0 * r_mean * (kStiffness * kTwinOverlap * r_mean) * grain.rolling.jn;
  }
  // A box for a solid fraction of 0.8 at full size (a dense 2D packing;
  // 0.45 when generated), twice as high as wide.
  const double d2 = (s.sizes.d_min * s.sizes.d_min + s.sizes.d_min * s.sizes.d_max + s.sizes.d_max * s.sizes.d_max) / 3.0;
  const double area = s.count * 0.25 * M_PI * d2 / 0.8;  // m^2
  s.hi = Vec2(std::sqrt(0.5 * area), std::sqrt(2.0 * area));
  std::mt19937_64 rng(kSeed);
  const std::vector<DiscDef> discs = random_discs(s, rng);
  auto w = std::make_unique<World>(ws);
  w->set_law(table_of<IwashitaOdaLaw>(grain, wall, grain));
  std::vector<Index> bodies;
  std::vector<double> radii;
  for (DiscDef d : discs) {
    radii.push_back(d.radius);
    d.radius *= s.radius_scale;
    bodies.push_back(w->add_disc(d));
  }
  const BoxWalls box = add_box(*w, s.lo, s.hi, {s.sizes.d_max, s.sizes.d_max, kWalls, kWalls});
  press(*w, box, r_mean, grain_mass(r_mean, ws), kStiffness);
  const double scale = s.radius_scale;
  return SceneWorld{std::move(w), [bodies, radii, scale](World& world) {
                      constexpr int kExpansionSteps = 500;
                      expand_radii(world, bodies, radii, scale, kExpansionSteps, kDensity);
                    }};
}

void long_rolling_arm(SceneOutcome& o, const SceneSize& n) {
  run_tracked(o, n, [&] { return rolling_arm_scene(n, true); });
  if (o.stopped || o.negative_dissipation || !(o.residual >= kStableResidual)) return;
  SceneOutcome twin;
  run_tracked(twin, n, [&] { return rolling_arm_scene(n, false); });
  if (twin.stopped) return;
  o.twin_residual = twin.residual;
  std::ostringstream m;
  m << std::setprecision(3) << "the ledger " << (o.residual_signed > 0.0 ? "lost " : "gained ") << o.residual * 100.0
    << "% of the energy put in: Bardet-Huang's k_r = 2 r N J_n follows the normal force, so the rolling springs' energy "
    << "changes with no work done (core/energy_ledger.h); the same scene with a constant k_r balances to "
    << twin.residual * 100.0 << "%" << (twin.stable() ? ": the law's bookkeeping, not an instability" : "");
  o.diagnosis += (o.diagnosis.empty() ? "" : "; ") + m.str();
}

// 5. Very stiff rolling springs: PFC's rolling resistance linear model
// (002 App. B, 004 Eq. 1) with k_r = 1e4 k_s Rbar^2 (002 and 004 use
// k_s Rbar^2), mu_r = 0.5, on spinning grains: the rotational modes set
// the step.
void stiff_rolling(SceneOutcome& o, const SceneSize& n) {
  run_tracked(o, n, [&] {
    WorldSettings ws;
    ws.local_damping = kDamping;
    auto grain = contact<RRLinearLaw>(kStiffness, kStiffness, kFriction);
    grain.rolling.kr_factor = 1e4;
    grain.rolling.mu_r = 0.5;
    return pressed<RRLinearLaw>(ws, grain, grain, n, kRadius, platen_spin(kRadius, kStiffness, ws));
  });
}

// 6. 003's dashpots: Table 2's "no rolling" row (k_r 1e8 N/m, k_theta 2.5
// N m/rad, c_r 1 N s/m, c_theta 1 N m s/rad, mu_r = mu_theta = 1) with
// Table 1's contacts (k_n 2.5e8, k_s 2e8 N/m, damping ratios 0.02,
// friction 0.5, platens too) on 5 mm discs, no local damping: dashpots
// the springs' step cannot carry. By default they shorten the step; with
// world.scale_damped_inertia the step stays the springs' and the bodies get
// their inertia raised (core/world_time_step.cpp, "Dashpots"); with
// world.implicit_dashpots the step stays the springs' and the moment
// dashpots are solved for (core/world_dashpots.cpp).
enum class StiffDashpots { kSetStep, kScale, kImplicit };
void dashpots_003(SceneOutcome& o, const SceneSize& n, StiffDashpots how) {
  run_tracked(o, n, [&] {
    WorldSettings ws;
    ws.scale_damped_inertia = how == StiffDashpots::kScale;
    ws.implicit_dashpots = how == StiffDashpots::kImplicit;
    auto grain = contact<RollingFrictionLaw>(2.5e8, 2e8, kFriction);
    grain.normal.beta = grain.tangential.beta = 0.02;
    grain.rolling = {1e8, 1.0, 1.0, 2.5, 1.0, 1.0};
    const double r = 5e-3;  // m (003 §3)
    return pressed<RollingFrictionLaw>(ws, grain, grain, n, r, platen_spin(r, 2.5e8, ws));
  });
}

// 7. Local damping (PFC's non-viscous damping) at its two ends.
void local_damping(SceneOutcome& o, const SceneSize& n, double alpha) {
  run_tracked(o, n, [&] {
    WorldSettings ws;
    ws.local_damping = alpha;
    const auto grain = contact<LinearLaw>(kStiffness, kStiffness, kFriction);
    return pressed<LinearLaw>(ws, grain, grain, n, kRadius);
  });
}

// 8. Clumps (clumps/) of three pebbles whose centres are 1e-3 of a radius
// apart: every contact with one is three contacts, nine between two.
void coincident_pebbles(SceneOutcome& o, const SceneSize& n) {
  run_tracked(o, n, [&] {
    WorldSettings ws;
    ws.local_damping = kDamping;
    const double e = 1e-3 * kRadius;  // m, pebble centre from the clump's centre
    std::vector<Pebble> pebbles;
    for (int k = 0; k < 3; ++k)
      pebbles.push_back({Vec2(e * std::cos(2.0 * M_PI * k / 3.0), e * std::sin(2.0 * M_PI * k / 3.0)), kRadius});
    const ClumpTemplate t = make_template("coincident", pebbles);
    const auto grain = contact<LinearLaw>(kStiffness, kStiffness, kFriction);
    // The lattice of the clumps' outer circles (radius + e), touching.
    Packing p = hex_packing(ws, table_of<LinearLaw>(grain, grain, grain), n, kRadius + e);
    auto w = std::make_unique<World>(ws);
    w->set_law(p.world->law());
    std::mt19937_64 rng(kSeed);
    std::uniform_real_distribution<double> angle(0.0, 2.0 * M_PI);
    for (Index g : p.grains) add_clump(*w, t, p.world->bodies().pos[static_cast<std::size_t>(g)], angle(rng), kDensity, kGrains);
    const BoxWalls box = add_box(*w, p.lo, p.hi, {2.0 * kRadius, 2.0 * kRadius, kWalls, kWalls});
    press(*w, box, kRadius, clump_mass(t, kDensity, ws.thickness).mass, kStiffness);
    return SceneWorld{std::move(w), {}};
  });
}

// 9. One disc of the packing placed with its centre 0.2 of its radius from
// the left wall: 0.8 of the radius inside it.
void disc_in_wall(SceneOutcome& o, const SceneSize& n) {
  run_tracked(o, n, [&] {
    WorldSettings ws;
    ws.local_damping = kDamping;
    const auto grain = contact<LinearLaw>(kStiffness, kStiffness, kFriction);
    Packing p = hex_packing(ws, table_of<LinearLaw>(grain, grain, grain), n, kRadius, [](std::vector<DiscDef>& d) {
      // The leftmost disc of the bottom row moves away from its
      // neighbours, into the wall at x = 0.
      DiscDef* first = &d.front();
      for (DiscDef& x : d)
        if (x.position.y() < first->position.y() ||
            (x.position.y() == first->position.y() && x.position.x() < first->position.x()))
          first = &x;
      first->position.x() -= 0.8 * kRadius;
    });
    press(*p.world, p.box, kRadius, grain_mass(kRadius, ws), kStiffness);
    return SceneWorld{std::move(p.world), {}};
  });
}

// 10. A biaxial case file (cases/protocols/biaxial_case.h) whose confining
// pressure its contacts cannot carry: 001's k_n = 8e7 N/m at 24 MPa, where
// 2 p t / k_n = 0.6 of a grain radius (cases/protocols/pressure_check.h).
// Read and checked as `shearband check` does; were it accepted, it would
// run (briefly) to show what the engine then does.
void pressure_beyond_contacts(SceneOutcome& o, const SceneSize&) {
  const std::string text = R"(
[case]
name = "stability_pressure"
kind = "biaxial"
[world]
local_damping = 0.5
[specimen]
kind = "hex"
radius = 1e-3
long_row = 8
rows = 8
[contact]
law = "linear"
kn = 8e7
ks = 8e7
friction = 0.5
[preparation]
max_steps = 20000
[boundary]
lateral = "walls"
pressure = 2.4e7
[shear]
axial_strain = 0.001
inertial_number = 1e-3
[output]
energy = false
)";
  try {
    CaseReader check = CaseReader::from_string(text, "stability_pressure (case text)");
    check_case(check);
    // Accepted: run it where it cannot disturb anything.
    const std::filesystem::path dir =
        std::filesystem::temp_directory_path() / ("shearband_stability_" + std::to_string(getpid()));
    CaseReader r = CaseReader::from_string(text, "stability_pressure (case text)");
    try {
      run_case(r, {dir, true});
      o.diagnosis = "accepted and run without an error";
    } catch (...) {
      std::filesystem::remove_all(dir);
      throw;
    }
    std::filesystem::remove_all(dir);
  } catch (const CaseError& e) {
    o.stopped = true;
    o.diagnosis = std::string("case error: ") + e.what();
  } catch (const InstabilityError& e) {
    o.stopped = true;
    o.steps = -1;  // somewhere in the run
    o.diagnosis = std::string("instability: ") + e.what();
  }
}

}  // namespace

std::vector<Scene> stability_scenes() {
  return {
      {"walls 1e13 N/m, grains 1e5 N/m", "002's wall stiffness against soft grains", stiff_walls},
      {"membrane discs 1e-3 of a grain's mass", "001's membranes, made light", light_membranes},
      {"k_n contrast 1e4 between contact types", "two grain materials, 1e8 and 1e4 N/m", stiffness_contrast},
      {"rolling arm eta = 1e-3 m on 0.6-1 mm discs", "001's largest eta, Iwashita-Oda", long_rolling_arm},
      {"rolling springs k_r = 1e4 k_s Rbar^2", "very stiff rolling resistance (rrlinear)", stiff_rolling},
      {"003 dashpots (Table 2, no rolling)", "c_r, c_theta = 1 on 5 mm discs; the dashpots set the step (default)",
       [](SceneOutcome& o, const SceneSize& n) { dashpots_003(o, n, StiffDashpots::kSetStep); }},
      {"003 dashpots, scaled inertia", "the same with world.scale_damped_inertia: the springs' step",
       [](SceneOutcome& o, const SceneSize& n) { dashpots_003(o, n, StiffDashpots::kScale); }},
      {"003 dashpots, implicit", "the same with world.implicit_dashpots: the springs' step",
       [](SceneOutcome& o, const SceneSize& n) { dashpots_003(o, n, StiffDashpots::kImplicit); }},
      {"local damping 0", "no damping but friction", [](SceneOutcome& o, const SceneSize& n) { local_damping(o, n, 0.0); }},
      {"local damping 0.99", "damping close to 1", [](SceneOutcome& o, const SceneSize& n) { local_damping(o, n, 0.99); }},
      {"clumps of 3 nearly coincident pebbles", "pebble centres 1e-3 r apart", coincident_pebbles},
      {"a disc 0.8 r inside a wall", "a placement mistake", disc_in_wall},
      {"pressure beyond the contacts: 2 p t / k_n = 0.6", "a biaxial case at 24 MPa with k_n = 8e7 N/m",
       pressure_beyond_contacts},
  };
}

}  // namespace sb::cases
