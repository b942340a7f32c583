#include "cases/outputs/outputs_fields.h"

#include "analysis/contact_stats.h"
#include "analysis/effective_strain.h"
#include "analysis/energy_ratios.h"
#include "analysis/fabric.h"
#include "analysis/local_strain.h"
#include "analysis/rotation.h"
#include "cases/outputs/outputs_bands.h"
#include "cases/outputs/outputs_csv.h"

#include <cmath>
#include <memory>

namespace sb::cases {

namespace fs = std::filesystem;

namespace {

// 0 for an undefined (NaN) summary number, so json and csv stay numeric.
double or_zero(double v) { return std::isfinite(v) ? v : 0.0; }

CsvTable particle_table(const FieldContext& c, const Snapshot& s, std::span<const double> value,
                        std::span<const std::uint8_t> valid) {
  CsvTable t{{"id", "x", "y", "r", "value", "valid"}, {}};
  t.rows.reserve(c.grains.size());
  for (const Index b : c.grains) {
    const auto k = static_cast<std::size_t>(b);
    const bool ok = valid[k] && std::isfinite(value[k]);
    t.rows.push_back({static_cast<double>(b), s.pos[k].x(), s.pos[k].y(), body_radius(s, b), ok ? value[k] : 0.0,
                      ok ? 1.0 : 0.0});
  }
  return t;
}

// The bands of a per-body field over the grains (outputs_bands.h).
nlohmann::json grain_bands(const FieldContext& c, const Snapshot& s, std::span<const double> value) {
  if (!(c.grain_diameter > 0.0)) return nlohmann::json{{"error", "no grain diameter"}};
  std::vector<Vec2> centres;
  std::vector<double> v;
  centres.reserve(c.grains.size());
  v.reserve(c.grains.size());
  for (const Index b : c.grains) {
    centres.push_back(s.pos[static_cast<std::size_t>(b)]);
    v.push_back(value[static_cast<std::size_t>(b)]);
  }
  return bands_json(centres, v, c.grain_diameter, c.regions);
}

nlohmann::json anisotropy_json(const Anisotropy& a) {
  return {{"contacts", a.contacts},       {"a_c", or_zero(a.a_c)},         {"theta_c", or_zero(a.theta_c)},
          {"a_n", or_zero(a.a_n)},        {"theta_n", or_zero(a.theta_n)}, {"a_t", or_zero(a.a_t)},
          {"theta_t", or_zero(a.theta_t)}, {"f0", or_zero(a.f0)},          {"stress_ratio_sff", or_zero(a.stress_ratio_sff())}};
}

}  // namespace

double body_radius(const Snapshot& s, Index b) {
  const double r = s.radius[static_cast<std::size_t>(b)];
  if (std::isfinite(r)) return r;
  double a = 0.0;
  for (std::size_t k = 0; k < s.shape_body.size(); ++k)
    if (s.shape_body[k] == b) a += s.shape_radius[k] * s.shape_radius[k];
  return std::sqrt(a);
}

std::vector<ContactRecord> grain_contacts(std::span<const ContactRecord> contacts, std::span<const Index> shape_body,
                                          std::span<const std::uint8_t> is_grain) {
  std::vector<ContactRecord> out;
  out.reserve(contacts.size());
  for (const ContactRecord& r : contacts) {
    if (r.a < 0 || r.b < 0) continue;
    const auto ba = static_cast<std::size_t>(shape_body[static_cast<std::size_t>(r.a)]);
    const auto bb = static_cast<std::size_t>(shape_body[static_cast<std::size_t>(r.b)]);
    if (ba != bb && is_grain[ba] && is_grain[bb]) out.push_back(r);
  }
  return out;
}

std::vector<std::array<double, 4>> active_walls(const World& world) {
  const Walls& w = world.walls();
  std::vector<std::array<double, 4>> out;
  for (Index i = 0; i < w.size(); ++i) {
    const auto k = static_cast<std::size_t>(i);
    if (w.active[k]) out.push_back({w.p0[k].x(), w.p0[k].y(), w.p1[k].x(), w.p1[k].y()});
  }
  return out;
}

SavedState saved_state_of(const World& world, double axial_strain) {
  SavedState s;
  s.snap = make_snapshot(world, axial_strain);
  s.vel = world.bodies().vel;
  s.omega = world.bodies().omega;
  const Bonds& b = world.bonds();
  for (Index k = 0; k < b.size(); ++k) {
    const auto i = static_cast<std::size_t>(k);
    s.bonds.push_back({b.a[i], b.b[i], b.fn[i]});
  }
  s.walls = active_walls(world);
  s.step = world.step_index();
  return s;
}

std::vector<std::string> write_geometry(const fs::path& out, const std::string& tag, const FieldContext& c,
                                        const SavedState& st) {
  const Snapshot& s = st.snap;
  std::vector<std::string> files;
  auto put = [&](const std::string& name, const CsvTable& t) {
    const std::string file = name + "_" + tag + ".csv";
    write_csv(out / "fields" / file, t);
    files.push_back("fields/" + file);
  };
  CsvTable shapes{{"shape", "body", "x", "y", "r", "grain"}, {}};
  shapes.rows.reserve(s.shape_body.size());
  for (std::size_t k = 0; k < s.shape_body.size(); ++k) {
    const auto b = static_cast<std::size_t>(s.shape_body[k]);
    // World position of the shape: centroid + R(angle) offset (core/bodies.h).
    const Vec2& o = c.shape_offset[k];
    const double ca = std::cos(s.angle[b]), sa = std::sin(s.angle[b]);
    const Vec2 p = o.isZero() ? s.pos[b] : Vec2(s.pos[b] + Vec2(ca * o.x() - sa * o.y(), sa * o.x() + ca * o.y()));
    shapes.rows.push_back({static_cast<double>(k), static_cast<double>(b), p.x(), p.y(), s.shape_radius[k],
                           c.is_grain[b] ? 1.0 : 0.0});
  }
  put("shapes", shapes);
  CsvTable w{{"wall", "x0", "y0", "x1", "y1"}, {}};
  for (std::size_t i = 0; i < st.walls.size(); ++i)
    w.rows.push_back({static_cast<double>(i), st.walls[i][0], st.walls[i][1], st.walls[i][2], st.walls[i][3]});
  put("walls", w);
  CsvTable bodies{{"body", "x", "y", "angle", "vx", "vy", "omega", "grain"}, {}};
  bodies.rows.reserve(s.pos.size());
  for (std::size_t b = 0; b < s.pos.size(); ++b)
    bodies.rows.push_back({static_cast<double>(b), s.pos[b].x(), s.pos[b].y(), s.angle[b], st.vel[b].x(),
                           st.vel[b].y(), st.omega[b], c.is_grain[b] ? 1.0 : 0.0});
  put("bodies", bodies);
  if (!st.bonds.empty()) {
    CsvTable t{{"bond", "shape_a", "shape_b", "fn"}, {}};
    for (std::size_t k = 0; k < st.bonds.size(); ++k)
      t.rows.push_back({static_cast<double>(k), static_cast<double>(st.bonds[k].a), static_cast<double>(st.bonds[k].b),
                        st.bonds[k].fn});
    put("bonds", t);
  }
  return files;
}

nlohmann::json write_state(const fs::path& out, const std::string& tag, const FieldContext& c, const SavedState& st) {
  const OutputsSpec& spec = *c.spec;
  const Snapshot& ref = *c.ref;
  const Snapshot& s = st.snap;
  const fs::path dir = out / "fields";
  nlohmann::json files = nlohmann::json::array();
  auto put = [&](const std::string& name, const CsvTable& t) {
    const std::string file = name + "_" + tag + ".csv";
    write_csv(dir / file, t);
    files.push_back("fields/" + file);
  };
  for (const std::string& f : write_geometry(out, tag, c, st)) files.push_back(f);

  const std::size_t nb = s.pos.size();
  nlohmann::json bands = nlohmann::json::object();  // per field (outputs_bands.h)
  if (spec.has_field("effective_strain")) {
    // 003 appendix: pairs in contact (or within the radius) at the reference state.
    const auto g = effective_strain(ref.pos, s.pos, c.neighbours);
    const std::vector<std::uint8_t> valid(nb, 1);
    put("effective_strain", particle_table(c, s, g, valid));
    bands["effective_strain"] = grain_bands(c, s, g);
  }
  if (spec.has_field("shear_strain") || spec.has_field("volumetric_strain") || spec.has_field("d2min")) {
    const auto ls = local_strain(ref.pos, s.pos, c.neighbours);
    std::vector<double> shear(nb), vol(nb), d2(nb);
    std::vector<std::uint8_t> valid(nb);
    for (std::size_t k = 0; k < nb; ++k) {
      valid[k] = ls[k].valid ? 1 : 0;
      shear[k] = ls[k].shear;
      vol[k] = ls[k].volumetric;
      d2[k] = ls[k].d2min;
    }
    if (spec.has_field("shear_strain")) put("shear_strain", particle_table(c, s, shear, valid));
    if (spec.has_field("volumetric_strain")) put("volumetric_strain", particle_table(c, s, vol, valid));
    if (spec.has_field("d2min")) put("d2min", particle_table(c, s, d2, valid));
  }
  if (spec.has_field("rotation")) {
    const auto rot = accumulated_rotation(ref.angle, s.angle);  // rad, CCW+
    const std::vector<std::uint8_t> valid(nb, 1);
    put("rotation", particle_table(c, s, rot, valid));
    std::vector<double> magnitude(rot.size());  // a band of rotation holds both signs (shear_band.h)
    for (std::size_t k = 0; k < rot.size(); ++k) magnitude[k] = std::abs(rot[k]);
    bands["rotation"] = grain_bands(c, s, magnitude);
  }

  nlohmann::json j;
  if (!bands.empty()) j["bands"] = bands;
  if (st.map) {
    const DissipationMap& m = *st.map;
    CsvTable t{{"ix", "iy", "x", "y", "value"}, {}};
    t.rows.reserve(m.values().size());
    for (int iy = 0; iy < m.ny(); ++iy)
      for (int ix = 0; ix < m.nx(); ++ix) {
        const Vec2 p = m.pixel_centre(ix, iy);
        t.rows.push_back({static_cast<double>(ix), static_cast<double>(iy), p.x(), p.y(), m.value(ix, iy)});
      }
    put("dissipation", t);
    j["dissipation"] = {{"pixel_sum", m.pixel_sum()}, {"outside", m.outside()}, {"total", m.total()}};
  }
  if (st.polar) {
    const PolarAccumulator& p = *st.polar;
    const bool any = p.total() > 0.0;
    const auto norm = any ? p.normalised() : std::vector<double>(static_cast<std::size_t>(p.sectors()), 0.0);
    CsvTable t{{"sector", "theta_lo", "theta_hi", "work", "normalised"}, {}};
    for (int k = 0; k < p.sectors(); ++k)
      t.rows.push_back({static_cast<double>(k), k * p.sector_width(), (k + 1) * p.sector_width(),
                        p.sums()[static_cast<std::size_t>(k)], norm[static_cast<std::size_t>(k)]});
    put("polar_dissipation", t);
    j["polar_dissipation_total"] = p.total();
  }

  // Grain-grain contacts: the contacts file and the state's numbers.
  const auto gg = grain_contacts(s.contacts, s.shape_body, c.is_grain);
  if (spec.has_field("contacts")) {
    CsvTable t{{"body_a", "body_b", "xa", "ya", "xb", "yb", "px", "py", "nx", "ny", "bx", "by", "fn", "ft", "m",
                "sliding"},
               {}};
    t.rows.reserve(gg.size());
    for (const ContactRecord& r : gg) {
      const Index ba = s.body_of(r.a), bb = s.body_of(r.b);
      const Vec2& pa = s.pos[static_cast<std::size_t>(ba)];
      const Vec2& pb = s.pos[static_cast<std::size_t>(bb)];
      t.rows.push_back({static_cast<double>(ba), static_cast<double>(bb), pa.x(), pa.y(), pb.x(), pb.y(), r.point.x(),
                        r.point.y(), r.normal.x(), r.normal.y(), r.branch.x(), r.branch.y(), r.fn, r.ft, r.m,
                        r.sliding ? 1.0 : 0.0});
    }
    put("contacts", t);
  }
  j["anisotropy"] = anisotropy_json(anisotropy(gg));
  // Contact statistics of the state: coordination over the grains (membrane
  // and wall contacts count as supports for the rattler test), sliding
  // fraction and mobilisation I_m = |T|/(mu N) (001 Eq. 9, Fig. 8) over
  // grain-grain contacts.
  {
    const std::size_t n = s.pos.size();
    std::unique_ptr<bool[]> include(new bool[n]);
    for (std::size_t k = 0; k < n; ++k) include[k] = c.is_grain[k] != 0;
    const Coordination z = coordination(s, std::span<const bool>(include.get(), n));
    Snapshot g;
    g.shape_body = s.shape_body;
    g.contacts = gg;
    nlohmann::json cs = {{"z", or_zero(z.z)}, {"z_mech", or_zero(z.z_mech)}, {"rattlers", z.rattlers},
                         {"sliding_fraction", or_zero(sliding_fraction(g))}};
    if (c.friction > 0.0) {
      const auto im = mobilisation(g, c.friction);
      std::vector<double> edges;
      for (int k = 0; k <= 10; ++k) edges.push_back(0.1 * k);
      const Histogram h = histogram(im, edges);
      std::vector<double> fraction = h.fraction;
      for (double& f : fraction) f = or_zero(f);
      cs["mobilisation_mean"] = or_zero(h.mean);
      cs["mobilisation_histogram"] = {{"edges", h.edges}, {"fraction", fraction}, {"above", h.above}};
    }
    j["contacts"] = cs;
  }
  j["files"] = files;
  return j;
}

nlohmann::json write_energy_ratios(const fs::path& out, double increment) {
  const fs::path series = out / "series.csv";
  if (!fs::exists(series)) return {};
  const CsvTable t = read_csv(series);
  static const std::vector<std::string> terms = {"E_strain", "D_slip", "D_roll", "D_damp", "D_visc", "E_kinetic"};
  if (!t.has("W_boundary") || t.rows.size() < 2) return {};
  for (const auto& n : terms)
    if (!t.has(n)) return {};
  // The first row may precede the ledger's first step (biaxial_run.cpp
  // records the reference row before any tracked step: every energy column
  // is then 0, not the stored energy E_0): such a row is left out and the
  // intervals start at the first whole increment after the next row.
  std::size_t first = 0;
  if (t.rows.size() > 2 && t.column("W_boundary")[0] == 0.0 && t.column("E_strain")[0] == 0.0 &&
      t.column("E_kinetic")[0] == 0.0)
    first = 1;
  auto from = [&](const std::string& n) {
    const auto c = t.column(n);
    return std::vector<double>(c.begin() + static_cast<std::ptrdiff_t>(first), c.end());
  };
  const auto eps = from("axial_strain");
  auto w = from("W_boundary");
  const auto wb = from("W_body");
  for (std::size_t i = 0; i < w.size(); ++i) w[i] += wb[i];
  std::vector<std::vector<double>> cols;
  for (const auto& n : terms) cols.push_back(from(n));
  std::vector<std::span<const double>> spans(cols.begin(), cols.end());
  const double start = first == 0 ? eps.front() : increment * std::ceil(eps.front() / increment - 1e-9);
  if (!(start <= eps.back())) return {};
  const EnergyRatios er = energy_ratios(eps, w, spans, increment, start);
  CsvTable o{{"strain_begin", "strain_end", "dW"}, {}};
  for (const auto& n : terms) o.columns.push_back("d" + n + "/dW");
  o.columns.push_back("sum");
  nlohmann::json rows = nlohmann::json::array();
  for (std::size_t i = 0; i < er.dW.size(); ++i) {
    std::vector<double> row = {er.strain_begin[i], er.strain_end[i], er.dW[i]};
    for (std::size_t k = 0; k < terms.size(); ++k) row.push_back(or_zero(er.ratio[k][i]));
    row.push_back(or_zero(er.sum[i]));
    rows.push_back(row);
    o.rows.push_back(std::move(row));
  }
  write_csv(out / "fields" / "energy_ratios.csv", o);
  return {{"file", "fields/energy_ratios.csv"}, {"columns", o.columns}, {"rows", rows}};
}

}  // namespace sb::cases
