// The imperfect specimen's regions filled as a jammed irregular packing
// (issue 13, deliverable 2; cases/specimens/sample_hex.h
// ImperfectionPacking::jammed), the shaken reading kept as it was, the
// size dispersity of the hexagonal specimens (deliverable 3), and the case
// keys that choose them. Expected values are computed here from the discs
// (exact areas by numerical integration, overlaps and near contacts by
// brute force), not taken from the builder's own report.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <iostream>
#include <limits>
#include <string>
#include <vector>

#include "cases/input/case_common.h"
#include "cases/input/case_reader.h"
#include "cases/protocols/biaxial_case.h"
#include "cases/specimens/sample_hex.h"
#include "core/errors.h"

using namespace sb;
using namespace sb::cases;

namespace {

constexpr double kR = 0.005;  // m, 003 §3

// Area of disc (c, r) inside the circle w by the midpoint rule over n x n
// cells of the disc's bounding square: independent of the closed-form lens
// in sample_hex.cpp; error ~ (perimeter x cell) / 2, about 1e-4 of a disc
// at n = 400.
double grid_area_in_circle(const Vec2& c, double r, const Circle& w, int n = 400) {
  const double h = 2.0 * r / n;
  long long in = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const Vec2 p(c.x() - r + (i + 0.5) * h, c.y() - r + (j + 0.5) * h);
      if ((p - c).squaredNorm() <= r * r && (p - w.centre).squaredNorm() <= w.radius * w.radius) ++in;
    }
  return static_cast<double>(in) * h * h;
}

double grid_porosity(const std::vector<DiscDef>& discs, const Circle& w) {
  double solid = 0.0;
  for (const DiscDef& d : discs) {
    const double dist = (d.position - w.centre).norm();
    if (dist >= w.radius + d.radius) continue;
    solid += dist + d.radius <= w.radius ? kPi * d.radius * d.radius : grid_area_in_circle(d.position, d.radius, w);
  }
  return 1.0 - solid / (kPi * w.radius * w.radius);
}

// Largest overlap r_i + r_j - |x_i - x_j| over all pairs, brute force (m).
double max_pair_overlap(const std::vector<DiscDef>& d) {
  double m = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < d.size(); ++i)
    for (std::size_t j = i + 1; j < d.size(); ++j) {
      const double rs = d[i].radius + d[j].radius;
      const double d2 = (d[i].position - d[j].position).squaredNorm();
      if (d2 < rs * rs) m = std::max(m, rs - std::sqrt(d2));
    }
  return m;
}

// The paper's imperfect specimen with the given packing.
ImperfectHexSpec paper_spec(ImperfectionPacking packing, double growth_friction = 0.5) {
  ImperfectHexSpec s = paper_imperfect_spec();
  s.packing = packing;
  s.jam.friction = growth_friction;
  return s;
}

const ImperfectSample& jammed_sample() {
  static const ImperfectSample s = imperfect_hex_specimen(paper_spec(ImperfectionPacking::jammed));
  return s;
}

