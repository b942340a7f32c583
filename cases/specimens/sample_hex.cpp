#include "cases/specimens/sample_hex.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <string>

#include "cases/specimens/sample_random.h"
#include "cases/specimens/scene.h"
#include "core/errors.h"
#include "core/world.h"

namespace sb::cases {

namespace {

std::string num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// Deterministic draws from the raw 64-bit output of std::mt19937_64 (whose
// sequence the standard fixes), not std::uniform_*_distribution (whose
// algorithms differ between standard libraries).
double draw_unit(std::mt19937_64& g) {
  return static_cast<double>(g() >> 11) * 0x1.0p-53;
}  // [0, 1)
std::uint64_t draw_below(std::mt19937_64& g, std::uint64_t n) {  // uniform in [0, n), n > 0, by rejection
  const std::uint64_t limit = std::numeric_limits<std::uint64_t>::max() - std::numeric_limits<std::uint64_t>::max() % n;
  std::uint64_t x;
  do x = g();
  while (x >= limit);
  return x % n;
}

// Signed area of disc(0, r) ∩ triangle(0, a, b): split the edge a-b at the
// parameters t1 < t2 where it crosses the circle; the part inside the
// circle contributes its triangle cross(p, q)/2, each part outside the
// circular sector r^2/2 * angle(p, q). Summed over the edges of a polygon
// (vertices relative to the disc centre) this is the area of disc ∩ polygon,
// signed by the orientation. Inside and outside are decided by the roots,
// not by testing points: an edge tangent to the circle within round-off
// (discriminant <= 0) is all outside, and then its sector is right to
// within the area of a chord of length ~sqrt(r * round-off).
double disc_triangle_area(const Vec2& a, const Vec2& b, double r) {
  const Vec2 d = b - a;
  const double dd = d.squaredNorm();
  const double r2 = r * r;
  auto sector = [r2](const Vec2& p, const Vec2& q) { return 0.5 * r2 * std::atan2(cross(p, q), p.dot(q)); };
  if (!(dd > 0.0)) return 0.0;
  // |a + t d|^2 = r^2: dd t^2 + 2 (a.d) t + (a.a - r^2) = 0.
  const double bh = a.dot(d), c = a.squaredNorm() - r2;
  const double disc = bh * bh - dd * c;
  if (!(disc > 0.0)) return sector(a, b);
  const double s = std::sqrt(disc);
  const double t1 = std::max((-bh - s) / dd, 0.0), t2 = std::min((-bh + s) / dd, 1.0);
  if (!(t1 < t2)) return sector(a, b);
  const Vec2 p = t1 > 0.0 ? Vec2(a + t1 * d) : a;
  const Vec2 q = t2 < 1.0 ? Vec2(a + t2 * d) : b;
  return sector(a, p) + 0.5 * cross(p, q) + sector(q, b);
}

// Area of disc (c, r) ∩ polygon v[0..n), any orientation.
double disc_polygon_area(const Vec2& c, double r, const Vec2* v, std::size_t n) {
  double s = 0.0;
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) s += disc_triangle_area(v[j] - c, v[i] - c, r);
  return std::abs(s);
}

bool inside_polygon(const Vec2& p, const Polygon& poly) {  // crossing number
  bool in = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Vec2& a = poly[i];
    const Vec2& b = poly[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) && p.x() < a.x() + (p.y() - a.y()) / (b.y() - a.y()) * (b.x() - a.x()))
      in = !in;
  }
  return in;
}

double point_segment_distance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 d = b - a;
  const double dd = d.squaredNorm();
  const double t = dd > 0.0 ? std::clamp((p - a).dot(d) / dd, 0.0, 1.0) : 0.0;
  return (p - (a + t * d)).norm();
}

double point_polygon_edge_distance(const Vec2& p, const Polygon& poly) {
  double m = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++)
    m = std::min(m, point_segment_distance(p, poly[j], poly[i]));
  return m;
}

bool segments_cross(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const double d1 = cross(b - a, c - a), d2 = cross(b - a, d - a);
  const double d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0)) && d1 != 0 && d2 != 0 && d3 != 0 && d4 != 0;
}

double polygon_polygon_distance(const Polygon& p, const Polygon& q) {
  if (inside_polygon(p[0], q) || inside_polygon(q[0], p)) return 0.0;
  double m = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0, j = p.size() - 1; i < p.size(); j = i++)
    for (std::size_t k = 0, l = q.size() - 1; k < q.size(); l = k++) {
      if (segments_cross(p[j], p[i], q[l], q[k])) return 0.0;
      m = std::min({m, point_segment_distance(p[i], q[l], q[k]), point_segment_distance(q[k], p[j], p[i])});
    }
  return m;
}

// ------------------------------------------------------------- regions

bool in_region(const Vec2& p, const Region& g) {
  if (g.shape == Region::Shape::circle) return (p - g.circle.centre).squaredNorm() <= g.circle.radius * g.circle.radius;
  return inside_polygon(p, g.polygon);
}

// The disc (p, r) lies wholly in the region, so removing it takes exactly
// pi r^2 out of the region's solid area.
bool disc_wholly_in_region(const Vec2& p, double r, const Region& g) {
  if (g.shape == Region::Shape::circle) {
    const double room = g.circle.radius - r;
    return room >= 0.0 && (p - g.circle.centre).squaredNorm() <= room * room;
  }
  return inside_polygon(p, g.polygon) && point_polygon_edge_distance(p, g.polygon) >= r;
}

