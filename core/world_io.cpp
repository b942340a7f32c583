// Checkpoints: World::save() and World::restore() (world.h), and the
// broadphase rebuild they share.
//
// File format, version 1. Every field is little-endian and of fixed size,
// whatever the host: integers as two's complement of their width (Index
// i32, step i64, material u16, masks u8), doubles as their IEEE-754 bit
// patterns (u64, so a restored world continues bit for bit), bools as u8
// 0/1, a Vec2 as x then y, a vector as its element count (u64) then the
// elements, a string as its length (u64) then the bytes.
//
//   header, 32 bytes
//     magic     8 bytes  89 'S' 'B' 'W' 'O' 'R' 'L' 'D'
//     version   u32      kVersion
//     flags     u32      0 (reserved)
//     size      u64      bytes of the payload that follows
//     checksum  u64      FNV-1a (64 bit) of the payload
//   payload: sections in this order, each a tag (4 ASCII bytes), its
//   length (u64) and its content:
//     SETT  WorldSettings, fields in declaration order (since version 4
//           implicit_dashpots)
//     BODY  Bodies, every array in declaration order
//     SHAP  Shapes        WALL  Walls (active included)     BOND  Bonds
//     LAW   index of the AnyLawTable alternative (u32), n_materials (i32),
//           params (vector; each Params as normal, tangential, rolling
//           part, each part's fields in declaration order; since version 3
//           rolling_friction's f_r_tangential)
//     PAIR  particle pairs, wall pairs (vectors of (a, b) as i32), then
//           their histories (vectors, part by part like the params)
//     EXCL  pairs excluded by hand (u64 keys); bonded pairs follow from BOND
//     STEP  initialized, plain, shapes_dirty, record_next, dt, dt_crit,
//           time, step, broadphase skin (0 before the first step), then
//           (since version 2) inertia_raised and the per-body factors of
//           the integration masses and inertias (vectors; world_time_step.cpp)
//     BRPH  (since version 5) the broadphase: origin, every proxy's
//           tight box (lo, hi vectors) and in-tree flag by handle, the
//           proxy owners, the shapes' and walls' proxies, the proxies
//           moved but not yet queried, need_compact, added_since_compact
//     PROF  (since version 5) the profile's counts (steps, proxies moved,
//           pairs added, compactions, the implicit dashpots' counts)
//     WORK  the energy bookkeeping (core/work_tracker.h,
//           WorkTracker::checkpoint_fields): tracking on, started,
//           StepWork, the previous step's forces per body (PrevForces) and
//           per wall, prev_dt, energy_in, (since version 5) whether the
//           stored energy is summed every step and at the next
//     LOAD  Loads (the external loads of the last step)
//     OWNR  the owner's bytes
// Not saved: the hooks (code), the profile's seconds, the contacts
// recorded for output (recorded_step() is -1 after a restore), the
// implicit dashpots' rows and solver vectors (made afresh every step), and
// the Box2D tree's shape: restore() makes a tree whose proxies have the
// saved fat boxes (world.h, save()), so its queries find the same pairs.
//
// Every struct is written through a structured binding that names all of
// its members (fields() below): a member added to any of them breaks the
// build here, rather than being silently left out of the file. Add it to
// the list and raise kVersion. A new member of World itself has no such
// tripwire: add it to Io::state() (or to the "not saved" list above) by
// hand; tests/test_checkpoint.cpp's bit-for-bit runs catch most omissions.
#include "core/world.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <concepts>
#include <cstring>
#include <istream>
#include <limits>
#include <ostream>
#include <string>
#include <tuple>
#include <type_traits>
#include <variant>

namespace sb {

// The state's reader and writer: a member of World, to reach its privates.
struct World::Io {
  using PairT = Pair;

