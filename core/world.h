// The World: bodies, shapes, walls, contacts and the time step.
//
// World::step() runs named phases in a fixed order (DESIGN.md "One time
// step"), each timed into StepProfile under the same name:
//   update_shapes      clump pebble positions from their bodies
//   update_broadphase  re-insert proxies whose tight box left its fat box;
//                      query them; new candidate pairs join the pair lists
//   contact_forces     one pass over the pairs: geometry, law, scatter
//   apply_loads        gravity and the load hooks of later issues
//   integrate          local damping, leapfrog update, walls move
//   boundary_control   servo / strain-rate controllers (cases/ sets them)
//   observe            energy and accumulators, only when attached
// Nothing in step() allocates once the pair lists have reached their
// working size (they grow amortised, like any vector, when contacts grow).
#pragma once

#include "core/bodies.h"
#include "core/bonds.h"
#include "core/broadphase.h"
#include "core/contact_law.h"
#include "core/laws.h"
#include "core/pair_set.h"
#include "core/profile.h"
#include "core/walls.h"

#include <functional>
#include <iosfwd>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace sb {

struct WorldSettings {
  double thickness = 1.0;          // m, disc thickness t (PFC2D convention)
  Vec2 gravity{0.0, 0.0};          // m/s^2
  double local_damping = 0.0;      // PFC2D non-viscous damping coefficient alpha, [0, 1)
  double skin = 0.0;               // m, broadphase margin; 0: skin_ratio * smallest radius
  double skin_ratio = 0.1;         // of the smallest radius, when skin = 0
  double dt = 0.0;                 // s, fixed step; 0: automatic (dt_safety * critical step)
  double dt_safety = 0.5;          // (0, 1]
  int dt_interval = 100;           // steps between re-estimates of the critical step
  double max_overlap_ratio = 0.5;  // overlap / smaller radius at which the run stops
  double max_move_ratio = 0.25;    // displacement per step / radius at which the run stops
  int threads = 1;                 // OpenMP threads for the contact and integration loops (results
                                   // differ from one thread's by round-off, are repeatable for a given count)
};

// One touching contact as analysis and output see it.
struct ContactRecord {
  Index a = -1;  // shape index, or -(wall + 1) for a wall
  Index b = -1;  // shape index
  Vec2 point{0.0, 0.0};   // m, contact point (middle of the overlap)
  Vec2 normal{1.0, 0.0};  // unit, from a to b
  double overlap = 0.0;   // m
  double fn = 0.0;        // N, on b along normal (compression > 0)
  double ft = 0.0;        // N, on b along perp(normal)
  double m = 0.0;         // N m, rolling moment on b
  bool sliding = false;
  Vec2 branch{0.0, 0.0};  // m, centroid of a's body to centroid of b's body (0 for a wall)
};

// Energy of the last step, filled only while World::track_work(true) (the
// energy ledger, core/energy_ledger.h, sums these over steps).
//
// Time bookkeeping of the leapfrog: step n evaluates forces F_n at x_n and
// moves the state to x_{n+1}, v_{n+1/2}. Every work term of step n is the
// trapezoidal work over the interval [x_{n-1}, x_n] (mean of the forces at
// n-1 and n times the displacement v_{n-1/2} dt), and the kinetic energy is
// K_n = sum m v_{n-1/2} . v_{n+1/2} / 2. With these, for linear springs,
// K_n - K_{n-1} equals the work of all forces over the interval exactly, so
// the balance closes to round-off when contacts neither form nor break.
struct StepWork {
  double slip = 0.0;      // J, sliding dissipation (001 Eq. 7)
  double roll = 0.0;      // J, plastic rolling dissipation (001 Eq. 8)
  double visc = 0.0;      // J, dashpots
  double damp = 0.0;      // J, local (non-viscous) damping
  double boundary = 0.0;  // J, work done on the grains by walls, kinematic bodies and external loads
  double body = 0.0;      // J, work of gravity
  double elastic = 0.0;   // J, energy stored in the contact springs at x_n
  double kinetic = 0.0;   // J, K_n (free degrees of freedom only)
  bool first = true;      // the first tracked step: no interval yet, the terms above are 0 but elastic/kinetic
};

