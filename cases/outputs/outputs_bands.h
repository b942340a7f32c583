// The shear bands of a biaxial run, measured (issue: "measure the shear
// band, don't eyeball it"): the bands of each written state's effective
// strain and |rotation| fields (analysis/shear_band.h, find_bands), the
// localisation index of every record, its onset, and the band angles of
// the theories from the run's own peak friction and dilatancy angles.
//
// summary.json:
//   outputs.states.<tag>.bands.<field>  every band found at that state:
//       inclination_deg     [0, 180), CCW from the minor principal stress direction (x)
//       angle_deg           the same folded into [0, 90]: the acute angle to the minor direction
//       point, direction    m, a point on the centre line; unit vector along the band
//       width_m, width_diameters   FWHM across the band (m; grain diameters d50)
//       significance, coverage, contrast, grains   as analysis/shear_band.h's Band
//       passes_imperfections  one bool per imperfection of the specimen (empty: none)
//   shear_band    the run's band as a whole (band_summary)
//       field, grain_diameter (m, median over the grains at the start of shearing)
//       state                the tag whose bands are the run's: "end", else "peak", else the last strain
//       bands                those bands, each with its differences to the three theories (deg)
//       angles               phi_peak_deg, psi_peak_deg (from the stress ratio at peak and the slope of
//                            the volumetric curve there), mohr_coulomb_deg, roscoe_deg, arthur_deg
//       onset                the localisation index's onset (axial strain, or null), threshold, fraction
// series.csv: localisation_index, the share of the effective strain carried by
// the top 10% of grains at each record (when the effective strain is written).
#pragma once

#include "analysis/shear_band.h"
#include "core/types.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <span>
#include <vector>

namespace sb::cases {

// The localisation index's share and onset threshold (shear_band.h:
// localisation_index, localisation_onset: 0.3 is three times a uniform
// field's 0.1).
constexpr double kLocalisationFraction = 0.1;  // -, top share of the grains
constexpr double kLocalisationOnset = 0.3;     // -, index at onset

// Half-width (axial strain) of the window of records around the peak whose
// volumetric slope gives the dilatancy angle at peak: +-0.5% strain holds
// 5-25 records of the shipped cases and is narrower than their peaks.
constexpr double kDilatancyWindow = 0.005;  // -

// The bands of one per-grain field as json (the keys above). centres: m;
// values: the band is where they are high (NaN: no value, skipped);
// grain_diameter: m; regions: the specimen's imperfections (may be empty).
nlohmann::json bands_json(std::span<const Vec2> centres, std::span<const double> values, double grain_diameter,
                          std::span<const Circle> regions);

// summary.json "shear_band" from the written states' numbers (outputs
// "states"), the series (axial_strain, volumetric_strain,
// localisation_index columns; read from <out>/series.csv) and the peak
// stress ratio. Null when no state holds effective-strain bands.
nlohmann::json band_summary(const std::filesystem::path& out, const nlohmann::json& states, double peak_stress_ratio,
                            double peak_strain, double grain_diameter);

}  // namespace sb::cases