  // The broadphase as the file holds it (BRPH): the proxies' tight boxes
  // and whether each is in the tree, by handle.
  struct Proxies {
    Vec2 origin{0.0, 0.0};              // m
    std::vector<Vec2> lo, hi;            // m
    std::vector<std::uint8_t> in_tree;  // 0/1
  };
  template <class A>
  static void state(A& a, World& w, double& skin, Proxies& proxies, std::string& owner);
  template <std::size_t I = 0>
  static void emplace_law(World& w, std::size_t index);
  template <class R>
  static void validate(World& w, const R& r, double skin, const Proxies& proxies);
};

namespace {

constexpr char kMagic[8] = {'\x89', 'S', 'B', 'W', 'O', 'R', 'L', 'D'};
constexpr std::uint32_t kVersion = 5;  // 2: the raised-inertia factors in STEP; 3: rolling_friction's f_r_tangential in LAW;
                                       // 4: implicit_dashpots in SETT; 5: BRPH and PROF
constexpr std::size_t kHeaderBytes = 32;

std::uint64_t fnv1a(std::string_view bytes) {
  std::uint64_t h = 1469598103934665603ULL;
  for (const char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ULL;
  }
  return h;
}

template <class T>
struct IsVector : std::false_type {};
template <class T, class A>
struct IsVector<std::vector<T, A>> : std::true_type {};

template <class T, class U>
concept Is = std::same_as<std::remove_const_t<T>, U>;

// Writes fields in the order they are visited.
class Writer {
 public:
  static constexpr bool kReading = false;
  std::string bytes;

  void raw(std::uint64_t v, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) bytes.push_back(static_cast<char>((v >> (8 * i)) & 0xffu));
  }
  template <class T>
  void operator()(T& x);
  void begin(const char (&tag)[5]) {
    bytes.append(tag, 4);
    open_ = bytes.size();
    raw(0, 8);  // the length, patched by end()
  }
  void end() {
    const std::uint64_t n = bytes.size() - open_ - 8;
    for (std::size_t i = 0; i < 8; ++i) bytes[open_ + i] = static_cast<char>((n >> (8 * i)) & 0xffu);
  }

 private:
  std::size_t open_ = 0;
};

// Reads fields in the same order, never past the end of the section.
class Reader {
 public:
  static constexpr bool kReading = true;
  Reader(std::string_view data, const std::string& source) : data_(data), source_(source), end_(data.size()) {}

  [[noreturn]] void fail(const std::string& why) const { throw InputError(source_ + ": " + why); }
  std::uint64_t raw(std::size_t n) {
    if (end_ - pos_ < n)
      fail("section " + section_ + " ends early (at byte " + std::to_string(pos_) +
           "): written by another build of format version " + std::to_string(kVersion) + "?");
    std::uint64_t v = 0;
    for (std::size_t i = 0; i < n; ++i) v |= static_cast<std::uint64_t>(static_cast<unsigned char>(data_[pos_ + i])) << (8 * i);
    pos_ += n;
    return v;
  }
  template <class T>
  void operator()(T& x);
  void begin(const char (&tag)[5]) {
    section_ = "(header)";
    end_ = data_.size();
    if (end_ - pos_ < 12) fail(std::string("section ") + tag + " is missing: the data ends at byte " + std::to_string(pos_));
    const std::string_view found = data_.substr(pos_, 4);
    if (found != std::string_view(tag, 4))
      fail(std::string("section ") + tag + " expected at byte " + std::to_string(pos_) + ", found '" +
           std::string(found) + "'");
    pos_ += 4;
    const std::uint64_t n = raw(8);
    if (n > end_ - pos_) fail(std::string("section ") + tag + " claims " + std::to_string(n) + " bytes, " +
                              std::to_string(end_ - pos_) + " remain");
    section_ = tag;
    end_ = pos_ + n;
  }
  void end() {
    if (pos_ != end_)
      fail("section " + section_ + " has " + std::to_string(end_ - pos_) +
           " bytes more than this build reads: written by another build of format version " + std::to_string(kVersion) + "?");
    end_ = data_.size();
  }
  void finish() const {
    if (pos_ != data_.size()) fail(std::to_string(data_.size() - pos_) + " bytes after the last section");
  }
  std::size_t left() const { return end_ - pos_; }

