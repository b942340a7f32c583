// Shear bands measured in a per-grain scalar field (effective strain, shear
// strain, |rotation|): inclination, width, offset and contrast of up to two
// bands; a localisation index and its onset; reference band angles from a
// run's own friction and dilatancy angles.
//
// Frame (core/types.h): x horizontal, y vertical = the axial direction of a
// biaxial test, so the MAJOR principal stress is along y and the MINOR along
// x. A band's inclination theta is measured CCW from the minor principal
// stress direction (the x axis by default, BandSearch::minor_direction_deg),
// in [0, 180) deg, so that the two bands of an X are told apart:
//
//        y (sigma1, axial)
//        ^
//        |   \       /          t = (cos theta, sin theta): along the band
//        |    \     /           n = perp(t) = (-sin theta, cos theta)
//        |     \   /            offset: signed distance of the centre line
//        |      \ /  theta      from the reference point, along n
//        |       X  )-------> x (sigma3)
//        "\" is the 120 deg band, "/" the 60 deg band of the X
//
// Method (find_bands; the numbers are BandSearch's defaults, lengths in grain
// diameters d; O(grains x angles), ~250 angles a band):
//  1. Profile: the grains are projected on the normal n(theta) of a trial
//     angle and deposited on a grid of step 0.25 d with linear ("cloud in
//     cell") weights, so the profile moves smoothly with theta. The profile is
//     the MEAN of the field over the grains in a 1 d window (a sum would follow
//     the chord length, which shrinks near the corners of the specimen);
//     windows holding fewer than max(8 grains, 1/4 of the fullest window at
//     that angle) are not used, so no used window is more than twice as noisy
//     as the central ones.
//  2. Coarse search, every 1 deg over [0, 180): the profile smoothed by a
//     Gaussian of 2 d and its RIDGE score R(s) = m(s) - max(m(s - g), m(s + g)),
//     g = 2.5 x 2 d: a band stands above its background on BOTH sides, a
//     gradient across the specimen (a monotone profile) never does, so it
//     scores <= 0. The best angle and s are kept; the band's width measured
//     there (step 4) sets the fine search's template.
//  3. Fine search, every 0.125 deg within +-2 deg of it (recentred while the
//     optimum falls outside): the least-squares fit of a band of Gaussian
//     profile (sigma = FWHM / 2.355, free amplitude and background) to every
//     grain, and the vertex of a least-squares parabola through the fits'
//     quality over the window. (The peak of a smoothed MEAN profile, the
//     obvious score, is biased where the specimen's sides cut its kernel's
//     strip near one end of the band: 2.4 deg on a 10 d band at 45 deg,
//     noise free. The fit has no such bias: its residual is zero at the true
//     line and only there.)
//  4. Measure at the final angle on the window-mean profile: background =
//     median of the profile outside the band (|s - c| > FWHM); peak = centre
//     value of a parabola fitted over the top (|s - c| <= FWHM/4: the largest
//     of noisy windows would be biased up, pulling the half level up and the
//     FWHM in); FWHM = distance between the half-maximum crossings, each found
//     walking out from the peak, interpolated between samples and moved to
//     where a line fitted to the flank (+-FWHM/6) crosses the half level;
//     centre c = their midpoint = the offset. Four rounds (the background of
//     the whole profile first). The 1 d window adds b^2/12 to the band's
//     variance: a Gaussian band of FWHM w reads sqrt(w^2 + 0.46 b^2), +0.9% at
//     w = 5 b; a top-hat reads w.
//  5. Accept if all hold:
//     - significance = peak / (sigma_f / sqrt(n)) >= 6, n the grains in the
//       window at the centre, sigma_f the field's noise: 1.4826 MAD of
//       (m - median) sqrt(n) over the independent windows of EVERY coarse
//       angle's profile (~14,000 on 5,000 grains). For independent grain
//       values sigma_f is their standard deviation; a field correlated along
//       the windows scatters more and sigma_f says so. Pooled because the
//       band's own profile has only a few independent stretches when the field
//       is patchy, and the largest of many such ratios passes any threshold.
//       Threshold: the search visits ~1e4 independent (angle, offset) cells on
//       5,000 grains, ~1e5 on 50,000; P(any of 1e5 normal cells > 6) ~ 1e-4.
//       Monte Carlo on 5,000 grains of 003's specimen (largest significance
//       of any band found, threshold off): 1,000 fields each of independent
//       Gaussian, log-normal (sigma_ln = 1) and exponential values: 4.5, 5.3,
//       5.4; 200 fields of Gaussian blobs 3 d and 6 d wide: 5.2 and 7.0 (one
//       field in 200 passes: patches as wide as a band, lined up by chance).
//     - FWHM >= 2 d: one grain far off the rest (a heavy-tailed field) makes a
//       spike one window wide; bands in sand are ~10 d (Roscoe 1970).
//     - coverage >= 0.6: the band's core (|s - c| <= FWHM/2) cut into 8 d
//       segments along it, at least 60% of them with a mean excess of half
//       the whole core's: a band runs through the specimen, a chance line of
//       patches or one outlier does not.
//     - both half-maximum crossings inside the used profile (a band cut by the
//       specimen's edge cannot be measured), FWHM at most half the used
//       profile (the median background must lie outside the band).
//  6. More bands: the grains within 1.5 FWHM of a found band's centre line are
//     masked out and the search is repeated; a new band is kept if it passes
//     step 5 and lies at least 20 deg (conjugate) or 10 d (parallel) from
//     every band found before; at most 2.
//
// Reference angles (reference_band_angles; theta from the minor principal
// stress direction, the conjugate band at 180 deg - theta):
//     Mohr-Coulomb (Coulomb 1776)        theta_C = 45 + phi/2
//     Roscoe (1970, Geotechnique 20:129) theta_R = 45 + psi/2
//     Arthur et al. (1977, Geotechnique 27:53), Vardoulakis (1980)
//                                        theta_A = 45 + (phi + psi)/4 = (theta_C + theta_R)/2
// with phi the peak (mobilised) friction angle and psi the dilatancy angle,
// both in degrees.
//
// Friction and dilatancy angles in 2D (Bolton 1986, Geotechnique 36:65-78,
// plane strain; Vermeer & de Borst 1984, Heron 29(3), the same definitions
// written tension positive). Stresses and strains COMPRESSION positive, as
// shearband reports them.
//   Friction: the Mohr circle of (sigma1, sigma3) touches the line tau =
//   sigma tan(phi): sin phi = radius / centre = (sigma1 - sigma3)/(sigma1 + sigma3),
//   i.e. StressState::stress_ratio (stress.h).
//   Dilatancy: in plane strain (d eps_2 = 0) the volumetric increment is
//   d eps_v = d eps_1 + d eps_3 and the largest shear increment is
//   d gamma = d eps_1 - d eps_3 (the diameter of the Mohr circle of strain
//   increments). The dilatancy angle is the angle of that circle's tangent
//   from the origin, sin psi = -d eps_v / d gamma: with compression positive
//   a dilating sample has d eps_v < 0 and psi > 0. From the axial and
//   volumetric increments a biaxial run records (d eps_1 = d eps_a, the major
//   one; d eps_3 = d eps_v - d eps_a):
//       sin psi = -d eps_v / (2 d eps_a - d eps_v).
//   Checks: isochoric (d eps_v = 0) psi = 0; d eps_3 = -3 d eps_1 (d eps_v =
//   -2 d eps_a) psi = 30 deg; the bound |sin psi| <= 1 needs d eps_1 and
//   d eps_3 of opposite signs (otherwise, e.g. isotropic compression, there
//   is no angle: NaN).
#pragma once

