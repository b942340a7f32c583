// Reading a biaxial case file (see biaxial_case.h for the sections).
#include "cases/protocols/biaxial_case.h"

#include "cases/input/outputs_spec.h"
#include "cases/protocols/pressure_check.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace sb::cases {

AnyLawTable with_grain_friction(const AnyLawTable& law, double mu) {
  AnyLawTable out = law;
  std::visit(
      [mu](auto& t) {
        auto p = t.at(kGrain, kGrain);
        p.tangential.mu = mu;
        t.set(kGrain, kGrain, p);
      },
      out);
  return out;
}

AnyLawTable with_free_grain_rolling(const AnyLawTable& law) {
  AnyLawTable out = law;
  std::visit(
      [](auto& t) {
        auto p = t.at(kGrain, kGrain);
        p.rolling = decltype(p.rolling){};
        t.set(kGrain, kGrain, p);
      },
      out);
  return out;
}

namespace {

void read_random(CaseReader& r, BiaxialCase& c) {
  RandomSampleSpec& s = c.random;
  const double w = r.number("specimen.width", Range::positive(), "m, generation box");
  const double h = r.number("specimen.height", Range::positive(), "m, generation box");
  s.lo = Vec2(0.0, 0.0);
  s.hi = Vec2(w, h);
  if (!r.has("specimen.count")) r.fail("specimen.count", "required: the number of grains");
  s.count = static_cast<int>(r.integer("specimen.count", 1, 10'000'000, "grains"));
  s.sizes.grading_d = r.numbers("specimen.grading_d", {}, Range::positive(), "m, sieve sizes");
  if (r.has("specimen.grading_d")) {
    s.sizes.grading_pass = r.numbers("specimen.grading_pass", Range::closed(0.0, 1.0), "fraction finer by mass");
    if (s.sizes.grading_d.size() != s.sizes.grading_pass.size() || s.sizes.grading_d.size() < 2)
      r.fail("specimen.grading_pass", "must have as many entries as specimen.grading_d (at least 2)");
    for (std::size_t i = 1; i < s.sizes.grading_d.size(); ++i)
      if (!(s.sizes.grading_d[i] > s.sizes.grading_d[i - 1]) || s.sizes.grading_pass[i] < s.sizes.grading_pass[i - 1])
        r.fail("specimen.grading_d", "sizes must increase and passing fractions must not decrease");
    if (std::fabs(s.sizes.grading_pass.back() - 1.0) > 1e-9) r.fail("specimen.grading_pass", "must end at 1");
    s.sizes.d_min = s.sizes.grading_d.front();
    s.sizes.d_max = s.sizes.grading_d.back();
  } else {
    s.sizes.d_min = r.number("specimen.diameter_min", Range::positive(), "m");
    s.sizes.d_max = r.number("specimen.diameter_max", Range::positive(), "m");
    if (s.sizes.d_max < s.sizes.d_min) r.fail("specimen.diameter_max", "must be >= specimen.diameter_min");
  }
  s.density = r.number("specimen.density", 2600.0, Range::positive(), "kg/m^3");
  s.radius_scale = r.number("specimen.radius_scale", 0.7, {0.0, 1.0, true, false}, "generation radius / final radius");
  s.material = kGrain;
  c.density = s.density;
  c.clump = r.choice("specimen.clump", "none", {"none", "square", "triangle"});
}

void read_hex(CaseReader& r, BiaxialCase& c) {
  HexSpec& h = c.hex.specimen;
  h.radius = r.number("specimen.radius", 0.005, Range::positive(), "m");
  h.n_long = static_cast<int>(r.integer("specimen.long_row", 50, 2, 100000, "discs in a long row"));
  h.rows = static_cast<int>(r.integer("specimen.rows", 100, 2, 100000, "rows"));
  h.density = r.number("specimen.density", 2600.0, Range::positive(), "kg/m^3");
  h.material = kGrain;
  c.density = h.density;
  h.radius_dispersity =
      r.number("specimen.radius_dispersity", 0.0, Range::closed(0.0, 0.2), "-, radii uniform in [(1 - d) r, r]");
  h.dispersity_seed = c.info.seed;
  c.hex.target_porosity = r.number("specimen.imperfection_porosity", 0.25, {0.0, 1.0, true, true}, "local porosity");
  c.hex.seed = c.info.seed;
  // How the imperfect regions are filled (cases/specimens/sample_hex.h).
  const std::string packing = r.choice("specimen.imperfection_packing", "shaken", {"shaken", "jammed"});
  c.hex.packing = packing == "jammed" ? ImperfectionPacking::jammed : ImperfectionPacking::shaken;
  // A jammed region grows with the case's grain stiffnesses and a friction
  // of its own (-1: the case's contact.friction).
  const double mu_grow = r.number("specimen.imperfection_growth_friction", -1.0, Range::at_least(-1.0),
                                  "grain friction while a jammed region grows; -1 = contact.friction");
  std::visit(
      [&](const auto& t) {
        const auto& p = t.at(kGrain, kGrain);
        c.hex.jam.kn = p.normal.kn;
        c.hex.jam.ks = p.tangential.ks;
        c.hex.jam.friction = mu_grow >= 0.0 ? mu_grow : p.tangential.mu;
      },
      c.law);
  if (mu_grow < 0.0 && mu_grow != -1.0)
    r.fail("specimen.imperfection_growth_friction", "must be >= 0, or -1 for contact.friction");
  const std::size_t n = r.table_count("specimen.imperfection");
  for (std::size_t i = 0; i < n; ++i) {
    const std::string p = "specimen.imperfection[" + std::to_string(i) + "]";
    Region reg;
    const auto xy = r.numbers(p + ".polygon", {}, Range{}, "m, [x0, y0, x1, y1, ...]");
    if (r.has(p + ".polygon")) {
      if (xy.size() < 6 || xy.size() % 2) r.fail(p + ".polygon", "needs at least 3 vertices as [x0, y0, x1, y1, ...]");
      reg.shape = Region::Shape::polygon;
      for (std::size_t k = 0; k < xy.size(); k += 2) reg.polygon.emplace_back(xy[k], xy[k + 1]);
    } else {
      reg.shape = Region::Shape::circle;
      if (!r.has(p + ".centre")) r.fail(p, "an imperfection needs a centre and a radius, or a polygon");
      reg.circle.centre = r.vec2(p + ".centre", "m");
      reg.circle.radius = r.number(p + ".radius", Range::positive(), "m");
    }
    c.hex.regions.push_back(reg);
  }
}

}  // namespace