 private:
  std::string_view data_;
  const std::string& source_;
  std::size_t pos_ = 0, end_ = 0;
  std::string section_ = "(header)";
};

template <class A, class... F>
void all(A& a, F&... f) {
  (a(f), ...);
}

// --- field lists (see the note at the top) ----------------------------------

template <class A, class T>
  requires std::is_empty_v<std::remove_const_t<T>>
void fields(A&, T&) {}  // empty law parts (NoRolling, LinearNormal::History)

template <class A, Is<WorldSettings> T>
void fields(A& a, T& s) {
  auto& [thickness, gravity, local_damping, skin, skin_ratio, dt, dt_safety, dt_interval, max_overlap_ratio,
         max_move_ratio, scale_damped_inertia, implicit_dashpots, threads] = s;
  all(a, thickness, gravity, local_damping, skin, skin_ratio, dt, dt_safety, dt_interval, max_overlap_ratio,
      max_move_ratio, scale_damped_inertia, implicit_dashpots, threads);
}

template <class A, Is<Bodies> T>
void fields(A& a, T& b) {
  auto& [pos, vel, angle, omega, force, moment, inv_mass, inv_inertia, fixed, mass, inertia, first_shape, shape_count,
         inv_radius2] = b;
  all(a, pos, vel, angle, omega, force, moment, inv_mass, inv_inertia, fixed, mass, inertia, first_shape, shape_count,
      inv_radius2);
}

template <class A, Is<Shapes> T>
void fields(A& a, T& s) {
  auto& [body, radius, offset, world_pos, material] = s;
  all(a, body, radius, offset, world_pos, material);
}

template <class A, Is<Walls> T>
void fields(A& a, T& w) {
  auto& [p0, p1, vel, force, stiffness, material, active] = w;
  all(a, p0, p1, vel, force, stiffness, material, active);
}

template <class A, Is<Bonds> T>
void fields(A& a, T& b) {
  auto& [i, j, kn, ks, normal_strength, shear_strength, fs, fn] = b;
  all(a, i, j, kn, ks, normal_strength, shear_strength, fs, fn);
}

template <class A, Is<StepWork> T>
void fields(A& a, T& w) {
  auto& [slip, roll, visc, damp, boundary, body, elastic, kinetic, first] = w;
  all(a, slip, roll, visc, damp, boundary, body, elastic, kinetic, first);
}

template <class A, Is<Loads> T>
void fields(A& a, T& l) {
  auto& [force, moment] = l;
  all(a, force, moment);
}

template <class A, Is<World::Io::PairT> T>
void fields(A& a, T& p) {
  auto& [i, j] = p;
  all(a, i, j);
}

template <class A, Is<PrevForces> T>
void fields(A& a, T& p) {
  auto& [damp, ext, reaction, damp_m, ext_m, reaction_m] = p;  // the checkpoint keeps the order below
  all(a, damp, damp_m, ext, ext_m, reaction, reaction_m);
}

// A law table and the composed law's Params and History (ContactLaw).
template <class A, class T>
  requires requires(T& t) { t.params; t.n_materials; }
void fields(A& a, T& t) {
  auto& [n_materials, params] = t;
  all(a, n_materials, params);
}
template <class A, class T>
  requires requires(T& t) { t.normal; t.tangential; t.rolling; }
void fields(A& a, T& p) {
  auto& [normal, tangential, rolling] = p;
  all(a, normal, tangential, rolling);
}

// The law parts (core/contact_law.h, core/rolling_laws.h) list their own
// members (Params::fields(), History::fields(), each with the same
// structured-binding tripwire).
template <class A, class T>
  requires requires(T& t) { t.fields(); }
void fields(A& a, T& t) {
  std::apply([&a](auto&... f) { all(a, f...); }, t.fields());
}

// --- the archives' one field function -------------------------------------

template <class T>
void Writer::operator()(T& x) {
  using U = std::remove_const_t<T>;
  if constexpr (std::is_same_v<U, bool>) {
    raw(x ? 1u : 0u, 1);
  } else if constexpr (std::is_integral_v<U>) {
    raw(static_cast<std::uint64_t>(static_cast<std::make_unsigned_t<U>>(x)), sizeof(U));
  } else if constexpr (std::is_same_v<U, double>) {
    raw(std::bit_cast<std::uint64_t>(x), 8);
  } else if constexpr (std::is_same_v<U, Vec2>) {
    raw(std::bit_cast<std::uint64_t>(x.x()), 8);
    raw(std::bit_cast<std::uint64_t>(x.y()), 8);
  } else if constexpr (std::is_same_v<U, std::string>) {
    raw(x.size(), 8);
    bytes += x;
  } else if constexpr (IsVector<U>::value) {
    raw(x.size(), 8);
    for (auto& e : x) (*this)(e);
  } else {
    fields(*this, x);
  }
}

template <class T>
void Reader::operator()(T& x) {
  if constexpr (std::is_same_v<T, bool>) {
    const std::uint64_t v = raw(1);
    if (v > 1) fail("section " + section_ + ": a flag holds " + std::to_string(v) + ", not 0 or 1");
    x = v == 1;
  } else if constexpr (std::is_integral_v<T>) {
    x = static_cast<T>(static_cast<std::make_unsigned_t<T>>(raw(sizeof(T))));
  } else if constexpr (std::is_same_v<T, double>) {
    x = std::bit_cast<double>(raw(8));
  } else if constexpr (std::is_same_v<T, Vec2>) {
    x.x() = std::bit_cast<double>(raw(8));
    x.y() = std::bit_cast<double>(raw(8));
  } else if constexpr (std::is_same_v<T, std::string>) {
    const std::uint64_t n = raw(8);
    if (n > left()) fail("section " + section_ + ": a text of " + std::to_string(n) + " bytes does not fit");
    x.resize(n);
    for (char& c : x) c = static_cast<char>(raw(1));
  } else if constexpr (IsVector<T>::value) {
    // Every element takes at least a byte (the empty histories are never
    // vectors of their own), so a count beyond the section is corrupt and
    // never reaches the allocator.
    const std::uint64_t n = raw(8);
    if (n > left()) fail("section " + section_ + ": a count of " + std::to_string(n) + " elements does not fit");
    x.resize(static_cast<std::size_t>(n));
    for (auto& e : x) (*this)(e);
  } else {
    fields(*this, x);
  }
}

template <class... V>
bool sizes_are(std::size_t n, const V&... v) {
  return ((v.size() == n) && ...);
}

}  // namespace

