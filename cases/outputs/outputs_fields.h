// The field files of one state of a biaxial run, and the numbers the
// summary keeps of it (biaxial_outputs.cpp decides when; this file, what).
//
// Files, all under <out>/fields/, one header line, full precision
// (format_double), <tag> = "0.0200" (a requested strain, 4 decimals),
// "peak" (largest q) or "end"; "start" is the reference state:
//   shapes_<tag>.csv   every disc shape (grains, pebbles, membrane discs):
//                      shape, body, x, y, r (m), grain (1 = a grain, 0 = membrane / boundary)
//   walls_<tag>.csv    active walls (platens, side walls): wall, x0, y0, x1, y1 (m)
//   bodies_<tag>.csv   every body (grains, clumps, membrane discs): body, x, y (m, centroid),
//                      angle (rad, CCW+, accumulated), vx, vy (m/s: the leapfrog's velocity,
//                      at t - dt/2), omega (rad/s, CCW+), grain (1/0); for the VTK files
//   bonds_<tag>.csv    only when the world has bonds (membrane segments): bond, shape_a,
//                      shape_b, fn (N, compression > 0)
//   <field>_<tag>.csv  per grain (body): id (body index), x, y (m, centroid), r (m: the disc
//                      radius; a clump: sqrt(sum of pebble r^2)), value, valid (1, or 0 where
//                      the field is undefined, e.g. a grain without neighbours: value is then 0)
//                      fields: effective_strain (-), shear_strain (-), volumetric_strain (-,
//                      expansion +), d2min (m^2), rotation (rad, CCW+, engine convention)
//   dissipation_<tag>.csv  per pixel: ix, iy, x, y (m, pixel centre), value (J, slip + rolling
//                      work since the start of shearing), row-major from the bottom row
//   polar_dissipation_<tag>.csv  per sector of the tangential direction: sector, theta_lo,
//                      theta_hi (rad, CCW+ from +x), work (J), normalised (work / mean over
//                      sectors; 0 while nothing has dissipated)
//   contacts_<tag>.csv grain-grain contacts: body_a, body_b, xa, ya, xb, yb (m, centroids),
//                      px, py (m, contact point), nx, ny (normal a -> b), bx, by (m, branch),
//                      fn, ft (N, on b), m (N m), sliding (1/0)
#pragma once

#include "analysis/dissipation_map.h"
#include "analysis/polar_histogram.h"
#include "analysis/snapshot.h"
#include "cases/input/outputs_spec.h"

#include <nlohmann/json.hpp>

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace sb::cases {

// A bond (membrane segment) as saved: the two shapes and its normal force.
struct SavedBond {
  Index a = -1, b = -1;  // shapes
  double fn = 0.0;       // N, compression > 0 (bonds.h)
};

// A state kept for writing: the snapshot and the accumulators as they were.
struct SavedState {
  Snapshot snap;                               // contacts: every recorded contact
  std::vector<Vec2> vel;                       // m/s, per body, world frame (leapfrog: at t - dt/2)
  std::vector<double> omega;                   // rad/s, CCW+, per body
  std::vector<SavedBond> bonds;                // the world's bonds
  std::vector<std::array<double, 4>> walls;    // m, active walls x0, y0, x1, y1
  std::int64_t step = 0;
  double q = 0.0;                              // Pa
  std::optional<DissipationMap> map;           // since the start of shearing
  std::optional<PolarAccumulator> polar;
};

// What every state is compared with and filtered by.
struct FieldContext {
  const OutputsSpec* spec = nullptr;
  const Snapshot* ref = nullptr;               // start of shearing
  std::span<const Index> grains;               // bodies
  std::span<const std::uint8_t> is_grain;      // per body
  std::span<const Vec2> shape_offset;          // m, body frame, per shape
  std::span<const BodyPair> neighbours;        // grain pairs at the reference state
  double friction = 0.0;                       // grain-grain mu (mobilisation)
  double grain_diameter = 0.0;                 // m, median grain diameter at the reference state (bands)
  std::span<const Circle> regions;         // the specimen's imperfections (bands pass through them?)
};

// The grain-grain contacts among `contacts` (walls and membrane discs left out).
std::vector<ContactRecord> grain_contacts(std::span<const ContactRecord> contacts, std::span<const Index> shape_body,
                                          std::span<const std::uint8_t> is_grain);

// m, the body's radius in the field files: the disc radius, or for a clump
// the radius of the disc with the pebbles' summed area (an upper bound:
// pebbles overlap).
double body_radius(const Snapshot& s, Index b);

// Active wall segments of a world.
std::vector<std::array<double, 4>> active_walls(const World& world);

// A state of the world to save: its snapshot, velocities, bonds and walls
// (the accumulators are the caller's).
SavedState saved_state_of(const World& world, double axial_strain);

// shapes_<tag>.csv, walls_<tag>.csv, bodies_<tag>.csv and (with bonds)
// bonds_<tag>.csv; returns the files written, relative to out.
std::vector<std::string> write_geometry(const std::filesystem::path& out, const std::string& tag,
                                        const FieldContext& c, const SavedState& s);

// Every field file the spec asks for at this state (and its geometry);
// returns the summary numbers of the state (files, anisotropy, contact
// statistics, dissipation totals).
nlohmann::json write_state(const std::filesystem::path& out, const std::string& tag, const FieldContext& c,
                           const SavedState& s);

// fields/energy_ratios.csv from series.csv's energy columns (001 Fig. 5):
// strain_begin, strain_end (-), dW (J, W_boundary + W_body), then one ratio
// per term (dE_strain/dW, dD_slip/dW, dD_roll/dW, dD_damp/dW, dD_visc/dW,
// dE_kinetic/dW; 0 where dW = 0) and their sum. Returns the table as json
// (empty when series.csv has no energy columns or too few rows).
nlohmann::json write_energy_ratios(const std::filesystem::path& out, double increment);

}  // namespace sb::cases