// One contact's dissipation in a step (for dissipation maps, 001 §4.3-4.4).
struct ContactDissipation {
  Vec2 point{0.0, 0.0};    // m, contact point
  Vec2 tangent{0.0, 0.0};  // unit, perp(normal)
  double slip = 0.0;       // J
  double roll = 0.0;       // J
};

// External loads of the step (apply_loads): set by the load hook, zeroed
// before it runs, added to the bodies' force and moment.
struct Loads {
  std::vector<Vec2> force;     // N, world frame, per body
  std::vector<double> moment;  // N m, CCW+, per body
};

class World {
 public:
  explicit World(const WorldSettings& settings = {});
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  // --- building (InputError on invalid values) -------------------------
  Index add_body(const BodyDef& def);
  Index add_shape(const ShapeDef& def);
  Index add_disc(const DiscDef& def);  // returns the body index (== its shape index in a disc-only scene)
  Index add_wall(const WallDef& def);
  // Take a wall out of the scene (side walls replaced by membranes); its
  // index stays valid, it no longer touches anything.
  void disable_wall(Index wall);
  void set_law(AnyLawTable table);
  // Local damping between stages (e.g. stronger while preparing).
  void set_local_damping(double alpha) {
    if (!(alpha >= 0.0 && alpha < 1.0)) throw InputError("local_damping must be in [0, 1)");
    settings_.local_damping = alpha;
  }
  // Change parameters between stages (e.g. friction 0.1 while consolidating,
  // 0.5 for shearing, 001 §3); the law type must stay the same, contact
  // histories are kept.
  void update_law(AnyLawTable table);
  // Exclude contacts between two shapes (bonded neighbours).
  void exclude_pair(Index shape_a, Index shape_b);
  // Bond two shapes (their contact is excluded while the bond holds).
  Index add_bond(const BondDef& def);

  // --- running -----------------------------------------------------------
  void step();
  // After positions or angles were set by hand between steps: bring the
  // shapes' world positions up to date (step() keeps them current itself).
  void sync_shapes() { update_shapes(); }
  void run(std::int64_t steps) {
    for (std::int64_t i = 0; i < steps; ++i) step();
  }
  // Energy bookkeeping of the step (StepWork): off by default, costs nothing then.
  void track_work(bool on) {
    if (on && !track_work_) {  // the next step is a first step again
      work_ = StepWork{};
      work_started_ = false;
    }
    track_work_ = on;
  }
  const StepWork& step_work() const { return work_; }
  // The elastic energy of the contact springs (StepWork::elastic) is a
  // state, needed only where it is read, and costs about a quarter of the
  // bookkeeping. Every step by default; with every_step = false only on the
  // first tracked step and on steps after measure_elastic_next_step(), and
  // step_work().elastic keeps the last measured value in between (so an
  // EnergyLedger balances exactly on the measured steps only).
  void elastic_energy_every_step(bool every_step) { elastic_every_ = every_step; }
  void measure_elastic_next_step() { elastic_next_ = true; }
  // The apply_loads phase: called once per step after the contact forces,
  // it sets external forces and moments in loads() (membrane pressure, a
  // prescribed moment, ...); they are added to the bodies and their work is
  // counted as boundary work. Gravity is built in.
  void set_loads(std::function<void(World&)> l) { load_hook_ = std::move(l); }
  Loads& loads() { return loads_; }
  const Loads& loads() const { return loads_; }
  // Called once per tracked step with the contacts that dissipated.
  void set_dissipation_observer(std::function<void(const std::vector<ContactDissipation>&)> o) {
    dissipation_observer_ = std::move(o);
  }
  // The boundary_control phase: called once per step after integrate.
  void set_controller(std::function<void(World&)> c) { controller_ = std::move(c); }
  // Change a disc's radius (radius expansion during sample preparation);
  // its mass and inertia follow from the density.
  void set_disc_radius(Index body, double radius, double density);
  // Scale a body's shapes about its centroid (radii and offsets by factor,
  // mass by factor^2, inertia by factor^4: density kept). Radius expansion
  // of clumps.
  void scale_body(Index body, double factor);
  // Record the forces of the next step's contacts for recorded_contacts().
  void record_contacts_next_step() { record_next_ = true; }

