// VTK files of a biaxial run's field states, for ParaView ([output] vtk =
// true, or `shearband vtk <out>` after the run). Written from the saved
// field files only (cases/outputs/outputs_fields.h), like the figures, so
// the run and `shearband vtk` write the same bytes. The format:
// cases/outputs/vtk_writer.h (base64 appended data, little endian, UInt64
// headers).
//
// In <out>/vtk/, per state <tag> (one per distinct step, below):
//   grains_<tag>.vtp    a point per grain shape (a disc, or a clump's pebble) at its centre, one
//                       vertex cell each. Point data: body (the body index: a clump's pebbles
//                       share it), radius (m, the shape's), velocity (m/s, the body centroid's,
//                       z = 0), spin (rad/s, CCW+), rotation (rad, CCW+, since the start of
//                       shearing), then every per-grain field the run saved at the state
//                       (effective_strain, shear_strain, volumetric_strain, d2min; NaN where
//                       the field is undefined, e.g. a grain without neighbours)
//   contacts_<tag>.vtp  (with the "contacts" field) a line per grain-grain contact, centroid of a
//                       to centroid of b. Cell data: body_a, body_b, normal (a -> b), force (N, on
//                       b: fn normal + ft tangent), fn, ft (N), moment (N m, rolling moment on b),
//                       sliding (1: at the Coulomb limit), mobilisation (I_m = |ft| / (mu fn),
//                       001 Eq. 9; NaN for fn <= 0 or mu = 0), mode (000's classification of the
//                       contact's motion at the state, analysis/contact_stats.h RollSlideMode:
//                       0 none, 1 sliding, 2 rolling with sliding (same spins), 3 pure rolling,
//                       4 rolling with sliding (opposite spins); from the rates r_A (omega_A -
//                       dalpha/dt), r_B (omega_B - dalpha/dt), dalpha/dt the pair line's
//                       rotation rate), rolling (1 for modes 3 and 4: 000's N_r)
//   boundary_<tag>.vtp  membrane discs as points (vertex cells; point data radius, body), the
//                       walls and the membrane's bonds as lines. Cell data: kind (0 membrane disc,
//                       1 wall, 2 bond), fn (N, a bond's normal force, compression > 0; NaN for
//                       the others). Wall end points have radius 0 and body -1
//   dissipation_<tag>.vti  (with the "dissipation" field) the pixel map as image data, cell
//                       data dissipation (J, slip + rolling work since the start of shearing)
//   states.pvd          the collection: each state's files at time = its axial strain (-),
//                       parts 0 grains, 1 contacts, 2 boundary, 3 dissipation
// Without fields/bodies_<tag>.csv (a run from before they were saved) the
// grains have no velocity, spin or rotation (unless the rotation field was
// saved) and the contacts no mode.
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace sb::cases {

// A state of summary.json "outputs"."states".
struct StateRef {
  std::string tag;
  double axial_strain = 0.0;  // -
  std::int64_t step = 0;
  nlohmann::json files;       // the files saved at the state (relative to the run's folder)
  bool has(const std::string& file) const;  // "fields/contacts_<tag>.csv" among them?
};

// The states in time: one per distinct step, in step order. Two tags of one
// step (a requested strain that is also the end, say) are the same state:
// the first by name is kept (strain tags sort before "end" and "peak").
// The VTK collection and `shearband movie` use this order.
std::vector<StateRef> state_timeline(const nlohmann::json& states);

// Writes <out>/vtk/ from the saved fields. outputs: summary.json's
// "outputs" (states, grain_friction, dissipation_grid). Returns what was
// written (the collection, the states, the parts).
nlohmann::json write_vtk(const std::filesystem::path& out, const nlohmann::json& outputs);

// `shearband vtk <out-dir>`: write_vtk from a finished run's summary.json.
// Returns the collection's path.
std::filesystem::path vtk_outputs(const std::filesystem::path& out_dir);

}  // namespace sb::cases