// --- the state, visited in file order by the writer and the reader ----------

template <class A>
void World::Io::state(A& a, World& w, double& skin, Proxies& proxies, std::string& owner) {
  a.begin("SETT");
  a(w.settings_);
  a.end();
  a.begin("BODY");
  a(w.bodies_);
  a.end();
  a.begin("SHAP");
  a(w.shapes_);
  a.end();
  a.begin("WALL");
  a(w.walls_);
  a.end();
  a.begin("BOND");
  a(w.bonds_);
  a.end();

  a.begin("LAW ");
  auto law = static_cast<std::uint32_t>(w.law_.index());
  a(law);
  if constexpr (A::kReading) {
    if (law >= std::variant_size_v<AnyLawTable>)
      a.fail("unknown contact law " + std::to_string(law) + " (this build knows " +
             std::to_string(std::variant_size_v<AnyLawTable>) + ")");
    emplace_law(w, law);  // and the matching (empty) histories
  }
  std::visit([&a](auto& t) { a(t); }, w.law_);
  a.end();

  a.begin("PAIR");
  a(w.pp_);
  a(w.pw_);
  std::visit(
      [&a](auto& h) {
        a(h.pp);
        a(h.pw);
      },
      w.hist_);
  a.end();

  a.begin("EXCL");
  a(w.manual_excluded_);
  a.end();

  a.begin("STEP");
  all(a, w.initialized_, w.plain_, w.shapes_dirty_, w.record_next_, w.dt_, w.dt_crit_, w.time_, w.step_, skin);
  all(a, w.inertia_raised_, w.inv_mass_factor_, w.inv_inertia_factor_);
  a.end();

  a.begin("BRPH");
  all(a, proxies.origin, proxies.lo, proxies.hi, proxies.in_tree, w.proxy_owner_, w.shape_proxy_, w.wall_proxy_,
      w.moved_, w.need_compact_, w.added_since_compact_);
  a.end();

  // The profile's counts (not its seconds): the summary reports per-step
  // figures from them (biaxial_shear.cpp, "implicit_dashpots").
  a.begin("PROF");
  all(a, w.profile_.steps, w.profile_.proxies_moved, w.profile_.pairs_added, w.profile_.compactions,
      w.profile_.dashpot_iterations, w.profile_.dashpot_rows, w.profile_.dashpot_rows_held, w.profile_.dashpot_passes);
  a.end();

  a.begin("WORK");
  w.work_.checkpoint_fields([&a](auto&... f) { all(a, f...); });
  a.end();

  a.begin("LOAD");
  a(w.loads_);
  a.end();

  a.begin("OWNR");
  a(owner);
  a.end();
}

template <std::size_t I>
void World::Io::emplace_law(World& w, std::size_t index) {
  if constexpr (I < std::variant_size_v<AnyLawTable>) {
    if (index != I) return emplace_law<I + 1>(w, index);
    using Law = typename std::variant_alternative_t<I, AnyLawTable>::LawType;
    w.law_.template emplace<I>();
    w.hist_ = Histories<Law>{};
  }
}

