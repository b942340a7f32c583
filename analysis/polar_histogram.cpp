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
  // The line's angle in [0, pi): fmod(theta, pi), then shifted by pi when
  // negative. For the angles atan2 returns, [-pi, pi], fmod is theta
  // itself but at +-pi (+-0), and the shifts alone give the same t: the
  // fast path, with the same sector for every such theta (fmod was a
  // third of a biaxial run's polar binning, which is some 10% of a
  // two-thread shearing step's samples, all on the first thread).
  double t = theta;
  if (!(std::fabs(t) <= kPi)) t = std::fmod(theta, kPi);
  if (t < 0.0) t += kPi;
  if (t >= kPi) t -= kPi;
  const int half = sectors() / 2;
  return std::clamp(static_cast<int>(std::floor(t / sector_width())), 0, half - 1);
}

void PolarAccumulator::add_angle(double theta, double work) {
  if (!std::isfinite(theta)) throw InputError("PolarAccumulator: direction angle is not finite");
  const auto k = static_cast<std::size_t>(line_sector(theta));
  const double half_work = 0.5 * work;
  sums_[k] += half_work;                     // theta
  sums_[k + sums_.size() / 2] += half_work;  // theta + 180 deg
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

void PolarAccumulator::add_sums(const PolarAccumulator& other) {
  if (other.sums_.size() != sums_.size())
    throw InputError("PolarAccumulator: adding " + std::to_string(other.sums_.size()) + " sectors to " +
                     std::to_string(sums_.size()));
  for (std::size_t k = 0; k < sums_.size(); ++k) sums_[k] += other.sums_[k];
}

void PolarAccumulator::clear() {
  std::fill(sums_.begin(), sums_.end(), 0.0);
}

}  // namespace sb
