// Basic types, units and sign conventions shared by every shearband module.
//
// Conventions (README.md "Design: Sign conventions in one place"):
//   - SI units everywhere: m, kg, s, N, Pa, rad.
//   - x horizontal, y vertical (the axial direction in a biaxial test).
//   - angles, angular velocities and moments counter-clockwise positive.
//   - discs are cylinders of thickness t (default 1 m, the PFC2D convention):
//     mass = rho*pi*r^2*t, a 2D stress is force / (length * t).
#pragma once

#include <Eigen/Core>

#include <cstdint>

namespace sb {

using Vec2 = Eigen::Vector2d;
using Index = std::int32_t;

inline constexpr double kPi = 3.14159265358979323846;

// 2D cross products.
inline double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }
// omega x r for a scalar (out-of-plane) omega: (-omega*r_y, omega*r_x).
inline Vec2 cross(double omega, const Vec2& r) { return {-omega * r.y(), omega * r.x()}; }
// Left perpendicular: the contact tangent t = perp(n) = (-n_y, n_x).
inline Vec2 perp(const Vec2& v) { return {-v.y(), v.x()}; }

// A circle in the plane: an imperfect region of a specimen (cases/specimens),
// a region a shear band may pass through (analysis/shear_band.h).
struct Circle {
  Vec2 centre{0.0, 0.0};  // m, world frame
  double radius = 0.0;    // m
};

// Degrees of freedom a body may have fixed (prescribed velocity, see Bodies).
enum Dof : std::uint8_t { kDofNone = 0, kDofX = 1, kDofY = 2, kDofRot = 4, kDofAll = 7 };

}  // namespace sb
