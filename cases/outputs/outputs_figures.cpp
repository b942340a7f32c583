#include "cases/outputs/outputs_figures.h"

#include "cases/outputs/output.h"
#include "cases/outputs/outputs_csv.h"

#ifdef SHEARBAND_HAVE_RENDER
#include "analysis/fabric.h"
#include "render/plots.h"
#include "render/png_io.h"
#endif

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>

#ifndef SHEARBAND_VERSION
#define SHEARBAND_VERSION "unknown"
#endif

namespace sb::cases {

namespace fs = std::filesystem;

std::string code_version() { return std::string("shearband ") + SHEARBAND_VERSION; }

bool have_renderer() {
#ifdef SHEARBAND_HAVE_RENDER
  return true;
#else
  return false;
#endif
}

namespace {

// How a particle field is shown.
struct FieldLook {
  std::string label, units;
  bool diverging = false;
  std::string sign_note;
};

const std::map<std::string, FieldLook>& looks() {
  static const std::map<std::string, FieldLook> m = {
      {"effective_strain", {"effective strain (003)", "\u2013", false, ""}},
      {"shear_strain", {"objective shear strain", "\u2013", false, ""}},
      {"volumetric_strain", {"volumetric strain", "\u2013", true, "expansion positive"}},
      {"d2min", {"D\u00b2min (non-affine residual)", "m\u00b2", false, ""}},
      // 003 Fig. 6 plots rotation clockwise positive; the file keeps CCW+.
      {"rotation", {"particle rotation", "rad", true, "clockwise positive (003 Fig. 6)"}},
      {"dissipation", {"friction dissipation since the start of shearing", "J", false, "slip + rolling work per pixel"}},
  };
  return m;
}

}  // namespace

std::string field_label(const std::string& field) {
  const FieldLook& l = looks().at(field);
  return l.label + " (" + l.units + ")";
}

double plotted_sign(const std::string& field) { return field == "rotation" ? -1.0 : 1.0; }

namespace {

std::string title_of(const std::string& what, const StateInfo& s) {
  const double pct = 100.0 * s.axial_strain;
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.2f%%", pct);
  return what + (s.tag == "peak" ? " at peak q" : s.tag == "end" ? " at the end" : "") + ", axial strain " + buf;
}

// The bands found in field f at state s (outputs_bands.h), or null when
// none were measured there.
const nlohmann::json* bands_of(const StateInfo& s, const std::string& f) {
  if (!s.bands.is_object() || !s.bands.contains(f) || !s.bands[f].is_array()) return nullptr;
  return &s.bands[f];
}

}  // namespace

nlohmann::json figure_manifest(const OutputsSpec& spec, const CaseInfo& info, const std::vector<StateInfo>& states,
                               const nlohmann::json& grid, bool energy_ratios) {
  nlohmann::json figs = nlohmann::json::array();
  const nlohmann::json size = {{"width", spec.width}, {"height", spec.height}, {"supersample", spec.supersample}};
  const nlohmann::json square = {{"width", spec.width}, {"height", spec.width}, {"supersample", spec.supersample}};
  const nlohmann::json wide = {
      {"width", spec.width}, {"height", std::max(200, spec.width * 3 / 4)}, {"supersample", spec.supersample}};
  auto meta = [&](const std::string& field, const std::string& strain, const std::string& state) {
    nlohmann::json m = nlohmann::json::array();
    m.push_back({"case", info.name});
    m.push_back({"field", field});
    m.push_back({"strain", strain});
    m.push_back({"state", state});
    m.push_back({"version", code_version()});
    if (field == "rotation") m.push_back({"convention", "clockwise positive as plotted (003 Fig. 6); CSV values CCW+"});
    return m;
  };
  auto range_of = [&](const std::string& field) -> nlohmann::json {
    const auto it = spec.fixed_range.find(field);
    if (it != spec.fixed_range.end()) return {{"mode", "fixed"}, {"lo", it->second.first}, {"hi", it->second.second}};
    return {{"mode", "percentile"}, {"lo", spec.percentile_lo}, {"hi", spec.percentile_hi}};
  };
  for (const StateInfo& s : states) {
    if (s.frame) continue;  // many, and drawn as a movie instead
    const std::string t = s.tag;
    const std::string strain = format_double(s.axial_strain);
    const nlohmann::json geometry = {{"shapes", "fields/shapes_" + t + ".csv"}, {"walls", "fields/walls_" + t + ".csv"}};
    auto base = [&](const std::string& kind, const std::string& field, const std::string& file,
                    const std::string& title, const nlohmann::json& opt) {
      return nlohmann::json{{"file", "figures/" + file + ".png"}, {"kind", kind},     {"field", field},
                            {"state", t},                       {"axial_strain", s.axial_strain},
                            {"title", title},                   {"options", opt}, {"metadata", meta(field, strain, t)}};
    };
    for (const auto& f : particle_field_names()) {
      if (!spec.has_figure(f)) continue;
      auto e = base("particle_field", f, f + "_" + t, title_of(looks().at(f).label, s), size);
      e["range"] = range_of(f);
      e["inputs"] = geometry;
      e["inputs"]["values"] = "fields/" + f + "_" + t + ".csv";
      if (const nlohmann::json* b = bands_of(s, f)) e["bands"] = *b;
      figs.push_back(e);
    }
    if (spec.has_figure("dissipation") && !grid.is_null()) {
      auto e = base("pixel_map", "dissipation", "dissipation_" + t, title_of("friction dissipation", s), size);
      e["range"] = range_of("dissipation");
      e["grid"] = grid;
      e["inputs"] = geometry;
      e["inputs"]["values"] = "fields/dissipation_" + t + ".csv";
      figs.push_back(e);
    }
    if (spec.has_figure("polar_dissipation") && s.dissipated) {
      auto e = base("rose_dissipation", "polar_dissipation", "polar_dissipation_" + t,
                    title_of("polar friction dissipation", s), square);
      e["inputs"] = {{"values", "fields/polar_dissipation_" + t + ".csv"}};
      figs.push_back(e);
    }
    if (spec.has_figure("contact_normals")) {
      auto e = base("rose_normals", "contact_normals", "contact_normals_" + t, title_of("contact normals", s), square);
      e["sectors"] = spec.sectors / 2;
      e["inputs"] = {{"contacts", "fields/contacts_" + t + ".csv"}};
      figs.push_back(e);
    }
    if (spec.has_figure("force_chains")) {
      auto e = base("force_chains", "force_chains", "force_chains_" + t, title_of("normal contact forces", s), size);
      e["inputs"] = geometry;
      e["inputs"]["contacts"] = "fields/contacts_" + t + ".csv";
      figs.push_back(e);
    }
    if (spec.has_figure("deformed")) {
      auto e = base("deformed", "deformed", "deformed_" + t, title_of("deformed configuration", s), size);
      e["bands"] = spec.bands;
      e["inputs"] = geometry;
      e["inputs"]["start"] = "fields/shapes_start.csv";
      figs.push_back(e);
    }
  }
  // Strips (003 Figs. 5-6, 8-11, 14-15): each particle field at the
  // requested strains side by side, one colour scale, the bands found at
  // the last of them drawn on it.
  std::vector<const StateInfo*> strip;
  for (const StateInfo& s : states)
    if (s.tag != "peak" && s.tag != "end" && !s.frame) strip.push_back(&s);
  if (strip.size() >= 2) {
    const nlohmann::json panel = {{"panel_width", std::max(160, spec.width / 2)},
                                  {"panel_height", std::max(240, spec.height / 2)},
                                  {"supersample", spec.supersample}};
    for (const auto& f : particle_field_names()) {
      if (!spec.has_figure(f)) continue;
      nlohmann::json panels = nlohmann::json::array();
      for (const StateInfo* s : strip) {
        char buf[64];
        std::snprintf(buf, sizeof buf, "axial strain %.1f%%", 100.0 * s->axial_strain);
        nlohmann::json p = {{"title", buf},
                            {"state", s->tag},
                            {"inputs",
                             {{"shapes", "fields/shapes_" + s->tag + ".csv"},
                              {"walls", "fields/walls_" + s->tag + ".csv"},
                              {"values", "fields/" + f + "_" + s->tag + ".csv"}}}};
        if (const nlohmann::json* b = bands_of(*s, f); b && s == strip.back()) p["bands"] = *b;
        panels.push_back(p);
      }
      figs.push_back({{"file", "figures/" + f + "_strip.png"},
                      {"kind", "particle_strip"},
                      {"field", f},
                      {"state", "strip"},
                      {"title", info.name + ": " + looks().at(f).label},
                      {"options", panel},
                      {"range", range_of(f)},
                      {"panels", panels},
                      {"metadata", meta(f, "strip", "strip")}});
    }
  }
  if (spec.has_figure("curves"))
    for (const char* c : {"q", "stress_ratio", "volumetric_strain"}) {
      const std::string name = std::string("curve_") + c;
      figs.push_back({{"file", "figures/" + name + ".png"}, {"kind", "curve"},  {"field", c},
                      {"state", "series"},                  {"title", info.name}, {"options", wide},
                      {"metadata", meta(c, "series", "series")}, {"inputs", {{"series", "series.csv"}}}});
    }
  if (spec.has_figure("energy_ratios") && energy_ratios)
    figs.push_back({{"file", "figures/energy_ratios.png"},
                    {"kind", "energy_ratios"},
                    {"field", "energy_ratios"},
                    {"state", "series"},
                    {"title", info.name + ": energy ratios per " + format_double(100.0 * spec.energy_increment) +
                                  "% axial strain"},
                    {"options", wide},
                    {"metadata", meta("energy_ratios", "series", "series")},
                    {"inputs", {{"table", "fields/energy_ratios.csv"}}}});
  return {{"version", code_version()}, {"case", info.name}, {"figures", figs}};
}

#ifndef SHEARBAND_HAVE_RENDER

std::vector<std::string> draw_figures(const fs::path&, const nlohmann::json&) {
  throw std::runtime_error("this build of shearband has no renderer (render/ needs OSMesa, libpng and FreeType; "
                           "configure with SHEARBAND_RENDER=ON): figures.json lists the figures to draw");
}

FigureImage draw_figure(const fs::path&, const nlohmann::json&) {
  throw std::runtime_error("this build of shearband has no renderer (render/ needs OSMesa, libpng and FreeType; "
                           "configure with SHEARBAND_RENDER=ON)");
}

#else

namespace {

namespace sr = sb::render;

// Disc geometry of a state (fields/shapes_<tag>.csv).
struct Geometry {
  std::vector<double> x, y, r;
  std::vector<Index> body;
  std::vector<std::uint8_t> boundary;  // 1 = not a grain (membrane disc)
  std::vector<sr::Segment> walls;
  sr::WorldBox view;
  sr::Discs discs() const { return {x, y, r}; }
};

// Liang-Barsky: the part of a segment inside the box; false if none.
bool clip_segment(sr::Segment& s, const sr::WorldBox& b) {
  double t0 = 0.0, t1 = 1.0;
  const double dx = s.x1 - s.x0, dy = s.y1 - s.y0;
  auto edge = [&](double p, double q) {
    if (p == 0.0) return q >= 0.0;
    const double t = q / p;
    if (p < 0.0) {
      if (t > t1) return false;
      t0 = std::max(t0, t);
    } else {
      if (t < t0) return false;
      t1 = std::min(t1, t);
    }
    return true;
  };
  if (!edge(-dx, s.x0 - b.x0) || !edge(dx, b.x1 - s.x0) || !edge(-dy, s.y0 - b.y0) || !edge(dy, b.y1 - s.y0))
    return false;
  s = {s.x0 + t0 * dx, s.y0 + t0 * dy, s.x0 + t1 * dx, s.y0 + t1 * dy};
  return true;
}

// view: [x0, y0, x1, y1] (m) to show instead of the state's own bounds (null: those).
Geometry load_geometry(const fs::path& out, const nlohmann::json& inputs, const nlohmann::json& view = nullptr) {
  Geometry g;
  const CsvTable t = read_csv(out / inputs.at("shapes").get<std::string>());
  const std::size_t cx = t.col("x"), cy = t.col("y"), cr = t.col("r"), cb = t.col("body"), cg = t.col("grain");
  double x0 = std::numeric_limits<double>::infinity(), y0 = x0, x1 = -x0, y1 = -x0;
  for (const auto& row : t.rows) {
    g.x.push_back(row[cx]);
    g.y.push_back(row[cy]);
    g.r.push_back(row[cr]);
    g.body.push_back(static_cast<Index>(row[cb]));
    g.boundary.push_back(row[cg] != 0.0 ? 0 : 1);
    x0 = std::min(x0, row[cx] - row[cr]);
    x1 = std::max(x1, row[cx] + row[cr]);
    y0 = std::min(y0, row[cy] - row[cr]);
    y1 = std::max(y1, row[cy] + row[cr]);
  }
  if (g.x.empty()) throw std::runtime_error(inputs.at("shapes").get<std::string>() + ": no shapes");
  // The specimen and 2% of its larger side around it; platens (three
  // specimen widths long) are clipped to this view.
  const double m = 0.02 * std::max(x1 - x0, y1 - y0);
  g.view = {x0 - m, y0 - m, x1 + m, y1 + m};
  if (!view.is_null())
    g.view = {view.at(0).get<double>(), view.at(1).get<double>(), view.at(2).get<double>(), view.at(3).get<double>()};
  const CsvTable w = read_csv(out / inputs.at("walls").get<std::string>());
  for (const auto& row : w.rows) {
    sr::Segment s{row[w.col("x0")], row[w.col("y0")], row[w.col("x1")], row[w.col("y1")]};
    if (clip_segment(s, g.view)) g.walls.push_back(s);
  }
  return g;
}

sr::FigureOptions options_of(const nlohmann::json& e) {
  sr::FigureOptions o;
  const auto& opt = e.at("options");
  o.width = opt.at("width").get<int>();
  o.height = opt.at("height").get<int>();
  o.supersample = opt.at("supersample").get<int>();
  o.title = e.at("title").get<std::string>();
  return o;
}

sr::RangeSpec range_of(const nlohmann::json& e) {
  const auto& r = e.at("range");
  const double lo = r.at("lo").get<double>(), hi = r.at("hi").get<double>();
  return r.at("mode").get<std::string>() == "fixed" ? sr::RangeSpec::fixed(lo, hi) : sr::RangeSpec::percentile(lo, hi);
}

std::vector<ContactRecord> load_contacts(const CsvTable& t) {
  std::vector<ContactRecord> out;
  out.reserve(t.rows.size());
  const std::size_t ia = t.col("body_a"), ib = t.col("body_b"), px = t.col("px"), py = t.col("py"),
                    nx = t.col("nx"), ny = t.col("ny"), bx = t.col("bx"), by = t.col("by"), fn = t.col("fn"),
                    ft = t.col("ft"), m = t.col("m"), sl = t.col("sliding");
  for (const auto& r : t.rows) {
    ContactRecord c;
    c.a = static_cast<Index>(r[ia]);
    c.b = static_cast<Index>(r[ib]);
    c.point = Vec2(r[px], r[py]);
    c.normal = Vec2(r[nx], r[ny]);
    c.branch = Vec2(r[bx], r[by]);
    c.fn = r[fn];
    c.ft = r[ft];
    c.m = r[m];
    c.sliding = r[sl] != 0.0;
    out.push_back(c);
  }
  return out;
}

// A particle field's value per shape of the geometry (NaN: no value),
// signed as plotted.
std::vector<double> load_values(const fs::path& out, const Geometry& g, const std::string& field,
                                const nlohmann::json& inputs) {
  const CsvTable t = read_csv(out / inputs.at("values").get<std::string>());
  std::map<Index, double> by_body;
  const std::size_t ci = t.col("id"), cv = t.col("value"), cok = t.col("valid");
  const double sign = plotted_sign(field);  // CCW+ file -> clockwise-positive plot
  for (const auto& row : t.rows)
    by_body[static_cast<Index>(row[ci])] = row[cok] != 0.0 ? sign * row[cv] : std::numeric_limits<double>::quiet_NaN();
  std::vector<double> value(g.x.size(), 0.0);
  for (std::size_t k = 0; k < value.size(); ++k) {
    const auto it = by_body.find(g.body[k]);
    if (it != by_body.end()) value[k] = it->second;
  }
  return value;
}

// The bands of a figure entry (outputs_bands.h) as lines: centre line and
// edges at half the FWHM, labelled with the angle to the minor principal
// direction and the width in grain diameters.
std::vector<sr::BandLine> band_lines(const nlohmann::json& e) {
  std::vector<sr::BandLine> lines;
  if (!e.contains("bands")) return lines;
  int k = 0;
  for (const auto& b : e.at("bands")) {
    sr::BandLine l;
    l.x = b.at("point").at(0).get<double>();
    l.y = b.at("point").at(1).get<double>();
    l.dx = b.at("direction").at(0).get<double>();
    l.dy = b.at("direction").at(1).get<double>();
    l.half_width = 0.5 * b.at("width_m").get<double>();
    char buf[96];
    std::snprintf(buf, sizeof buf, "band %d: %.1f\u00b0, %.1f d", ++k, b.at("inclination_deg").get<double>(),
                  b.at("width_diameters").get<double>());
    l.label = buf;
    lines.push_back(l);
  }
  return lines;
}

// The legend entry of the grey discs: grains with no neighbours at the
// start of shearing have no strain (short enough for a 240 px figure).
const char* kNoNeighbours = "no neighbours";

sr::Plot draw_particle_field(const fs::path& out, const nlohmann::json& e) {
  const Geometry g = load_geometry(out, e.at("inputs"), e.value("view", nlohmann::json()));
  const std::string field = e.at("field").get<std::string>();
  const FieldLook& look = looks().at(field);
  const std::vector<double> value = load_values(out, g, field, e.at("inputs"));
  sr::ParticleFieldPlot p;
  p.discs = g.discs();
  p.value = value;
  p.boundary = g.boundary;
  p.walls = g.walls;
  p.field = look.label;
  p.units = look.units;
  p.colormap = look.diverging ? sr::ColormapKind::diverging : sr::ColormapKind::sequential;
  p.range = range_of(e);
  p.sign_note = look.sign_note;
  p.view = g.view;
  p.no_value_label = kNoNeighbours;
  p.bands = band_lines(e);
  return sr::plot_particle_field(p, options_of(e));
}

sr::StripPlot draw_particle_strip(const fs::path& out, const nlohmann::json& e) {
  const std::string field = e.at("field").get<std::string>();
  const FieldLook& look = looks().at(field);
  // The panels hold spans (render/plots.h FieldPanel): every panel's
  // geometry and values are loaded first and kept until the strip is drawn.
  std::vector<Geometry> geometry;
  std::vector<std::vector<double>> values;
  for (const auto& pe : e.at("panels")) {
    geometry.push_back(load_geometry(out, pe.at("inputs")));
    values.push_back(load_values(out, geometry.back(), field, pe.at("inputs")));
  }
  sr::FieldStripPlot p;
  std::size_t k = 0;
  for (const auto& pe : e.at("panels")) {
    const Geometry& g = geometry[k];
    p.panels.push_back({pe.at("title").get<std::string>(), g.discs(), values[k], g.boundary, g.walls, band_lines(pe),
                        std::nullopt});
    ++k;
  }
  p.field = look.label;
  p.units = look.units;
  p.colormap = look.diverging ? sr::ColormapKind::diverging : sr::ColormapKind::sequential;
  p.range = range_of(e);
  p.sign_note = look.sign_note;
  p.no_value_label = kNoNeighbours;
  sr::StripOptions o;
  const auto& opt = e.at("options");
  o.panel_width = opt.at("panel_width").get<int>();
  o.panel_height = opt.at("panel_height").get<int>();
  o.supersample = opt.at("supersample").get<int>();
  o.title = e.at("title").get<std::string>();
  return sr::plot_field_strip(p, o);
}

sr::Plot draw_pixel_map(const fs::path& out, const nlohmann::json& e) {
  const Geometry g = load_geometry(out, e.at("inputs"));
  const CsvTable t = read_csv(out / e.at("inputs").at("values").get<std::string>());
  const auto values = t.column("value");
  const FieldLook& look = looks().at("dissipation");
  const PixelGrid pg = pixel_grid(e.at("grid"));
  sr::PixelMapPlot p;
  p.nx = pg.nx;
  p.ny = pg.ny;
  p.x0 = pg.x0;
  p.y0 = pg.y0;
  p.dx = p.dy = pg.pixel;
  p.value = values;
  const sr::WorldBox box{p.x0, p.y0, p.x0 + p.nx * p.dx, p.y0 + p.ny * p.dy};
  std::vector<sr::Segment> walls;
  for (sr::Segment s : g.walls)
    if (clip_segment(s, box)) walls.push_back(s);
  p.walls = walls;
  p.field = look.label;
  p.units = look.units;
  p.range = range_of(e);
  p.sign_note = look.sign_note;
  return sr::plot_pixel_map(p, options_of(e));
}

sr::Plot draw_rose_dissipation(const fs::path& out, const nlohmann::json& e) {
  const CsvTable t = read_csv(out / e.at("inputs").at("values").get<std::string>());
  const auto v = t.column("normalised");
  sr::RosePlot p;
  p.values = v;
  p.start = t.rows.empty() ? 0.0 : t.rows.front()[t.col("theta_lo")];
  p.quantity = "friction dissipation / mean over sectors, by contact tangent";
  return sr::plot_rose(p, options_of(e));
}

sr::Plot draw_rose_normals(const fs::path& out, const nlohmann::json& e) {
  const auto contacts = load_contacts(read_csv(out / e.at("inputs").at("contacts").get<std::string>()));
  const DirectionalBins bins = directional_bins(contacts, e.at("sectors").get<int>());
  const Anisotropy an = anisotropy(contacts);
  std::vector<double> v = bins.density;
  for (double& d : v) d = std::isfinite(d) ? d : 0.0;
  sr::RosePlot p;
  p.values = v;
  p.half = true;
  p.quantity = "contact-normal density E(\u03b8) (1/rad)";
  // R&B: E(theta) = (1 + a_c cos 2(theta - theta_c)) / (2 pi) (fabric.h).
  if (std::isfinite(an.a_c)) p.fit = sr::RoseFit{1.0 / (2.0 * kPi), an.a_c, an.theta_c};
  return sr::plot_rose(p, options_of(e));
}

sr::Plot draw_force_chains(const fs::path& out, const nlohmann::json& e) {
  const Geometry g = load_geometry(out, e.at("inputs"));
  const CsvTable t = read_csv(out / e.at("inputs").at("contacts").get<std::string>());
  std::vector<sr::Segment> chains;
  std::vector<double> fn;
  const std::size_t xa = t.col("xa"), ya = t.col("ya"), xb = t.col("xb"), yb = t.col("yb"), cf = t.col("fn");
  for (const auto& r : t.rows) {
    chains.push_back({r[xa], r[ya], r[xb], r[yb]});
    fn.push_back(r[cf]);
  }
  sr::ForceChainPlot p;
  p.discs = g.discs();
  p.boundary = g.boundary;
  p.chains = chains;
  p.normal_force = fn;
  p.walls = g.walls;
  p.view = g.view;
  return sr::plot_force_chains(p, options_of(e));
}

sr::Plot draw_deformed(const fs::path& out, const nlohmann::json& e) {
  const Geometry g = load_geometry(out, e.at("inputs"));
  const CsvTable s0 = read_csv(out / e.at("inputs").at("start").get<std::string>());
  // Band of each shape from its position at the start of shearing (shape
  // indices are the same in both files).
  const std::size_t cy = s0.col("y"), cx = s0.col("x"), cr = s0.col("r"), cg = s0.col("grain");
  if (s0.rows.size() != g.x.size()) throw std::runtime_error("shapes_start.csv and the state differ in shape count");
  double x0 = std::numeric_limits<double>::infinity(), y0 = x0, x1 = -x0, y1 = -x0;
  std::vector<double> y_start;
  for (const auto& r : s0.rows) {
    y_start.push_back(r[cy]);
    if (r[cg] == 0.0) continue;
    x0 = std::min(x0, r[cx] - r[cr]);
    x1 = std::max(x1, r[cx] + r[cr]);
    y0 = std::min(y0, r[cy] - r[cr]);
    y1 = std::max(y1, r[cy] + r[cr]);
  }
  const int bands = e.at("bands").get<int>();
  const std::vector<int> band = sr::row_bands(y_start, y0, y1, bands);
  const std::vector<double> ox = {x0, x1, x1, x0}, oy = {y0, y0, y1, y1};
  sr::DeformedPlot p;
  p.discs = g.discs();
  p.category = band;
  p.boundary = g.boundary;
  p.walls = g.walls;
  p.outline_x = ox;
  p.outline_y = oy;
  p.legend = "colour: " + std::to_string(bands) + " bands of initial height; dashed: initial specimen outline";
  p.view = g.view;
  return sr::plot_deformed(p, options_of(e));
}

sr::Plot draw_curve(const fs::path& out, const nlohmann::json& e) {
  const CsvTable t = read_csv(out / e.at("inputs").at("series").get<std::string>());
  const std::string c = e.at("field").get<std::string>();
  std::vector<double> x = t.column("axial_strain");
  for (double& v : x) v *= 100.0;
  std::vector<std::vector<double>> ys;
  sr::CurvesPlot p;
  p.x_label = "axial strain (%)";
  std::vector<std::pair<std::string, bool>> labels;  // label, dashed
  if (c == "q") {
    ys.push_back(t.column("q"));
    for (double& v : ys.back()) v /= 1e3;
    labels.emplace_back("q = \u03c3\u2081 \u2212 \u03c3\u2083", false);
    p.y_label = "deviatoric stress q (kPa)";
  } else if (c == "stress_ratio") {
    ys.push_back(t.column("stress_ratio"));
    labels.emplace_back("measured (\u03c3\u2081 \u2212 \u03c3\u2083)/(\u03c3\u2081 + \u03c3\u2083)", false);
    if (t.has("stress_ratio_sff")) {
      ys.push_back(t.column("stress_ratio_sff"));
      labels.emplace_back("stress-force-fabric (a_c + a_n + a_t)/2", true);
    }
    p.y_label = "stress ratio t/s";
  } else {
    ys.push_back(t.column("volumetric_strain"));
    for (double& v : ys.back()) v *= 100.0;
    labels.emplace_back("volumetric strain", false);
    p.y_label = "volumetric strain (%), compression positive";
  }
  for (std::size_t k = 0; k < ys.size(); ++k) p.series.push_back({labels[k].first, x, ys[k], std::nullopt, labels[k].second});
  p.legend = c == "volumetric_strain" ? sr::LegendPlace::top_left : sr::LegendPlace::bottom_right;
  return sr::plot_curves(p, options_of(e));
}

sr::Plot draw_energy_ratios(const fs::path& out, const nlohmann::json& e) {
  const CsvTable t = read_csv(out / e.at("inputs").at("table").get<std::string>());
  const auto b = t.column("strain_begin"), en = t.column("strain_end");
  std::vector<double> x(b.size());
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = 50.0 * (b[i] + en[i]);  // %, interval middle
  std::vector<std::vector<double>> ys;
  std::vector<std::string> labels;
  for (std::size_t c = 3; c < t.columns.size(); ++c) {
    auto y = t.column(t.columns[c]);
    if (std::all_of(y.begin(), y.end(), [](double v) { return v == 0.0; })) continue;  // e.g. no dashpots
    ys.push_back(std::move(y));
    labels.push_back(t.columns[c]);
  }
  sr::CurvesPlot p;
  for (std::size_t k = 0; k < ys.size(); ++k)
    p.series.push_back({labels[k], x, ys[k], std::nullopt, labels[k] == "sum"});
  p.x_label = "axial strain (%), interval middle";
  p.y_label = "increment ratio dE/dW";
  p.legend = sr::LegendPlace::top_right;
  return sr::plot_curves(p, options_of(e));
}

}  // namespace

FigureImage draw_figure(const fs::path& out, const nlohmann::json& entry) {
  const std::string kind = entry.at("kind").get<std::string>();
  if (kind != "particle_field") throw std::runtime_error("draw_figure: only particle fields, not '" + kind + "'");
  const sr::Plot p = draw_particle_field(out, entry);
  return {p.image.width(), p.image.height(), p.image.bytes()};
}

std::vector<std::string> draw_figures(const fs::path& out, const nlohmann::json& manifest) {
  std::vector<std::string> written;
  for (const auto& e : manifest.at("figures")) {
    const std::string kind = e.at("kind").get<std::string>();
    sr::Plot plot;
    if (kind == "particle_strip")
      plot.image = draw_particle_strip(out, e).image;
    else if (kind == "particle_field")
      plot = draw_particle_field(out, e);
    else if (kind == "pixel_map")
      plot = draw_pixel_map(out, e);
    else if (kind == "rose_dissipation")
      plot = draw_rose_dissipation(out, e);
    else if (kind == "rose_normals")
      plot = draw_rose_normals(out, e);
    else if (kind == "force_chains")
      plot = draw_force_chains(out, e);
    else if (kind == "deformed")
      plot = draw_deformed(out, e);
    else if (kind == "curve")
      plot = draw_curve(out, e);
    else if (kind == "energy_ratios")
      plot = draw_energy_ratios(out, e);
    else
      throw std::runtime_error("figures.json: unknown figure kind '" + kind + "'");
    sr::PngMetadata meta;
    for (const auto& kv : e.at("metadata")) meta.emplace_back(kv.at(0).get<std::string>(), kv.at(1).get<std::string>());
    const std::string file = e.at("file").get<std::string>();
    fs::create_directories((out / file).parent_path());
    sr::write_png((out / file).string(), plot.image, meta);
    written.push_back(file);
  }
  return written;
}

#endif

}  // namespace sb::cases
