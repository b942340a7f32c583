#include "cases/specimens/biaxial_specimen.h"

#include "cases/input/case_common.h"
#include "clumps/replace.h"
#include "clumps/templates.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace sb::cases {

namespace {

// Platen overhang in specimen widths and side-wall overhang in specimen
// heights (biaxial_box): platens three specimen widths long, side walls
// 10% longer than the height at each end, so the corners stay closed
// while the walls move (the specimen widens as it is sheared).
constexpr double kPlatenOverhangWidths = 1.0;  // -
constexpr double kSideOverhangHeights = 0.1;   // -

// The walls of the disc world in which a clump specimen's discs are
// expanded reach this far past every corner: the walls stay still there,
// so any length beyond the specimen's size (mm to cm) does.
constexpr double kDiscWorldOverhang = 1.0;  // m

// Discs at `scale` of their size as grains of the specimen.
void add_grains(World& world, Specimen& s, const std::vector<DiscDef>& discs, double scale) {
  for (const DiscDef& d : discs) {
    DiscDef g = d;
    g.radius *= scale;
    g.material = kGrain;
    s.grains.push_back(world.add_disc(g));
    s.final_radius.push_back(d.radius);
    s.solid_area += kPi * d.radius * d.radius;
  }
}

// 001 §3: the disc sample is generated first (radius expansion in the
// box, in a world of its own), then every disc is replaced by a clump of
// the template whose equivalent diameter and centroid are the disc's, with
// a random orientation; the overlaps this creates are relaxed by the
// consolidation that follows (servo walls, preparation friction and
// damping).
void add_clump_grains(World& world, Specimen& s, const std::vector<DiscDef>& discs, const RandomSampleSpec& spec,
                      const std::string& clump, std::uint64_t seed, const DiscPreparation& prep) {
  World discs_world(prep.world);
  discs_world.set_law(prep.law);
  std::vector<Index> bodies;
  std::vector<double> final_radii;
  for (const DiscDef& d : discs) {
    DiscDef g = d;
    g.radius *= spec.radius_scale;
    bodies.push_back(discs_world.add_disc(g));
    final_radii.push_back(d.radius);
  }
  const Vec2 lo = spec.lo, hi = spec.hi;
  add_box(discs_world, lo, hi, {kDiscWorldOverhang, kDiscWorldOverhang, kWall, kSideWall});
  expand_radii(discs_world, bodies, final_radii, spec.radius_scale, std::max(1, prep.expansion_steps), spec.density);
  std::vector<Vec2> centres;
  std::vector<double> radii;
  for (Index b = 0; b < discs_world.bodies().size(); ++b) {
    centres.push_back(discs_world.bodies().pos[static_cast<std::size_t>(b)]);
    radii.push_back(discs[static_cast<std::size_t>(b)].radius);
  }
  const ClumpTemplate shape = named_template(clump, 1.0);
  const Replacement rep = replace_discs(centres, radii, shape, {seed, lo, hi});
  std::vector<ClumpPlacement> small = rep.clumps;
  for (ClumpPlacement& p : small) p.equivalent_diameter *= kClumpInsertScale;
  s.grains = add_clumps(world, shape, small, spec.density, kGrain);
  s.clump_growth = true;
  for (const ClumpPlacement& p : rep.clumps) s.solid_area += 0.25 * kPi * p.equivalent_diameter * p.equivalent_diameter;
  s.report["sample"] = {{"kind", "clumps"},
                        {"template", clump},
                        {"clumps", rep.report.clumps},
                        {"pebbles", rep.report.pebbles},
                        {"solid_fraction_before", rep.report.solid_fraction_before},
                        {"covered_fraction_before", rep.report.covered_fraction_before},
                        {"covered_fraction_after", rep.report.covered_fraction_after},
                        {"max_overlap_ratio", rep.report.max_overlap_ratio},
                        {"overlapping_pairs", rep.report.overlapping_pairs}};
}

}  // namespace

BoxSpec biaxial_box(const Vec2& lo, const Vec2& hi) {
  return {kPlatenOverhangWidths * (hi.x() - lo.x()), kSideOverhangHeights * (hi.y() - lo.y()), kWall, kSideWall};
}

