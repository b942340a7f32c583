// Reading [fields] and [figures] (keys and units in outputs_spec.h).
#include "cases/input/outputs_spec.h"

#include "cases/outputs/biaxial_outputs.h"

#include <algorithm>
#include <cstdio>
#include <set>

namespace sb::cases {

const std::vector<std::string>& particle_field_names() {
  static const std::vector<std::string> n = {"effective_strain", "shear_strain", "volumetric_strain", "d2min",
                                             "rotation"};
  return n;
}

const std::vector<std::string>& field_names() {
  static const std::vector<std::string> n = {"effective_strain", "shear_strain",      "volumetric_strain",
                                             "d2min",            "rotation",          "dissipation",
                                             "polar_dissipation", "contacts",         "energy_ratios"};
  return n;
}

const std::vector<std::string>& figure_names() {
  static const std::vector<std::string> n = {
      "effective_strain", "shear_strain",    "volumetric_strain", "d2min",    "rotation", "dissipation",
      "polar_dissipation", "contact_normals", "force_chains",      "deformed", "curves",   "energy_ratios"};
  return n;
}

bool OutputsSpec::has_field(const std::string& name) const {
  return std::find(fields.begin(), fields.end(), name) != fields.end();
}

bool OutputsSpec::has_figure(const std::string& name) const {
  return std::find(figures.begin(), figures.end(), name) != figures.end();
}

bool OutputsSpec::writes_states() const {
  return any_state() && std::any_of(fields.begin(), fields.end(), [](const std::string& f) { return f != "energy_ratios"; });
}

std::string strain_tag(double strain) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4f", strain);
  return buf;
}

namespace {

std::string quoted_list(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "\"" : ", \"") + n + "\"";
  return s;
}

// An array of names from `allowed` (CaseReader has no string arrays: the
// node is read here and marked used). Returned in `allowed` order.
std::vector<std::string> read_names(CaseReader& r, const std::string& path, const std::vector<std::string>& allowed,
                                    const std::vector<std::string>& fallback) {
  r.document(path, {"array of names", "every one available", "any of " + quoted_list(allowed), ""});
  const toml::node* n = r.table().at_path(path).node();
  if (!n) return fallback;
  r.accept_table(path);
  const toml::array* arr = n->as_array();
  const std::string want = "must be an array of names from " + quoted_list(allowed);
  if (!arr) r.fail(path, want);
  std::set<std::string> seen;
  for (const toml::node& e : *arr) {
    const auto* s = e.as_string();
    if (!s) r.fail(path, want);
    const std::string v = s->get();
    if (std::find(allowed.begin(), allowed.end(), v) == allowed.end())
      r.fail(path, "\"" + v + "\" is not a name; " + want);
    if (!seen.insert(v).second) r.fail(path, "\"" + v + "\" appears twice");
  }
  std::vector<std::string> out;
  for (const auto& a : allowed)
    if (seen.count(a)) out.push_back(a);
  return out;
}

// The data a figure is drawn from: a field of [fields].names (or none).
std::string field_of_figure(const std::string& fig) {
  if (fig == "contact_normals" || fig == "force_chains") return "contacts";
  if (fig == "deformed" || fig == "curves") return "";
  return fig;  // particle fields, dissipation, polar_dissipation, energy_ratios
}

}  // namespace

