// Friction-dissipation map (001 §4.3): sliding and rolling work of every
// contact added, step by step, to the pixel holding the contact point.
//
//   y ^  iy = ny-1 +---+---+---+
//     |            |   |   |   |      pixel (ix, iy) covers
//     |       iy=0 +---+---+---+      [x0 + ix*h, x0 + (ix+1)*h) x [y0 + iy*h, y0 + (iy+1)*h)
//     |       (x0, y0)
//     +-------------------------> x   values()[iy*nx + ix], row 0 at the bottom
//
// A point outside the grid (or not finite) is added to outside(), never
// lost: sum(values()) + outside() equals the sum of all increments (up to
// round-off). The paper uses h = 0.8 mm and 31,250 pixels on 100 x 200 mm.
// Attach one map per quantity (e.g. slip and roll separately, or one for both).
#pragma once

#include "core/types.h"

#include <cmath>
#include <span>
#include <vector>

namespace sb {

class DissipationMap {
 public:
  // origin: m, lower-left corner; pixel: m, > 0; nx, ny >= 1.
  DissipationMap(const Vec2& origin, double pixel, int nx, int ny);

  // Adds a dissipation increment (J) at a contact point (m, world frame).
  void add(const Vec2& point, double work) {
    const long long k = pixel_of(point);
    if (k < 0)
      outside_ += work;
    else
      values_[static_cast<std::size_t>(k)] += work;
  }
  // Starts loading the pixel holding `point` into the cache (nothing if
  // outside): the binning asks for one a few contacts ahead.
  void prefetch(const Vec2& point) const {
    const long long k = pixel_of(point);
    if (k >= 0) __builtin_prefetch(&values_[static_cast<std::size_t>(k)], 1);
  }
  // Index into values() of the pixel holding `point`, -1 if outside
  // (inline: a biaxial run calls it for every dissipating contact of
  // every step).
  long long pixel_of(const Vec2& point) const {
    const double fx = std::floor((point.x() - origin_.x()) / pixel_);
    const double fy = std::floor((point.y() - origin_.y()) / pixel_);
    // NaN fails both comparisons and lands outside.
    if (!(fx >= 0.0 && fx < nx_ && fy >= 0.0 && fy < ny_)) return -1;
    return static_cast<long long>(fy) * nx_ + static_cast<long long>(fx);
  }
  Vec2 pixel_centre(int ix, int iy) const;  // m

  std::span<const double> values() const { return values_; }  // J per pixel, row-major from the bottom
  double value(int ix, int iy) const { return values_[static_cast<std::size_t>(iy) * nx_ + ix]; }
  double outside() const { return outside_; }  // J
  double pixel_sum() const;                    // J, sum over pixels
  double total() const { return pixel_sum() + outside_; }
  void clear();
  // The sums as a checkpoint kept them (values().size() of them; false if not).
  bool assign(std::span<const double> values, double outside);

  const Vec2& origin() const { return origin_; }
  double pixel() const { return pixel_; }
  int nx() const { return nx_; }
  int ny() const { return ny_; }

 private:
  Vec2 origin_;
  double pixel_;
  int nx_, ny_;
  std::vector<double> values_;
  double outside_ = 0.0;
};

}  // namespace sb