double region_area(const Region& g) {
  return g.shape == Region::Shape::circle ? window_area(g.circle) : window_area(g.polygon);
}
double disc_area_in_region(const Vec2& c, double r, const Region& g) {
  return g.shape == Region::Shape::circle ? disc_area_in(c, r, g.circle) : disc_area_in(c, r, g.polygon);
}

Rect region_bounds(const Region& g) {
  if (g.shape == Region::Shape::circle) {
    const Vec2 e(g.circle.radius, g.circle.radius);
    return {g.circle.centre - e, g.circle.centre + e};
  }
  Rect b{g.polygon[0], g.polygon[0]};
  for (const Vec2& v : g.polygon) {
    b.lo = b.lo.cwiseMin(v);
    b.hi = b.hi.cwiseMax(v);
  }
  return b;
}

double region_distance(const Region& a, const Region& b) {
  using S = Region::Shape;
  if (a.shape == S::circle && b.shape == S::circle)
    return std::max(0.0, (a.circle.centre - b.circle.centre).norm() - a.circle.radius - b.circle.radius);
  if (a.shape == S::polygon && b.shape == S::polygon) return polygon_polygon_distance(a.polygon, b.polygon);
  const Circle& c = a.shape == S::circle ? a.circle : b.circle;
  const Polygon& p = a.shape == S::circle ? b.polygon : a.polygon;
  if (inside_polygon(c.centre, p)) return 0.0;
  return std::max(0.0, point_polygon_edge_distance(c.centre, p) - c.radius);
}

// Largest size dispersity offered (HexSpec::radius_dispersity): discs down
// to 0.8 r. A "small" dispersity (issue 13); beyond it the lattice is no
// longer the paper's specimen in any sense.
constexpr double kMaxDispersity = 0.2;  // -

// The radii of a dispersed lattice come from a generator of their own,
// seeded through a seed_seq (its algorithm is fixed by the standard) with
// this tag beside the case's seed, so that they share no stream with the
// imperfections' generator seeded with the bare seed.
constexpr std::uint64_t kDispersityStream = 0x6469737065727365ULL;  // "disperse"

void check_spec(const HexSpec& s) {
  if (!(s.radius > 0.0) || !std::isfinite(s.radius))
    throw InputError("hex: radius must be > 0 m (got " + num(s.radius) + ")");
  if (s.n_long < 1) throw InputError("hex: n_long must be >= 1 (got " + std::to_string(s.n_long) + ")");
  if (s.rows < 1) throw InputError("hex: rows must be >= 1 (got " + std::to_string(s.rows) + ")");
  if (!(s.density > 0.0)) throw InputError("hex: density must be > 0 kg/m^3 (got " + num(s.density) + ")");
  if (!(s.gap > -s.radius) || !std::isfinite(s.gap))
    throw InputError("hex: gap must be > -radius, an overlap below one radius (got " + num(s.gap) + " m)");
  if (!(s.radius_dispersity >= 0.0 && s.radius_dispersity <= kMaxDispersity))
    throw InputError("hex: radius_dispersity must be in [0, " + num(kMaxDispersity) + "] (got " +
                     num(s.radius_dispersity) + ")");
}

// Width and height of the bounding box (row spacing sqrt(3)/2 * pitch).
Vec2 box_size(const HexSpec& s) {
  const double a = 2.0 * s.radius + s.gap;
  return {2.0 * s.radius + (s.n_long - 1) * a, 2.0 * s.radius + (s.rows - 1) * 0.5 * std::sqrt(3.0) * a};
}

// The lattice in row order (row 0 at the bottom, left to right).
std::vector<DiscDef> lattice(const HexSpec& s, HexReport& rep) {
  check_spec(s);
  const double r = s.radius, a = 2.0 * r + s.gap;
  const double h = 0.5 * std::sqrt(3.0) * a;  // row spacing
  std::vector<DiscDef> out;
  out.reserve(static_cast<std::size_t>(s.rows) * static_cast<std::size_t>(s.n_long));
  for (int j = 0; j < s.rows; ++j) {
    const bool long_row = j % 2 == 0;
    const int n = long_row ? s.n_long : s.n_long - 1;
    const double x0 = s.origin.x() + r + (long_row ? 0.0 : 0.5 * a);
    const double y = s.origin.y() + r + j * h;
    for (int i = 0; i < n; ++i) {
      DiscDef d;
      d.position = Vec2(x0 + i * a, y);
      d.radius = r;
      d.density = s.density;
      d.material = s.material;
      out.push_back(d);
    }
  }
  // Dispersity: r_i = r (1 - d u), u uniform in [0, 1), in lattice order.
  // Shrinking only: the sites stay where the equal discs put them.
  if (s.radius_dispersity > 0.0) {
    std::seed_seq seq{static_cast<std::uint32_t>(s.dispersity_seed), static_cast<std::uint32_t>(s.dispersity_seed >> 32),
                      static_cast<std::uint32_t>(kDispersityStream), static_cast<std::uint32_t>(kDispersityStream >> 32)};
    std::mt19937_64 g(seq);
    for (DiscDef& d : out) d.radius = r * (1.0 - s.radius_dispersity * draw_unit(g));
  }
  rep.discs = static_cast<int>(out.size());
  rep.long_rows = (s.rows + 1) / 2;
  rep.short_rows = s.rows / 2;
  rep.pitch = a;
  rep.box.lo = s.origin;
  rep.box.hi = s.origin + box_size(s);
  rep.width = rep.box.hi.x() - rep.box.lo.x();
  rep.height = rep.box.hi.y() - rep.box.lo.y();
  rep.lattice_porosity = hex_lattice_porosity(r, a);
  rep.box_porosity = porosity(out, rep.box);
  return out;
}