// Case-file text of 003's imperfect free-rolling case with `set`
// assignments; the error it raises, or "".
std::string case_error(const std::vector<std::string>& sets) {
  try {
    auto r = CaseReader::from_file(std::string(SHEARBAND_SOURCE_DIR) + "/cases/seed003/imperfect_free_rolling.toml");
    for (const auto& s : sets) r.set(s);
    BiaxialCase c = load_biaxial(r, read_case_info(r, {"biaxial"}));
    r.finish();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

BiaxialCase load_paper_case(const std::vector<std::string>& sets) {
  auto r = CaseReader::from_file(std::string(SHEARBAND_SOURCE_DIR) + "/cases/seed003/imperfect_free_rolling.toml");
  for (const auto& s : sets) r.set(s);
  BiaxialCase c = load_biaxial(r, read_case_info(r, {"biaxial"}));
  r.finish();
  return c;
}

}  // namespace

// ------------------------------------------------------------- jammed fill

TEST(ImperfectJammed, PorosityWithinHalfADiscOfTheTarget) {
  const ImperfectSample& s = jammed_sample();
  const ImperfectHexSpec spec = paper_spec(ImperfectionPacking::jammed);
  ASSERT_EQ(s.report.regions.size(), 2u);
  int total_before = 0, total_after = 0;
  for (std::size_t k = 0; k < 2; ++k) {
    const Circle& w = spec.regions[k].circle;
    const RegionReport& rr = s.report.regions[k];
    const double area = kPi * w.radius * w.radius;
    const double half_disc = 0.5 * kPi * kR * kR / area;  // 0.0030
    // The porosity over the region from the discs themselves, by a grid
    // count independent of the closed-form measure.
    const double p = grid_porosity(s.discs, w);
    EXPECT_NEAR(p, 0.25, half_disc + 1e-4) << "region " << k + 1;
    EXPECT_NEAR(porosity(s.discs, w), p, 1e-4);
    // Every lattice disc with its centre in the circle was removed: the
    // lattice holds 151 or 152 such sites in a circle of 64.36 mm.
    int sites = 0;
    const HexSample lat = hex_specimen(spec.specimen);
    for (const DiscDef& d : lat.discs) sites += (d.position - w.centre).squaredNorm() <= w.radius * w.radius;
    EXPECT_EQ(rr.before, sites);
    EXPECT_EQ(rr.removed, sites);
    total_before += rr.before;
    total_after += rr.placed;
  }
  // What stays outside is the lattice; what is inside is the fill.
  EXPECT_EQ(static_cast<int>(s.discs.size()), 4950 - total_before + total_after);
}

TEST(ImperfectJammed, NoOverlapsAndEqualDiscs) {
  const ImperfectSample& s = jammed_sample();
  // Overlaps left from the DEM growth: its contacts were loaded to the
  // lattice's strain at 0.1 MPa (2.3e-4) and unloaded; 1e-3 r bounds it.
  EXPECT_LT(max_pair_overlap(s.discs), 1e-3 * kR);
  for (const DiscDef& d : s.discs) EXPECT_EQ(d.radius, kR);
  const Rect box = s.report.regular.box;
  for (const DiscDef& d : s.discs) {
    EXPECT_GE(d.position.x() - d.radius, box.lo.x() - 1e-12);
    EXPECT_LE(d.position.x() + d.radius, box.hi.x() + 1e-12);
  }
}

// The contact network of each region at the confining stress. What the
// builder reaches at the paper's porosity 0.25 (with growth friction 0.5)
// is measured here from the positions: a region disc's loaded contacts are
// the discs it would overlap when every disc is swollen by the lattice's
// strain at 0.1 MPa, eps = p t / (sqrt(3) k_n) (sample_hex.cpp, "Loaded
// state"), with a margin for the slight relaxation on unloading.
TEST(ImperfectJammed, ContactNetworkAtTheConfiningStress) {
  const ImperfectSample& s = jammed_sample();
  const ImperfectHexSpec spec = paper_spec(ImperfectionPacking::jammed);
  const double eps = spec.jam.pressure * spec.jam.thickness / (std::sqrt(3.0) * spec.jam.kn);
  for (std::size_t k = 0; k < 2; ++k) {
    const RegionReport& rr = s.report.regions[k];
    const Circle& w = spec.regions[k].circle;
    // The region's discs: not on a lattice site (the fill's positions are
    // random), found by their distance from the nearest site.
    const HexSample lat = hex_specimen(spec.specimen);
    std::vector<const DiscDef*> fill;
    for (const DiscDef& d : s.discs) {
      if ((d.position - w.centre).norm() > w.radius + 2.0 * kR) continue;
      double near = std::numeric_limits<double>::infinity();
      for (const DiscDef& q : lat.discs) near = std::min(near, (q.position - d.position).squaredNorm());
      if (std::sqrt(near) > 1e-9) fill.push_back(&d);
    }
    ASSERT_EQ(static_cast<int>(fill.size()), rr.placed);
    int rattlers = 0;
    long long contacts = 0;
    for (const DiscDef* f : fill) {
      int c = 0;
      for (const DiscDef& q : s.discs) {
        if (&q == f) continue;
        const double reach = (1.0 + 2.0 * eps) * (f->radius + q.radius);
        if ((q.position - f->position).squaredNorm() < reach * reach) ++c;
      }
      contacts += c;
      rattlers += c < 2;
    }
    const double mean = static_cast<double>(contacts) / static_cast<double>(fill.size());
    std::cout << "region " << k + 1 << ": " << fill.size() << " discs, porosity " << rr.porosity_after
              << ", near contacts per disc " << mean << ", rattlers " << rattlers << " (report: "
              << rr.mean_contacts << ", " << rr.rattlers << "), mean stress " << rr.mean_stress << " Pa vs lattice "
              << rr.lattice_stress << " Pa, " << rr.count_rounds << " rounds, " << rr.seconds << " s\n";
    // The near contacts include every loaded one (and a few at a gap below
    // the margin), so they bound the report from above.
    EXPECT_GE(mean + 1e-12, rr.mean_contacts);
    EXPECT_LE(rattlers, rr.rattlers);
    // The lattice's measure at the loaded state is p: the check that the
    // stress measure and the swelling agree (1% for the round-off of the
    // few lattice contacts that are not exactly at 2r).
    EXPECT_NEAR(rr.lattice_stress, spec.jam.pressure, 0.01 * spec.jam.pressure);
    EXPECT_EQ(rr.growth_friction, 0.5);
  }
}

TEST(ImperfectJammed, SeedDeterminesTheFill) {
  ImperfectHexSpec spec = paper_spec(ImperfectionPacking::jammed);
  spec.regions.resize(1);
  const ImperfectSample a = imperfect_hex_specimen(spec);
  const ImperfectSample b = imperfect_hex_specimen(spec);
  ASSERT_EQ(a.discs.size(), b.discs.size());
  for (std::size_t i = 0; i < a.discs.size(); ++i) {
    EXPECT_EQ(a.discs[i].position.x(), b.discs[i].position.x());
    EXPECT_EQ(a.discs[i].position.y(), b.discs[i].position.y());
  }
  spec.seed = 2;
  const ImperfectSample c = imperfect_hex_specimen(spec);
  bool differs = c.discs.size() != a.discs.size();
  for (std::size_t i = 0; !differs && i < a.discs.size(); ++i) differs = c.discs[i].position != a.discs[i].position;
  EXPECT_TRUE(differs);
}

// ----------------------------------------------------- shaken, as before

// The shaken reading is the default and unchanged: 26 lattice discs wholly
// inside each region removed, the rest within it moved, every other disc on
// its lattice site, porosity = lattice's in the circle + 26 pi r^2 / A
// (computed here by the grid count).
TEST(ImperfectJammed, ShakenIsTheDefaultAndUnchanged) {
  const ImperfectHexSpec def = paper_imperfect_spec();
  EXPECT_EQ(def.packing, ImperfectionPacking::shaken);
  const ImperfectSample s = imperfect_hex_specimen(paper_spec(ImperfectionPacking::shaken));
  ASSERT_EQ(s.discs.size(), 4898u);  // 003 §4
  const HexSample lat = hex_specimen(def.specimen);
  for (std::size_t k = 0; k < 2; ++k) {
    const Circle& w = def.regions[k].circle;
    const double area = kPi * w.radius * w.radius;
    EXPECT_NEAR(grid_porosity(s.discs, w), grid_porosity(lat.discs, w) + 26.0 * kPi * kR * kR / area, 2e-4);
    EXPECT_EQ(s.report.regions[k].removed, 26);
    EXPECT_EQ(s.report.regions[k].rattlers, 0);  // jammed-only fields stay empty
    EXPECT_EQ(s.report.regions[k].placed, 0);
  }
  // Outside the regions (centre beyond R + r from both): on the lattice
  // sites, bit for bit.
  std::vector<std::pair<double, double>> sites;
  for (const DiscDef& d : lat.discs) sites.emplace_back(d.position.x(), d.position.y());
  std::sort(sites.begin(), sites.end());
  int outside = 0;
  for (const DiscDef& d : s.discs) {
    bool far = true;
    for (const auto& g : def.regions) far = far && (d.position - g.circle.centre).norm() > g.circle.radius + kR;
    if (!far) continue;
    ++outside;
    EXPECT_TRUE(std::binary_search(sites.begin(), sites.end(), std::pair{d.position.x(), d.position.y()}));
  }
  EXPECT_GT(outside, 4500);
}

// ---------------------------------------------------------------- dispersity

TEST(HexDispersity, RadiiUniformInTheBand) {
  HexSpec spec;
  spec.radius_dispersity = 0.1;
  spec.dispersity_seed = 7;
  const HexSample s = hex_specimen(spec);
  const HexSample equal = hex_specimen(HexSpec{});
  ASSERT_EQ(s.discs.size(), 4950u);
  double sum = 0.0;
  for (const DiscDef& d : s.discs) {
    EXPECT_GE(d.radius, 0.9 * kR);
    EXPECT_LE(d.radius, kR);
    sum += d.radius;
  }
  // Mean (1 - d/2) r; standard error d r / sqrt(12 n) = 2.1e-6 m: 4 of them.
  const double n = static_cast<double>(s.discs.size());
  EXPECT_NEAR(sum / n, 0.95 * kR, 4.0 * 0.1 * kR / std::sqrt(12.0 * n));
  // Sites unchanged: each disc sits where the equal disc of its order does.
  for (std::size_t i = 0; i < s.discs.size(); ++i) EXPECT_EQ(s.discs[i].position, equal.discs[i].position);
  // No overlaps (shrinking only), and the seed matters.
  EXPECT_LE(max_pair_overlap(s.discs), 0.0);
  spec.dispersity_seed = 8;
  const HexSample other = hex_specimen(spec);
  int same = 0;
  for (std::size_t i = 0; i < s.discs.size(); ++i) same += other.discs[i].radius == s.discs[i].radius;
  EXPECT_LT(same, 10);
}

TEST(HexDispersity, ZeroIsTheEqualLatticeAndRangeIsChecked) {
  HexSpec spec;
  spec.dispersity_seed = 12345;  // unused at d = 0
  const HexSample s = hex_specimen(spec);
  for (const DiscDef& d : s.discs) EXPECT_EQ(d.radius, kR);
  spec.radius_dispersity = 0.25;
  EXPECT_THROW(hex_specimen(spec), InputError);
  spec.radius_dispersity = -0.01;
  EXPECT_THROW(hex_specimen(spec), InputError);
}

// ------------------------------------------------------------ case keys

TEST(ImperfectJammedKeys, ReadAndValidated) {
  const BiaxialCase def = load_paper_case({});
  EXPECT_EQ(def.hex.packing, ImperfectionPacking::shaken);
  EXPECT_EQ(def.hex.specimen.radius_dispersity, 0.0);
  const BiaxialCase c = load_paper_case({"specimen.imperfection_packing=\"jammed\"", "specimen.radius_dispersity=0.05",
                                         "specimen.imperfection_growth_friction=1.0"});
  EXPECT_EQ(c.hex.packing, ImperfectionPacking::jammed);
  EXPECT_EQ(c.hex.specimen.radius_dispersity, 0.05);
  EXPECT_EQ(c.hex.jam.friction, 1.0);
  EXPECT_EQ(c.hex.jam.kn, 2.5e8);  // the case's contact.kn, ks (003 Table 1)
  EXPECT_EQ(c.hex.jam.ks, 2.0e8);
  EXPECT_EQ(c.hex.jam.pressure, 1e5);
  // Growth friction defaults to the case's contact.friction.
  EXPECT_EQ(load_paper_case({"specimen.imperfection_packing=\"jammed\""}).hex.jam.friction, 0.5);

  std::string e = case_error({"specimen.imperfection_packing=\"loose\""});
  EXPECT_NE(e.find("specimen.imperfection_packing"), std::string::npos) << e;
  EXPECT_NE(e.find("shaken"), std::string::npos) << e;
  EXPECT_NE(e.find("jammed"), std::string::npos) << e;
  e = case_error({"specimen.radius_dispersity=0.3"});
  EXPECT_NE(e.find("specimen.radius_dispersity"), std::string::npos) << e;
  e = case_error({"specimen.imperfection_growth_friction=-0.5"});
  EXPECT_NE(e.find("specimen.imperfection_growth_friction"), std::string::npos) << e;
}
