#include "core/world.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>
#include <sstream>
#include <string>

namespace sb {

namespace {

using Clock = std::chrono::steady_clock;

// Adds the seconds since `start` to `slot` when it goes out of scope.
struct PhaseTimer {
  double& slot;
  Clock::time_point start = Clock::now();
  ~PhaseTimer() { slot += std::chrono::duration<double>(Clock::now() - start).count(); }
};

bool finite(const Vec2& v) { return std::isfinite(v.x()) && std::isfinite(v.y()); }

std::string fmt_vec(const Vec2& v) {
  std::ostringstream s;
  s << "(" << v.x() << ", " << v.y() << ")";
  return s.str();
}

}  // namespace

World::World(const WorldSettings& s) : settings_(s), law_(LawTable<LinearLaw>{}), hist_(Histories<LinearLaw>{}) {
  if (!(s.thickness > 0.0)) throw InputError("thickness must be > 0 m, got " + std::to_string(s.thickness));
  if (!(s.local_damping >= 0.0 && s.local_damping < 1.0))
    throw InputError("local_damping must be in [0, 1), got " + std::to_string(s.local_damping));
  if (!(s.skin >= 0.0) || !(s.skin_ratio > 0.0)) throw InputError("skin must be >= 0 m and skin_ratio > 0");
  if (!(s.dt >= 0.0)) throw InputError("dt must be >= 0 s (0 = automatic)");
  if (!(s.dt_safety > 0.0 && s.dt_safety <= 1.0)) throw InputError("dt_safety must be in (0, 1]");
  if (s.threads < 1) throw InputError("threads must be >= 1");
#ifndef _OPENMP
  if (s.threads > 1) throw InputError("threads > 1 needs a build with OpenMP (SHEARBAND_OPENMP)");
#endif
  if (s.dt_interval < 1) throw InputError("dt_interval must be >= 1 step");
  if (!finite(s.gravity)) throw InputError("gravity must be finite");
}

World::~World() = default;

// --- building ------------------------------------------------------------

Index World::add_body(const BodyDef& d) {
  const Index i = bodies_.size();
  const std::string who = "body " + std::to_string(i) + ": ";
  if (!finite(d.position) || !finite(d.velocity) || !std::isfinite(d.angle) || !std::isfinite(d.omega))
    throw InputError(who + "position, velocity, angle and omega must be finite");
  if (!(d.mass > 0.0) || !std::isfinite(d.mass)) throw InputError(who + "mass must be > 0 kg, got " + std::to_string(d.mass));
  if (!(d.inertia > 0.0) || !std::isfinite(d.inertia))
    throw InputError(who + "inertia must be > 0 kg m^2, got " + std::to_string(d.inertia));
  if (d.fixed > kDofAll) throw InputError(who + "fixed must be a mask of kDofX | kDofY | kDofRot");
  bodies_.pos.push_back(d.position);
  bodies_.vel.push_back(d.velocity);
  bodies_.angle.push_back(d.angle);
  bodies_.omega.push_back(d.omega);
  bodies_.force.emplace_back(0.0, 0.0);
  bodies_.moment.push_back(0.0);
  bodies_.inv_mass.push_back(1.0 / d.mass);
  bodies_.inv_inertia.push_back(1.0 / d.inertia);
  bodies_.fixed.push_back(d.fixed);
  bodies_.mass.push_back(d.mass);
  bodies_.inertia.push_back(d.inertia);
  bodies_.first_shape.push_back(shapes_.size());
  bodies_.shape_count.push_back(0);
  bodies_.inv_radius2.push_back(0.0);
  return i;
}

Index World::add_shape(const ShapeDef& d) {
  const Index s = shapes_.size();
  const std::string who = "shape " + std::to_string(s) + ": ";
  if (d.body < 0 || d.body >= bodies_.size()) throw InputError(who + "body index out of range");
  if (!(d.radius > 0.0) || !std::isfinite(d.radius))
    throw InputError(who + "radius must be > 0 m, got " + std::to_string(d.radius));
  if (!finite(d.offset)) throw InputError(who + "offset must be finite");
  if (d.material < 0 || d.material > 65535) throw InputError(who + "material index out of range");
  const auto b = static_cast<std::size_t>(d.body);
  if (bodies_.shape_count[b] > 0 && bodies_.first_shape[b] + bodies_.shape_count[b] != s)
    throw InputError(who + "the shapes of one body must be added consecutively");
  if (bodies_.shape_count[b] == 0) bodies_.first_shape[b] = s;
  ++bodies_.shape_count[b];
  // 1/r^2 of the body's smallest shape (the instability check's scale).
  bodies_.inv_radius2[b] = std::max(bodies_.inv_radius2[b], 1.0 / (d.radius * d.radius));
  shapes_.body.push_back(d.body);
  shapes_.radius.push_back(d.radius);
  shapes_.offset.push_back(d.offset);
  const double c = std::cos(bodies_.angle[b]), sn = std::sin(bodies_.angle[b]);
  shapes_.world_pos.push_back(bodies_.pos[b] + Vec2(c * d.offset.x() - sn * d.offset.y(), sn * d.offset.x() + c * d.offset.y()));
  shapes_.material.push_back(static_cast<std::uint16_t>(d.material));
  plain_ = plain_ && d.body == s && d.offset.isZero();
  if (initialized_) {
    // A shape added after the first step (membranes replacing walls) gets
    // its proxy now and is queried at the next broadphase update.
    const Index h = bp_->add(shape_box(s), bp_->size());
    shape_proxy_.push_back(h);
    proxy_owner_.push_back(s);
    moved_.push_back(h);
  }
  return s;
}

Index World::add_disc(const DiscDef& d) {
  if (!(d.radius > 0.0) || !std::isfinite(d.radius))
    throw InputError("disc " + std::to_string(bodies_.size()) + ": radius must be > 0 m, got " + std::to_string(d.radius));
  if (!(d.density > 0.0) || !std::isfinite(d.density))
    throw InputError("disc " + std::to_string(bodies_.size()) + ": density must be > 0 kg/m^3, got " +
                     std::to_string(d.density));
  BodyDef b;
  b.position = d.position;
  b.angle = d.angle;
  b.velocity = d.velocity;
  b.omega = d.omega;
  b.mass = disc_mass(d.radius, d.density, settings_.thickness);
  b.inertia = disc_inertia(b.mass, d.radius);
  b.fixed = d.fixed;
  const Index body = add_body(b);
  add_shape({body, Vec2(0.0, 0.0), d.radius, d.material});
  return body;
}

Index World::add_wall(const WallDef& d) {
  const Index w = walls_.size();
  const std::string who = "wall " + std::to_string(w) + ": ";
  if (!finite(d.p0) || !finite(d.p1) || !finite(d.velocity)) throw InputError(who + "end points and velocity must be finite");
  if ((d.p1 - d.p0).norm() <= 0.0) throw InputError(who + "end points must differ");
  if (d.material < 0 || d.material > 65535) throw InputError(who + "material index out of range");
  walls_.p0.push_back(d.p0);
  walls_.p1.push_back(d.p1);
  walls_.vel.push_back(d.velocity);
  walls_.force.emplace_back(0.0, 0.0);
  walls_.stiffness.push_back(0.0);
  walls_.material.push_back(static_cast<std::uint16_t>(d.material));
  walls_.active.push_back(1);
  if (initialized_) {
    const Index h = bp_->add(wall_box(w), bp_->size());
    wall_proxy_.push_back(h);
    proxy_owner_.push_back(-(w + 1));
    moved_.push_back(h);
  }
  return w;
}

void World::disable_wall(Index w) {
  if (w < 0 || w >= walls_.size()) throw InputError("disable_wall: wall index out of range");
  const auto i = static_cast<std::size_t>(w);
  if (!walls_.active[i]) return;
  walls_.active[i] = 0;
  walls_.vel[i].setZero();
  walls_.force[i].setZero();
  if (initialized_) {
    bp_->remove(wall_proxy_[i]);  // its box overlaps nothing now: the next compaction drops its pairs
    compact_pairs();
  }
}

void World::set_law(AnyLawTable table) {
  std::visit([](const auto& t) { validate(t); }, table);
  if (initialized_) throw InputError("the contact law must be set before the first step");
  law_ = std::move(table);
  std::visit(
      [this](const auto& t) {
        using Law = typename std::decay_t<decltype(t)>::LawType;
        hist_ = Histories<Law>{};
      },
      law_);
}

void World::update_law(AnyLawTable table) {
  std::visit([](const auto& t) { validate(t); }, table);
  if (table.index() != law_.index()) throw InputError("update_law: the contact law type cannot change during a run");
  law_ = std::move(table);
}

void World::set_disc_radius(Index body, double radius, double density) {
  if (body < 0 || body >= bodies_.size()) throw InputError("set_disc_radius: body index out of range");
  const auto b = static_cast<std::size_t>(body);
  if (bodies_.shape_count[b] != 1 || !shapes_.offset[static_cast<std::size_t>(bodies_.first_shape[b])].isZero())
    throw InputError("set_disc_radius: body " + std::to_string(body) + " is not a plain disc");
  if (!(radius > 0.0) || !(density > 0.0)) throw InputError("set_disc_radius: radius and density must be > 0");
  shapes_.radius[static_cast<std::size_t>(bodies_.first_shape[b])] = radius;
  const double m = disc_mass(radius, density, settings_.thickness);
  bodies_.mass[b] = m;
  bodies_.inertia[b] = disc_inertia(m, radius);
  bodies_.inv_mass[b] = 1.0 / m;
  bodies_.inv_inertia[b] = 1.0 / bodies_.inertia[b];
  bodies_.inv_radius2[b] = 1.0 / (radius * radius);
}

void World::scale_body(Index body, double factor) {
  if (body < 0 || body >= bodies_.size()) throw InputError("scale_body: body index out of range");
  if (!(factor > 0.0) || !std::isfinite(factor)) throw InputError("scale_body: factor must be > 0");
  const auto b = static_cast<std::size_t>(body);
  const Index s0 = bodies_.first_shape[b];
  for (Index s = s0; s < s0 + bodies_.shape_count[b]; ++s) {
    shapes_.radius[static_cast<std::size_t>(s)] *= factor;
    shapes_.offset[static_cast<std::size_t>(s)] *= factor;
  }
  bodies_.mass[b] *= factor * factor;
  bodies_.inertia[b] *= factor * factor * factor * factor;
  bodies_.inv_mass[b] = 1.0 / bodies_.mass[b];
  bodies_.inv_inertia[b] = 1.0 / bodies_.inertia[b];
  bodies_.inv_radius2[b] /= factor * factor;
  shapes_dirty_ = true;  // world positions follow at the start of the next step
}

void World::exclude_pair(Index a, Index b) {
  if (a < 0 || b < 0 || a >= shapes_.size() || b >= shapes_.size()) throw InputError("exclude_pair: shape index out of range");
  if (excluded_.size() == 0) excluded_.reset(64);
  excluded_.insert(pair_key(a, b));
  manual_excluded_.push_back(pair_key(a, b));
  // A candidate pair of the two already listed is dropped by the next
  // compaction, at the start of the next step.
  if (initialized_) need_compact_ = true;
}

Index World::add_bond(const BondDef& d) {
  const std::string who = "bond " + std::to_string(bonds_.size()) + ": ";
  if (d.a < 0 || d.b < 0 || d.a >= shapes_.size() || d.b >= shapes_.size() || d.a == d.b)
    throw InputError(who + "shape indices out of range");
  if (!(d.kn > 0.0) || !(d.ks >= 0.0)) throw InputError(who + "kn must be > 0 and ks >= 0 N/m");
  if (!(d.normal_strength > 0.0) || !(d.shear_strength > 0.0)) throw InputError(who + "strengths must be > 0 N");
  bonds_.a.push_back(d.a);
  bonds_.b.push_back(d.b);
  bonds_.kn.push_back(d.kn);
  bonds_.ks.push_back(d.ks);
  bonds_.normal_strength.push_back(d.normal_strength);
  bonds_.shear_strength.push_back(d.shear_strength);
  bonds_.fs.push_back(0.0);
  bonds_.fn.push_back(0.0);
  if (excluded_.size() == 0) excluded_.reset(64);
  excluded_.insert(pair_key(d.a, d.b));
  if (initialized_) need_compact_ = true;
  return bonds_.size() - 1;
}

// The bond_forces phase. A bond that breaks is removed (order kept) and
// its pair may become a contact again.
void World::bond_forces() {
  std::size_t keep = 0;
  double elastic = 0.0;
  for (std::size_t k = 0; k < bonds_.a.size(); ++k) {
    const auto a = static_cast<std::size_t>(bonds_.a[k]), b = static_cast<std::size_t>(bonds_.b[k]);
    const auto ba = static_cast<std::size_t>(shapes_.body[a]), bb = static_cast<std::size_t>(shapes_.body[b]);
    const Vec2 d = shapes_.world_pos[b] - shapes_.world_pos[a];
    const double dist = d.norm();
    const Vec2 n = dist > 0.0 ? Vec2(d / dist) : Vec2(1.0, 0.0);
    const Vec2 t = perp(n);
    const double ov = shapes_.radius[a] + shapes_.radius[b] - dist;
    // Contact point in the middle of the gap or overlap; lever arms from the
    // body centroids (kinematics.h's slip rate).
    const Vec2 c = shapes_.world_pos[a] + (shapes_.radius[a] - 0.5 * ov) * n;
    const Vec2 la = c - bodies_.pos[ba], lb = c - bodies_.pos[bb];
    const Vec2 vc = (bodies_.vel[bb] + cross(bodies_.omega[bb], lb)) - (bodies_.vel[ba] + cross(bodies_.omega[ba], la));
    const BondResult r = bond_eval(bonds_.kn[k], bonds_.ks[k], bonds_.normal_strength[k], bonds_.shear_strength[k],
                                   bonds_.fs[k], ov, vc.dot(t), dt_);
    if (r.broken) {
      // The pair may touch again: rebuild the exclusion set without it and
      // let the broadphase query the shape again.
      PairSet next;
      next.reset(bonds_.a.size() + manual_excluded_.size());
      for (std::size_t j = 0; j < bonds_.a.size(); ++j)
        if (j != k) next.insert(pair_key(bonds_.a[j], bonds_.b[j]));
      for (std::uint64_t key : manual_excluded_) next.insert(key);
      excluded_ = next;
      moved_.push_back(shape_proxy_[a]);
      continue;
    }
    const Vec2 f = r.fn * n + r.fs * t;
    bodies_.force[ba] -= f;
    bodies_.force[bb] += f;
    bodies_.moment[ba] += cross(la, -f);
    bodies_.moment[bb] += cross(lb, f);
    if (track_work_ && elastic_now_)
      elastic += 0.5 * bonds_.kn[k] * ov * ov + (bonds_.ks[k] > 0.0 ? 0.5 * r.fs * r.fs / bonds_.ks[k] : 0.0);
    bonds_.fn[k] = r.fn;
    if (keep != k) {
      bonds_.a[keep] = bonds_.a[k];
      bonds_.b[keep] = bonds_.b[k];
      bonds_.kn[keep] = bonds_.kn[k];
      bonds_.ks[keep] = bonds_.ks[k];
      bonds_.normal_strength[keep] = bonds_.normal_strength[k];
      bonds_.shear_strength[keep] = bonds_.shear_strength[k];
      bonds_.fs[keep] = bonds_.fs[k];
      bonds_.fn[keep] = bonds_.fn[k];
    }
    ++keep;
  }
  if (keep != bonds_.a.size()) {
    for (auto* v : {&bonds_.a, &bonds_.b}) v->resize(keep);
    for (auto* v : {&bonds_.kn, &bonds_.ks, &bonds_.normal_strength, &bonds_.shear_strength, &bonds_.fs, &bonds_.fn})
      v->resize(keep);
  }
  if (track_work_ && elastic_now_) work_.elastic += elastic;
}

// --- geometry helpers ----------------------------------------------------

Aabb World::shape_box(Index s) const {
  const auto i = static_cast<std::size_t>(s);
  const Vec2 r(shapes_.radius[i], shapes_.radius[i]);
  return {shapes_.world_pos[i] - r, shapes_.world_pos[i] + r};
}

Aabb World::wall_box(Index w) const {
  const auto i = static_cast<std::size_t>(w);
  return {walls_.p0[i].cwiseMin(walls_.p1[i]), walls_.p0[i].cwiseMax(walls_.p1[i])};
}

// --- initialisation --------------------------------------------------------

void World::initialize() {
  std::visit(
      [this](const auto& t) {
        for (std::size_t s = 0; s < shapes_.material.size(); ++s)
          if (shapes_.material[s] >= t.n_materials)
            throw InputError("shape " + std::to_string(s) + ": material " + std::to_string(shapes_.material[s]) +
                             " has no entry in the contact table (" + std::to_string(t.n_materials) + " materials)");
        for (std::size_t w = 0; w < walls_.material.size(); ++w)
          if (walls_.material[w] >= t.n_materials)
            throw InputError("wall " + std::to_string(w) + ": material has no entry in the contact table");
      },
      law_);
  for (Index b = 0; b < bodies_.size(); ++b)
    if (bodies_.shape_count[static_cast<std::size_t>(b)] == 0)
      throw InputError("body " + std::to_string(b) + " has no shape");

  plain_ = plain_ && bodies_.size() == shapes_.size();
  update_shapes();

  double r_min = std::numeric_limits<double>::infinity();
  for (Index s = 0; s < shapes_.size(); ++s) r_min = std::min(r_min, shapes_.radius[static_cast<std::size_t>(s)]);
  const double skin = settings_.skin > 0.0 ? settings_.skin : settings_.skin_ratio * (std::isfinite(r_min) ? r_min : 1e-3);
  build_broadphase(skin);
  initialized_ = true;
  moved_.clear();

  if (settings_.dt > 0.0) dt_ = settings_.dt;
  check_time_step();
}

// Build the broadphase from the current state: proxies for every shape and
// active wall, the listed pairs kept (with their histories), every fat-box
// overlap added, then compacted and sorted. Used by the first step and by
// checkpoints (world_io.cpp), so a restored world pairs exactly as this one.
void World::build_broadphase(double skin) {
  World& w = *this;
  const double inf = std::numeric_limits<double>::infinity();
  Vec2 lo(inf, inf);
  for (Index s = 0; s < w.shapes_.size(); ++s) lo = lo.cwiseMin(w.shape_box(s).lo);
  for (Index k = 0; k < w.walls_.size(); ++k) lo = lo.cwiseMin(w.wall_box(k).lo);
  if (!std::isfinite(lo.x())) lo.setZero();
  w.bp_ = std::make_unique<Broadphase>(skin, lo);
  w.shape_proxy_.clear();
  w.wall_proxy_.clear();
  w.proxy_owner_.clear();
  w.moved_.clear();
  for (Index s = 0; s < w.shapes_.size(); ++s) {
    w.shape_proxy_.push_back(w.bp_->add(w.shape_box(s), w.bp_->size()));
    w.proxy_owner_.push_back(s);
  }
  for (Index k = 0; k < w.walls_.size(); ++k) {
    w.wall_proxy_.push_back(w.bp_->add(w.wall_box(k), w.bp_->size()));
    w.proxy_owner_.push_back(-(k + 1));
    if (!w.walls_.active[static_cast<std::size_t>(k)]) w.bp_->remove(w.wall_proxy_.back());
  }
  w.pair_set_.reset(2 * (w.pp_.size() + w.pw_.size()) + 4 * static_cast<std::size_t>(w.bp_->size()));
  for (const Pair& p : w.pp_)
    w.pair_set_.insert(pair_key(w.shape_proxy_[static_cast<std::size_t>(p.a)], w.shape_proxy_[static_cast<std::size_t>(p.b)]));
  for (const Pair& p : w.pw_)
    w.pair_set_.insert(pair_key(w.wall_proxy_[static_cast<std::size_t>(p.a)], w.shape_proxy_[static_cast<std::size_t>(p.b)]));
  for (Index h = 0; h < w.bp_->size(); ++h) {
    const Index owner = w.proxy_owner_[static_cast<std::size_t>(h)];
    if (owner < 0 && !w.walls_.active[static_cast<std::size_t>(-owner - 1)]) continue;  // not in the tree
    w.query_buf_.clear();
    w.bp_->query(h, w.query_buf_);
    for (const Index o : w.query_buf_)
      if (o > h) w.add_candidate(h, o);
  }
  w.compact_pairs();
}

// --- phases --------------------------------------------------------------

void World::update_shapes() {
  if (plain_ && bodies_.pos.size() == shapes_.body.size()) {
    std::copy(bodies_.pos.begin(), bodies_.pos.end(), shapes_.world_pos.begin());
    return;
  }
  // One rotation per body (its shapes are consecutive), not per shape.
  for (std::size_t b = 0; b < bodies_.pos.size(); ++b) {
    const auto s0 = static_cast<std::size_t>(bodies_.first_shape[b]);
    const auto n = static_cast<std::size_t>(bodies_.shape_count[b]);
    const Vec2& x = bodies_.pos[b];
    if (n == 1 && shapes_.offset[s0].isZero()) {
      shapes_.world_pos[s0] = x;
      continue;
    }
    const double c = std::cos(bodies_.angle[b]), sn = std::sin(bodies_.angle[b]);
    for (std::size_t s = s0; s < s0 + n; ++s) {
      const Vec2& o = shapes_.offset[s];
      shapes_.world_pos[s] = x + Vec2(c * o.x() - sn * o.y(), sn * o.x() + c * o.y());
    }
  }
}

void World::add_candidate(Index ha, Index hb) {
  const Index oa = proxy_owner_[static_cast<std::size_t>(ha)];
  const Index ob = proxy_owner_[static_cast<std::size_t>(hb)];
  if (oa < 0 && ob < 0) return;  // wall-wall
  if (oa >= 0 && ob >= 0) {
    if (shapes_.body[static_cast<std::size_t>(oa)] == shapes_.body[static_cast<std::size_t>(ob)]) return;  // same clump
    if (excluded_.size() > 0 && excluded_.contains(pair_key(oa, ob))) return;
    if (!pair_set_.insert(pair_key(ha, hb))) return;
    pp_.push_back({std::min(oa, ob), std::max(oa, ob)});
    std::visit([](auto& h) { h.pp.emplace_back(); }, hist_);
  } else {
    if (!pair_set_.insert(pair_key(ha, hb))) return;
    const Index w = oa < 0 ? -oa - 1 : -ob - 1;
    const Index s = oa < 0 ? ob : oa;
    pw_.push_back({w, s});
    std::visit([](auto& h) { h.pw.emplace_back(); }, hist_);
  }
  ++added_since_compact_;
  ++profile_.pairs_added;
}

void World::update_broadphase() {
  // moved_ may already hold proxies created since the last step.
  const std::size_t ns = shapes_.body.size();
  const Vec2* c = shapes_.world_pos.data();
  const double* r = shapes_.radius.data();
  const Index* proxy = shape_proxy_.data();
  for (std::size_t s = 0; s < ns; ++s) {
    const Aabb box{c[s] - Vec2(r[s], r[s]), c[s] + Vec2(r[s], r[s])};
    if (bp_->left_fat_box(proxy[s], box)) [[unlikely]] {
      bp_->move(proxy[s], box);
      moved_.push_back(proxy[s]);
    }
  }
  for (Index w = 0; w < walls_.size(); ++w) {
    if (!walls_.active[static_cast<std::size_t>(w)]) continue;
    const Index h = wall_proxy_[static_cast<std::size_t>(w)];
    const Aabb box = wall_box(w);
    if (bp_->left_fat_box(h, box)) {
      bp_->move(h, box);
      moved_.push_back(h);
    }
  }
  profile_.proxies_moved += static_cast<std::int64_t>(moved_.size());
  for (Index h : moved_) {
    query_buf_.clear();
    bp_->query(h, query_buf_);
    for (Index o : query_buf_)
      if (o != h) add_candidate(h, o);
  }
  moved_.clear();
  if (need_compact_ || added_since_compact_ > (pp_.size() + pw_.size()) / 8 + 64) compact_pairs();
}

// Drop pairs whose fat boxes no longer overlap (they cannot touch: a fat box
// contains its shape), sort the rest for memory order, rebuild the key set.
// Runs when many pairs were added since the last time, not every step.
void World::compact_pairs() {
  ++profile_.compactions;
  auto excluded = [this](const Pair& p, bool particle_pair) {
    return particle_pair && excluded_.size() > 0 && excluded_.contains(pair_key(p.a, p.b));
  };
  std::visit(
      [this, &excluded](auto& h) {
        auto keep = [this, &excluded](auto& pairs, auto& hist, auto proxy_a, auto proxy_b, bool sort) {
          std::vector<std::size_t> order;
          order.reserve(pairs.size());
          for (std::size_t k = 0; k < pairs.size(); ++k)
            if (bp_->fat_overlap(proxy_a(pairs[k]), proxy_b(pairs[k])) && !excluded(pairs[k], &pairs == &pp_))
              order.push_back(k);
          if (sort)
            std::sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) {
              return pairs[x].a != pairs[y].a ? pairs[x].a < pairs[y].a : pairs[x].b < pairs[y].b;
            });
          std::decay_t<decltype(pairs)> p2;
          std::decay_t<decltype(hist)> h2;
          p2.reserve(order.size() + order.size() / 4 + 16);
          h2.reserve(order.size() + order.size() / 4 + 16);
          for (std::size_t k : order) {
            p2.push_back(pairs[k]);
            h2.push_back(hist[k]);
          }
          pairs.swap(p2);
          hist.swap(h2);
        };
        keep(
            pp_, h.pp, [this](const Pair& p) { return shape_proxy_[static_cast<std::size_t>(p.a)]; },
            [this](const Pair& p) { return shape_proxy_[static_cast<std::size_t>(p.b)]; }, true);
        keep(
            pw_, h.pw, [this](const Pair& p) { return wall_proxy_[static_cast<std::size_t>(p.a)]; },
            [this](const Pair& p) { return shape_proxy_[static_cast<std::size_t>(p.b)]; }, true);
      },
      hist_);
  pair_set_.reset(2 * (pp_.size() + pw_.size()) + 64);
  for (const Pair& p : pp_)
    pair_set_.insert(pair_key(shape_proxy_[static_cast<std::size_t>(p.a)], shape_proxy_[static_cast<std::size_t>(p.b)]));
  for (const Pair& p : pw_)
    pair_set_.insert(pair_key(wall_proxy_[static_cast<std::size_t>(p.a)], shape_proxy_[static_cast<std::size_t>(p.b)]));
  added_since_compact_ = 0;
  need_compact_ = false;
}