double solid_in_region(const std::vector<DiscDef>& discs, const std::vector<char>& removed, const Region& g) {
  double s = 0.0;
  for (std::size_t i = 0; i < discs.size(); ++i)
    if (!removed[i]) s += disc_area_in_region(discs[i].position, discs[i].radius, g);
  return s;
}


// ------------------------------------------------------------ jammed fill
//
// A region filled by DEM (ImperfectionPacking::jammed, issue 13):
//
//  1. Every lattice disc with its centre in the region is removed. The
//     lattice discs within kRingReach of the region's bounds stay, as fixed
//     bodies (kDofAll at rest: infinitely stiff surroundings, as a
//     consolidated lattice nearly is, 2.3e-4 strain at 0.1 MPa).
//  2. The region's count n = round(((1 - target) A - S_ring) / a) with A its
//     area, S_ring the fixed discs' area inside it (exact clipped measure)
//     and a the mean disc area (pi r^2 for equal discs).
//  3. n discs are placed at random (uniform in the region, rejected when
//     they overlap a fixed disc at full size or a placed one, all placed at
//     start_scale of their size: random sequential addition), in a World of
//     their own, and grown to full size in growth_steps (expand_radii,
//     cases/specimens/scene.h), then left to settle for settle_steps, with
//     local damping and the growth friction.
//  4. Loaded state: every disc of that world (region and ring) is swollen
//     by the strain eps_p = p t / (sqrt(3) k_n) that the hexagonal lattice
//     takes at the confining stress p (a lattice contact carries f = 2 p r t
//     / sqrt(3) and overlaps f / k_n = 2 r eps_p), which compresses the
//     cavity as the consolidated lattice around it is compressed, and the
//     discs settle again. The contacts then are the region's network at
//     that stress: their count per disc, the rattlers (fewer than 2), and
//     the mean stress sum over contacts of d_c f_n / (2 t V) (d_c centre to
//     contact point; the trace of the Love-Weber average, compression +),
//     for the region's discs (V their area / (1 - porosity)) and for the
//     ring's discs that touch six others of the ring (V the lattice cell
//     sqrt(3)/2 a^2): the latter is p by construction, the check of the
//     measure. The final radii are then set back (the output carries them).
//  5. The region's porosity is measured exactly; discs that settle across
//     the region's edge take area out of it, so if it is more than half a
//     mean disc from the target, n is corrected by the deficit and steps 3
//     to 5 are repeated (up to max_count_rounds; the closest is kept).
//
// Deterministic: one thread, the imperfections' std::mt19937_64.

// Lattice discs within this many radii of a region's bounds are kept in the
// region's world as its fixed surroundings: a region disc settles at most
// about one radius beyond the edge (into the site of a removed disc whose
// centre was just inside), so it can touch only discs within 3r.
constexpr double kRingReach = 3.0;  // r

// Random placement gives up after this many rejected positions in a row
// (the density at start_scale 0.7 is about 0.37, far below random
// sequential addition's jamming limit of 0.547 in 2D, so a few tries do).
constexpr long long kMaxPlacementTries = 1'000'000;

struct JamRound {
  std::vector<DiscDef> fill;  // final radii
  double solid = 0.0;         // m^2, ring + fill inside the region
  double mean_contacts = 0.0, mean_stress = 0.0, lattice_stress = 0.0, max_overlap = 0.0;
  int rattlers = 0;
};

