#include "analysis/convergence.h"

#include "analysis/series.h"
#include "core/errors.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace sb {

double relative_error(double value, double reference) {
  if (!std::isfinite(value) || !std::isfinite(reference) || reference == 0.0)
    return std::numeric_limits<double>::quiet_NaN();
  return std::fabs(value - reference) / std::fabs(reference);
}

double curve_l2_difference(std::span<const double> x, std::span<const double> y, std::span<const double> x_ref,
                           std::span<const double> y_ref, int grid) {
  if (x.size() != y.size() || x_ref.size() != y_ref.size())
    throw InputError("curve_l2_difference: abscissa and values differ in length (" + std::to_string(x.size()) +
                     " and " + std::to_string(y.size()) + ", reference " + std::to_string(x_ref.size()) + " and " +
                     std::to_string(y_ref.size()) + ")");
  if (x.size() < 2 || x_ref.size() < 2)
    throw InputError("curve_l2_difference: a curve needs at least 2 samples (got " + std::to_string(x.size()) +
                     ", reference " + std::to_string(x_ref.size()) + ")");
  // Checked here, before the common interval is taken from the ends (which
  // would misname a decreasing curve as one that shares no interval).
  auto check_non_decreasing = [](std::span<const double> xs, const char* which) {
    for (std::size_t i = 1; i < xs.size(); ++i)
      if (!(xs[i] >= xs[i - 1]))
        throw InputError(std::string("curve_l2_difference: the ") + which + " abscissa decreases (or is NaN) at sample " +
                         std::to_string(i) + " (" + std::to_string(xs[i - 1]) + " then " + std::to_string(xs[i]) + ")");
  };
  check_non_decreasing(x, "run's");
  check_non_decreasing(x_ref, "reference's");
  if (grid < 2) throw InputError("curve_l2_difference: grid must be >= 2, got " + std::to_string(grid));
  const double a = std::max(x.front(), x_ref.front()), b = std::min(x.back(), x_ref.back());
  if (!(b > a))
    throw InputError("curve_l2_difference: the curves share no interval (run [" + std::to_string(x.front()) + ", " +
                     std::to_string(x.back()) + "], reference [" + std::to_string(x_ref.front()) + ", " +
                     std::to_string(x_ref.back()) + "])");
  const double h = (b - a) / (grid - 1);
  double diff = 0.0, norm = 0.0;  // trapezoidal sums, value unit^2 x abscissa unit
  for (int k = 0; k < grid; ++k) {
    const double xk = k + 1 == grid ? b : a + k * h;  // the last point exactly on b: no rounding past the end
    const double w = (k == 0 || k + 1 == grid) ? 0.5 * h : h;
    const double yr = interpolate_at(x_ref, y_ref, xk);
    const double d = interpolate_at(x, y, xk) - yr;
    diff += w * d * d;
    norm += w * yr * yr;
  }
  if (!(norm > 0.0)) throw InputError("curve_l2_difference: the reference curve is zero over the common interval");
  return std::sqrt(diff / norm);
}

double observed_order(double e1, double h1, double e2, double h2) {
  if (!(e1 > 0.0 && e2 > 0.0 && h1 > 0.0 && h2 > 0.0) || h1 == h2) return std::numeric_limits<double>::quiet_NaN();
  return std::log(e1 / e2) / std::log(h1 / h2);
}

}  // namespace sb