// What a file that passed its checksum may still get wrong (a writer bug,
// a hand-made file): every index the step follows must be in range.
template <class R>
void World::Io::validate(World& w, const R& r, double skin, const Proxies& px) {
  auto bad = [&r](const std::string& why) { r.fail("inconsistent state: " + why); };
  try {
    World probe(w.settings_);
  } catch (const InputError& e) {
    bad(std::string("settings: ") + e.what());
  }
  const Bodies& b = w.bodies_;
  const Shapes& s = w.shapes_;
  const std::size_t nb = b.pos.size(), ns = s.body.size(), nw = w.walls_.p0.size(), nbond = w.bonds_.a.size();
  if (!sizes_are(nb, b.vel, b.angle, b.omega, b.force, b.moment, b.inv_mass, b.inv_inertia, b.fixed, b.mass, b.inertia,
                 b.first_shape, b.shape_count, b.inv_radius2))
    bad("the body arrays differ in length");
  if (!sizes_are(ns, s.radius, s.offset, s.world_pos, s.material)) bad("the shape arrays differ in length");
  const Walls& wl = w.walls_;
  if (!sizes_are(nw, wl.p1, wl.vel, wl.force, wl.stiffness, wl.material, wl.active)) bad("the wall arrays differ in length");
  const Bonds& bd = w.bonds_;
  if (!sizes_are(nbond, bd.b, bd.kn, bd.ks, bd.normal_strength, bd.shear_strength, bd.fs, bd.fn))
    bad("the bond arrays differ in length");
  auto shape_ok = [ns](Index i) { return i >= 0 && static_cast<std::size_t>(i) < ns; };
  for (std::size_t i = 0; i < ns; ++i) {
    if (s.body[i] < 0 || static_cast<std::size_t>(s.body[i]) >= nb) bad("shape " + std::to_string(i) + ": body out of range");
    if (w.plain_ && (s.body[i] != static_cast<Index>(i) || !s.offset[i].isZero()))
      bad("flagged plain (one centred disc per body) but shape " + std::to_string(i) + " is not");
  }
  for (std::size_t i = 0; i < nb; ++i) {
    if (b.fixed[i] > kDofAll) bad("body " + std::to_string(i) + ": fixed is not a DOF mask");
    const Index first = b.first_shape[i], count = b.shape_count[i];
    if (count < 0 || (count > 0 && (!shape_ok(first) || static_cast<std::size_t>(first) + static_cast<std::size_t>(count) > ns)))
      bad("body " + std::to_string(i) + ": shapes out of range");
    for (Index k = first; count > 0 && k < first + count; ++k)
      if (s.body[static_cast<std::size_t>(k)] != static_cast<Index>(i))
        bad("body " + std::to_string(i) + ": shape " + std::to_string(k) + " belongs to another body");
  }
  if (w.inertia_raised_ && !sizes_are(nb, w.inv_mass_factor_, w.inv_inertia_factor_))
    bad("the raised-inertia factors are not one per body");
  for (std::size_t i = 0; i < w.inv_mass_factor_.size(); ++i)
    if (!(w.inv_mass_factor_[i] > 0.0 && w.inv_mass_factor_[i] <= 1.0)) bad("a raised-mass factor is not in (0, 1]");
  for (std::size_t i = 0; i < w.inv_inertia_factor_.size(); ++i)
    if (!(w.inv_inertia_factor_[i] > 0.0 && w.inv_inertia_factor_[i] <= 1.0))
      bad("a raised-inertia factor is not in (0, 1]");
  for (std::size_t i = 0; i < nw; ++i)
    if (wl.active[i] > 1) bad("wall " + std::to_string(i) + ": active is not 0 or 1");
  for (std::size_t k = 0; k < nbond; ++k)
    if (!shape_ok(bd.a[k]) || !shape_ok(bd.b[k]) || bd.a[k] == bd.b[k]) bad("bond " + std::to_string(k) + ": shapes out of range");
  std::visit(
      [&](auto& t) {
        if (t.n_materials < 1 || t.n_materials > 65536 ||
            t.params.size() != static_cast<std::size_t>(t.n_materials) * static_cast<std::size_t>(t.n_materials))
          bad("the contact table does not hold n_materials^2 entries");
        try {
          sb::validate(t);
        } catch (const InputError& e) {
          bad(e.what());
        }
        // initialize() checks the materials at the first step; a restored
        // initialized world never runs it again.
        if (w.initialized_) {
          for (std::size_t i = 0; i < ns; ++i)
            if (s.material[i] >= t.n_materials) bad("shape " + std::to_string(i) + ": material not in the contact table");
          for (std::size_t i = 0; i < nw; ++i)
            if (wl.material[i] >= t.n_materials) bad("wall " + std::to_string(i) + ": material not in the contact table");
        }
      },
      w.law_);
  for (const Pair& p : w.pp_)
    if (!shape_ok(p.a) || !shape_ok(p.b) || p.a >= p.b) bad("a particle pair refers to shapes out of range");
  for (const Pair& p : w.pw_)
    if (p.a < 0 || static_cast<std::size_t>(p.a) >= nw || !shape_ok(p.b)) bad("a wall pair refers to a wall or shape out of range");
  std::visit(
      [&](auto& h) {
        if (h.pp.size() != w.pp_.size() || h.pw.size() != w.pw_.size()) bad("contact histories and pairs differ in number");
      },
      w.hist_);
  if (!w.initialized_ && (!w.pp_.empty() || !w.pw_.empty())) bad("pairs listed before the first step");
  for (const std::uint64_t key : w.manual_excluded_)
    if ((key & 0xffffffffu) >= ns || (key >> 32) >= ns) bad("an excluded pair refers to shapes out of range");
  if (!(w.loads_.force.empty() || w.loads_.force.size() == nb) || w.loads_.force.size() != w.loads_.moment.size())
    bad("the loads do not match the bodies");
  if (const char* why = w.work_.mismatch(nb, nw)) bad(why);
  if (w.initialized_ && !(w.dt_ > 0.0 && std::isfinite(w.dt_) && skin > 0.0 && std::isfinite(skin)))
    bad("a running world needs dt > 0 and a broadphase skin > 0");
  // The broadphase: one proxy per shape and per wall, each owned by what
  // points at it, boxes finite; none before the first step.
  const std::size_t np = px.lo.size();
  if (!w.initialized_ && (np != 0 || !w.proxy_owner_.empty() || !w.moved_.empty()))
    bad("broadphase proxies listed before the first step");
  if (w.initialized_) {
    if (!sizes_are(np, px.hi, px.in_tree, w.proxy_owner_) || w.shape_proxy_.size() != ns || w.wall_proxy_.size() != nw)
      bad("the broadphase proxies do not match the shapes and walls");
    auto handle_ok = [np](Index h) { return h >= 0 && static_cast<std::size_t>(h) < np; };
    for (std::size_t i = 0; i < ns; ++i) {
      if (!handle_ok(w.shape_proxy_[i]) || w.proxy_owner_[static_cast<std::size_t>(w.shape_proxy_[i])] != static_cast<Index>(i))
        bad("shape " + std::to_string(i) + ": its broadphase proxy is out of range or not its own");
      if (!px.in_tree[static_cast<std::size_t>(w.shape_proxy_[i])]) bad("shape " + std::to_string(i) + ": its proxy is not in the tree");
    }
    for (std::size_t i = 0; i < nw; ++i) {
      if (!handle_ok(w.wall_proxy_[i]) ||
          w.proxy_owner_[static_cast<std::size_t>(w.wall_proxy_[i])] != -static_cast<Index>(i) - 1)
        bad("wall " + std::to_string(i) + ": its broadphase proxy is out of range or not its own");
      // An active wall's proxy is in the tree, a disabled wall's is not
      // (the step moves the first and never the second).
      if ((px.in_tree[static_cast<std::size_t>(w.wall_proxy_[i])] != 0) != (wl.active[i] != 0))
        bad("wall " + std::to_string(i) + ": active, but its proxy is out of the tree (or the other way round)");
    }
    for (std::size_t h = 0; h < np; ++h) {
      if (px.in_tree[h] > 1) bad("proxy " + std::to_string(h) + ": in_tree is not 0 or 1");
      if (!(px.lo[h].allFinite() && px.hi[h].allFinite() && (px.lo[h].array() <= px.hi[h].array()).all()))
        bad("proxy " + std::to_string(h) + ": its box is not finite or not ordered");
    }
    for (const Index h : w.moved_)
      if (!handle_ok(h)) bad("a moved proxy is out of range");
  }
}

