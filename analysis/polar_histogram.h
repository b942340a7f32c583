// Polar distribution of accumulated friction dissipation (001 §4.4): each
// increment binned by its contact's TANGENTIAL direction t = perp(n), 36
// sectors of 10 degrees, normalised by the mean over sectors.
//
// A direction is axial (t and -t are the same line), so sectors cover the
// full 0-360 degrees (CCW+ from +x, engine convention) and are filled
// symmetrically: an increment w adds w/2 to the sector of theta and w/2 to
// the sector of theta + 180 deg, exactly (the sector count is even, and the
// partner is found by index, not by re-binning theta + pi). The rose is then
// point-symmetric as in 001 Fig. 9, and the sectors sum to the total work.
// Sector k covers [k*w, (k+1)*w) with w = 2 pi / sectors.
#pragma once

#include "core/types.h"

#include <cmath>
#include <span>
#include <vector>

namespace sb {

class PolarAccumulator {
 public:
  explicit PolarAccumulator(int sectors = 36);  // even, >= 2

  // w (J) along an axial direction (any non-zero vector, e.g. perp(normal)),
  // in the sector add_angle(atan2(y, x), w) puts it (see the .cpp).
  void add(const Vec2& direction, double work);
  // w (J) along the line at angle theta (rad, CCW+ from +x, any value).
  void add_angle(double theta, double work);

  // Sector of the LINE at angle theta: in [0, sectors/2) (its partner is + sectors/2).
  int line_sector(double theta) const;
  double sector_width() const { return 2.0 * kPi / static_cast<double>(sums_.size()); }  // rad
  double sector_centre(int k) const { return (k + 0.5) * sector_width(); }               // rad, CCW+
  int sectors() const { return static_cast<int>(sums_.size()); }

  std::span<const double> sums() const { return sums_; }  // J per sector
  double total() const;                                   // J
  // sums / mean(sums) (001 §4.4); NaN everywhere while the total is zero.
  std::vector<double> normalised() const;
  void clear();
  // Adds another accumulator's sums, sector by sector (its sectors() must
  // be the same).
  void add_sums(const PolarAccumulator& other);
  // The sums as a checkpoint kept them (sectors() of them; false if not).
  bool assign(std::span<const double> sums);

 private:
  // 1 - x / (|x| + y): rises with the angle of a direction (y >= 0) from 0
  // at 0 deg to 2 at 180 deg, without a trigonometric call.
  static double pseudo_angle(const Vec2& d) { return 1.0 - d.x() / (std::fabs(d.x()) + d.y()); }
  std::vector<double> sums_;
  // add's sector search: the unit directions of the edges k w (k = 1 ..
  // sectors/2 - 1, at k - 1), and for each of the kBinsPerSector * sectors/2
  // bins of the pseudo-angle over [0, 2], the sector at the bin's low end.
  static constexpr std::size_t kBinsPerSector = 4;
  std::vector<Vec2> edges_;
  std::vector<std::size_t> bin_sector_;
};

}  // namespace sb
