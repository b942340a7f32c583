#include "analysis/polar_histogram.h"

#include "core/errors.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>

namespace sb {

PolarAccumulator::PolarAccumulator(int sectors) {
  if (sectors < 2 || sectors % 2 != 0)
    throw InputError("PolarAccumulator: sectors must be even and >= 2, got " + std::to_string(sectors));
  sums_.assign(static_cast<std::size_t>(sectors), 0.0);
}

int PolarAccumulator::line_sector(double theta) const {
  double t = std::fmod(theta, kPi);  // the line's angle in [0, pi)
  if (t < 0.0) t += kPi;
  if (t >= kPi) t -= kPi;
  const int half = sectors() / 2;
  return std::clamp(static_cast<int>(std::floor(t / sector_width())), 0, half - 1);
}

void PolarAccumulator::add_angle(double theta, double work) {
  if (!std::isfinite(theta)) throw InputError("PolarAccumulator: direction angle is not finite");
  const int k = line_sector(theta);
  sums_[static_cast<std::size_t>(k)] += 0.5 * work;                  // theta
  sums_[static_cast<std::size_t>(k + sectors() / 2)] += 0.5 * work;  // theta + 180 deg
}

void PolarAccumulator::add(const Vec2& direction, double work) {
  if (!(direction.squaredNorm() > 0.0)) throw InputError("PolarAccumulator: zero direction");
  add_angle(std::atan2(direction.y(), direction.x()), work);
}

double PolarAccumulator::total() const {
  return std::accumulate(sums_.begin(), sums_.end(), 0.0);
}

std::vector<double> PolarAccumulator::normalised() const {
  const double mean = total() / static_cast<double>(sums_.size());
  std::vector<double> out(sums_.size(), std::numeric_limits<double>::quiet_NaN());
  if (mean != 0.0)
    for (std::size_t k = 0; k < out.size(); ++k) out[k] = sums_[k] / mean;  // 001 §4.4
  return out;
}

bool PolarAccumulator::assign(std::span<const double> sums) {
  if (sums.size() != sums_.size()) return false;
  std::copy(sums.begin(), sums.end(), sums_.begin());
  return true;
}

void PolarAccumulator::clear() {
  std::fill(sums_.begin(), sums_.end(), 0.0);
}

}  // namespace sb