void World::apply_loads() {
  const Vec2 g = settings_.gravity;
  if (!g.isZero())
    for (std::size_t i = 0; i < bodies_.pos.size(); ++i) bodies_.force[i] += bodies_.mass[i] * g;
  if (!load_hook_) return;
  const std::size_t n = bodies_.pos.size();
  loads_.force.assign(n, Vec2(0.0, 0.0));
  loads_.moment.assign(n, 0.0);
  load_hook_(*this);
  for (std::size_t i = 0; i < n; ++i) {
    bodies_.force[i] += loads_.force[i];
    bodies_.moment[i] += loads_.moment[i];
  }
}

void World::integrate() {
  const bool damp = settings_.local_damping > 0.0;
  if (track_work_)
    damp ? integrate_bodies<true, true>() : integrate_bodies<false, true>();
  else
    damp ? integrate_bodies<true, false>() : integrate_bodies<false, false>();
  for (std::size_t w = 0; w < walls_.p0.size(); ++w) {
    walls_.p0[w] += walls_.vel[w] * dt_;
    walls_.p1[w] += walls_.vel[w] * dt_;
  }
}

// Leapfrog: v(t + dt/2) = v(t - dt/2) + F(t)/m dt, x(t + dt) = x(t) + v(t + dt/2) dt,
// for each free degree of freedom; a fixed one keeps its prescribed velocity.
// Local non-viscous damping (PFC2D): each free DOF's force gets
// -alpha*|F|*sign(v).
template <bool kDamp, bool kWork>
void World::integrate_range(std::size_t i0, std::size_t i1, IntegratePartial& part) {
  const double dt = dt_;
  const double alpha = settings_.local_damping;
  double finite_sum = 0.0;  // NaN or inf anywhere makes it non-finite
  double worst_move = 0.0;  // max of (|v| dt / r)^2
  auto sgn = [](double v) { return static_cast<double>((v > 0.0) - (v < 0.0)); };
  // Energy bookkeeping (StepWork): trapezoidal work over [x_{n-1}, x_n],
  // whose displacement is v0 * prev_dt_ (v0 = v_{n-1/2}, before the update).
  double kinetic = 0.0, damp_work = 0.0, body_work = 0.0, boundary = 0.0;
  const bool have_loads = static_cast<bool>(load_hook_);
  const Vec2 g = settings_.gravity;
  const bool first = work_.first;
  // The state of a body is held in locals and written back once: a packed
  // reload of components just stored one by one stalls on store forwarding
  // (it cost a third of this loop).
  for (std::size_t i = i0; i < i1; ++i) {
    const std::uint8_t fixed = bodies_.fixed[i];
    double vx = bodies_.vel[i].x(), vy = bodies_.vel[i].y(), w = bodies_.omega[i];
    double fx = bodies_.force[i].x(), fy = bodies_.force[i].y(), m = bodies_.moment[i];
    if constexpr (kDamp) {
      fx -= alpha * std::fabs(fx) * sgn(vx);
      fy -= alpha * std::fabs(fy) * sgn(vy);
      m -= alpha * std::fabs(m) * sgn(w);
    }
    const double vx0 = vx, vy0 = vy, w0 = w;
    if (fixed == kDofNone) [[likely]] {
      const double k = bodies_.inv_mass[i] * dt;
      vx += fx * k;
      vy += fy * k;
      w += m * bodies_.inv_inertia[i] * dt;
      worst_move = std::max(worst_move, (vx * vx + vy * vy) * bodies_.inv_radius2[i]);
    } else {
      if (!(fixed & kDofX)) vx += fx * bodies_.inv_mass[i] * dt;
      if (!(fixed & kDofY)) vy += fy * bodies_.inv_mass[i] * dt;
      if (!(fixed & kDofRot)) w += m * bodies_.inv_inertia[i] * dt;
    }
    if constexpr (kWork) {
      const Vec2 v0(vx0, vy0), v(vx, vy), f(fx, fy);
      // Per DOF masks: 1 where free, 0 where fixed (prescribed velocity).
      const Vec2 free((fixed & kDofX) ? 0.0 : 1.0, (fixed & kDofY) ? 0.0 : 1.0);
      const double free_r = (fixed & kDofRot) ? 0.0 : 1.0;
      const Vec2 fixed_xy = Vec2(1.0, 1.0) - free;
      const double mass = bodies_.mass[i], inertia = bodies_.inertia[i];
      kinetic += 0.5 * (mass * free.cwiseProduct(v0).dot(v) + free_r * inertia * w0 * w);
      PrevForces& pf = prev_[i];
      const Vec2 fd = f - bodies_.force[i];
      const double md = m - bodies_.moment[i];
      const Vec2 fe = have_loads ? loads_.force[i] : Vec2(0.0, 0.0);
      const double me = have_loads ? loads_.moment[i] : 0.0;
      // Contact force on a kinematic DOF (the reaction it pushes back with).
      const Vec2 fr = (bodies_.force[i] - fe - mass * g).cwiseProduct(fixed_xy);
      const double mr = (1.0 - free_r) * (bodies_.moment[i] - me);
      if (!first) {
        const Vec2 dx = v0 * prev_dt_;
        const double dth = w0 * prev_dt_;
        damp_work -= (0.5 * (pf.damp + fd)).cwiseProduct(free).dot(dx) + 0.5 * (pf.damp_m + md) * free_r * dth;
        body_work += mass * g.cwiseProduct(free).dot(dx);
        boundary += (0.5 * (pf.ext + fe)).cwiseProduct(free).dot(dx) + 0.5 * (pf.ext_m + me) * free_r * dth;
        boundary -= (0.5 * (pf.reaction + fr)).dot(dx) + 0.5 * (pf.reaction_m + mr) * dth;
      }
      pf = {fd, md, fe, me, fr, mr};
    }
    (void)vx0;
    (void)vy0;
    (void)w0;
    const double px = bodies_.pos[i].x() + vx * dt, py = bodies_.pos[i].y() + vy * dt;
    const double th = bodies_.angle[i] + w * dt;
    bodies_.vel[i] = Vec2(vx, vy);
    bodies_.omega[i] = w;
    bodies_.pos[i] = Vec2(px, py);
    bodies_.angle[i] = th;
    finite_sum += px + py + th + vx + vy + w;
  }
  part = {finite_sum, worst_move, kinetic, damp_work, body_work, boundary};
}

