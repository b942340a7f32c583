// The geometry of one contact, derived in one place: normal, tangent,
// overlap, the contact point (the middle of the overlap) and the distances
// from the disc centres to it. Every user derives it here: the contact loop
// (world_contacts.cpp: plain discs, clump pebbles, walls), the bonds
// (world_bonds.cpp), the time-step estimate (world_time_step.cpp),
// elastic_energy() and count_contacts(). The relative velocity at the
// contact is core/kinematics.h's, which builds on this file.
//
//      A (c_A, r_A)                 B (c_B, r_B)
//         o------ rho_A ----> * <---- rho_B ------o       n: unit, A -> B
//                             ^ t                         t = perp(n)
//               |<- overlap ->|  (the discs' surfaces meet at c_A + r_A n
//                                 and c_B - r_B n; * is midway)
//
//   dist    = |c_B - c_A|
//   overlap = r_A + r_B - dist              (< 0: a gap, as a bond sees it)
//   rho_A   = r_A - overlap / 2,  rho_B = r_B - overlap / 2
//   point   = c_A + rho_A n                 (= c_B - rho_B n)
//
// A wall is always A (core/walls.h): q the closest point of its segment to
// the disc centre c, n from q to c, dist = |c - q|, overlap = r - dist,
// rho = r - overlap / 2 and point = c - rho n.
//
// The expressions and their order of operations are those the step used
// before they were gathered here (results are bit for bit the same); the
// functions are inline so the contact loop pays nothing for them (it uses
// the pieces, see below).
#pragma once

#include "core/types.h"
#include "core/walls.h"

namespace sb {

// The square-root-free early-out of the contact loop: two shapes whose
// centres are sqrt(d2) apart are separated when d2 >= reach^2 (reach:
// r_A + r_B, or r for a disc and a wall). A NaN distance is not
// separated: the contact goes on to the law, and the integrator's
// non-finite check stops the run naming the body.
inline bool separated(double d2, double reach) { return d2 >= reach * reach; }

// The pieces, one definition each. The contact loop calls them one by one:
// there a struct returned by value (with Eigen members) stays in memory,
// its normal reloaded from the stack and its contact point computed even
// where unread; the pieces stay in registers.
//   normal:  unit, d / |d| for d from A's centre to B's (pair_normal), or
//            from the wall's closest point to the disc centre
//            (wall_normal); when |d| = 0 any unit vector will do, a fixed
//            one (+x, +y) so that a run repeats
//   overlap: reach - dist (reach: r_A + r_B, or r against a wall)
//   rho:     the centre to the contact point, r - overlap / 2
inline Vec2 pair_normal(const Vec2& d, double dist) { return dist > 0.0 ? Vec2(d / dist) : Vec2(1.0, 0.0); }
// The same from 1/d^2 (inv_d2), for a loop that has it anyway
// (world_contacts.cpp, the rolling velocity): no division of its own.
inline Vec2 pair_normal(const Vec2& d, double dist, double inv_d2) {
  return dist > 0.0 ? Vec2(d * (dist * inv_d2)) : Vec2(1.0, 0.0);
}
inline Vec2 wall_normal(const Vec2& d, double dist) { return dist > 0.0 ? Vec2(d / dist) : Vec2(0.0, 1.0); }
inline double contact_overlap(double reach, double dist) { return reach - dist; }
inline double contact_rho(double r, double overlap) { return r - 0.5 * overlap; }
// The contact point from A's centre along n (a wall's: from the disc centre
// along -n, contact_point_wall).
inline Vec2 contact_point(const Vec2& ca, double rho_a, const Vec2& n) { return ca + rho_a * n; }
inline Vec2 contact_point_wall(const Vec2& c, double rho, const Vec2& n) { return c - rho * n; }

// All of it at once, for the callers outside the contact loop.
struct DiscPairGeometry {
  Vec2 n{1.0, 0.0};      // unit, A -> B; +x when the centres coincide
  Vec2 t{0.0, 1.0};      // unit, perp(n)
  double dist = 0.0;     // m, centre distance
  double overlap = 0.0;  // m, r_A + r_B - dist (< 0: a gap)
  double rho_a = 0.0;    // m, A's centre to the contact point, along n
  double rho_b = 0.0;    // m, B's centre to the contact point, along -n
  Vec2 point{0.0, 0.0};  // m, world frame, the middle of the overlap (or of the gap)
};

// From the centre difference d = c_B - c_A and its length dist = |d|, for a
// caller that has them from the early-out (the time-step estimate).
inline DiscPairGeometry disc_pair(const Vec2& ca, double ra, double rb, const Vec2& d, double dist) {
  const Vec2 n = pair_normal(d, dist);
  const double overlap = contact_overlap(ra + rb, dist);
  const double rho_a = contact_rho(ra, overlap);
  return {n, perp(n), dist, overlap, rho_a, contact_rho(rb, overlap), contact_point(ca, rho_a, n)};
}
inline DiscPairGeometry disc_pair(const Vec2& ca, double ra, const Vec2& cb, double rb) {
  const Vec2 d = cb - ca;
  return disc_pair(ca, ra, rb, d, d.norm());
}

struct DiscWallGeometry {
  Vec2 q{0.0, 0.0};      // m, world frame, the closest point of the wall segment to the disc centre
  Vec2 n{0.0, 1.0};      // unit, wall (A) -> disc centre (B); +y when the centre lies on the segment
  Vec2 t{-1.0, 0.0};     // unit, perp(n)
  double dist = 0.0;     // m, |c - q|
  double overlap = 0.0;  // m, r - dist
  double rho = 0.0;      // m, the disc centre to the contact point, along -n
  Vec2 point{0.0, 0.0};  // m, world frame, the middle of the overlap
};

// From the closest point q, the difference d = c - q and its length.
inline DiscWallGeometry disc_wall(const Vec2& q, const Vec2& c, double r, const Vec2& d, double dist) {
  const Vec2 n = wall_normal(d, dist);
  const double overlap = contact_overlap(r, dist);
  const double rho = contact_rho(r, overlap);
  return {q, n, perp(n), dist, overlap, rho, contact_point_wall(c, rho, n)};
}
// A disc of centre c and radius r against the wall segment [p0, p1].
inline DiscWallGeometry disc_wall(const Vec2& p0, const Vec2& p1, const Vec2& c, double r) {
  const Vec2 q = closest_point_on_segment(p0, p1, c);
  const Vec2 d = c - q;
  return disc_wall(q, c, r, d, d.norm());
}

}  // namespace sb
