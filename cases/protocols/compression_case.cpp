#include "cases/protocols/compression_case.h"

#include "cases/outputs/output.h"
#include "cases/outputs/progress.h"
#include "cases/outputs/state_hash.h"
#include "cases/specimens/scene.h"

#include <chrono>
#include <cmath>
#include <random>
#include <sstream>

namespace sb::cases {

namespace {

// The box's walls reach past each corner by this fraction of its larger side.
constexpr double kOverhang = 0.05;  // -

}  // namespace

CompressionCase load_compression(CaseReader& r, CaseInfo info) {
  CompressionCase c;
  c.info = std::move(info);
  c.world = read_world(r);
  c.law = read_contact(r);
  const double w = r.number("sample.width", Range::positive(), "m");
  const double h = r.number("sample.height", Range::positive(), "m");
  c.sample.lo = Vec2(0.0, 0.0);
  c.sample.hi = Vec2(w, h);
  c.sample.count = static_cast<int>(r.integer("sample.count", 1, 10'000'000, "discs"));
  c.sample.sizes.d_min = r.number("sample.diameter_min", Range::positive(), "m");
  c.sample.sizes.d_max = r.number("sample.diameter_max", Range::positive(), "m");
  if (c.sample.sizes.d_max < c.sample.sizes.d_min) r.fail("sample.diameter_max", "must be >= sample.diameter_min");
  c.sample.density = r.number("sample.density", 2600.0, Range::positive(), "kg/m^3");
  c.strain_rate = r.number("compression.strain_rate", Range::positive(), "1/s");
  c.final_strain = r.number("compression.final_strain", {0.0, 0.9, true, false}, "axial strain");
  c.output = read_output(r);
  return c;
}

nlohmann::json run_compression(const CompressionCase& c, const RunOptions& opts, const nlohmann::json& echo) {
  const auto wall_start = std::chrono::steady_clock::now();
  std::mt19937_64 rng(c.info.seed);
  World world(c.world);
  world.set_law(c.law);
  for (const DiscDef& d : random_discs(c.sample, rng)) world.add_disc(d);
  const double W = c.sample.hi.x(), H0 = c.sample.hi.y();
  // Walls 5% of the larger side longer at each end, so corners stay closed;
  // the top one closes at the strain rate.
  const double e = kOverhang * std::max(W, H0);
  const BoxWalls box = add_box(world, c.sample.lo, c.sample.hi, {e, e, kWall, kWall});
  const Index bottom = box.bottom, top = box.top, left = box.left, right = box.right;
  world.walls().vel[static_cast<std::size_t>(top)] = Vec2(0.0, -c.strain_rate * H0);
  const double t = c.world.thickness;

  SeriesWriter series(opts.out / "series.csv",
                      {"step", "time", "axial_strain", "sigma_top", "sigma_bottom", "sigma_left", "sigma_right",
                       "kinetic_energy", "coordination", "wall_s"});
  Progress progress(opts.quiet, c.output.progress_every);
  double axial = 0.0, peak = 0.0;
  auto record = [&]() {
    const auto& f = world.walls().force;
    const double height = world.walls().p0[top].y() - world.walls().p0[bottom].y();
    const auto n = world.count_contacts();
    const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    // Compression positive: the grains push the top wall up (+y), the
    // bottom wall down, the left wall to -x, the right wall to +x.
    const double s_top = f[top].y() / (W * t);
    peak = std::max(peak, s_top);
    series.row({static_cast<double>(world.step_index()), world.time(), axial, s_top, -f[bottom].y() / (W * t),
                -f[left].x() / (height * t), f[right].x() / (height * t), world.kinetic_energy(),
                2.0 * n.particle_particle / world.bodies().size(), wall_s});
  };
  while (axial < c.final_strain) {
    world.step();
    axial = (H0 - world.walls().p0[top].y()) / H0;
    if (world.step_index() % c.output.record_every == 0) record();
    if (world.step_index() % 256 == 0) {
      std::ostringstream m;
      m << "axial strain " << 100 * axial << "%, sigma_top " << world.walls().force[top].y() / (W * t) / 1e3 << " kPa";
      progress.update("compression", axial / c.final_strain, world.step_index(), m.str());
    }
  }
  record();
  series.commit();
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  nlohmann::json s;
  s["case"] = echo;
  s["discs"] = world.bodies().size();
  s["steps"] = world.step_index();
  s["dt"] = world.dt();
  s["time"] = world.time();
  s["final_axial_strain"] = axial;
  s["peak_sigma_top"] = peak;
  s["wall_s"] = wall_s;
  s["steps_per_s"] = world.step_index() / wall_s;
  s["state_hash"] = hex(state_hash(world));
  write_json(opts.out / "summary.json", s);
  return s;
}

}  // namespace sb::cases