// Bodies in one range, or one range per thread; the partial sums are
// combined in thread order (repeatable for a given thread count).
template <bool kDamp, bool kWork>
void World::integrate_bodies() {
  const double dt = dt_;
  const std::size_t n = bodies_.pos.size();
  if constexpr (kWork) prev_.resize(n);
  const int nt = threads_for(n);
  IntegratePartial total;
  if (nt <= 1) {
    integrate_range<kDamp, kWork>(0, n, total);
  } else {
    std::vector<IntegratePartial> parts(static_cast<std::size_t>(nt));
#pragma omp parallel for num_threads(nt) schedule(static, 1)
    for (int t = 0; t < nt; ++t)
      integrate_range<kDamp, kWork>(n * static_cast<std::size_t>(t) / static_cast<std::size_t>(nt),
                                    n * static_cast<std::size_t>(t + 1) / static_cast<std::size_t>(nt),
                                    parts[static_cast<std::size_t>(t)]);
    for (const IntegratePartial& p : parts) {
      total.finite_sum += p.finite_sum;
      total.worst_move = std::max(total.worst_move, p.worst_move);
      total.kinetic += p.kinetic;
      total.damp_work += p.damp_work;
      total.body_work += p.body_work;
      total.boundary += p.boundary;
    }
  }
  const double finite_sum = total.finite_sum, worst_move = total.worst_move;
  if constexpr (kWork) {
    work_.kinetic = total.kinetic;
    work_.damp = total.damp_work;
    work_.body = total.body_work;
    work_.boundary += total.boundary;
  }
  if (!std::isfinite(finite_sum)) [[unlikely]] {
    std::size_t bad = 0;
    while (bad < n && std::isfinite(bodies_.pos[bad].x() + bodies_.pos[bad].y() + bodies_.angle[bad] +
                                    bodies_.vel[bad].x() + bodies_.vel[bad].y() + bodies_.omega[bad]))
      ++bad;
    std::ostringstream s;
    s << "step " << step_ << ": body " << bad << " has a non-finite state (position " << fmt_vec(bodies_.pos[bad])
      << ", velocity " << fmt_vec(bodies_.vel[bad]) << "); likely cause: the time step " << dt_
      << " s is too large for the stiffness, or a parameter is NaN";
    throw InstabilityError(s.str());
  }
  const double limit = settings_.max_move_ratio / dt;
  if (worst_move > limit * limit) [[unlikely]] {
    std::size_t fast = 0;
    while (fast < n && !(bodies_.fixed[fast] == kDofNone &&
                         bodies_.vel[fast].squaredNorm() * bodies_.inv_radius2[fast] > limit * limit))
      ++fast;
    std::ostringstream s;
    s << "step " << step_ << ": body " << fast << " moves " << bodies_.vel[fast].norm() * dt
      << " m in one step, more than " << settings_.max_move_ratio
      << " of its radius; likely cause: an instability (time step too large for the stiffness) or an impact far "
         "faster than the case intends";
    throw InstabilityError(s.str());
  }
}

