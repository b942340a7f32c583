#include "analysis/dissipation_map.h"

#include "core/errors.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

namespace sb {

DissipationMap::DissipationMap(const Vec2& origin, double pixel, int nx, int ny)
    : origin_(origin), pixel_(pixel), nx_(nx), ny_(ny) {
  if (!(pixel > 0.0) || !std::isfinite(pixel))
    throw InputError("DissipationMap: pixel size must be finite and > 0, got " + std::to_string(pixel));
  if (nx < 1 || ny < 1)
    throw InputError("DissipationMap: nx and ny must be >= 1, got " + std::to_string(nx) + " x " + std::to_string(ny));
  if (!origin.allFinite()) throw InputError("DissipationMap: origin must be finite");
  values_.assign(static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny), 0.0);
}

Vec2 DissipationMap::pixel_centre(int ix, int iy) const {
  return origin_ + Vec2((ix + 0.5) * pixel_, (iy + 0.5) * pixel_);
}

double DissipationMap::pixel_sum() const {
  return std::accumulate(values_.begin(), values_.end(), 0.0);
}

bool DissipationMap::assign(std::span<const double> values, double outside) {
  if (values.size() != values_.size()) return false;
  std::copy(values.begin(), values.end(), values_.begin());
  outside_ = outside;
  return true;
}

void DissipationMap::clear() {
  std::fill(values_.begin(), values_.end(), 0.0);
  outside_ = 0.0;
}

}  // namespace sb
