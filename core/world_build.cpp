// Building a World: bodies, shapes, discs, walls, bonds, exclusions, the
// contact law, and the changes between stages (radius expansion, damping,
// law parameters). Everything here validates its input (InputError naming
// the offending value) and runs between steps, never inside one.
#include "core/contact_geometry.h"
#include "core/world.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <string>

namespace sb {

namespace {

// Material indices are stored as std::uint16_t (Shapes, Walls).
constexpr int kMaxMaterial = std::numeric_limits<std::uint16_t>::max();
// Room for this many excluded pairs when the first one is added (the set
// doubles past it, PairSet).
constexpr std::size_t kExclusionSetStart = 64;

bool finite(const Vec2& v) { return std::isfinite(v.x()) && std::isfinite(v.y()); }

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
  if (s.implicit_dashpots && s.scale_damped_inertia)
    throw InputError("world.implicit_dashpots and world.scale_damped_inertia are two answers to one problem (dashpots "
                     "the springs' step cannot carry): set one of them");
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
  if (!inv_mass_factor_.empty()) {  // a body added after an estimate: not raised until the next one
    inv_mass_factor_.push_back(1.0);
    inv_inertia_factor_.push_back(1.0);
  }
  return i;
}

Index World::add_shape(const ShapeDef& d) {
  const Index s = shapes_.size();
  const std::string who = "shape " + std::to_string(s) + ": ";
  if (d.body < 0 || d.body >= bodies_.size()) throw InputError(who + "body index out of range");
  if (!(d.radius > 0.0) || !std::isfinite(d.radius))
    throw InputError(who + "radius must be > 0 m, got " + std::to_string(d.radius));
  if (!finite(d.offset)) throw InputError(who + "offset must be finite");
  if (d.material < 0 || d.material > kMaxMaterial) throw InputError(who + "material index out of range");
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
  if (d.material < 0 || d.material > kMaxMaterial) throw InputError(who + "material index out of range");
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
  if (excluded_.size() == 0) excluded_.reset(kExclusionSetStart);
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
  if (excluded_.size() == 0) excluded_.reset(kExclusionSetStart);
  excluded_.insert(pair_key(d.a, d.b));
  if (initialized_) need_compact_ = true;
  return bonds_.size() - 1;
}

// The scene as built, before the first step: no contact may start deeper
// than the overlap at which a run stops (max_overlap_ratio of the smaller
// radius). Such a contact is a placement mistake (a disc put inside a wall
// or on top of another), not an instability: the contact loop would stop
// the first step with a message blaming stiffness, wall speed or time
// step. Checked on the candidate pairs (every touching pair is one: their
// fat boxes overlap), so bonded and excluded pairs and the pebbles of one
// clump, which never make contacts, are not checked.
void World::check_start_overlaps() const {
  const double ratio = settings_.max_overlap_ratio;  // -
  auto fail = [&](const std::string& what, double overlap, double r, const std::string& fix) {
    std::ostringstream s;
    s << what << " overlaps by " << overlap << " m, " << overlap / r << " of the smaller radius, before the first step"
      << " (a run stops at max_overlap_ratio = " << ratio << "): " << fix;
    throw InputError(s.str());
  };
  for (const Pair& p : pw_) {
    const auto w = static_cast<std::size_t>(p.a), s = static_cast<std::size_t>(p.b);
    const double r = shapes_.radius[s];  // m
    const DiscWallGeometry g = disc_wall(walls_.p0[w], walls_.p1[w], shapes_.world_pos[s], r);
    if (g.overlap > ratio * r)
      fail("shape " + std::to_string(s) + " (body " + std::to_string(shapes_.body[s]) + ") starts inside wall " +
               std::to_string(w) + ": it",
           g.overlap, r, "place the disc clear of the wall (walls are two-sided: a centre beyond the wall is pushed out on that side)");
  }
  for (const Pair& p : pp_) {
    const auto a = static_cast<std::size_t>(p.a), b = static_cast<std::size_t>(p.b);
    const double rs = shapes_.radius[a] + shapes_.radius[b];  // m
    const double dist = (shapes_.world_pos[b] - shapes_.world_pos[a]).norm();  // m
    const double r = std::min(shapes_.radius[a], shapes_.radius[b]);          // m
    if (contact_overlap(rs, dist) > ratio * r)
      fail("shapes " + std::to_string(a) + " and " + std::to_string(b) + " start one inside the other: the pair",
           contact_overlap(rs, dist), r,
           "move them apart, or generate them smaller and grow them in place (radius expansion)");
  }
}

}  // namespace sb