void World::step() {
  if (!initialized_) initialize();
  if (shapes_dirty_) {
    update_shapes();
    shapes_dirty_ = false;
  }
  if (track_work_) {
    const bool first = work_.first && !work_started_;
    const double elastic = work_.elastic;
    work_ = StepWork{};
    work_.first = first;
    elastic_now_ = elastic_every_ || elastic_next_ || first;
    elastic_next_ = false;
    if (!elastic_now_) work_.elastic = elastic;  // the last measured value
  }
  {
    PhaseTimer t{profile_.update_broadphase};
    update_broadphase();
  }
  {
    PhaseTimer t{profile_.contact_forces};
    contact_forces();
  }
  if (!bonds_.a.empty()) {
    PhaseTimer t{profile_.bond_forces};
    bond_forces();
  }
  {
    PhaseTimer t{profile_.apply_loads};
    apply_loads();
  }
  if (track_work_) wall_work();
  {
    PhaseTimer t{profile_.integrate};
    integrate();
  }
  {
    PhaseTimer t{profile_.update_shapes};
    update_shapes();
  }
  if (track_work_) {
    PhaseTimer t{profile_.observe};
    if (dissipation_observer_) dissipation_observer_(dissipation_);
    work_started_ = true;
    prev_dt_ = dt_;
    check_energy();
  }
  ++step_;
  time_ += dt_;
  if (controller_) {
    PhaseTimer t{profile_.boundary_control};
    controller_(*this);
  }
  ++profile_.steps;
  if (step_ % settings_.dt_interval == 0) check_time_step();
}

