#include "cases/app/bench.h"

#include "analysis/contact_stats.h"
#include "analysis/dissipation_binning.h"
#include "analysis/dissipation_map.h"
#include "analysis/fabric.h"
#include "analysis/polar_histogram.h"
#include "analysis/snapshot.h"
#include "analysis/stress.h"
#include "cases/input/case_common.h"
#include "cases/specimens/sample_random.h"
#include "cases/specimens/scene.h"
#include "clumps/replace.h"
#include "clumps/templates.h"
#include "core/controller.h"
#include "core/world.h"

#include <sys/resource.h>
#include <time.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>
#include <random>

namespace sb::cases {

namespace {

// The grain contact of the benchmark for each law: every key at the
// example the seeds give (core/law_keys.h; the parts' kNumbers cite them):
// k_n = k_s = 8e7 N/m (001 Table 2), Iwashita-Oda eta = 1e-5 m with
// Bardet-Huang k_r (001), RRLCM mu_r = 0.1 with k_r = k_s Rbar^2 (002
// App. B), 003's "rolling resistance 1" row of Table 2 without its two
// dashpots: Table 2's c_r and c_theta are absolute (N s/m, N m s/rad), sized
// for 003's 5 mm discs; on these 0.6-1 mm discs c_theta = 0.1 N m s/rad
// limits the step to about 5e-10 s (I / c), where the per-step radius
// expansion below outruns the grains' motion. The dashpot terms cost the
// same with c = 0. Friction mu (0 while preparing, 0.5 shearing).
template <class Law>
typename Law::Params grain_params(double mu) {
  typename Law::Params p;
  p.normal = examples<typename Law::NormalPart>();
  p.tangential = examples<typename Law::TangentialPart>();
  p.rolling = examples<typename Law::RollingPart>();
  p.tangential.mu = mu;
  Law::complete(p);
  return p;
}

template <class Law>
LawTable<Law> table(double mu_grain) {
  LawTable<Law> t(kMaterialCount, grain_params<Law>(mu_grain));
  t.set(kGrain, kWall, grain_params<Law>(0.0));  // frictionless walls
  return t;
}

double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

double peak_rss_bytes() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) * 1024.0;
}

// The box's walls reach past each corner by this fraction of its side.
constexpr double kBenchOverhang = 0.05;  // -

