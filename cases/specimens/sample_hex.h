// Regular hexagonal specimen and the imperfect specimen (003 §3-4, Figs. 3
// and 12), with exact porosity measures over windows.
//
// Regular specimen (003 §3): equal discs of radius
// r, `rows` rows alternating n_long and n_long - 1 discs, row 0 long:
//
//      y ^    short row:    ( )( )( )( )         centres x = 2r, 4r, ...
//        |    long row:   ( )( )( )( )( )        centres x = r, 3r, ...
//        +-------------------------------> x     rows sqrt(3)*r apart, row 0 at y = r
//
// With the paper's r = 5 mm, 50/49 discs and 100 rows: 4,950 discs in a box
// 2*r*n_long = 500 mm wide and 99*sqrt(3)*r + 2r = 867.4 mm high (origin is
// the box's lower-left corner). Lattice neighbours are exactly 2r apart.
//
// Exactly touching discs in the engine: core/world_contacts.cpp makes a
// contact only when d^2 < (r_a + r_b)^2, so a touching pair carries no force
// until it is compressed. In floating point some computed neighbour
// distances come out an ulp or two below 2r (sqrt(3)*r is rounded); such a
// pair is a contact with an overlap of ~1e-18 m, i.e. ~1e-10 N at
// k_n = 2.5e8 N/m: nothing. The geometry is not shrunk or offset by
// default; `gap` (pitch = 2r + gap) is there only if a case asks for it.
//
// Imperfect specimen (003 §4, Fig. 12): in each region (a circle or a
// polygon) k discs wholly inside it are removed, chosen with a seeded
// std::mt19937_64, k = round((S0 - (1 - target) A) / (pi r^2)) with S0 the
// lattice's solid area in the region by the exact clipped measure and A the
// region's area; this brings the local porosity within half a disc
// (0.5 pi r^2 / A) of the target (0.25). The remaining discs wholly inside
// are then shaken by hard-disc Monte Carlo (first at a reduced radius, then
// grown back to r; accepted only without overlap with any disc and keeping
// the disc wholly in the region) until the arrangement is irregular. As
// they stay wholly inside, the shaking leaves the local porosity exactly
// where the removal put it. Discs cut by the region's edge and discs
// outside the regions keep their lattice positions bit for bit.
#pragma once

#include <cstdint>
#include <vector>

#include "core/bodies.h"

