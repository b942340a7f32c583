#include "analysis/series.h"

#include "core/errors.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace sb {

namespace {

void check_abscissa(std::span<const double> x, std::span<const double> y, const char* who) {
  if (x.size() != y.size())
    throw InputError(std::string(who) + ": abscissa has " + std::to_string(x.size()) + " samples, series " +
                     std::to_string(y.size()));
  for (std::size_t k = 1; k < x.size(); ++k)
    if (!(x[k] >= x[k - 1]))
      throw InputError(std::string(who) + ": abscissa decreases at sample " + std::to_string(k) + " (" +
                       std::to_string(x[k - 1]) + " -> " + std::to_string(x[k]) + ")");
}

}  // namespace

double interpolate_at(std::span<const double> x, std::span<const double> y, double x0) {
  check_abscissa(x, y, "interpolate_at");
  if (x.empty() || !(x0 >= x.front() && x0 <= x.back()))
    throw InputError("interpolate_at: " + std::to_string(x0) + " is outside the sampled range");
  const auto it = std::lower_bound(x.begin(), x.end(), x0);  // first x >= x0
  const auto i = static_cast<std::size_t>(it - x.begin());
  if (x[i] == x0 || i == 0) return y[i];
  const double s = (x0 - x[i - 1]) / (x[i] - x[i - 1]);
  return y[i - 1] + s * (y[i] - y[i - 1]);
}

std::optional<TurningPoint> first_minimum(std::span<const double> x, std::span<const double> y, double tol) {
  check_abscissa(x, y, "first_minimum");
  if (!(tol >= 0.0)) throw InputError("first_minimum: tol must be >= 0, got " + std::to_string(tol));
  const std::size_t n = y.size();
  std::size_t imax = 0, imin = 0;
  bool descending = false;
  for (std::size_t i = 1; i < n; ++i) {
    if (!descending) {
      if (y[i] > y[imax]) {
        imax = i;
      } else if (y[i] < y[imax] - tol) {
        descending = true;  // every sample since imax was >= y[imax] - tol > y[i]: i is the lowest so far
        imin = i;
      }
    } else if (y[i] < y[imin]) {
      imin = i;
    } else if (y[i] > y[imin] + tol) {
      TurningPoint tp{static_cast<Index>(imin), x[imin], y[imin]};
      if (imin > 0 && imin + 1 < n) {
        // Vertex of the parabola through (x0, y0), (x1, y1), (x2, y2).
        const double x0 = x[imin - 1], x1 = x[imin], x2 = x[imin + 1];
        const double y0 = y[imin - 1], y1 = y[imin], y2 = y[imin + 1];
        const double den = (x1 - x0) * (y1 - y2) - (x1 - x2) * (y1 - y0);
        if (den != 0.0 && x0 < x1 && x1 < x2) {
          const double num = (x1 - x0) * (x1 - x0) * (y1 - y2) - (x1 - x2) * (x1 - x2) * (y1 - y0);
          const double xv = std::clamp(x1 - 0.5 * num / den, x0, x2);
          // Lagrange form of the same parabola at xv.
          const double l0 = (xv - x1) * (xv - x2) / ((x0 - x1) * (x0 - x2));
          const double l1 = (xv - x0) * (xv - x2) / ((x1 - x0) * (x1 - x2));
          const double l2 = (xv - x0) * (xv - x1) / ((x2 - x0) * (x2 - x1));
          tp.x = xv;
          tp.y = y0 * l0 + y1 * l1 + y2 * l2;
        }
      }
      return tp;
    }
  }
  return std::nullopt;
}

double noise_level(std::span<const double> y) {
  if (y.size() < 3) return 0.0;
  double s = 0.0;
  for (std::size_t i = 1; i + 1 < y.size(); ++i) {
    const double d2 = y[i + 1] - 2.0 * y[i] + y[i - 1];
    s += d2 * d2;
  }
  return std::sqrt(s / (6.0 * static_cast<double>(y.size() - 2)));
}

}  // namespace sb