std::shared_ptr<const OutputsSpec> read_outputs_spec(CaseReader& r) {
  auto spec = std::make_shared<OutputsSpec>();
  OutputsSpec& s = *spec;
  const bool energy = r.table().at_path("output.energy").value_or(true);

  // [fields]
  const bool fields = r.has("fields");
  if (fields && !r.table().at_path("fields").is_table()) r.fail("fields", "must be a section [fields]");
  std::vector<std::string> all_fields = field_names();
  if (!energy) all_fields.pop_back();  // energy_ratios needs the ledger
  if (fields) {
    s.fields = read_names(r, "fields.names", field_names(), all_fields);
    if (s.has_field("energy_ratios") && !energy)
      r.fail("fields.names", "\"energy_ratios\" needs the energy ledger (output.energy = true)");
    s.strains = r.numbers("fields.strains", {}, Range::closed(0.0, 0.5), "axial strain");
    std::sort(s.strains.begin(), s.strains.end());
    for (std::size_t i = 1; i < s.strains.size(); ++i)
      if (strain_tag(s.strains[i]) == strain_tag(s.strains[i - 1]))
        r.fail("fields.strains", "two strains share the file tag " + strain_tag(s.strains[i]) +
                                     " (4 decimals): give distinct values");
    // The tags have 4 decimals: a finer schedule would repeat them.
    s.every_strain = r.number("fields.every_strain", 0.0, Range::closed(0.0, 0.5), "axial strain, 0 = off");
    if (s.every_strain > 0.0 && s.every_strain < 1e-4)
      r.fail("fields.every_strain", "must be 0 (off) or at least 1e-4 (the state tags have 4 decimals)");
    s.peak = r.boolean("fields.peak", true);
    s.end = r.boolean("fields.end", true);
    const toml::node* nb = r.table().at_path("fields.neighbours").node();
    if (nb && (nb->is_integer() || nb->is_floating_point()))
      s.neighbour_radius = r.number("fields.neighbours", Range::positive(), "m, cutoff between grain centres");
    else if (r.text("fields.neighbours", "contacts") != "contacts")
      r.fail("fields.neighbours", "must be \"contacts\" or a cutoff radius (m, > 0)");
    r.document("fields.neighbours",
               {"string or number", "\"contacts\"", "\"contacts\" or > 0", "m, cutoff between grain centres"});
    s.pixel = r.number("fields.pixel", 0.8e-3, Range::positive(), "m, dissipation-map pixel (001 §4.3)");
    s.sectors = static_cast<int>(r.integer("fields.sectors", 36, 2, 3600, "over 360 deg, even"));
    if (s.sectors % 2) r.fail("fields.sectors", "must be even (a direction and its opposite share the work)");
    s.energy_increment =
        r.number("fields.energy_increment", 0.003, {0.0, 0.5, true, false}, "axial strain (001 Fig. 5: 0.003)");
  }
  s.anisotropy = r.boolean("fields.anisotropy", true);
  s.statistics = r.boolean("fields.statistics", false);
  s.vtk = r.boolean("output.vtk", false);
  if (s.vtk && !s.writes_states())
    r.fail("output.vtk", "writes the field states: give [fields] with strains, every_strain, peak or end and a "
                         "per-state field");

  // [figures]
  if (!r.has("figures")) return spec;
  if (!r.table().at_path("figures").is_table()) r.fail("figures", "must be a section [figures]");
  std::vector<std::string> available;
  for (const auto& f : figure_names()) {
    const std::string need = field_of_figure(f);
    const bool per_state = f != "curves" && f != "energy_ratios";
    if ((need.empty() || s.has_field(need)) && (!per_state || s.writes_states())) available.push_back(f);
  }
  s.figures = read_names(r, "figures.names", figure_names(), available);
  for (const auto& f : s.figures)
    if (std::find(available.begin(), available.end(), f) == available.end()) {
      const std::string need = field_of_figure(f);
      if (!need.empty() && !s.has_field(need))
        r.fail("figures.names", "\"" + f + "\" is drawn from the field \"" + need + "\": add it to fields.names");
      r.fail("figures.names", "\"" + f + "\" is drawn per state: give fields.strains, fields.peak or fields.end and a per-state field");
    }
  s.width = static_cast<int>(r.integer("figures.width", 1200, 200, 8000, "px"));
  s.height = static_cast<int>(r.integer("figures.height", 1600, 200, 8000, "px"));
  s.supersample = static_cast<int>(r.integer("figures.supersample", 4, 1, 8, "times, anti-aliasing"));
  const auto p =
      r.numbers("figures.percentiles", {s.percentile_lo, s.percentile_hi}, Range::closed(0.0, 100.0), "percent");
  if (p.size() != 2 || !(p[0] < p[1])) r.fail("figures.percentiles", "must be [lo, hi] with lo < hi (percent)");
  s.percentile_lo = p[0];
  s.percentile_hi = p[1];
  if (r.has("figures.range")) {
    if (!r.table().at_path("figures.range").is_table())
      r.fail("figures.range", "must be a section [figures.range] of field = [lo, hi]");
    std::vector<std::string> ranged = particle_field_names();
    ranged.push_back("dissipation");
    for (const auto& f : ranged) {
      const std::string path = "figures.range." + f;
      const auto v = r.numbers(path, {}, Range{}, "plotted units");
      if (!r.has(path)) continue;
      if (v.size() != 2 || !(v[0] < v[1])) r.fail(path, "must be [lo, hi] with lo < hi");
      s.fixed_range[f] = {v[0], v[1]};
    }
  }
  s.bands = static_cast<int>(r.integer("figures.bands", 10, 1, 1000, "initial row bands in the deformed figure"));
  return spec;
}

}  // namespace sb::cases