// Boundary work of the walls over [x_{n-1}, x_n]: the force the walls exert
// on the grains (minus walls.force) times the walls' displacement in the
// previous step (trapezoid in the force).
void World::wall_work() {
  const std::size_t nw = walls_.p0.size();
  if (!work_.first && prev_wall_force_.size() == nw)
    for (std::size_t w = 0; w < nw; ++w)
      work_.boundary -= (0.5 * (prev_wall_force_[w] + walls_.force[w])).dot(prev_wall_vel_[w] * prev_dt_);
  prev_wall_force_ = walls_.force;
  prev_wall_vel_ = walls_.vel;
}

// Kinetic energy cannot exceed all the energy the system was given (stored
// and kinetic at the start, plus the work of boundaries, loads and gravity)
// once dissipation is counted as a loss: if it does, by a margin far above
// the ledger's bookkeeping error, energy is being created by the integration.
void World::check_energy() {
  if (work_.first) energy_in_ = work_.elastic + work_.kinetic;
  energy_in_ += work_.boundary + work_.body;
  if (work_.kinetic > 2.0 * std::max(energy_in_, 0.0) + 1e-12) [[unlikely]] {
    std::ostringstream s;
    s << "step " << step_ << ": the kinetic energy " << work_.kinetic
      << " J exceeds twice all the energy put into the system (" << energy_in_
      << " J: initial plus boundary and body work); energy is being created, likely cause: a time step too large "
         "for the stiffness or the dashpots";
    throw InstabilityError(s.str());
  }
}