JamRound jam_round(const std::vector<DiscDef>& ring, double s_ring, long long n, const Region& g,
                   const ImperfectHexSpec& spec, std::mt19937_64& rng) {
  const JamSpec& js = spec.jam;
  const double r = spec.specimen.radius, d = spec.specimen.radius_dispersity, s0 = js.start_scale;
  const double pitch = 2.0 * r + spec.specimen.gap;
  JamRound out;

  // Placement: radii drawn first (dispersity as the lattice's), then centres.
  std::vector<DiscDef> fill(static_cast<std::size_t>(n));
  for (DiscDef& f : fill) {
    f.radius = d > 0.0 ? r * (1.0 - d * draw_unit(rng)) : r;
    f.density = spec.specimen.density;
    f.material = spec.specimen.material;
  }
  const Rect b = region_bounds(g);
  for (std::size_t k = 0; k < fill.size(); ++k) {
    long long tries = 0;
    for (;;) {
      if (++tries > kMaxPlacementTries)
        throw InputError("imperfections: could not place region disc " + std::to_string(k + 1) + " of " +
                         std::to_string(n) + " at start_scale " + num(s0) + "; lower the start scale");
      const Vec2 p(b.lo.x() + (b.hi.x() - b.lo.x()) * draw_unit(rng), b.lo.y() + (b.hi.y() - b.lo.y()) * draw_unit(rng));
      if (!in_region(p, g)) continue;
      const double rk = s0 * fill[k].radius;
      bool free = true;
      for (const DiscDef& q : ring) {
        const double rs = rk + q.radius;
        if ((q.position - p).squaredNorm() < rs * rs) {
          free = false;
          break;
        }
      }
      for (std::size_t j = 0; free && j < k; ++j) {
        const double rs = rk + s0 * fill[j].radius;
        if ((fill[j].position - p).squaredNorm() < rs * rs) free = false;
      }
      if (!free) continue;
      fill[k].position = p;
      break;
    }
  }

  // The region's world: ring fixed, fill grown (LinearLaw, no dashpots:
  // the local damping settles it).
  WorldSettings ws;
  ws.thickness = js.thickness;
  ws.local_damping = js.local_damping;
  World w(ws);
  LinearLaw::Params lp;
  lp.normal.kn = js.kn;
  lp.tangential.ks = js.ks;
  lp.tangential.mu = js.friction;
  w.set_law(LawTable<LinearLaw>(1, lp));
  const Index n_ring = static_cast<Index>(ring.size());
  std::vector<double> final_radius;
  for (const DiscDef& q : ring) {
    DiscDef f = q;
    f.material = 0;
    f.fixed = kDofAll;
    w.add_disc(f);
    final_radius.push_back(q.radius);
  }
  std::vector<Index> grown;
  std::vector<double> grown_radius;
  for (const DiscDef& q : fill) {
    DiscDef f = q;
    f.material = 0;
    f.radius = s0 * q.radius;
    grown.push_back(w.add_disc(f));
    grown_radius.push_back(q.radius);
    final_radius.push_back(q.radius);
  }
  const double rho = spec.specimen.density;
  expand_radii(w, grown, grown_radius, s0, js.growth_steps, rho);
  w.run(js.settle_steps);

  // Loaded state (step 4 above).
  const double eps = js.pressure * js.thickness / (std::sqrt(3.0) * js.kn);
  const Index n_all = w.bodies().size();
  for (Index i = 0; i < n_all; ++i) w.set_disc_radius(i, (1.0 + eps) * final_radius[static_cast<std::size_t>(i)], rho);
  w.run(js.settle_steps);
  w.record_contacts_next_step();
  w.step();
  std::vector<int> contacts(static_cast<std::size_t>(n_all), 0), ring_contacts(static_cast<std::size_t>(n_all), 0);
  std::vector<double> moment_sum(static_cast<std::size_t>(n_all), 0.0);  // N m, sum of d_c f_n
  for (const ContactRecord& c : w.recorded_contacts()) {
    if (c.a < 0 || !(c.fn > 0.0)) continue;
    for (const Index i : {c.a, c.b}) {
      const std::size_t u = static_cast<std::size_t>(i);
      ++contacts[u];
      if (c.a < n_ring && c.b < n_ring) ++ring_contacts[u];
      moment_sum[u] += (c.point - w.bodies().pos[u]).norm() * c.fn;
    }
  }
  const double t = js.thickness;
  double lattice_sum = 0.0;
  int lattice_discs = 0;
  for (Index i = 0; i < n_ring; ++i) {
    const std::size_t u = static_cast<std::size_t>(i);
    if (ring_contacts[u] == 6 && contacts[u] == 6) {
      lattice_sum += moment_sum[u];
      ++lattice_discs;
    }
  }
  const double cell = 0.5 * std::sqrt(3.0) * pitch * pitch;  // m^2 per lattice disc
  out.lattice_stress = lattice_discs > 0 ? lattice_sum / (2.0 * t * cell * lattice_discs) : 0.0;
  double fill_sum = 0.0, fill_area = 0.0;
  int fill_contacts = 0;
  for (std::size_t k = 0; k < fill.size(); ++k) {
    const std::size_t u = static_cast<std::size_t>(n_ring) + k;
    fill_contacts += contacts[u];
    if (contacts[u] < 2) ++out.rattlers;
    fill_sum += moment_sum[u];
    fill_area += kPi * fill[k].radius * fill[k].radius;
    fill[k].position = w.bodies().pos[u];
  }
  out.mean_contacts = fill.empty() ? 0.0 : static_cast<double>(fill_contacts) / static_cast<double>(fill.size());
  out.solid = s_ring;
  for (const DiscDef& f : fill) out.solid += disc_area_in_region(f.position, f.radius, g);
  const double area = region_area(g), poro = 1.0 - out.solid / area;
  out.mean_stress = fill_area > 0.0 ? fill_sum * (1.0 - poro) / (2.0 * t * fill_area) : 0.0;
  // Largest overlap left at the final radii (region with region and ring).
  for (std::size_t k = 0; k < fill.size(); ++k) {
    for (const DiscDef& q : ring)
      out.max_overlap = std::max(out.max_overlap, q.radius + fill[k].radius - (q.position - fill[k].position).norm());
    for (std::size_t j = k + 1; j < fill.size(); ++j)
      out.max_overlap =
          std::max(out.max_overlap, fill[j].radius + fill[k].radius - (fill[j].position - fill[k].position).norm());
  }
  out.fill = std::move(fill);
  return out;
}