template <class Law>
nlohmann::json run_bench_law(const BenchOptions& o) {
  const double d_min = 1.24e-3, d_max = 1.96e-3, density = 2600.0;
  const double phi = 0.85;  // solid fraction after radius expansion
  // Box area from the expected solid area: E[d^2] for d uniform in [a, b].
  const double ed2 = (d_min * d_min + d_min * d_max + d_max * d_max) / 3.0;
  const double L = std::sqrt(o.n * 0.25 * kPi * ed2 / phi);
  const double rss0 = peak_rss_bytes();

  WorldSettings ws;
  ws.local_damping = 0.7;
  ws.threads = o.threads;
  World w(ws);
  w.set_law(table<Law>(0.0));
  std::mt19937_64 rng(o.seed);
  RandomSampleSpec spec;
  spec.count = o.n;
  spec.lo = Vec2(0.0, 0.0);
  spec.hi = Vec2(L, L);
  spec.sizes.d_min = d_min;
  spec.sizes.d_max = d_max;
  spec.density = density;
  spec.radius_scale = 0.7;
  const auto discs = random_discs(spec, rng);
  const bool clumps = o.clumps != "none";
  std::vector<Index> bodies;
  if (!clumps) {
    for (const DiscDef& d : discs) {
      DiscDef s = d;
      s.radius *= spec.radius_scale;
      bodies.push_back(w.add_disc(s));
    }
  } else {
    // 001 §3: each disc replaced by a clump of its equivalent diameter (at
    // the generation scale here; all grow together below).
    std::vector<Vec2> c;
    std::vector<double> r;
    for (const DiscDef& d : discs) {
      c.push_back(d.position);
      r.push_back(d.radius * spec.radius_scale);
    }
    const ClumpTemplate shape = named_template(o.clumps, 1.0);
    bodies = add_clumps(w, shape, replace_discs(c, r, shape, {o.seed, spec.lo, spec.hi}).clumps, density, kGrain);
  }
  // Walls 5% of the box longer at each end, all of the platens' material
  // (frictionless against the grains, table() above).
  const double e = kBenchOverhang * L;
  const BoxWalls box = add_box(w, spec.lo, spec.hi, {e, e, kWall, kWall});
  const Index bottom = box.bottom, top = box.top, left = box.left, right = box.right;

  // Radius expansion, 0.7 -> 1 in 2000 steps.
  const int grow = 2000;
  if (clumps) {
    grow_bodies(w, bodies, spec.radius_scale, grow);
  } else {
    std::vector<double> radii;
    for (const DiscDef& d : discs) radii.push_back(d.radius);
    expand_radii(w, bodies, radii, spec.radius_scale, grow, density);
  }
  // Servo on all four walls to the confining stress, then (timed part)
  // platens at the strain rate and the side walls on servo.
  // Relax 0.2 of the error per step, at most 0.05 m/s: the benchmark's
  // preparation need only be dense, not quasi-static like a biaxial run's.
  const ServoLaw servo{0.2, 0.05};  // -, m/s
  bool shearing = false;
  double platen_speed = 0.0;
  w.set_controller([&](World& world) {
    // As a biaxial run reads the ledger: the stored energy every 100 steps.
    if (o.accumulators != "none" && world.step_index() % 100 == 0) world.measure_elastic_next_step();
    Walls& walls = world.walls();
    const double width = walls.p0[right].x() - walls.p0[left].x();
    const double height = walls.p0[top].y() - walls.p0[bottom].y();
    auto hold = [&](Index wall, Vec2 inward, double length) {
      const double area = length * ws.thickness;
      const double stress = -walls.force[wall].dot(inward) / area;
      walls.vel[wall] = inward * servo.velocity(o.pressure - stress, walls.stiffness[wall] / area, world.dt());
    };
    hold(left, Vec2(1.0, 0.0), height);
    hold(right, Vec2(-1.0, 0.0), height);
    if (shearing) {
      walls.vel[top] = Vec2(0.0, -platen_speed);
      walls.vel[bottom] = Vec2(0.0, platen_speed);
    } else {
      hold(top, Vec2(0.0, -1.0), width);
      hold(bottom, Vec2(0.0, 1.0), width);
    }
  });
  w.run(4000);
  w.update_law(table<Law>(0.5));
  w.run(1000);
  shearing = true;
  {
    const double height = w.walls().p0[top].y() - w.walls().p0[bottom].y();
    // 0.2% axial strain per 20,000 steps, shared by the two platens.
    platen_speed = 0.5 * 0.002 * height / (20000.0 * w.dt());
  }
  // Accumulators as a biaxial run attaches them (biaxial_outputs.cpp).
  std::optional<DissipationMap> map;
  std::optional<PolarAccumulator> polar;
  DissipationBinning binning;
  if (o.accumulators != "none") {
    w.track_work(true);
    w.elastic_energy_every_step(false);
  }
  if (o.accumulators == "all") {
    const double pixel = 0.8e-3;  // m, 001 §4.3
    const int cells = static_cast<int>(std::ceil(1.2 * L / pixel));
    map.emplace(Vec2(-0.1 * L, -0.1 * L), pixel, cells, cells);
    polar.emplace(36);
    w.set_dissipation_observer([&](const std::vector<ContactDissipation>& d) {
      binning.add(d, &*map, &*polar, w.settings().threads);  // as a biaxial run bins them
    });
  }
  // Records as a biaxial run makes them (biaxial_shear.cpp): the contacts
  // of one step in every `record_every`, analysed after that step.
  const std::int64_t record_every = o.record_every >= 0 ? o.record_every : (o.accumulators == "all" ? 500 : 0);
  std::int64_t records = 0;
  double record_check = 0.0;  // a sum of the analysed values, printed so none is optimised away
  auto analyse_record = [&]() {
    const Snapshot s = make_snapshot(w, 0.0);
    const Mat2 sigma = average_stress(s.contacts, L * L, ws.thickness);
    const Coordination z = coordination(s);
    const std::vector<double> edges{0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0};
    const Histogram h = histogram(mobilisation(s, 0.5), edges);
    const Anisotropy an = anisotropy(s.contacts);
    record_check += stress_state(sigma).q + z.z_mech + h.mean + sliding_fraction(s) + an.a_n;
    ++records;
  };
  w.run(200);  // the platens start moving before timing
  const auto contacts0 = w.count_contacts();
  w.profile().reset();
  const auto t0 = std::chrono::steady_clock::now();
  const double cpu0 = cpu_seconds();
  if (record_every == 0) {
    w.run(o.steps);
  } else {
    for (std::int64_t i = 1; i <= o.steps; ++i) {
      const bool rec = i % record_every == 0;
      if (rec) w.record_contacts_next_step();
      w.step();
      if (rec) analyse_record();
    }
  }
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double cpu = cpu_seconds() - cpu0;
  const auto contacts1 = w.count_contacts();
  // Contacts per particle (a clump's pebble contacts count for the clump).
  const double cpp = 0.5 *
                     ((2.0 * contacts0.particle_particle + contacts0.particle_wall) +
                      (2.0 * contacts1.particle_particle + contacts1.particle_wall)) /
                     w.bodies().size();
  const StepProfile& p = w.profile();
  nlohmann::json j;
  j["particle_steps_per_s"] = static_cast<double>(o.n) * static_cast<double>(o.steps) / secs;
  if (clumps) {
    j["clumps"] = o.clumps;
    j["pebbles"] = w.shapes().size();
    j["pebble_steps_per_s"] = static_cast<double>(w.shapes().size()) * static_cast<double>(o.steps) / secs;
    j["pebble_steps_per_cpu_s"] = static_cast<double>(w.shapes().size()) * static_cast<double>(o.steps) / cpu;
  }
  j["threads"] = o.threads;
  j["n"] = o.n;
  j["steps"] = o.steps;
  j["contacts_per_particle"] = cpp;
  j["candidate_pairs_per_particle"] = static_cast<double>(w.candidate_pairs()) / o.n;
  j["seconds"] = secs;
  // CPU time of the process over the timed steps: with one thread, the
  // figure that other load on the machine disturbs least.
  j["cpu_seconds"] = cpu;
  j["particle_steps_per_cpu_s"] = static_cast<double>(o.n) * static_cast<double>(o.steps) / cpu;
  j["dt"] = w.dt();
  j["law"] = o.law;
  j["accumulators"] = o.accumulators;
  if (map) j["dissipation_total_J"] = map->total();
  j["record_every"] = record_every;
  j["records"] = records;
  if (records > 0) j["record_check"] = record_check;
  // Memory: the peak resident set the scene added, per particle and per
  // contact (at the end of the timed steps).
  const double scene_bytes = peak_rss_bytes() - rss0;
  j["bytes_per_particle"] = scene_bytes / o.n;
  j["bytes_per_contact"] = scene_bytes / static_cast<double>(contacts1.particle_particle + contacts1.particle_wall);
  j["profile_s"] = {{"update_broadphase", p.update_broadphase}, {"contact_forces", p.contact_forces},
                    {"integrate", p.integrate},                 {"update_shapes", p.update_shapes},
                    {"boundary_control", p.boundary_control},   {"proxies_moved", p.proxies_moved},
                    {"compactions", p.compactions},             {"implicit_dashpots", p.implicit_dashpots},
                    {"dashpot_iterations", p.dashpot_iterations}};
  return j;
}

}  // namespace

nlohmann::json run_bench(const BenchOptions& o) {
  nlohmann::json j;
  // "none": the plain law (free rolling), the benchmark's name for "linear".
  if (!with_law_named(o.law == "none" ? "linear" : o.law, [&]<class Law>() { j = run_bench_law<Law>(o); }))
    throw std::invalid_argument("bench --law must be none or a contact law: " + o.law);
  return j;
}

}  // namespace sb::cases