// --- time step -------------------------------------------------------------

// Critical time step of the stiffest mode present: for every body with
// contacts, 1/w for translation, w^2 = K_t / m with K_t = sum over its
// contacts of max(k_n, k_s) (an upper bound of the largest eigenvalue of
// sum k_n n n^T + k_s t t^T), and for rotation, w^2 = K_r / I with
// K_r = sum k_n (l x n)^2 + k_s (l . n)^2 + k_r (l the lever arm from the
// centroid to the contact point): the PFC2D estimate sqrt(m / k) (PFC2D
// manual, "time step"). Dashpots shorten it: an explicit step of a damped
// oscillator is stable for w dt < 2 (sqrt(1 + z^2) - z), z = C / (2 sqrt(K m));
// each mode's step is (1/w)(sqrt(1 + z^2) - z), which tends to m / C when
// the dashpot dominates (003's rolling dashpots, Table 2, do).
// Contacts that do not exist yet: every body is also bounded by the one
// stiffest contact it could make, with any material in the scene (walls
// included), for the estimate holds for the next dt_interval steps and a
// contact made in between must not meet a step sized for softer ones. (A
// packing confined by walls 1e7 times stiffer than its grains, as 002's,
// blew up when the first grain touched a wall: test_energy.cpp.)
double World::estimate_critical_dt() {
  auto rotational = [](double kn, double ks, double kr, const Vec2& l, const Vec2& n) {
    const double ln = l.dot(n), lxn = cross(l, n);
    return kn * lxn * lxn + ks * ln * ln + kr;
  };
  const std::size_t nb = bodies_.pos.size();
  std::vector<double> kt(nb, 0.0), kr(nb, 0.0), ct(nb, 0.0), cr(nb, 0.0);
  auto add = [&](std::size_t body, const PairStiffness& k, const Vec2& lever, const Vec2& n) {
    kt[body] += std::max(k.kn, k.ks);
    ct[body] += std::max(k.cn, k.cs);
    kr[body] += rotational(k.kn, k.ks, k.kr, lever, n);
    cr[body] += rotational(k.cn, k.cs, k.cr, lever, n);
  };
  std::visit(
      [&](const auto& table) {
        using Law = typename std::decay_t<decltype(table)>::LawType;
        for (const Pair& p : pp_) {
          const auto a = static_cast<std::size_t>(p.a), b = static_cast<std::size_t>(p.b);
          const Vec2 d = shapes_.world_pos[b] - shapes_.world_pos[a];
          const double rsum = shapes_.radius[a] + shapes_.radius[b];
          if (d.squaredNorm() >= rsum * rsum) continue;
          const double dist = d.norm();
          const Vec2 n = dist > 0.0 ? Vec2(d / dist) : Vec2(1.0, 0.0);
          const double ov = rsum - dist;
          const auto ba = static_cast<std::size_t>(shapes_.body[a]), bb = static_cast<std::size_t>(shapes_.body[b]);
          ContactInput in;
          in.overlap = ov;
          in.r_eff = shapes_.radius[a] * shapes_.radius[b] / rsum;
          in.r_min = std::min(shapes_.radius[a], shapes_.radius[b]);
          in.inv_m_sum = bodies_.inv_mass[ba] + bodies_.inv_mass[bb];
          in.inv_i_sum = bodies_.inv_inertia[ba] + bodies_.inv_inertia[bb];
          const auto& par = table.at(shapes_.material[a], shapes_.material[b]);
          const PairStiffness k = stiffness_of<Law>(par, par.normal.kn * ov, in);
          const Vec2 c = shapes_.world_pos[a] + (shapes_.radius[a] - 0.5 * ov) * n;
          add(ba, k, c - bodies_.pos[ba], n);
          add(bb, k, c - bodies_.pos[bb], n);
        }
        for (const Pair& p : pw_) {
          const auto w = static_cast<std::size_t>(p.a), s = static_cast<std::size_t>(p.b);
          const Vec2 q = closest_point_on_segment(walls_.p0[w], walls_.p1[w], shapes_.world_pos[s]);
          const double r = shapes_.radius[s];
          if ((shapes_.world_pos[s] - q).squaredNorm() >= r * r) continue;
          const auto b = static_cast<std::size_t>(shapes_.body[s]);
          ContactInput in;
          in.overlap = r - (shapes_.world_pos[s] - q).norm();
          in.r_eff = in.r_min = r;
          in.inv_m_sum = bodies_.inv_mass[b];
          in.inv_i_sum = bodies_.inv_inertia[b];
          const auto& par = table.at(walls_.material[w], shapes_.material[s]);
          const PairStiffness k = stiffness_of<Law>(par, par.normal.kn * in.overlap, in);
          const Vec2 dn = shapes_.world_pos[s] - q;
          add(b, k, q - bodies_.pos[b], dn.norm() > 0.0 ? Vec2(dn.normalized()) : Vec2(0.0, 1.0));
        }
        for (std::size_t k = 0; k < bonds_.a.size(); ++k) {
          const auto a = static_cast<std::size_t>(bonds_.a[k]), b = static_cast<std::size_t>(bonds_.b[k]);
          const Vec2 d = shapes_.world_pos[b] - shapes_.world_pos[a];
          const Vec2 n = d.norm() > 0.0 ? Vec2(d.normalized()) : Vec2(1.0, 0.0);
          const Vec2 c = shapes_.world_pos[a] + shapes_.radius[a] * n;
          PairStiffness k_b;
          k_b.kn = bonds_.kn[k];
          k_b.ks = bonds_.ks[k];
          for (const std::size_t s : {a, b}) {
            const auto body = static_cast<std::size_t>(shapes_.body[s]);
            add(body, k_b, c - bodies_.pos[body], n);
          }
        }
        // The stiffest single contact each body could make: each of its
        // shapes against every material present, an equal disc or a wall.
        {
          std::vector<std::uint8_t> present(static_cast<std::size_t>(table.n_materials), 0);
          std::vector<std::uint8_t> is_wall_material(present.size(), 0);
          for (const auto m : shapes_.material) present[m] = 1;
          for (std::size_t w = 0; w < walls_.material.size(); ++w)
            if (walls_.active[w]) present[walls_.material[w]] = is_wall_material[walls_.material[w]] = 1;
          for (std::size_t s = 0; s < shapes_.radius.size(); ++s) {
            const auto b = static_cast<std::size_t>(shapes_.body[s]);
            const double r = shapes_.radius[s];
            const double lever = (shapes_.world_pos[s] - bodies_.pos[b]).norm() + r;
            const bool centred = lever == r;  // a plain disc: l along n
            for (std::size_t m = 0; m < present.size(); ++m) {
              if (!present[m]) continue;
              const auto& par = table.at(shapes_.material[s], static_cast<int>(m));
              for (const bool wall : {false, true}) {
                if (wall && !is_wall_material[m]) continue;
                ContactInput in;
                in.r_min = r;
                in.r_eff = wall ? r : 0.5 * r;
                in.inv_m_sum = bodies_.inv_mass[b] * (wall ? 1.0 : 2.0);
                in.inv_i_sum = bodies_.inv_inertia[b] * (wall ? 1.0 : 2.0);
                const PairStiffness k = stiffness_of<Law>(par, 0.0, in);
                kt[b] = std::max(kt[b], std::max(k.kn, k.ks));
                ct[b] = std::max(ct[b], std::max(k.cn, k.cs));
                const double kl = centred ? k.ks : std::max(k.kn, k.ks), cl = centred ? k.cs : std::max(k.cn, k.cs);
                kr[b] = std::max(kr[b], kl * lever * lever + k.kr);
                cr[b] = std::max(cr[b], cl * lever * lever + k.cr);
              }
            }
          }
        }
        // The step of one mode of stiffness k, damping c, inertia m.
        auto mode = [](double k, double c, double m) {
          if (k <= 0.0) return c > 0.0 ? m / c : std::numeric_limits<double>::infinity();
          const double z = c / (2.0 * std::sqrt(k * m));
          return std::sqrt(m / k) * (std::sqrt(1.0 + z * z) - z);
        };
        double best = std::numeric_limits<double>::infinity();
        for (std::size_t i = 0; i < nb; ++i) {
          if (kt[i] > 0.0 || ct[i] > 0.0) best = std::min(best, mode(kt[i], ct[i], bodies_.mass[i]));
          if (kr[i] > 0.0 || cr[i] > 0.0) best = std::min(best, mode(kr[i], cr[i], bodies_.inertia[i]));
        }
        // Every body with a shape has a bound above (validated tables have
        // k_n > 0); without bodies there is nothing to integrate.
        dt_crit_ = std::isfinite(best) ? best : 1e-6;
      },
      law_);
  return dt_crit_;
}