#include <optional>
#include <span>
#include <vector>

#include "core/types.h"

namespace sb {

// Options of find_bands. Lengths in grain diameters d (the `grain_diameter`
// argument) unless a unit is given; the defaults' reasons are in the method
// notes above.
struct BandSearch {
  // Profile.
  double window = 1.0;                // d, width of the averaging window across the band: one grain, the
                                      // smallest scale at which a per-grain field is a field (step 1)
  double step = 0.25;                 // d, sampling step of the profile (4 samples a window)
  int min_window_grains = 8;          // grains, fewest in a window for its mean to be used
  double min_window_fraction = 0.25;  // -, ... and at least this share of the fullest window at that angle:
                                      // its noise is then at most 1/sqrt(0.25) = 2 x the central windows'
  // Angles.
  double coarse_step_deg = 1.0;  // deg; a band 100 d long misaligned by 0.5 deg smears by < 1 d
  double fine_step_deg = 0.125;  // deg, around the coarse best, then the vertex of a parabola
  double search_kernel = 2.0;    // d, Gaussian sigma of the coarse search's smoothing (FWHM 4.7 d, the low
                                 // end of bands in DEM, 5-15 d); the fine search fits the band's own width
                                 // (sigma from 0.5 d to 3 x this)
  double ridge_gap = 2.5;        // search_kernel sigmas, side samples of the ridge score at s +- gap
  // Detection.
  double min_significance = 6.0;    // -, peak / noise of one window (step 5)
  double max_width_fraction = 0.5;  // -, largest FWHM as a share of the used profile extent
  double min_width = 2.0;           // d, narrowest band: two windows (one grain far off the rest makes a spike
                                    // one window wide; bands in sand are ~10 d, Roscoe 1970)
  double min_coverage = 0.6;        // -, share of the band's length (segments `segment_length` long) whose
                                    // core excess is at least half the whole core's: a band runs through
  double segment_length = 8.0;      // d, ~40 grains of a 5 d band's core; 6-12 segments along 003's specimen
  // Several bands.
  int max_bands = 2;                       // an X, or two parallel bands
  double mask_half_width = 1.5;            // FWHM, grains this close to a found band's centre line are left out of
                                           // the next search (a Gaussian band is down to 0.2% there)
  double min_angle_separation_deg = 20.0;  // deg, a later band this far from every earlier one is a new band ...
  double min_offset_separation = 10.0;     // d, ... or, if nearly parallel, its centre line this far away
  // Frame.
  double minor_direction_deg = 0.0;  // deg, CCW from +x, the minor principal stress direction (x in a
                                     // biaxial test; from stress.h: StressState::theta1 + 90 deg)
  std::optional<Vec2> reference;     // m, world frame; default: the centroid of the grains used
};

struct Band {
  double inclination_deg = 0.0;  // deg, [0, 180), CCW from the minor principal stress direction
  Vec2 direction{1.0, 0.0};      // -, unit, along the band, world frame
  Vec2 normal{0.0, 1.0};         // -, unit, perp(direction), world frame
  Vec2 reference{0.0, 0.0};      // m, world frame, the point offsets are measured from
  double offset = 0.0;           // m, signed distance of the centre line from `reference` along `normal`
  double width = 0.0;            // m, FWHM of the profile across the band, background subtracted
  double width_diameters = 0.0;  // -, width / grain diameter
  double background = 0.0;       // field unit, median of the profile outside the band
  double peak = 0.0;             // field unit, top of the profile (parabola over the top) minus background
  double contrast = 0.0;         // -, (background + peak) / background; NaN if background <= 0
  double significance = 0.0;     // -, peak / noise of one window at the centre (method step 5)
  double coverage = 0.0;         // -, share of the band's length where it stands out (see min_coverage)
  int grains = 0;                // grains within half a width of the centre line