namespace sb::cases {

// ---------------------------------------------------------------- windows

struct Rect {
  Vec2 lo{0.0, 0.0}, hi{0.0, 0.0};  // m, axis-aligned, lo < hi
};
// Circle (core/types.h): radius > 0 here.
// A simple polygon (either orientation, convex or not); vertices in m.
using Polygon = std::vector<Vec2>;

// Area of the disc (c, r) inside the window, exactly (closed form, no
// sampling). m^2.
double disc_area_in(const Vec2& c, double r, const Rect& w);
double disc_area_in(const Vec2& c, double r, const Circle& w);   // circle-circle lens
double disc_area_in(const Vec2& c, double r, const Polygon& w);  // sum of disc-triangle pieces

// Area of a window. m^2.
double window_area(const Rect& w);
double window_area(const Circle& w);
double window_area(const Polygon& w);

// Porosity 1 - (solid area inside the window) / (window area), each disc's
// area clipped exactly to the window. Assumes the discs do not overlap each
// other (an overlap would be counted twice).
double porosity(const std::vector<DiscDef>& discs, const Rect& w);
double porosity(const std::vector<DiscDef>& discs, const Circle& w);
double porosity(const std::vector<DiscDef>& discs, const Polygon& w);

// Porosity of the infinite hexagonal packing of discs of radius r at pitch
// a: 1 - 2*pi*r^2 / (sqrt(3)*a^2); 1 - pi/(2*sqrt(3)) = 0.0931 at a = 2r.
double hex_lattice_porosity(double r, double pitch);

// ------------------------------------------------------- regular specimen

struct HexSpec {
  double radius = 0.005;    // m, every disc (003 §3: 5 mm)
  int n_long = 50;          // discs in a long row; short rows hold n_long - 1 (003 §3)
  int rows = 100;           // rows, the first (bottom) one long (003 §3)
  double density = 2600.0;  // kg/m^3 (003 Table 1)
  int material = 0;
  Vec2 origin{0.0, 0.0};  // m, lower-left corner of the bounding box
  double gap = 0.0;       // m, added to the neighbour distance (pitch 2r + gap); 0 = exact touching (the paper)
  // Size dispersity d in [0, 0.2] (-): each disc's radius is drawn
  // uniformly in [(1 - d) r, r] (shrinking only, so the lattice stays free
  // of overlaps; the discs then touch nowhere until consolidated). 0 = the
  // paper's equal discs (003 §3), and no number is drawn: the lattice is
  // bit for bit the one without the option. Issue 13 asks whether a small
  // dispersity ("PFC specimens are rarely perfectly equal") explains 003's
  // strengths.
  double radius_dispersity = 0.0;
  std::uint64_t dispersity_seed = 1;  // std::mt19937_64 seed of the radii (the case's seed), through a seed_seq of its own
};

struct HexReport {
  int discs = 0;
  int long_rows = 0, short_rows = 0;
  double pitch = 0.0;                // m, centre distance of lattice neighbours
  Rect box;                          // m, bounding box of the discs
  double width = 0.0, height = 0.0;  // m
  double lattice_porosity = 0.0;     // infinite packing at this pitch
  double box_porosity = 0.0;         // in the bounding box
};

struct HexSample {
  std::vector<DiscDef> discs;  // spatial (Morton) order
  HexReport report;
};

// The regular specimen. Throws InputError naming the bad field.
HexSample hex_specimen(const HexSpec& spec);

// ------------------------------------------------------ imperfect specimen

struct Region {
  enum class Shape { circle, polygon };
  Shape shape = Shape::circle;
  Circle circle;    // Shape::circle
  Polygon polygon;  // Shape::polygon
};

// How a region is filled (issue 13, deliverable 2).
//   shaken: k lattice discs wholly inside are removed and the rest shaken
//           by hard-disc Monte Carlo (above); the region ends as a loose
//           cloud of few contacts.
//   jammed: every lattice disc with its centre in the region is removed
//           and the region's disc count (from the exact window measure,
//           for the target porosity) is placed at random at a reduced
//           radius and grown to r by DEM in a world of its own, against
//           the surrounding lattice held fixed (JamSpec below).
enum class ImperfectionPacking { shaken, jammed };

// The DEM growth of a jammed region. Contacts: linear spring-dashpot with
// Coulomb friction (core/contact_law.h LinearLaw), the case's stiffnesses
// and a growth friction of its own (the case's friction is restored for
// shearing: only the positions leave this world).
struct JamSpec {
  double kn = 2.5e8;             // N/m, grain normal stiffness (the case's contact.kn; 003 Table 1)
  double ks = 2.0e8;             // N/m, grain tangential stiffness (contact.ks; 003 Table 1)
  double friction = 0.5;         // -, grain friction while growing (003 Table 1's 0.5 unless the case says)
  double pressure = 1e5;         // Pa, the confining stress at which the region's stress is compared (003 §3)
  double thickness = 1.0;        // m, disc thickness (the case's world.thickness)
  double start_scale = 0.7;      // (0, 1): placement radius / final radius
  int growth_steps = 20000;      // DEM steps of the radius growth (expand_radii)
  int settle_steps = 10000;      // DEM steps at full size (and again once loaded), local damping on
  double local_damping = 0.7;    // [0, 1), PFC alpha while growing
  int max_count_rounds = 4;      // tries at the disc count (each re-places and re-grows) to land within half a disc
};

struct ImperfectHexSpec {
  HexSpec specimen;
  ImperfectionPacking packing = ImperfectionPacking::shaken;
  JamSpec jam;                      // packing = jammed only
  std::vector<Region> regions;      // disjoint, at least 2r apart, inside the box shrunk by r
  double target_porosity = 0.25;    // local porosity in each region (003 §4)
  std::uint64_t seed = 1;           // std::mt19937_64 seed: removal choice and shaking
  double shake_radius_scale = 0.8;  // (0, 1]: discs are shaken at this fraction of r, then grown back to r
  int sweeps = 1000;                // Monte Carlo sweeps at the reduced radius (one trial move per shaken disc each)
  int max_growth_sweeps = 50000;    // sweeps allowed for growing back to r (an InputError if not enough; ~1,000 used)
  double initial_step = 0.1;        // (0, 1]: first trial step in units of r (then adapted per disc, ~35% acceptance)
};

struct RegionReport {
  int before = 0, removed = 0, after = 0;  // discs with their centre in the region
  int shaken = 0;                          // of `after`, those wholly inside (the others, cut by the edge, stay put)
  double area = 0.0;                       // m^2, of the region
  double porosity_before = 0.0;            // regular lattice, region as window
  double porosity_target = 0.0;
  double porosity_after = 0.0;  // final arrangement, region as window (exact); within 0.5 pi r^2 / area of the target
  double mean_displacement = 0.0;  // m, mean over the shaken discs of the distance from their lattice sites
  long long moves_tried = 0, moves_accepted = 0;
  int growth_sweeps = 0;  // sweeps spent growing the discs back to r
  // packing = jammed only (0 for shaken). The contact network is measured
  // with every disc of the region and of the fixed ring around it swollen
  // by the lattice's elastic strain at the confining stress (see
  // sample_hex.cpp "Loaded state"), i.e. the cavity compressed as the
  // lattice is at that stress.
  int placed = 0;               // discs placed in the region (== after)
  int count_rounds = 0;         // placements tried to get the porosity within half a disc
  double growth_friction = 0.0; // -, grain friction while growing
  double mean_contacts = 0.0;   // loaded contacts per region disc (with the ring discs and each other)
  int rattlers = 0;             // region discs with fewer than 2 loaded contacts
  double mean_stress = 0.0;     // Pa, region discs' mean stress, sum of d_c f_n over their contacts / (2 t V)
  double lattice_stress = 0.0;  // Pa, the same measure over the ring's six-fold lattice discs (p, analytically)
  double max_overlap = 0.0;     // m, largest overlap left among the final discs (at full radius)
  double seconds = 0.0;         // s, wall time of the DEM fill (not reproducible; a report only)
};

struct ImperfectReport {
  HexReport regular;          // the specimen before the imperfections
  ImperfectionPacking packing = ImperfectionPacking::shaken;
  int discs = 0;              // after
  double box_porosity = 0.0;  // after, same bounding box
  std::vector<RegionReport> regions;
};

struct ImperfectSample {
  std::vector<DiscDef> discs;  // spatial (Morton) order
  ImperfectReport report;
};

// The imperfect specimen. Throws InputError naming the bad field.
ImperfectSample imperfect_hex_specimen(const ImperfectHexSpec& spec);

// Radius of a circular region from which `removed` discs must go to raise
// its porosity from the lattice value to `target`: removed * pi r^2 =
// (target - lattice) * pi R^2, so R = r * sqrt(removed / (target - lattice)).
// Continuum estimate (the lattice porosity in a finite circle deviates by a
// few 1e-4); the builder counts removals from the exact measure.
double region_radius_for_removal(const HexSpec& spec, double target, int removed);

// The default placement mimicking Fig. 12: two equal circles of radius
// `radius`, centres `separation` apart on a line through the specimen
// centre inclined at `angle` (rad, CCW from +x), symmetric about the centre.
std::vector<Region> symmetric_regions(const HexSpec& spec, double angle, double separation, double radius);

// The paper's imperfect specimen (003 §4): the default HexSpec, target 0.25,
// two regions of region_radius_for_removal(spec, 0.25, 26) = 64.4 mm on the
// specimen's rising diagonal (atan(867.4 / 500) = 60.0 deg from horizontal,
// within the Mohr-Coulomb band inclination 45 deg + phi/2 for phi ~ 30 deg),
// their centres a quarter of the diagonal from the specimen centre, i.e.
// at (125.0, 216.8) and (375.0, 650.5) mm. 4,898 discs; local porosities
// 0.25023 and 0.24996. The angle and positions are our choice: the paper
// does not state them.
ImperfectHexSpec paper_imperfect_spec();

}  // namespace sb::cases