BiaxialCase load_biaxial(CaseReader& r, CaseInfo info) {
  BiaxialCase c;
  c.info = std::move(info);
  c.world = read_world(r);
  c.law = read_contact(r);

  const std::string kind = r.choice("specimen.kind", "random", {"random", "hex"});
  c.specimen = kind == "hex" ? SpecimenKind::kHex : SpecimenKind::kRandom;
  if (c.specimen == SpecimenKind::kRandom)
    read_random(r, c);
  else
    read_hex(r, c);

  c.prep.expansion_steps = static_cast<int>(r.integer("preparation.expansion_steps", 2000, 0, 100'000'000, "steps"));
  c.prep.friction = r.number("preparation.friction", -1.0, Range::at_least(-1.0), "grain friction; -1 = shearing value");
  c.prep.free_rolling = r.choice("preparation.rolling", "case", {"case", "free"}) == "free";
  c.prep.local_damping =
      r.number("preparation.local_damping", -1.0, {-1.0, 1.0, false, true}, "PFC alpha while preparing; -1 = world's");
  c.prep.tolerance = r.number("preparation.tolerance", 0.01, {0.0, 1.0, true, true}, "relative stress error");
  c.prep.unbalanced = r.number("preparation.unbalanced", 0.01, {0.0, 1.0, true, true}, "unbalanced-force ratio");
  c.prep.max_steps = r.integer("preparation.max_steps", 2'000'000, 1, INT64_MAX, "steps per stage");
  c.prep.check_every = r.integer("preparation.check_every", 200, 1, 1'000'000, "steps between convergence checks");

  const std::string lateral = r.choice("boundary.lateral", "membrane", {"membrane", "walls", "grain_pressure"});
  c.lateral = lateral == "walls" ? Lateral::kWalls : lateral == "grain_pressure" ? Lateral::kGrainPressure
                                                                                 : Lateral::kMembrane;
  c.pressure = r.number("boundary.pressure", 1e5, Range::positive(), "Pa, confining stress");
  c.hex.jam.pressure = c.pressure;  // a jammed region's network is measured at it
  c.hex.jam.thickness = c.world.thickness;
  c.grain_bin = r.number("boundary.grain_bin", 0.0, Range::non_negative(), "m, 0 = a quarter of the mean grain diameter");

  c.membrane.diameter = r.number("membrane.diameter", 0.5e-3, Range::positive(), "m (001 Table 2)");
  c.membrane.kn = r.number("membrane.kn", 8e6, Range::positive(), "N/m, bond normal stiffness");
  c.membrane.ks = r.number("membrane.ks", 8e6, Range::non_negative(), "N/m, bond shear stiffness");
  c.membrane.strength = r.number("membrane.strength", 1e50, Range::positive(), "N, bond strengths");
  c.membrane.density = r.number("membrane.density", 2600.0, Range::positive(), "kg/m^3");
  c.membrane.material = kMembrane;

  const std::string mode = r.choice("shear.mode", "drained", {"drained", "constant_volume"});
  c.shear.mode = mode == "constant_volume" ? ShearMode::kConstantVolume : ShearMode::kDrained;
  c.shear.final_strain = r.number("shear.axial_strain", 0.1, {0.0, 0.5, true, false}, "final axial strain");
  c.shear.strain_rate = r.number("shear.strain_rate", 0.0, Range::non_negative(), "1/s, 0 = from inertial_number");
  c.shear.inertial_number =
      r.number("shear.inertial_number", 0.0, Range::non_negative(), "-, 0 = from strain_rate (002 Eq. 2)");
  if ((c.shear.strain_rate > 0.0) == (c.shear.inertial_number > 0.0))
    r.fail(r.has("shear.strain_rate") ? "shear.strain_rate" : "shear.inertial_number",
           "give exactly one of shear.strain_rate (1/s) and shear.inertial_number");
  c.shear.ramp_strain = r.number("shear.ramp_strain", 0.002, Range::non_negative(), "axial strain of the smooth start");

  c.output = read_output(r);
  c.energy = r.boolean("output.energy", true);
  c.save_states = r.boolean("output.save_states", false);
  c.start_from = r.text("case.start_from", "");
  if (r.has("case.start_from")) {
    std::error_code ec;  // e.g. a name too long for the file system: no such file either
    if (!std::filesystem::is_regular_file(c.start_from, ec))
      r.fail("case.start_from", "no such file (a state written by a run with [output] save_states = true)");
  }
  c.outputs = read_outputs_spec(r);

  // d50 of the grains (number median of the diameters; 001 reports 1.59 mm).
  if (c.specimen == SpecimenKind::kHex) {
    c.d50 = 2.0 * c.hex.specimen.radius;
  } else if (c.random.sizes.grading_d.empty()) {
    c.d50 = 0.5 * (c.random.sizes.d_min + c.random.sizes.d_max);
  } else {
    const auto& d = c.random.sizes.grading_d;
    const auto& f = c.random.sizes.grading_pass;
    c.d50 = d.back();
    for (std::size_t i = 1; i < d.size(); ++i)
      if (f[i] >= 0.5) {
        c.d50 = d[i - 1] + (d[i] - d[i - 1]) * (0.5 - f[i - 1]) / std::max(f[i] - f[i - 1], 1e-300);
        break;
      }
  }
  check_pressure_carried(r, c);
  return c;
}

}  // namespace sb::cases
