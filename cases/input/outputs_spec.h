// What a biaxial case asks its outputs for: the [fields] and [figures]
// sections, and read_outputs_spec, which reads them.
//
// [fields] (absent: no field files; the series columns below still follow
// their defaults)
//   names      = [...]   fields to write, default all of (* needs output.energy = true):
//                "effective_strain"   003 appendix Eqs. 2-15 (-), per grain
//                "shear_strain"       objective best-fit shear E1 - E2 (-), per grain (local_strain.h)
//                "volumetric_strain"  objective tr E, expansion positive (-), per grain
//                "d2min"              Falk-Langer non-affine residual (m^2), per grain
//                "rotation"           accumulated since the start of shearing (rad, CCW+), per grain
//                "dissipation"        001 §4.3 pixel map of slip + rolling work (J per pixel)
//                "polar_dissipation"  001 §4.4 sectors of the tangential direction (J, and / mean)
//                "contacts"           grain-grain contacts with forces (force chains, normal roses)
//                "energy_ratios"*     001 Fig. 5 increments dE/dW (one file, not per state)
//   strains    = [0.02, 0.05]  axial strains (-, [0, 0.5]) at which the fields are written: at the
//                              first record whose axial strain is >= each (0 = the reference state)
//   every_strain = 0     axial strain (-, 0 = off, else [1e-4, 0.5]) between states written for
//                        movies and VTK: at the first record past each multiple k * every_strain
//                        (k = 0, 1, ...), tagged like strains; no per-state figures for these
//   peak       = true    also at the record of the largest q (written at the end of the run)
//   end        = true    also at the last record
//   neighbours = "contacts" | r (m)  neighbours of the strain fields: the grains in contact at the
//                              start of shearing, or every grain whose centre is within r then
//   pixel      = 0.8e-3  m, side of the dissipation-map pixels (001 §4.3)
//   sectors    = 36      polar dissipation sectors over 360 deg (even; 001 §4.4); contact-normal
//                        roses use sectors / 2 over 180 deg
//   energy_increment = 0.003  axial strain per energy-ratio interval (001 Fig. 5)
//   anisotropy = true    series.csv columns a_c, a_n, a_t, stress_ratio_sff (004 Eq. 2 in 2D)
//   statistics = false   series.csv columns z_mech, sliding_fraction, mobilisation_mean,
//                        n_rolling, n_sliding, rolling_sliding_ratio (001 Eq. 9, 000 §3)
//
// [output] vtk = false   VTK files of every state for ParaView in <out>/vtk/ (outputs_vtk.h);
//                        needs states ([fields] strains, every_strain, peak or end)
//
// [figures] (absent: no figures; they need a build with render/)
//   names       = [...]  default all whose data the case writes:
//                 a particle field name above (a field plot per state), "dissipation" (pixel
//                 map), "polar_dissipation" and "contact_normals" (roses), "force_chains",
//                 "deformed" (initial row bands), "curves" (q, stress ratio, volumetric strain
//                 against axial strain), "energy_ratios"
//   width = 1200, height = 1600  px of the specimen figures; roses are width x width, curves
//                 width x 3/4 width
//   supersample = 4      1..8, anti-aliasing
//   percentiles = [2, 98]  colour range of every field without a fixed one
//   [figures.range] effective_strain = [0, 0.3], rotation = [-0.2, 0.2], ...  fixed colour ranges
//                 per field, in the plotted units (rotation: rad, clockwise positive as plotted)
//   bands = 10           initial row bands of the deformed configuration
#pragma once

#include "cases/input/case_reader.h"

#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace sb::cases {

// The per-particle fields, in file order.
const std::vector<std::string>& particle_field_names();
// Every field name [fields].names accepts, in order.
const std::vector<std::string>& field_names();
// Every figure name [figures].names accepts, in order.
const std::vector<std::string>& figure_names();

struct OutputsSpec {
  // [fields]
  std::vector<std::string> fields;  // in field_names() order
  std::vector<double> strains;      // -, increasing
  double every_strain = 0.0;        // -, 0: no schedule
  bool peak = false;
  bool end = false;
  double neighbour_radius = 0.0;    // m; 0: contacts at the reference state
  double pixel = 0.8e-3;            // m
  int sectors = 36;
  double energy_increment = 0.003;  // -
  bool anisotropy = true;
  bool statistics = false;
  // [output]
  bool vtk = false;
  // [figures]
  std::vector<std::string> figures;  // in figure_names() order
  int width = 1200, height = 1600, supersample = 4;  // px, px, -
  double percentile_lo = 2.0, percentile_hi = 98.0;
  std::map<std::string, std::pair<double, double>> fixed_range;  // field -> [lo, hi]
  int bands = 10;

  bool has_field(const std::string& name) const;
  bool has_figure(const std::string& name) const;
  bool any_state() const { return !strains.empty() || every_strain > 0.0 || peak || end; }
  // Whether states are written at all: a state asked for and a field
  // written per state (every field but energy_ratios).
  bool writes_states() const;
};

// Reads [fields] and [figures] (every key validated like the rest).
std::shared_ptr<const OutputsSpec> read_outputs_spec(CaseReader& r);

// The file tag of a requested strain: "0.0200" (4 decimals, stable).
std::string strain_tag(double strain);

}  // namespace sb::cases