  // --- state -------------------------------------------------------------
  const Bodies& bodies() const { return bodies_; }
  Bodies& bodies() { return bodies_; }  // velocities of fixed DOFs, test set-ups
  const Shapes& shapes() const { return shapes_; }
  const Bonds& bonds() const { return bonds_; }
  const Walls& walls() const { return walls_; }
  Walls& walls() { return walls_; }  // wall velocities are set by controllers
  const WorldSettings& settings() const { return settings_; }
  const AnyLawTable& law() const { return law_; }

  double dt() const { return dt_; }
  double time() const { return time_; }
  std::int64_t step_index() const { return step_; }
  double critical_dt() const { return dt_crit_; }  // s, last estimate (without the safety factor)
  const StepProfile& profile() const { return profile_; }
  StepProfile& profile() { return profile_; }

  // Touching contacts with their forces, as evaluated in the last step run
  // after record_contacts_next_step() (the geometry is that of the start of
  // that step). recorded_step() is the index of that step, -1 if none.
  const std::vector<ContactRecord>& recorded_contacts() const { return records_; }
  std::int64_t recorded_step() const { return recorded_step_; }
  struct ContactCounts {
    Index particle_particle = 0;
    Index particle_wall = 0;
  };
  ContactCounts count_contacts() const;
  Index candidate_pairs() const { return static_cast<Index>(pp_.size() + pw_.size()); }
  double kinetic_energy() const;  // J, from the stored (half-step) velocities
  double elastic_energy() const;  // J, springs of touching contacts

  // Re-estimate the critical time step now (also done every dt_interval steps).
  double estimate_critical_dt();

  // --- checkpoints (core/world_io.cpp; the file format is described there) --
  // save() writes the whole state: settings, bodies, shapes, walls, bonds,
  // the law table, the candidate pairs with their contact histories, the
  // exclusions, time, step, dt, the energy bookkeeping and `owner_data`
  // (bytes the owner keeps beside the world, e.g. a test protocol's state).
  // The controller, the load hook and the observers are code, not state:
  // the owner installs them again on the restored world.
  //
  // Bit for bit: the order of the pair list (round-off of the force sums)
  // and the moments proxies leave their fat boxes depend on the history of
  // the Box2D tree, which a file cannot hold. So save() first rebuilds this
  // world's broadphase from the current state, exactly as restore() builds
  // the copy's (rebuild_broadphase()); from there both continue bit for bit.
  // Contacts and their histories are kept; the rebuild changes no force.
  void save(std::ostream& out, std::string_view owner_data = {});
  // Replace this world's state (settings included) by one written by
  // save(); installed hooks stay. Returns the owner data. InputError naming
  // `source` and the problem (not a state file, another format version,
  // truncated, corrupted, inconsistent); the header and the checksum are
  // checked before anything is changed.
  std::string restore(std::istream& in, const std::string& source = "world state");
  // The rebuild save() does, alone: a run resumed from a state calls it
  // where the run that wrote the state saved, to follow it bit for bit.
  void rebuild_broadphase();
  struct Io;  // the reader and writer (world_io.cpp), a member to reach the state

 private:
  struct Pair {
    Index a, b;  // shapes (a < b), or (wall, shape) in the wall list
  };
  template <class Law>
  struct Histories {
    std::vector<typename Law::History> pp, pw;
  };
  template <class V>
  struct HistoriesOf;
  template <class... L>
  struct HistoriesOf<std::variant<LawTable<L>...>> {
    using type = std::variant<Histories<L>...>;
  };
  using AnyHistories = typename HistoriesOf<AnyLawTable>::type;
  // Per-body forces of the previous tracked step (trapezoidal work).
  struct PrevForces {
    Vec2 damp{0.0, 0.0};
    double damp_m = 0.0;
    Vec2 ext{0.0, 0.0};
    double ext_m = 0.0;
    Vec2 reaction{0.0, 0.0};  // contact force on a kinematic (fixed-DOF) body
    double reaction_m = 0.0;
  };

