// The only file of shearband that includes Box2D (README.md "Design: The rooms").
#include "core/broadphase.h"

#include <box2d/b2_dynamic_tree.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace sb {

struct Broadphase::Tree {
  b2DynamicTree tree;
};

namespace {

// The cached copy of a fat box (the tree's float box in metres: one
// division and one addition, each rounded in double) is pulled in by this
// fraction of the skin, far above that rounding (~1e-16 of a coordinate)
// and far below any length that matters. It then lies inside the tree's
// own box: left_fat_box() moves a proxy no later than its tight box leaves
// the tree's box (so queries miss nothing), and fat_overlap() never keeps
// a pair the tree would not report.
constexpr double kFatBoxShrinkOfSkin = 1e-9;

}  // namespace

Broadphase::Broadphase(double skin, Vec2 origin)
    : skin_(skin), scale_(0.1 / skin), origin_(std::move(origin)), shrink_(kFatBoxShrinkOfSkin * skin), tree_(std::make_unique<Tree>()) {
  if (!(skin > 0.0) || !std::isfinite(skin)) throw std::invalid_argument("broadphase skin must be > 0");
  // b2_aabbExtension is 0.1 tree units in Box2D 2.4 (b2_common.h); the
  // scale above assumes it.
  static_assert(b2_aabbExtension == 0.1f * b2_lengthUnitsPerMeter, "Box2D aabb extension changed");
}

Broadphase::~Broadphase() = default;

Broadphase::Box Broadphase::to_tree_outward(const Aabb& b) const {
  constexpr float kDown = -std::numeric_limits<float>::infinity();
  constexpr float kUp = std::numeric_limits<float>::infinity();
  return {std::nextafter(static_cast<float>((b.lo.x() - origin_.x()) * scale_), kDown),
          std::nextafter(static_cast<float>((b.lo.y() - origin_.y()) * scale_), kDown),
          std::nextafter(static_cast<float>((b.hi.x() - origin_.x()) * scale_), kUp),
          std::nextafter(static_cast<float>((b.hi.y() - origin_.y()) * scale_), kUp)};
}

static b2AABB to_b2(float lx, float ly, float hx, float hy) {
  b2AABB a;
  a.lowerBound.Set(lx, ly);
  a.upperBound.Set(hx, hy);
  return a;
}

Index Broadphase::add(const Aabb& tight, Index user) {
  const Box t = to_tree_outward(tight);
  const Index handle = static_cast<Index>(fat_.size());
  // userData carries the handle (never dereferenced).
  void* data = reinterpret_cast<void*>(static_cast<std::uintptr_t>(handle));
  const int id = tree_->tree.CreateProxy(to_b2(t.lx, t.ly, t.hx, t.hy), data);
  fat_.emplace_back();
  tree_id_.push_back(id);
  user_.push_back(user);
  tight_.push_back(tight);
  cache_fat_box(handle, id);
  return handle;
}

void Broadphase::cache_fat_box(Index handle, int id) {
  const b2AABB& f = tree_->tree.GetFatAABB(id);
  const Vec2 s(shrink_, shrink_);
  fat_[static_cast<std::size_t>(handle)] = {
      Vec2(f.lowerBound.x / scale_ + origin_.x(), f.lowerBound.y / scale_ + origin_.y()) + s,
      Vec2(f.upperBound.x / scale_ + origin_.x(), f.upperBound.y / scale_ + origin_.y()) - s};
}

void Broadphase::move(Index proxy, const Aabb& tight) {
  const Box t = to_tree_outward(tight);
  const auto h = static_cast<std::size_t>(proxy);
  const int id = tree_id_[h];
  // Zero displacement: no velocity prediction, the fat box is tight + skin.
  // MoveProxy re-inserts when the (float) tight box left the tree's box;
  // left_fat_box() may ask a hair early, and then the tree keeps its box
  // (returns false), and so does tight_.
  if (tree_->tree.MoveProxy(id, to_b2(t.lx, t.ly, t.hx, t.hy), b2Vec2(0.0f, 0.0f))) tight_[h] = tight;
  cache_fat_box(proxy, id);
}

void Broadphase::remove(Index proxy) {
  const auto h = static_cast<std::size_t>(proxy);
  if (tree_id_[h] < 0) return;
  tree_->tree.DestroyProxy(tree_id_[h]);
  tree_id_[h] = -1;
  const double inf = std::numeric_limits<double>::infinity();
  fat_[h] = {Vec2(inf, inf), Vec2(-inf, -inf)};
}

namespace {
struct Collector {
  const b2DynamicTree* tree;
  const std::vector<Index>* user;
  std::vector<Index>* out;
  bool QueryCallback(int32 id) {
    const auto handle = static_cast<std::size_t>(reinterpret_cast<std::uintptr_t>(tree->GetUserData(id)));
    out->push_back((*user)[handle]);
    return true;
  }
};
}  // namespace

void Broadphase::query(Index proxy, std::vector<Index>& out) const {
  // Query with the tree's own (float) fat box, not the cached copy.
  const b2AABB& f = tree_->tree.GetFatAABB(tree_id_[static_cast<std::size_t>(proxy)]);
  Collector c{&tree_->tree, &user_, &out};
  tree_->tree.Query(&c, f);
}

Aabb Broadphase::fat_box(Index proxy) const {
  const b2AABB& f = tree_->tree.GetFatAABB(tree_id_[static_cast<std::size_t>(proxy)]);
  return {Vec2(f.lowerBound.x / scale_ + origin_.x(), f.lowerBound.y / scale_ + origin_.y()),
          Vec2(f.upperBound.x / scale_ + origin_.x(), f.upperBound.y / scale_ + origin_.y())};
}

}  // namespace sb