// Steps 1, 2 and 5 of the jammed fill: removes the region's lattice discs
// (marks them in `removed`), appends the fill to `added`.
void jam_region(const std::vector<DiscDef>& discs, std::vector<char>& removed, const Region& g,
                const ImperfectHexSpec& spec, std::mt19937_64& rng, RegionReport& rr, std::vector<DiscDef>& added) {
  // The fixed surroundings: the kept lattice discs near the region and
  // (regions may be as close as 2r) any earlier region's discs near it.
  const auto t0 = std::chrono::steady_clock::now();
  const double r = spec.specimen.radius, d = spec.specimen.radius_dispersity;
  rr.porosity_before = 1.0 - solid_in_region(discs, removed, g) / rr.area;
  for (std::size_t i = 0; i < discs.size(); ++i)
    if (!removed[i] && in_region(discs[i].position, g)) {
      removed[i] = 1;
      ++rr.before;
    }
  rr.removed = rr.before;
  const Rect b = region_bounds(g);
  const double reach = kRingReach * r;
  std::vector<DiscDef> ring;
  double s_ring = 0.0;
  for (std::size_t i = 0; i < discs.size(); ++i) {
    const Vec2& p = discs[i].position;
    if (removed[i] || p.x() < b.lo.x() - reach || p.x() > b.hi.x() + reach || p.y() < b.lo.y() - reach ||
        p.y() > b.hi.y() + reach)
      continue;
    ring.push_back(discs[i]);
    s_ring += disc_area_in_region(p, discs[i].radius, g);
  }
  for (const DiscDef& q : added) {
    const Vec2& p = q.position;
    if (p.x() < b.lo.x() - reach || p.x() > b.hi.x() + reach || p.y() < b.lo.y() - reach || p.y() > b.hi.y() + reach)
      continue;
    ring.push_back(q);
    s_ring += disc_area_in_region(p, q.radius, g);
  }
  // Mean disc area: E[(1 - d u)^2] = 1 - d + d^2 / 3 for u uniform in [0, 1).
  const double a = kPi * r * r * (1.0 - d + d * d / 3.0);
  const double s_target = (1.0 - spec.target_porosity) * rr.area;
  long long n = std::max(0LL, std::llround((s_target - s_ring) / a));
  JamRound best;
  bool have = false;
  for (int round = 1; round <= spec.jam.max_count_rounds; ++round) {
    JamRound j = jam_round(ring, s_ring, n, g, spec, rng);
    rr.count_rounds = round;
    const double deficit = s_target - j.solid;
    if (!have || std::abs(deficit) < std::abs(s_target - best.solid)) {
      best = std::move(j);
      have = true;
    }
    if (std::abs(deficit) <= 0.5 * a) break;
    const long long dn = std::llround(deficit / a);
    n = std::max(0LL, n + (dn != 0 ? dn : (deficit > 0.0 ? 1 : -1)));
  }
  rr.placed = static_cast<int>(best.fill.size());
  rr.after = rr.placed;
  rr.growth_friction = spec.jam.friction;
  rr.mean_contacts = best.mean_contacts;
  rr.rattlers = best.rattlers;
  rr.mean_stress = best.mean_stress;
  rr.lattice_stress = best.lattice_stress;
  rr.max_overlap = best.max_overlap;
  added.insert(added.end(), best.fill.begin(), best.fill.end());
  rr.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

// ---------------------------------------------------------------- windows

double disc_area_in(const Vec2& c, double r, const Circle& w) {
  // Circle-circle lens (e.g. Weisstein, "Circle-Circle Intersection",
  // MathWorld): with d1 = (d^2 + r^2 - R^2)/(2d), d2 = d - d1 the distances
  // from each centre to the common chord, area = sum r_i^2 acos(d_i/r_i) -
  // d_i sqrt(r_i^2 - d_i^2).
  const double d = (c - w.centre).norm(), R = w.radius;
  if (d >= r + R) return 0.0;
  if (d <= std::abs(r - R)) return kPi * std::min(r, R) * std::min(r, R);
  const double d1 = (d * d + r * r - R * R) / (2.0 * d), d2 = d - d1;
  auto part = [](double ri, double di) {
    const double x = std::clamp(di / ri, -1.0, 1.0);
    return ri * ri * std::acos(x) - di * std::sqrt(std::max(0.0, ri * ri - di * di));
  };
  return part(r, d1) + part(R, d2);
}

double disc_area_in(const Vec2& c, double r, const Polygon& w) {
  if (w.size() < 3) return 0.0;
  Vec2 lo = w[0], hi = w[0];
  for (const Vec2& v : w) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  if (c.x() + r <= lo.x() || c.x() - r >= hi.x() || c.y() + r <= lo.y() || c.y() - r >= hi.y()) return 0.0;
  if (inside_polygon(c, w) && point_polygon_edge_distance(c, w) >= r) return kPi * r * r;
  return disc_polygon_area(c, r, w.data(), w.size());
}

double disc_area_in(const Vec2& c, double r, const Rect& w) {
  if (c.x() + r <= w.lo.x() || c.x() - r >= w.hi.x() || c.y() + r <= w.lo.y() || c.y() - r >= w.hi.y()) return 0.0;
  if (c.x() - r >= w.lo.x() && c.x() + r <= w.hi.x() && c.y() - r >= w.lo.y() && c.y() + r <= w.hi.y())
    return kPi * r * r;
  const Vec2 p[4] = {w.lo, {w.hi.x(), w.lo.y()}, w.hi, {w.lo.x(), w.hi.y()}};
  return disc_polygon_area(c, r, p, 4);
}

double window_area(const Rect& w) {
  return (w.hi.x() - w.lo.x()) * (w.hi.y() - w.lo.y());
}
double window_area(const Circle& w) {
  return kPi * w.radius * w.radius;
}
double window_area(const Polygon& w) {  // shoelace
  double s = 0.0;
  for (std::size_t i = 0, j = w.size() - 1; i < w.size(); j = i++) s += cross(w[j], w[i]);
  return 0.5 * std::abs(s);
}

template <class W>
static double porosity_of(const std::vector<DiscDef>& discs, const W& w) {
  const double a = window_area(w);
  if (!(a > 0.0)) throw InputError("porosity: the window has no area");
  double s = 0.0;
  for (const auto& d : discs) s += disc_area_in(d.position, d.radius, w);
  return 1.0 - s / a;
}
double porosity(const std::vector<DiscDef>& discs, const Rect& w) {
  return porosity_of(discs, w);
}
double porosity(const std::vector<DiscDef>& discs, const Circle& w) {
  return porosity_of(discs, w);
}
double porosity(const std::vector<DiscDef>& discs, const Polygon& w) {
  return porosity_of(discs, w);
}

// A rhombic cell of side a and area sqrt(3)/2 a^2 holds one disc.
double hex_lattice_porosity(double r, double pitch) {
  return 1.0 - 2.0 * kPi * r * r / (std::sqrt(3.0) * pitch * pitch);
}

// ------------------------------------------------------- regular specimen

HexSample hex_specimen(const HexSpec& spec) {
  HexSample s;
  s.discs = lattice(spec, s.report);
  sort_spatially(s.discs, 2.0 * spec.radius);
  return s;
}

// ------------------------------------------------------ imperfect specimen

double region_radius_for_removal(const HexSpec& spec, double target, int removed) {
  const double lat = hex_lattice_porosity(spec.radius, 2.0 * spec.radius + spec.gap);
  if (!(target > lat)) throw InputError("imperfections: target_porosity must exceed the lattice porosity " + num(lat));
  if (removed < 0) throw InputError("imperfections: removed must be >= 0 (got " + std::to_string(removed) + ")");
  return spec.radius * std::sqrt(removed / (target - lat));
}

std::vector<Region> symmetric_regions(const HexSpec& spec, double angle, double separation, double radius) {
  check_spec(spec);
  const Vec2 centre = spec.origin + 0.5 * box_size(spec);
  const Vec2 half = 0.5 * separation * Vec2(std::cos(angle), std::sin(angle));
  std::vector<Region> g(2);
  g[0].circle = {centre - half, radius};
  g[1].circle = {centre + half, radius};
  return g;
}

ImperfectHexSpec paper_imperfect_spec() {
  ImperfectHexSpec s;
  const HexSpec& h = s.specimen;
  const Vec2 size = box_size(h);
  const double diagonal = size.norm();
  s.target_porosity = 0.25;  // 003 §4
  // 26 per region: 4,950 - 2 * 26 = 4,898 (003 §4, Fig. 12).
  s.regions =
      symmetric_regions(h, std::atan2(size.y(), size.x()), 0.5 * diagonal, region_radius_for_removal(h, 0.25, 26));
  return s;
}

ImperfectSample imperfect_hex_specimen(const ImperfectHexSpec& spec) {
  ImperfectSample out;
  ImperfectReport& rep = out.report;
  std::vector<DiscDef> discs = lattice(spec.specimen, rep.regular);
  const double r = spec.specimen.radius;
  if (spec.specimen.gap < 0.0)
    throw InputError("imperfections: gap must be >= 0 (got " + num(spec.specimen.gap) +
                     " m): shaking needs discs that do not overlap");
  if (!(spec.target_porosity > rep.regular.lattice_porosity && spec.target_porosity < 1.0))
    throw InputError("imperfections: target_porosity must lie between the lattice porosity " +
                     num(rep.regular.lattice_porosity) + " and 1 (got " + num(spec.target_porosity) + ")");
  if (spec.sweeps < 0) throw InputError("imperfections: sweeps must be >= 0 (got " + std::to_string(spec.sweeps) + ")");
  if (!(spec.initial_step > 0.0 && spec.initial_step <= 1.0))
    throw InputError("imperfections: initial_step must be in (0, 1] radii (got " + num(spec.initial_step) + ")");
  if (!(spec.shake_radius_scale > 0.0 && spec.shake_radius_scale <= 1.0))
    throw InputError("imperfections: shake_radius_scale must be in (0, 1] (got " + num(spec.shake_radius_scale) + ")");
  if (spec.packing == ImperfectionPacking::jammed) {
    const JamSpec& j = spec.jam;
    if (!(j.kn > 0.0)) throw InputError("imperfections: jam.kn must be > 0 N/m (got " + num(j.kn) + ")");
    if (!(j.ks >= 0.0)) throw InputError("imperfections: jam.ks must be >= 0 N/m (got " + num(j.ks) + ")");
    if (!(j.friction >= 0.0)) throw InputError("imperfections: jam.friction must be >= 0 (got " + num(j.friction) + ")");
    if (!(j.pressure > 0.0)) throw InputError("imperfections: jam.pressure must be > 0 Pa (got " + num(j.pressure) + ")");
    if (!(j.thickness > 0.0))
      throw InputError("imperfections: jam.thickness must be > 0 m (got " + num(j.thickness) + ")");
    if (!(j.start_scale > 0.0 && j.start_scale < 1.0))
      throw InputError("imperfections: jam.start_scale must be in (0, 1) (got " + num(j.start_scale) + ")");
    if (j.growth_steps < 1 || j.settle_steps < 0 || j.max_count_rounds < 1)
      throw InputError("imperfections: jam.growth_steps and jam.max_count_rounds must be >= 1, jam.settle_steps >= 0");
    if (!(j.local_damping >= 0.0 && j.local_damping < 1.0))
      throw InputError("imperfections: jam.local_damping must be in [0, 1) (got " + num(j.local_damping) + ")");
  }
  if (spec.max_growth_sweeps < 0)
    throw InputError("imperfections: max_growth_sweeps must be >= 0 (got " + std::to_string(spec.max_growth_sweeps) +
                     ")");

  // Regions: valid shapes, inside the box shrunk by r (a shaken disc never
  // pokes out of the specimen), at least 2r apart (no disc of one region
  // reaches into another's window, so each region's porosity is its own).
  const Rect inner{rep.regular.box.lo + Vec2(r, r), rep.regular.box.hi - Vec2(r, r)};
  for (std::size_t k = 0; k < spec.regions.size(); ++k) {
    const Region& g = spec.regions[k];
    const std::string name = "imperfections: region " + std::to_string(k + 1);
    if (g.shape == Region::Shape::circle && !(g.circle.radius > 0.0))
      throw InputError(name + ": radius must be > 0 (got " + num(g.circle.radius) + " m)");
    if (g.shape == Region::Shape::polygon && (g.polygon.size() < 3 || !(window_area(g.polygon) > 0.0)))
      throw InputError(name + ": a polygon needs at least 3 vertices and a positive area");
    const Rect b = region_bounds(g);
    if (b.lo.x() < inner.lo.x() || b.lo.y() < inner.lo.y() || b.hi.x() > inner.hi.x() || b.hi.y() > inner.hi.y())
      throw InputError(name + " reaches outside the specimen (keep it one radius inside the box [" +
                       num(rep.regular.box.lo.x()) + ", " + num(rep.regular.box.hi.x()) + "] x [" +
                       num(rep.regular.box.lo.y()) + ", " + num(rep.regular.box.hi.y()) + "] m)");
    for (std::size_t l = 0; l < k; ++l)
      if (region_distance(g, spec.regions[l]) < 2.0 * r)
        throw InputError(name + " is closer than 2 radii to region " + std::to_string(l + 1) +
                         "; regions must be disjoint and 2r apart");
  }

  const std::vector<DiscDef> lattice_discs = discs;
  std::vector<char> removed(discs.size(), 0);
  std::mt19937_64 rng(spec.seed);
  const double disc_area = kPi * r * r;

  std::vector<DiscDef> added;  // the jammed regions' discs
  for (const Region& g : spec.regions) {
    RegionReport rr;
    rr.area = region_area(g);
    rr.porosity_target = spec.target_porosity;
    if (spec.packing == ImperfectionPacking::jammed) {
      jam_region(discs, removed, g, spec, rng, rr, added);
      rep.regions.push_back(rr);
      continue;
    }
    std::vector<std::size_t> members, candidates;
    for (std::size_t i = 0; i < discs.size(); ++i)
      if (in_region(discs[i].position, g)) {
        members.push_back(i);
        if (disc_wholly_in_region(discs[i].position, r, g)) candidates.push_back(i);
      }
    rr.before = static_cast<int>(members.size());
    const double s0 = solid_in_region(discs, removed, g);
    rr.porosity_before = 1.0 - s0 / rr.area;
    // Discs to remove: each takes pi r^2 out of the window (only wholly
    // enclosed ones are chosen), so k = round((S0 - (1 - target) A) / (pi r^2)).
    const double s_target = (1.0 - spec.target_porosity) * rr.area;
    const long long k = std::max(0LL, std::llround((s0 - s_target) / disc_area));
    if (k > static_cast<long long>(candidates.size()))
      throw InputError("imperfections: a region would need " + std::to_string(k) +
                       " discs removed but wholly holds only " + std::to_string(candidates.size()) +
                       "; enlarge it or lower target_porosity");
    for (std::size_t m = 0; m < static_cast<std::size_t>(k); ++m) {  // partial Fisher-Yates
      const std::size_t pick = m + draw_below(rng, candidates.size() - m);
      std::swap(candidates[m], candidates[pick]);
      removed[candidates[m]] = 1;
    }
    rr.removed = static_cast<int>(k);
    rr.after = rr.before - rr.removed;

    // Shake the remaining discs that lie wholly in the region; they stay
    // wholly in it (centre at least r inside the edge), so each keeps
    // contributing exactly pi r^2 and the region's porosity after the shake
    // equals the one after the removal, exactly. The discs cut by the
    // region's edge (centre within r of it) stay where they are: moving
    // them would change the region's solid area. (Letting them move with
    // the centre merely kept in the region drifts the porosity down by up
    // to 0.01: they creep inward, away from the jammed lattice outside.)
    // Neighbours that can touch the shaken discs: every other kept disc
    // with its centre within 2r of the region's bounds.
    std::vector<std::size_t> moving, others;
    for (std::size_t i : candidates)
      if (!removed[i]) moving.push_back(i);
    std::sort(moving.begin(), moving.end());
    std::vector<char> is_moving(discs.size(), 0);
    for (std::size_t i : moving) is_moving[i] = 1;
    const Rect b = region_bounds(g);
    const double reach = 2.0 * r * (1.0 + 1e-9);
    for (std::size_t i = 0; i < discs.size(); ++i) {
      const Vec2& p = discs[i].position;
      if (removed[i] || is_moving[i]) continue;
      if (p.x() > b.lo.x() - reach && p.x() < b.hi.x() + reach && p.y() > b.lo.y() - reach && p.y() < b.hi.y() + reach)
        others.push_back(i);
    }
    rr.shaken = static_cast<int>(moving.size());
    // Shaking. The lattice is jammed (each disc touches six neighbours): a
    // disc with no vacancy beside it cannot move at all, and next to a
    // single vacancy only along a cusp. So the shaken discs move at a
    // reduced radius lambda * r (lambda = shake_radius_scale, a loose state
    // where they rearrange freely) for `sweeps` sweeps, and are then grown
    // back: after every further sweep lambda rises to the largest value the
    // current positions allow, until it is 1. Every move is hard-disc Monte
    // Carlo, accepted only without overlap at the current radii (the other
    // discs at full radius), so the end state has radius r everywhere and
    // no overlap.
    // One trial step per disc, adapted by its own acceptance (x1.1 on
    // accept, x0.95 on reject: ~35% acceptance): a disc caged in a pocket of
    // the fixed lattice at the region's edge needs far smaller moves than
    // one in the open, and a common step would serve neither.
    std::vector<double> step(discs.size(), spec.initial_step * r);
    double lambda = spec.shake_radius_scale;
    auto free_at = [&](std::size_t i, const Vec2& p, double lam) {
      for (std::size_t j : others) {
        const double rs = lam * discs[i].radius + discs[j].radius;
        if ((discs[j].position - p).squaredNorm() < rs * rs) return false;
      }
      for (std::size_t j : moving) {
        if (j == i) continue;
        const double rs = lam * (discs[i].radius + discs[j].radius);
        if ((discs[j].position - p).squaredNorm() < rs * rs) return false;
      }
      return true;
    };
    auto sweep = [&]() {
      for (std::size_t i : moving) {
        const Vec2 trial = discs[i].position + step[i] * Vec2(2.0 * draw_unit(rng) - 1.0, 2.0 * draw_unit(rng) - 1.0);
        ++rr.moves_tried;
        if (!disc_wholly_in_region(trial, r, g) || !free_at(i, trial, lambda)) {
          step[i] = std::max(step[i] * 0.95, 1e-9 * r);
          continue;
        }
        discs[i].position = trial;
        step[i] = std::min(step[i] * 1.1, r);
        ++rr.moves_accepted;
      }
    };
    // The largest lambda <= 1 without overlap at the current positions.
    auto grow = [&]() {
      bool full = true;  // no overlap at lambda = 1, tested on squared distances as free_at does
      double allowed = 1.0;
      for (std::size_t i : moving) {
        for (std::size_t j : others) {
          const double d = (discs[j].position - discs[i].position).norm(), rs = discs[i].radius + discs[j].radius;
          if (d * d < rs * rs) {
            full = false;
            allowed = std::min(allowed, (d - discs[j].radius) / discs[i].radius);
          }
        }
        for (std::size_t j : moving) {
          if (j <= i) continue;
          const double d = (discs[j].position - discs[i].position).norm(), rs = discs[i].radius + discs[j].radius;
          if (d * d < rs * rs) {
            full = false;
            allowed = std::min(allowed, d / rs);
          }
        }
      }
      lambda = full ? 1.0 : std::max(lambda, allowed * (1.0 - 1e-9));
    };
    for (int k2 = 0; k2 < spec.sweeps; ++k2) sweep();
    grow();
    while (lambda < 1.0) {
      if (rr.growth_sweeps == spec.max_growth_sweeps)
        throw InputError("imperfections: the shaken discs did not grow back to full size within max_growth_sweeps = " +
                         std::to_string(spec.max_growth_sweeps) + " (reached " + num(lambda) +
                         " of the radius); raise max_growth_sweeps or target_porosity");
      sweep();
      ++rr.growth_sweeps;
      grow();
    }
    double disp = 0.0;
    for (std::size_t i : moving) disp += (discs[i].position - lattice_discs[i].position).norm();
    rr.mean_displacement = moving.empty() ? 0.0 : disp / static_cast<double>(moving.size());
    rep.regions.push_back(rr);
  }

  for (std::size_t i = 0; i < discs.size(); ++i)
    if (!removed[i]) out.discs.push_back(discs[i]);
  out.discs.insert(out.discs.end(), added.begin(), added.end());
  rep.packing = spec.packing;
  // Final porosities by the exact measure over the final discs.
  for (std::size_t k = 0; k < spec.regions.size(); ++k) {
    const Region& g = spec.regions[k];
    double sum = 0.0;
    for (const auto& d : out.discs) sum += disc_area_in_region(d.position, d.radius, g);
    rep.regions[k].porosity_after = 1.0 - sum / rep.regions[k].area;
  }
  rep.discs = static_cast<int>(out.discs.size());
  rep.box_porosity = porosity(out.discs, rep.regular.box);
  sort_spatially(out.discs, 2.0 * r);
  return out;
}

}  // namespace sb::cases