// --- the public functions ------------------------------------------------------

void World::save(std::ostream& out, std::string_view owner_data) {
  Writer a;
  double skin = bp_ ? bp_->skin() : 0.0;
  Io::Proxies proxies;
  if (bp_) {
    proxies.origin = bp_->origin();
    for (Index h = 0; h < bp_->size(); ++h) {
      proxies.lo.push_back(bp_->tight_box(h).lo);
      proxies.hi.push_back(bp_->tight_box(h).hi);
      proxies.in_tree.push_back(bp_->in_tree(h) ? 1 : 0);
    }
  }
  // The profile's counts go into the file; the seconds are this process's.
  std::string owner(owner_data);
  Io::state(a, *this, skin, proxies, owner);
  Writer head;
  head.bytes.append(kMagic, sizeof kMagic);
  head.raw(kVersion, 4);
  head.raw(0, 4);
  head.raw(a.bytes.size(), 8);
  head.raw(fnv1a(a.bytes), 8);
  out.write(head.bytes.data(), static_cast<std::streamsize>(head.bytes.size()));
  out.write(a.bytes.data(), static_cast<std::streamsize>(a.bytes.size()));
  if (!out) throw std::runtime_error("World::save: the output stream failed");
}

std::string World::restore(std::istream& in, const std::string& source) {
  auto fail = [&source](const std::string& why) -> void { throw InputError(source + ": " + why); };
  char head[kHeaderBytes];
  in.read(head, kHeaderBytes);
  const auto got_head = static_cast<std::size_t>(in.gcount());
  if (got_head == 0) fail("empty: no world state to restore");
  if (got_head >= sizeof kMagic && std::memcmp(head, kMagic, sizeof kMagic) != 0)
    fail("not a shearband world state (its first bytes are not the magic of World::save)");
  if (got_head < kHeaderBytes) fail("truncated: the file ends inside the header (" + std::to_string(got_head) + " bytes)");
  auto field = [&head](std::size_t at, std::size_t n) {
    std::uint64_t v = 0;
    for (std::size_t i = 0; i < n; ++i) v |= static_cast<std::uint64_t>(static_cast<unsigned char>(head[at + i])) << (8 * i);
    return v;
  };
  const std::uint64_t version = field(8, 4), flags = field(12, 4), size = field(16, 8), checksum = field(24, 8);
  if (version != kVersion)
    fail("format version " + std::to_string(version) + "; this build reads version " + std::to_string(kVersion));
  if (flags != 0) fail("unknown header flags " + std::to_string(flags));
  // Read what the header promises in pieces, so that a corrupt size cannot
  // ask for more memory than the file holds.
  std::string payload;
  while (payload.size() < size && in) {
    const std::size_t chunk = static_cast<std::size_t>(std::min<std::uint64_t>(size - payload.size(), 1u << 20));
    const std::size_t at = payload.size();
    payload.resize(at + chunk);
    in.read(payload.data() + at, static_cast<std::streamsize>(chunk));
    payload.resize(at + static_cast<std::size_t>(in.gcount()));
  }
  if (payload.size() < size)
    fail("truncated: the header promises " + std::to_string(size) + " bytes of state, the file holds " +
         std::to_string(payload.size()));
  if (fnv1a(payload) != checksum) fail("corrupted: the checksum of the state does not match its header");

  // Checked: from here on the world is replaced (a later error leaves it
  // half-filled, to be discarded).
  Reader r(payload, source);
  double skin = 0.0;
  Io::Proxies proxies;
  std::string owner;
  profile_.reset();
  Io::state(r, *this, skin, proxies, owner);
  r.finish();
  Io::validate(*this, r, skin, proxies);

  excluded_ = PairSet{};
  if (!bonds_.a.empty() || !manual_excluded_.empty()) {
    excluded_.reset(bonds_.a.size() + manual_excluded_.size());
    for (std::size_t k = 0; k < bonds_.a.size(); ++k) excluded_.insert(pair_key(bonds_.a[k], bonds_.b[k]));
    for (const std::uint64_t key : manual_excluded_) excluded_.insert(key);
  }
  records_.clear();
  recorded_step_ = -1;
  dissipation_.clear();
  bp_.reset();
  pair_set_ = PairSet{};
  if (initialized_) restore_broadphase(skin, proxies.origin, proxies.lo, proxies.hi, proxies.in_tree);
  return owner;
}

}  // namespace sb
