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
  const int half = sectors / 2;
  for (int k = 1; k < half; ++k) edges_.emplace_back(std::cos(k * sector_width()), std::sin(k * sector_width()));
  bin_sector_.assign(kBinsPerSector * static_cast<std::size_t>(half), 0);
  for (std::size_t b = 0; b < bin_sector_.size(); ++b) {
    const double p = 2.0 * static_cast<double>(b) / static_cast<double>(bin_sector_.size());
    std::size_t k = 0;
    while (k + 1 < static_cast<std::size_t>(half) && pseudo_angle(edges_[k]) <= p) ++k;
    bin_sector_[b] = k;
  }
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

// The sector of a direction without its angle: the direction turned into
// the upper half plane (the line is the same), a first guess from its
// pseudo-angle, moved while the direction lies beyond one of the two
// edges around it, each tested by the sign of its cross product with the
// direction (|direction| sin of the angle between them).
// atan2 and the branch on the angle's sign, which a contact's tangent
// takes at random, made this 40 ns a contact, four fifths of the binning
// (dissipation_binning.h), which was a fifth of a 001 disc case's
// shearing samples on one thread; it is 8-9 ns now. A direction
// within kEdgeMargin (rad) of an edge, or of the line at 0 and 180 deg,
// goes the old way, add_angle(atan2): the rounding of atan2, of the shift
// by pi and of t / w put that way's edges within ~1e-15 rad of k w, and the
// edges' directions and the cross products are as close, so every other
// direction lands in the same sector either way (test_analysis_maps).
void PolarAccumulator::add(const Vec2& direction, double work) {
  constexpr double kEdgeMargin = 1e-12;  // rad
  const double x = direction.x(), y = direction.y();
  if (!(x * x + y * y > 0.0)) throw InputError("PolarAccumulator: zero direction");
  const double turn = 1.0 - 2.0 * static_cast<double>(y < 0.0);  // -1 below the x axis: no branch
  const Vec2 u(turn * x, turn * y);
  const double margin = kEdgeMargin * (std::fabs(x) + std::fabs(y));  // >= kEdgeMargin |direction|
  if (!(u.y() > margin)) [[unlikely]] {  // near 0 or 180 deg, or not finite
    add_angle(std::atan2(y, x), work);
    return;
  }
  // u.y() > 0: the pseudo-angle is in [0, 2], its bin in range.
  const std::size_t bins = bin_sector_.size();
  const auto bin = static_cast<std::size_t>(pseudo_angle(u) * (0.5 * static_cast<double>(bins)));
  std::size_t k = bin_sector_[std::min(bins - 1, bin)];
  const std::size_t last = edges_.size();  // the last sector of the half plane
  // The cross product with edge e (+ beyond it); the half plane's ends
  // (0 and 180 deg) count as far behind and far ahead.
  constexpr double kFar = std::numeric_limits<double>::infinity();
  auto cross = [&](std::size_t e) { return edges_[e - 1].x() * u.y() - edges_[e - 1].y() * u.x(); };
  double below = k > 0 ? cross(k) : kFar;  // edge k: the direction must lie beyond it
  while (below < 0.0) {
    --k;
    below = k > 0 ? cross(k) : kFar;
  }
  double above = k < last ? cross(k + 1) : -kFar;  // edge k + 1: it must lie before it
  while (above > 0.0) {
    ++k;
    below = above;
    above = k < last ? cross(k + 1) : -kFar;
  }
  // Only the two edges around it can be within the margin (w >> kEdgeMargin).
  if (!(std::fabs(below) > margin && std::fabs(above) > margin)) [[unlikely]] {
    add_angle(std::atan2(y, x), work);
    return;
  }
  const double half_work = 0.5 * work;
  sums_[k] += half_work;                     // the line's angle
  sums_[k + sums_.size() / 2] += half_work;  // + 180 deg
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