  void initialize();
  void build_broadphase(double skin);
  void update_shapes();
  void update_broadphase();
  void add_candidate(Index proxy_a, Index proxy_b);
  void compact_pairs();
  void contact_forces();
  // A contiguous range of the particle pairs and where its results go (the
  // bodies' arrays, or one thread's buffers).
  struct ContactChunk {
    std::size_t k0 = 0, k1 = 0;
    Vec2* force = nullptr;
    double* moment = nullptr;
    std::vector<ContactRecord>* records = nullptr;        // when recording
    std::vector<ContactDissipation>* dissipation = nullptr;  // when observed
    ContactWork work;
    Index bad_a = -1, bad_b = -1;  // the first contact overlapping too much
    double bad_overlap = 0.0, bad_radius = 0.0;
    void fail(Index a, Index b, double ov, double r) {
      bad_a = a;
      bad_b = b;
      bad_overlap = ov;
      bad_radius = r;
    }
  };
  template <class Law, bool kPlain, bool kWork, bool kRecord>
  void particle_contacts(const LawTable<Law>& table, std::vector<typename Law::History>& hist,
                         ContactChunk& chunk) const;
  template <class F>
  void particle_pass(F&& chunk_of, bool record, bool work);
  int threads_for(std::size_t items) const;
  template <class Law, bool kWork, bool kRecord>
  void wall_contacts(const LawTable<Law>& table, std::vector<typename Law::History>& hist);
  void bond_forces();
  void apply_loads();
  void wall_work();
  void integrate();
  template <bool kDamp, bool kWork>
  void integrate_bodies();
  struct IntegratePartial {
    double finite_sum = 0.0, worst_move = 0.0;
    double kinetic = 0.0, damp_work = 0.0, body_work = 0.0, boundary = 0.0;
  };
  template <bool kDamp, bool kWork>
  void integrate_range(std::size_t i0, std::size_t i1, IntegratePartial& p);
  void check_time_step();
  void check_energy();
  [[noreturn]] void fail_overlap(Index a, Index b, double overlap, double r) const;
  Aabb shape_box(Index s) const;
  Aabb wall_box(Index w) const;

  WorldSettings settings_;
  Bodies bodies_;
  Shapes shapes_;
  Walls walls_;
  Bonds bonds_;
  AnyLawTable law_;
  AnyHistories hist_;

  // Broadphase: handles of shapes and walls, and the pair lists.
  std::unique_ptr<Broadphase> bp_;
  std::vector<Index> shape_proxy_, wall_proxy_;
  std::vector<Index> proxy_owner_;  // handle -> shape index, or -(wall + 1)
  std::vector<Index> moved_;        // handles re-inserted this step
  std::vector<Index> query_buf_;
  std::vector<Pair> pp_, pw_;
  PairSet pair_set_;                // keys of all pairs (handles)
  PairSet excluded_;                // shape pairs never to become contacts: bonded, or excluded by hand
  std::vector<std::uint64_t> manual_excluded_;
  bool need_compact_ = false;
  bool shapes_dirty_ = false;       // shape offsets changed since the last update_shapes
  std::size_t added_since_compact_ = 0;

  // Contacts recorded at the last recording step.
  std::vector<ContactRecord> records_;
  bool record_next_ = false;
  std::int64_t recorded_step_ = -1;

  std::function<void(World&)> load_hook_;
  std::function<void(World&)> controller_;
  std::function<void(const std::vector<ContactDissipation>&)> dissipation_observer_;
  Loads loads_;
  std::vector<ContactDissipation> dissipation_;
  std::vector<PrevForces> prev_;
  std::vector<Vec2> prev_wall_force_, prev_wall_vel_;
  // Per-thread buffers of the threaded loops (empty with one thread).
  std::vector<std::vector<Vec2>> thread_force_;
  std::vector<std::vector<double>> thread_moment_;
  std::vector<std::vector<ContactRecord>> thread_records_;
  std::vector<std::vector<ContactDissipation>> thread_dissipation_;
  std::vector<ContactChunk> chunks_;
  double prev_dt_ = 0.0;
  double energy_in_ = 0.0;  // J, initial energy plus input work since tracking began
  bool initialized_ = false;
  bool plain_ = true;      // every body is one centred disc: shape i belongs to body i
  bool track_work_ = false;
  bool elastic_every_ = true, elastic_next_ = false;
  bool elastic_now_ = true;  // this step sums StepWork::elastic
  bool work_started_ = false;
  StepWork work_;
  double dt_ = 0.0;        // s
  double dt_crit_ = 0.0;   // s
  double time_ = 0.0;      // s
  std::int64_t step_ = 0;
  StepProfile profile_;
};

}  // namespace sb
