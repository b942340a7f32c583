#include "cases/outputs/outputs_bands.h"

#include "cases/outputs/outputs_csv.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace sb::cases {

namespace fs = std::filesystem;

namespace {

// deg, the acute angle between a band and the minor principal direction.
double folded(double inclination_deg) { return inclination_deg <= 90.0 ? inclination_deg : 180.0 - inclination_deg; }

nlohmann::json number_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

// Least-squares slope of y against x over the rows with |x - x0| <= h; NaN
// with fewer than 3 rows or no spread in x.
double slope_near(const std::vector<double>& x, const std::vector<double>& y, double x0, double h) {
  double sx = 0.0, sy = 0.0, sxx = 0.0, sxy = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!(std::abs(x[i] - x0) <= h) || !std::isfinite(y[i])) continue;
    sx += x[i];
    sy += y[i];
    sxx += x[i] * x[i];
    sxy += x[i] * y[i];
    ++n;
  }
  if (n < 3) return std::nan("");
  const double den = n * sxx - sx * sx;
  if (!(den > 0.0)) return std::nan("");
  return (n * sxy - sx * sy) / den;
}

}  // namespace

nlohmann::json bands_json(std::span<const Vec2> centres, std::span<const double> values, double grain_diameter,
                          std::span<const Circle> regions) {
  nlohmann::json out = nlohmann::json::array();
  std::vector<Band> bands;
  try {
    bands = find_bands(centres, values, grain_diameter);
  } catch (const std::exception& e) {
    // A specimen too small to hold a band's profile is not an error of the
    // run: say why there is none.
    return nlohmann::json{{"error", e.what()}};
  }
  for (const Band& b : bands) {
    const Vec2 p = b.reference + b.offset * b.normal;
    nlohmann::json hits = nlohmann::json::array();
    for (const RegionHit& h : passes_through(b, regions)) hits.push_back(h.passes);
    out.push_back({{"inclination_deg", b.inclination_deg},
                   {"angle_deg", folded(b.inclination_deg)},
                   {"point", {p.x(), p.y()}},
                   {"direction", {b.direction.x(), b.direction.y()}},
                   {"width_m", b.width},
                   {"width_diameters", b.width_diameters},
                   {"significance", b.significance},
                   {"coverage", b.coverage},
                   {"contrast", number_or_null(b.contrast)},
                   {"grains", b.grains},
                   {"passes_imperfections", hits}});
  }
  return out;
}

nlohmann::json band_summary(const fs::path& out, const nlohmann::json& states, double peak_stress_ratio,
                            double peak_strain, double grain_diameter) {
  // The run's bands: at the end (the band is developed there), else at the
  // peak, else at the last requested strain.
  std::string tag;
  for (const char* t : {"end", "peak"})
    if (states.contains(t) && states[t].contains("bands") && states[t]["bands"].contains("effective_strain")) {
      tag = t;
      break;
    }
  if (tag.empty())
    for (auto it = states.begin(); it != states.end(); ++it)
      if (it->contains("bands") && (*it)["bands"].contains("effective_strain")) tag = it.key();
  if (tag.empty()) return nullptr;

  // Friction angle from the peak stress ratio (sin phi = t/s); dilatancy
  // angle from the slope of the volumetric curve around the peak.
  const double phi = friction_angle_from_ratio_deg(peak_stress_ratio);
  double psi = std::nan("");
  nlohmann::json onset = {{"threshold", kLocalisationOnset}, {"fraction", kLocalisationFraction},
                          {"axial_strain", nullptr}};
  const fs::path series = out / "series.csv";
  if (fs::exists(series)) {
    const CsvTable t = read_csv(series);
    if (t.has("axial_strain") && t.has("volumetric_strain")) {
      const auto ea = t.column("axial_strain"), ev = t.column("volumetric_strain");
      const double s = slope_near(ea, ev, peak_strain, kDilatancyWindow);
      if (std::isfinite(s)) psi = dilatancy_angle_from_axial_volumetric_deg(1.0, s);
      if (t.has("localisation_index")) {
        const auto li = t.column("localisation_index");
        std::vector<double> x, y;  // records where the index is defined
        for (std::size_t i = 0; i < li.size(); ++i)
          if (std::isfinite(li[i]) && li[i] > 0.0) {
            x.push_back(ea[i]);
            y.push_back(li[i]);
          }
        if (!x.empty()) {
          const auto o = localisation_onset(x, y, kLocalisationOnset);
          if (o) onset["axial_strain"] = *o;
          onset["index_at_peak"] = y[static_cast<std::size_t>(
              std::min_element(x.begin(), x.end(), [&](double a, double b) {
                return std::abs(a - peak_strain) < std::abs(b - peak_strain);
              }) - x.begin())];
          onset["index_at_end"] = y.back();
        }
      }
    }
  }
  nlohmann::json angles = {{"phi_peak_deg", number_or_null(phi)}, {"psi_peak_deg", number_or_null(psi)},
                           {"dilatancy_window", kDilatancyWindow}};
  BandAngles ref{};
  const bool have_angles = std::isfinite(phi) && std::isfinite(psi);
  if (have_angles) {
    ref = reference_band_angles(phi, psi);
    angles["mohr_coulomb_deg"] = ref.mohr_coulomb_deg;
    angles["roscoe_deg"] = ref.roscoe_deg;
    angles["arthur_deg"] = ref.arthur_deg;
  }
  nlohmann::json bands = nlohmann::json::array();
  const nlohmann::json& found = states[tag]["bands"]["effective_strain"];
  if (found.is_array())
    for (nlohmann::json b : found) {
      if (have_angles) {
        const double a = b["angle_deg"].get<double>();
        b["minus_mohr_coulomb_deg"] = a - ref.mohr_coulomb_deg;
        b["minus_roscoe_deg"] = a - ref.roscoe_deg;
        b["minus_arthur_deg"] = a - ref.arthur_deg;
      }
      bands.push_back(b);
    }
  return {{"field", "effective_strain"}, {"grain_diameter", grain_diameter}, {"state", tag},
          {"bands", bands},             {"angles", angles},                 {"onset", onset}};
}

}  // namespace sb::cases