nlohmann::json grading_report(const std::vector<DiscDef>& discs) {
  std::vector<double> d;
  for (const DiscDef& g : discs) d.push_back(2.0 * g.radius);
  std::sort(d.begin(), d.end());
  double total = 0.0;
  for (double x : d) total += x * x;
  auto finer = [&](double fraction) {
    double acc = 0.0;
    for (double x : d) {
      acc += x * x;
      if (acc >= fraction * total) return x;
    }
    return d.empty() ? 0.0 : d.back();
  };
  const double d10 = finer(0.1), d50 = finer(0.5), d60 = finer(0.6);
  return {{"d_min", d.empty() ? 0.0 : d.front()}, {"d_max", d.empty() ? 0.0 : d.back()}, {"d10", d10}, {"d50", d50},
          {"d60", d60}, {"Cu", d10 > 0.0 ? d60 / d10 : 0.0}, {"by", "mass (area), as a sieve curve"}};
}

Specimen build_random_specimen(World& world, const RandomSampleSpec& spec, const std::string& clump,
                               std::uint64_t seed, const DiscPreparation& prep) {
  Specimen s;
  std::mt19937_64 rng(seed);
  const auto discs = random_discs(spec, rng);
  s.report["grading"] = grading_report(discs);
  for (const DiscDef& d : discs) s.mean_diameter += 2.0 * d.radius / static_cast<double>(discs.size());
  if (clump == "none")
    add_grains(world, s, discs, spec.radius_scale);
  else
    add_clump_grains(world, s, discs, spec, clump, seed, prep);
  s.walls = add_box(world, spec.lo, spec.hi, biaxial_box(spec.lo, spec.hi));
  return s;
}

Specimen build_hex_specimen(World& world, const ImperfectHexSpec& spec) {
  Specimen s;
  std::vector<DiscDef> discs;
  if (spec.regions.empty()) {
    HexSample h = hex_specimen(spec.specimen);
    discs = std::move(h.discs);
    s.report["sample"] = {{"kind", "hex"},
                          {"discs", h.report.discs},
                          {"width", h.report.width},
                          {"height", h.report.height},
                          {"box_porosity", h.report.box_porosity},
                          {"lattice_porosity", h.report.lattice_porosity}};
  } else {
    ImperfectSample h = imperfect_hex_specimen(spec);
    discs = std::move(h.discs);
    nlohmann::json regions = nlohmann::json::array();
    const bool jammed = h.report.packing == ImperfectionPacking::jammed;
    for (const auto& r : h.report.regions) {
      nlohmann::json j = {{"before", r.before}, {"removed", r.removed}, {"after", r.after}, {"porosity", r.porosity_after}};
      if (jammed) {  // sample_hex.h RegionReport: the network at the confining stress
        j["count_rounds"] = r.count_rounds;
        j["growth_friction"] = r.growth_friction;
        j["mean_contacts"] = r.mean_contacts;
        j["rattlers"] = r.rattlers;
        j["mean_stress"] = r.mean_stress;
        j["lattice_stress"] = r.lattice_stress;
        j["max_overlap"] = r.max_overlap;
        j["seconds"] = r.seconds;
      }
      regions.push_back(j);
    }
    s.report["sample"] = {{"kind", "hex_imperfect"},
                          {"packing", jammed ? "jammed" : "shaken"},
                          {"discs", h.report.discs},
                          {"box_porosity", h.report.box_porosity},
                          {"regions", regions}};
  }
  add_grains(world, s, discs, 1.0);
  // The box of the lattice (sample_hex.h): 2 r n_long wide, rows sqrt(3) r
  // apart plus a radius above and below.
  const double r = spec.specimen.radius;
  const double width = 2.0 * r * spec.specimen.n_long;
  const double height = (spec.specimen.rows - 1) * std::sqrt(3.0) * r + 2.0 * r;
  const Vec2 lo = spec.specimen.origin;
  const Vec2 hi(lo.x() + width, lo.y() + height);
  s.walls = add_box(world, lo, hi, biaxial_box(lo, hi));
  // Equal discs: 2r exactly; dispersed ones: their number mean.
  s.mean_diameter = 2.0 * r;
  if (spec.specimen.radius_dispersity > 0.0) {
    double sum = 0.0;
    for (const DiscDef& d : discs) sum += 2.0 * d.radius;
    s.mean_diameter = discs.empty() ? 0.0 : sum / static_cast<double>(discs.size());
    s.report["sample"]["radius_dispersity"] = spec.specimen.radius_dispersity;
  }
  return s;
}

}  // namespace sb::cases
