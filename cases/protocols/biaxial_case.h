// The biaxial test (kind = "biaxial"): the main job of shearband (003
// §3-4, 001 §3). A specimen between rigid platens, a lateral boundary
// (flexible bonded membranes, rigid servo walls, or pressure on the
// outermost grains), preparation to a confining stress, then shearing,
// drained (constant lateral stress) or at constant volume.
//
// The case file sections (every key validated; units as noted):
//   [specimen]     kind = "random" | "hex", and its geometry
//   [preparation]  radius expansion and isotropic consolidation
//   [boundary]     lateral = "membrane" | "walls" | "grain_pressure", pressure
//   [membrane]     disc diameter, bond stiffnesses and strength (001 Table 2)
//   [shear]        mode, final axial strain, rate (or inertial number), ramp
//   [output]       record interval, energy ledger, progress, save_states
//
// Stage states: "consolidate once, shear many times".
//   [output] save_states = true writes <out>/state_<stage>.bin at the end of
//   each preparation stage: expansion (random specimens), consolidation,
//   lateral (membranes or grain pressure installed and consolidated). The
//   last one written is the state right before shearing.
//   [case] start_from = "<path>/state_<stage>.bin" (relative to the working
//   directory, like --out) skips the building and the stages up to that
//   one, restores the world and the protocol state, and runs the rest.
// The resumed case is a complete case file of the same kind. What the
// state already holds is taken from it; the keys those stages used must
// still describe it, or the run stops before any step with a CaseError
// naming the key:
//   any state            specimen.kind, specimen.clump, specimen.count
//                        (random), the grain sizes (d50), specimen.density;
//                        [world] but local_damping; contact.law and every
//                        kn and ks of [contact] and its sub-tables
//   from consolidation   boundary.pressure
//   lateral              boundary.lateral, and [membrane] or boundary.grain_bin
// (the other [specimen] keys are not compared: the grains are the state's).
// Everything else applies from the resumed case: [shear], friction,
// damping and rolling parameters of [contact] (set when shearing starts,
// as in a straight run), world.local_damping, [output], [fields],
// [figures], and [preparation] and [boundary] for the stages still to run.
// A straight run, one that saved its states and every run resumed from one
// of them give the same series.csv (wall_s aside; steps and times go on
// from the state's): a save changes nothing in the world (core/world.h,
// save()).
#pragma once

#include "cases/input/case_common.h"
#include "cases/outputs/biaxial_outputs.h"
#include "cases/protocols/run_options.h"
#include "cases/specimens/sample_hex.h"
#include "cases/specimens/sample_random.h"
#include "core/membrane.h"

#include <string>
#include <vector>

namespace sb::cases {

enum class SpecimenKind { kRandom, kHex };
enum class Lateral { kMembrane, kWalls, kGrainPressure };
enum class ShearMode { kDrained, kConstantVolume };

struct PreparationSpec {
  int expansion_steps = 2000;      // steps of radius growth (random specimens)
  double friction = -1.0;          // grain-grain friction while preparing; < 0: the shearing value
  bool free_rolling = false;       // true: no rolling resistance between grains while preparing (every specimen
                                   // of a mu_r series is then the same packing; 004 prepares before it shears)
  double local_damping = -1.0;     // local damping while preparing; < 0: world.local_damping
  double tolerance = 0.01;         // |stress - target| / target on every boundary to finish
  double unbalanced = 0.01;        // unbalanced-force ratio to finish
  std::int64_t max_steps = 2'000'000;  // per stage; the run stops with an error beyond
  std::int64_t check_every = 200;  // steps between convergence checks
};

struct ShearSpec {
  ShearMode mode = ShearMode::kDrained;
  double final_strain = 0.1;   // axial strain at which the run ends
  double strain_rate = 0.0;    // 1/s; 0: from inertial_number
  double inertial_number = 0.0;  // target I = eps_dot d50 sqrt(rho / p) (002 Eq. 2)
  double ramp_strain = 0.002;  // the rate rises linearly over the time this strain takes at full rate
};

struct BiaxialCase {
  CaseInfo info;
  WorldSettings world;
  AnyLawTable law;  // the shearing law ([contact])
  SpecimenKind specimen = SpecimenKind::kRandom;
  RandomSampleSpec random;
  std::string clump = "none";  // "square", "triangle": each disc replaced by a clump (001 §3)
  ImperfectHexSpec hex;  // hex.regions empty: the regular specimen
  PreparationSpec prep;
  Lateral lateral = Lateral::kMembrane;
  double pressure = 1e5;     // Pa, confining stress
  MembraneSpec membrane;
  double grain_bin = 0.0;    // m, bin height for grain_pressure (0: a quarter of the mean grain diameter)
  ShearSpec shear;
  OutputSpec output;
  bool energy = true;        // attach the energy ledger while shearing
  bool save_states = false;  // [output] save_states: write <out>/state_<stage>.bin at each preparation stage's end
  std::string start_from;    // [case] start_from: a saved stage state to continue from ("": build the specimen)
  std::shared_ptr<const OutputsSpec> outputs;  // [fields], [figures]
  double d50 = 0.0;          // m, median grain diameter (derived)
  double density = 0.0;      // kg/m^3, of the grains
};

BiaxialCase load_biaxial(CaseReader& r, CaseInfo info);

// A copy of the law with the grain-grain friction set to mu.
AnyLawTable with_grain_friction(const AnyLawTable& law, double mu);
// A copy of the law whose grain-grain rolling part has its default
// parameters: every rolling law's defaults carry no rolling resistance (a
// zero limit or zero stiffnesses: core/rolling_laws.h), so the grains roll
// freely.
AnyLawTable with_free_grain_rolling(const AnyLawTable& law);

}  // namespace sb::cases
