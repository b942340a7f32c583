// Sampled series against a monotone abscissa (axial strain): interpolation
// and turning points, shared by energy_ratios.h and critical_state.h.
#pragma once

#include "core/types.h"

#include <optional>
#include <span>

namespace sb {

// Piecewise-linear value of y at x0 (x non-decreasing; InputError outside
// [x.front(), x.back()] or if x decreases). At a repeated abscissa equal to
// x0 the first sample's value is returned.
double interpolate_at(std::span<const double> x, std::span<const double> y, double x0);

// A turning point of a sampled series: the sample index and the vertex of
// the parabola through it and its two neighbours (exact for a series that is
// quadratic near the turn; the sample itself at an end of the series).
struct TurningPoint {
  Index index = -1;
  double x = 0.0;  // abscissa of the vertex
  double y = 0.0;  // value at the vertex
};

// The first local minimum reached after a descent: y falls (by more than
// tol below its running maximum), reaches a minimum, then rises by more than
// tol above it. tol (same unit as y, >= 0) makes the search robust to noise.
// nullopt if y never descends and rises again.
std::optional<TurningPoint> first_minimum(std::span<const double> x, std::span<const double> y, double tol = 0.0);

// Standard deviation of the sample-to-sample noise on a series that is
// smooth at the sampling scale: rms of the second differences over sqrt(6)
// (for white noise of variance s^2, y[i+1] - 2 y[i] + y[i-1] has variance
// 6 s^2; a smooth trend adds only its curvature times the spacing squared).
// 0 for fewer than 3 samples. Used to set the tolerance of first_minimum.
double noise_level(std::span<const double> y);

}  // namespace sb