  // m, signed distance of p (world frame) from the centre line, along `normal`.
  double signed_distance(const Vec2& p) const { return normal.dot(p - reference) - offset; }
};

// The bands of a per-grain field in the order found, the strongest ridge
// first (at most options.max_bands; empty if none passes). centres: m, world
// frame; values: one per grain, the band is where they are HIGH (pass
// |rotation|, not the signed rotation, whose bands hold both signs); NaN
// values (grains without neighbours), other non-finite values and
// non-finite centres are skipped. grain_diameter: m, > 0 (the mean
// diameter, d50). InputError on mismatched sizes, bad options, or a grain
// diameter so small against the specimen that it must be in the wrong unit.
std::vector<Band> find_bands(std::span<const Vec2> centres, std::span<const double> values, double grain_diameter,
                             const BandSearch& options = {});

// The window-mean profile across a band of the given inclination (deg, from
// options.minor_direction_deg), as find_bands measures it: for figures and
// checks. s: m, along the normal from the reference; mean: field unit, NaN
// where the window is not used; grains: CIC-weighted grains in the window.
struct BandProfile {
  Vec2 normal{0.0, 1.0};     // -, unit, world frame
  Vec2 reference{0.0, 0.0};  // m
  std::vector<double> s;
  std::vector<double> mean;
  std::vector<double> grains;
};
BandProfile band_profile(std::span<const Vec2> centres, std::span<const double> values, double grain_diameter,
                         double inclination_deg, const BandSearch& options = {});

// Does the band pass through a circle (e.g. an imperfection seeded in the
// specimen)? Yes when the distance from the circle's centre to the band's
// centre line is at most half the band width plus the radius (Circle:
// core/types.h).
struct RegionHit {
  double distance = 0.0;  // m, |centre line to circle centre|
  bool passes = false;
};
std::vector<RegionHit> passes_through(const Band& band, std::span<const Circle> regions);

// ---- Localisation index --------------------------------------------------------

// Share of the field's total carried by the top `fraction` of grains (field
// >= 0, NaN skipped): fraction for a uniform field, 1 for a field held by
// that share of the grains. With n grains the top f n are counted, the last
// one fractionally (the Lorenz curve interpolated), so a uniform field gives
// f exactly for any n. NaN if no grain or the total is 0. InputError on a
// negative value or fraction outside (0, 1].
// Not spatial: pointwise scatter alone raises it (an exponential field gives
// f (1 - ln f) = 0.33 at f = 0.1, a half-normal one 0.26); find_bands says
// where.
double localisation_index(std::span<const double> values, double fraction = 0.1);

// Axial strain at onset of localisation: the first crossing of `threshold`
// from below by the index series, interpolated linearly between the two
// records that bracket it; the first record's strain if the index starts at
// or above it (onset at or before the first record); nullopt if it never
// reaches it. strain: non-decreasing (InputError otherwise). Default 0.3:
// three times the uniform value of the top 10% share, and above what a
// spatially uncorrelated scatter reaches unless it is as wide as an
// exponential (0.33; Gaussian scatter with a coefficient of variation c gives
// 0.1 + 0.175 c). Compare with the index before the peak of the same run.
std::optional<double> localisation_onset(std::span<const double> strain, std::span<const double> index,
                                         double threshold = 0.3);

// ---- Reference angles ------------------------------------------------------------

struct BandAngles {
  double mohr_coulomb_deg = 0.0;  // deg, 45 + phi/2
  double roscoe_deg = 0.0;        // deg, 45 + psi/2
  double arthur_deg = 0.0;        // deg, 45 + (phi + psi)/4
};
// phi, psi: deg, the run's peak friction and dilatancy angles. Angles from
// the minor principal stress direction; the conjugate band is at 180 - theta.
BandAngles reference_band_angles(double phi_deg, double psi_deg);

// deg, sin phi = (sigma1 - sigma3)/(sigma1 + sigma3), stresses in Pa,
// compression positive; NaN if sigma1 + sigma3 <= 0 or the ratio is outside [0, 1].
double friction_angle_deg(double sigma1, double sigma3);
// deg, from the ratio q / (sigma1 + sigma3) (StressState::stress_ratio).
double friction_angle_from_ratio_deg(double stress_ratio);

// deg, sin psi = -(d eps_1 + d eps_3)/(d eps_1 - d eps_3), principal
// increments, compression positive; NaN if d eps_1 - d eps_3 <= 0 or |sin psi| > 1.
double dilatancy_angle_deg(double d_eps_1, double d_eps_3);
// deg, the same from a biaxial run's axial and volumetric increments (both
// compression positive): d eps_1 = d eps_a, d eps_3 = d eps_v - d eps_a.
double dilatancy_angle_from_axial_volumetric_deg(double d_eps_axial, double d_eps_volumetric);

}  // namespace sb