void World::check_time_step() {
  estimate_critical_dt();
  if (settings_.dt > 0.0) {
    if (settings_.dt > dt_crit_) {
      std::ostringstream s;
      s << "step " << step_ << ": the fixed time step dt = " << settings_.dt
        << " s exceeds the critical time step " << dt_crit_
        << " s estimated from the contact stiffnesses and masses; lower dt or leave it 0 (automatic)";
      throw InstabilityError(s.str());
    }
    dt_ = settings_.dt;
  } else {
    // Automatic: change dt only when it is more than 10% above the target
    // (never above the critical step) or far below it (hysteresis), so that
    // the step rarely changes: a leapfrog with a constant step is
    // symplectic and its energy bookkeeping exact; each change of step
    // costs the ledger an error of order (change of dt / dt) * E_kinetic.
    const double target = settings_.dt_safety * dt_crit_;
    if (dt_ <= 0.0 || dt_ > std::min(1.1 * target, dt_crit_) || dt_ < 0.7 * target) dt_ = target;
  }
}

// --- observation -----------------------------------------------------------

double World::kinetic_energy() const {
  double e = 0.0;
  for (std::size_t i = 0; i < bodies_.pos.size(); ++i)
    e += 0.5 * (bodies_.mass[i] * bodies_.vel[i].squaredNorm() + bodies_.inertia[i] * bodies_.omega[i] * bodies_.omega[i]);
  return e;
}

