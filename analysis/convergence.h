// Errors of one run against a reference run, for work-precision studies
// (`shearband converge`, cases/app/converge.h): a scalar's relative error,
// the L2 difference of two sampled curves over their common abscissa, and
// the observed order of a discretisation from two errors.
#pragma once

#include <span>

namespace sb {

// |value - reference| / |reference|; NaN when the reference is 0 or either
// is not finite (a relative error has no meaning there).
double relative_error(double value, double reference);

// The L2 difference of y(x) from y_ref(x_ref) over the abscissa both cover,
// [max(x.front, x_ref.front), min(x.back, x_ref.back)], normalised by the
// reference's L2 norm over the same interval:
//   e = sqrt( int (y - y_ref)^2 dx / int y_ref^2 dx ).
// Both curves are interpolated piecewise-linearly (interpolate_at, series.h)
// onto `grid` equally spaced points (>= 2) and integrated by the trapezoidal
// rule, so that runs recorded at different strains compare point for point.
// Abscissae must be non-decreasing (axial strain under strain control).
// InputError on mismatched sizes, decreasing abscissae, fewer than 2
// samples, no common interval, or a reference that is zero over it.
double curve_l2_difference(std::span<const double> x, std::span<const double> y, std::span<const double> x_ref,
                           std::span<const double> y_ref, int grid = 1001);

// Observed order of convergence from errors e1, e2 at steps h1, h2 of a
// discretisation whose error behaves as C h^p:
//   p = log(e1 / e2) / log(h1 / h2).
// NaN unless all four are positive and h1 != h2.
double observed_order(double e1, double h1, double e2, double h2);

}  // namespace sb