World::ContactCounts World::count_contacts() const {
  ContactCounts c;
  for (const Pair& p : pp_) {
    const auto a = static_cast<std::size_t>(p.a), b = static_cast<std::size_t>(p.b);
    const double rs = shapes_.radius[a] + shapes_.radius[b];
    if ((shapes_.world_pos[b] - shapes_.world_pos[a]).squaredNorm() < rs * rs) ++c.particle_particle;
  }
  for (const Pair& p : pw_) {
    const auto w = static_cast<std::size_t>(p.a), s = static_cast<std::size_t>(p.b);
    const Vec2 q = closest_point_on_segment(walls_.p0[w], walls_.p1[w], shapes_.world_pos[s]);
    if ((shapes_.world_pos[s] - q).squaredNorm() < shapes_.radius[s] * shapes_.radius[s]) ++c.particle_wall;
  }
  return c;
}

void World::fail_overlap(Index a, Index b, double overlap, double r) const {
  std::ostringstream s;
  s << "step " << step_ << ": contact between " << (a < 0 ? "wall " + std::to_string(-a - 1) : "shape " + std::to_string(a))
    << " and shape " << b << " overlaps by " << overlap << " m, " << overlap / r
    << " of the smaller radius (limit " << settings_.max_overlap_ratio
    << ") at dt = " << dt_ << " s (critical step estimate " << dt_crit_
    << " s); likely cause: too soft a contact for the load, a wall moving too fast, or too large a time step";
  throw InstabilityError(s.str());
}

}  // namespace sb
