// The World: bodies, shapes, walls, contacts and the time step.
//
// World::step() (world_step.cpp) runs named phases in this order, each
// timed into StepProfile under the same name (README.md "Design: One time step"):
//   initialize         first step only: materials checked, shapes placed,
//                      the broadphase built, no contact starting deeper
//                      than max_overlap_ratio (InputError), the first time
//                      step chosen
//   update_shapes      only when shapes changed between steps (scale_body):
//                      pebble positions from their bodies
//   update_broadphase  re-insert proxies whose tight box left its fat box;
//                      query them; new candidate pairs join the pair lists;
//                      compact the lists when many were added (drop
//                      the pairs that can no longer touch, merge the new
//                      ones into memory order)
//   contact_forces     one pass over the pairs: geometry, law, scatter
//   bond_forces        only with bonds: bond law, broken bonds removed
//   apply_loads        gravity and the load hook (membrane pressure, ...)
//   implicit_dashpots  only with WorldSettings::implicit_dashpots and a law
//                      with a moment dashpot: those dashpots' moments solved
//                      for with the step's new rates (world_dashpots.cpp)
//   wall_work          only while tracking work: the walls' boundary work
//   integrate          local damping, leapfrog update, walls move; each
//                      range of bodies then places its shapes (pebble
//                      positions, update_shapes(b0, b1)) in the same loop,
//                      so that shapes are current between steps
//   observe            only while tracking work: the dissipation observer,
//                      then the energy check
//                      (here step_index() and time() advance)
//   boundary_control   only with a controller: servo / strain-rate
//                      controllers set wall velocities for the next step
//   check_time_step    every dt_interval steps: re-estimate the critical step
// What the step does is decided once at its start, in a StepContext handed
// to the phases that branch on it (recording, energy tracking, stored
// energy, dissipation list, damping, implicit dashpots).
//
// Allocation: after the first step, a step allocates nothing on the heap
// (tests/test_step_alloc.cpp counts operator new over steps of a packing
// at rest with every optional part on, one thread and two), except
//   - when the lists grow: candidate pairs and their histories, the pair
//     key set, the moved-proxy and query lists, the recorded contacts, the
//     dissipation list (amortised, like any vector: only when a step needs
//     more than any step before it);
//   - compact_pairs (world_broadphase.cpp): the pairs added since the last
//     compaction, sorted and merged into the lists in place, when more were
//     added than 1/kCompactFraction of the list, or exclusions changed
//     between steps (exclude_pair, add_bond);
//   - the first step after bodies, shapes or walls were added, after a
//     change of thread count or track_work(true): the arrays sized per body,
//     wall or thread grow;
//   - Box2D's tree, when a proxy moves and its node pool is full (a move
//     frees a node for each it takes: only while the tree grows; Box2D's
//     own malloc, which the test does not count);
//   - the hooks (load hook, controller, observers): whatever they do; and
//     an error's message.
// Buffers refilled every step or every dt_interval steps (the loads, the
// per-chunk wall sums, the integrator's partial sums, the walls'
// previous force and velocity, the time-step estimate's per-body sums, the
// exclusion set rebuilt when a bond breaks) are assigned in place:
// vector::assign and copy assignment reuse storage that is large enough.
#pragma once

#include "core/bodies.h"
#include "core/bonds.h"
#include "core/broadphase.h"
#include "core/chunk_queue.h"
#include "core/contact_law.h"
#include "core/laws.h"
#include "core/pair_set.h"
#include "core/profile.h"
#include "core/walls.h"
#include "core/work_tracker.h"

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
  double skin_ratio = 0.2;         // of the smallest radius, when skin = 0 (world_broadphase.cpp: why 0.2)
  double dt = 0.0;                 // s, fixed step; 0: automatic (dt_safety * critical step)
  double dt_safety = 0.5;          // (0, 1]
  int dt_interval = 100;           // steps between re-estimates of the critical step
  double max_overlap_ratio = 0.5;  // overlap / smaller radius at which the run stops
  double max_move_ratio = 0.25;    // displacement per step / radius at which the run stops
  // Dashpots the explicit step cannot carry (C dt / m > 0.5, 003 Table 2's
  // rolling dashpots): false (default) shortens the step to carry them;
  // true keeps the springs' step and raises those bodies' mass or inertia
  // instead (density scaling, world_time_step.cpp "Dashpots"): the body's
  // inertia changes, in motions as fast as the step (README.md "Dashpots
  // and the time step").
  bool scale_damped_inertia = false;
  // The rolling moment's absolute dashpot (003's c_theta, Iwashita-Oda's
  // C_r) integrated implicitly instead (core/world_dashpots.cpp): the step
  // stays the springs' and the dashpot still resists a steady rotation
  // with c w. Not with scale_damped_inertia.
  bool implicit_dashpots = false;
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
  // The bookkeeping is a WorkTracker (core/work_tracker.h) the step calls.
  void track_work(bool on) { work_.set_on(on); }
  const StepWork& step_work() const { return work_.work(); }
  // The elastic energy of the contact springs (StepWork::elastic) is a
  // state, needed only where it is read, and costs about a quarter of the
  // bookkeeping. Every step by default; with every_step = false only on the
  // first tracked step and on steps after measure_elastic_next_step(), and
  // step_work().elastic keeps the last measured value in between (so an
  // EnergyLedger balances exactly on the measured steps only).
  void elastic_energy_every_step(bool every_step) { work_.elastic_every_step(every_step); }
  void measure_elastic_next_step() { work_.measure_elastic_next_step(); }
  // The contact pass prefetches the second disc of each pair from this
  // many plain discs (-1: from the measured threshold, world_contacts.cpp
  // kPrefetchFromBodies). Prefetching never changes a result; tests set 0
  // to run the prefetching loop on a small scene.
  void set_prefetch_from(Index bodies) { prefetch_from_ = bodies; }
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
  // Dashpots do not set the step (world_time_step.cpp, "Dashpots"): a body
  // whose dashpots would make the explicit step unstable is integrated
  // with its mass or inertia raised to what the step needs. What that did
  // at the last estimate: how many bodies, and the largest factor.
  struct DampedInertia {
    Index translational = 0;  // bodies whose mass is raised
    Index rotational = 0;     // bodies whose inertia is raised
    double max_mass_factor = 1.0;     // -, integration mass / mass
    double max_inertia_factor = 1.0;  // -, integration inertia / inertia
  };
  DampedInertia damped_inertia() const;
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
  // Bit for bit, and without touching this world: the file holds the pair
  // list in its order and every broadphase proxy's tight box, from which
  // restore() re-makes the same fat boxes (core/broadphase.h, tight_box).
  // The Box2D tree's shape is not kept and does not matter: the pairs a
  // query finds are added in sorted order (update_broadphase). A restored
  // world continues as this one does, whether this one saved or not.
  void save(std::ostream& out, std::string_view owner_data = {});
  // Replace this world's state (settings included) by one written by
  // save(); installed hooks stay. Returns the owner data. InputError naming
  // `source` and the problem (not a state file, another format version,
  // truncated, corrupted, inconsistent); the header and the checksum are
  // checked before anything is changed.
  std::string restore(std::istream& in, const std::string& source = "world state");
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
  // What this step does, decided once at the start of step() from the
  // requests made between steps (record_contacts_next_step(), track_work(),
  // measure_elastic_next_step(), set_dissipation_observer(),
  // set_local_damping()) and handed to the phases that branch on it. The
  // branches are taken once per phase, outside the loops (template
  // parameters of the loops).
  struct StepContext {
    bool record = false;       // the contacts' forces go to recorded_contacts()
    bool track_work = false;   // the energy bookkeeping runs (work_)
    bool elastic_now = false;  // ... and sums the stored energy this step
    bool dissipation = false;  // ... and lists the contacts that dissipated for the observer
    bool damp = false;         // local damping is on
    bool implicit = false;     // the law's moment dashpots go to implicit_dashpots (WorldSettings::implicit_dashpots)
  };
  // One contact's moment dashpot left to implicit_dashpots: the moment
  // M on B (-M on A) is m_spring + dash, dash = -c (w_B - w_A) at the
  // step's new rates, |M| <= limit.
  struct DashpotRow {
    Index a = -1;          // body A, or -1 for a wall
    Index b = -1;          // body B
    double c = 0.0;        // N m s/rad
    double m_spring = 0.0; // N m, the rest of the contact's moment on B, already applied
    double limit = 0.0;    // N m
    double w_old = 0.0;    // rad/s, w_B - w_A the contact loop saw (v(t - dt/2))
    double dash = 0.0;     // N m, the dashpot's moment on B, once solved
    std::int64_t record = -1;  // its ContactRecord (records_), when recording
  };

  void initialize();
  void build_broadphase(double skin);
  // A checkpoint's broadphase (world_io.cpp): proxies re-made from their
  // tight boxes [lo, hi] in handle order (Broadphase::tight_box), the pair
  // list as restored.
  void restore_broadphase(double skin, const Vec2& origin, const std::vector<Vec2>& lo, const std::vector<Vec2>& hi,
                          const std::vector<std::uint8_t>& in_tree);
  // pair_set_ made afresh from the pair lists, with room for `spare` more keys.
  void rebuild_pair_keys(std::size_t spare);
  void update_shapes();
  void update_shapes(std::size_t body_begin, std::size_t body_end);  // the shapes of these bodies
  void update_broadphase();
  void add_candidate(Index proxy_a, Index proxy_b);
  void compact_pairs();
  StepContext begin_step();
  void contact_forces(const StepContext& ctx);
  // A force and moment on a body outside the chunk's own range, added
  // after the threaded pass by the thread that ran the body's chunk
  // (World::contact_pass).
  struct SpilledLoad {
    Index body;
    double moment;  // N m
    Vec2 force;     // N
  };
  // A contiguous range of the particle pairs and where its results go: the
  // bodies' arrays, directly for the bodies [own_lo, own_hi) and, when
  // `spill` is set (a threaded pass), through `spill` for the others.
  // The wall pairs of the same pass: all of them, or (threaded) those of
  // the bodies [own_lo, own_hi), their loads on the walls summed into
  // wall_force and wall_stiffness (World::wall_contacts).
  struct ContactChunk {
    std::size_t k0 = 0, k1 = 0;
    Vec2* force = nullptr;
    double* moment = nullptr;
    Index own_lo = 0, own_hi = 0;
    SpilledLoad* spill = nullptr;  // room for two per pair of the chunk
    std::size_t spilled = 0;
    std::vector<ContactRecord>* records = nullptr;        // when recording
    std::vector<DashpotRow>* rows = nullptr;              // when StepContext::implicit
    std::vector<ContactDissipation>* dissipation = nullptr;  // when observed
    bool want_elastic = false;  // StepContext::elastic_now
    bool prefetch = false;      // prefetch the second body of the pair kPrefetchPairs ahead (world_contacts.cpp)
    Vec2* wall_force = nullptr;        // N, per wall
    double* wall_stiffness = nullptr;  // N/m, per wall: the sum of its contacts' k_n
    ContactWork work, wall_work;
    bool bad = false;              // a contact overlapped too much; the first one:
    Index bad_a = -1, bad_b = -1;  // its shapes (a < 0: wall -a - 1)
    double bad_overlap = 0.0, bad_radius = 0.0;
    void fail(Index a, Index b, double ov, double r) {
      if (bad) return;
      bad = true;
      bad_a = a;
      bad_b = b;
      bad_overlap = ov;
      bad_radius = r;
    }
  };
  template <class Law, bool kPlain, bool kWork, bool kRecord, bool kRows, bool kSplit, bool kPrefetch>
  void particle_contacts(const LawTable<Law>& table, std::vector<typename Law::History>& hist,
                         ContactChunk& chunk) const;
  template <class F, class G>
  void contact_pass(F&& chunk_of, G&& walls_of, const StepContext& ctx);
  int threads_for(std::size_t items) const;  // the setting, or one for a short loop (core/threads.h)
  bool prefetch_pays() const;                // enough bodies to prefetch (set_prefetch_from)
  // The bodies of a threaded loop after the contact pass, as ranges and
  // the thread of each: the last threaded contact pass's chunks and the
  // threads that ran them, when that pass ran on `t_count` threads and its
  // chunks cover the n bodies (so each thread's bodies stay in its core's
  // cache from phase to phase); else [n t / t_count, n (t + 1) / t_count)
  // on thread t. A loop keeps its sums per range and adds them in range
  // order.
  struct BodyRange {
    std::size_t lo = 0, hi = 0;  // the bodies [lo, hi)
    std::size_t thread = 0;
  };
  const std::vector<BodyRange>& body_ranges(std::size_t t_count);
  // [0, n) cut into t_count even ranges, range t on thread t (world_contacts.cpp).
  static void even_ranges(std::size_t n, std::size_t t_count, std::vector<BodyRange>& out);
  static std::size_t contact_chunks(std::size_t pairs);  // a threaded contact pass's chunks (world_contacts.cpp)
  // The wall pairs: all of them into chunks[0], or (kSplit, a threaded
  // pass) those of the bodies of the chunks that ran on `thread`, each into
  // its body's chunk (body_chunk_).
  template <class Law, bool kWork, bool kRecord, bool kSplit>
  void wall_contacts(const LawTable<Law>& table, std::vector<typename Law::History>& hist, ContactChunk* chunks,
                     std::size_t thread);
  void bond_forces(const StepContext& ctx);
  void apply_loads();
  void implicit_dashpots(const StepContext& ctx);
  int solve_dashpots();
  void integrate(const StepContext& ctx);
  template <bool kDamp, bool kWork, bool kRaised>
  void integrate_bodies();
  struct IntegratePartial {
    double finite_sum = 0.0;  // of every coordinate and velocity: NaN or inf anywhere makes it non-finite
    double worst_move = 0.0;  // max over free bodies of (|v| / r)^2, 1/s^2
    IntegrateWork work;       // the energy bookkeeping's terms, when tracked
  };
  template <bool kDamp, bool kWork, bool kRaised>
  void integrate_range(std::size_t i0, std::size_t i1, PrevForces* prev, IntegratePartial& p);
  void check_time_step();
  void raise_damped_inertia();
  void check_start_overlaps() const;
  [[noreturn]] void fail_overlap(Index a, Index b, double overlap, double r) const;
  [[noreturn]] void fail_non_finite() const;
  [[noreturn]] void fail_too_fast(double limit) const;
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
  std::size_t pp_sorted_ = 0, pw_sorted_ = 0;  // the lists' fronts in memory order (compact_pairs)
  PairSet pair_set_;                // keys of all pairs (handles)
  PairSet excluded_;                // shape pairs never to become contacts: bonded, or excluded by hand
  std::vector<std::uint64_t> manual_excluded_;
  // Requests made between steps, served at the start of the next one.
  bool need_compact_ = false;       // exclusions changed: compact at the next update_broadphase
  bool shapes_dirty_ = false;       // shape offsets changed since the last update_shapes
  // Pairs added since the last compaction: (pp_.size() - pp_sorted_) +
  // (pw_.size() - pw_sorted_), but for a restored world, whose sorted fronts
  // start at 0 while this count comes from the checkpoint (it sets when
  // the next compaction runs, so a resumed run compacts when the saved one
  // would have).
  std::size_t added_since_compact_ = 0;

  // Contacts recorded at the last recording step.
  std::vector<ContactRecord> records_;
  bool record_next_ = false;        // record_contacts_next_step(): read into StepContext::record
  std::int64_t recorded_step_ = -1;

  std::function<void(World&)> load_hook_;
  std::function<void(World&)> controller_;
  std::function<void(const std::vector<ContactDissipation>&)> dissipation_observer_;
  Loads loads_;
  std::vector<ContactDissipation> dissipation_;
  WorkTracker work_;
  // The threaded loops' buffers (empty with one thread), per chunk of the
  // contact pass (World::contact_pass) or per thread.
  std::vector<SpilledLoad> chunk_spill_;                   // chunk c's from 2 k0 + c: two per pair
  std::vector<std::uint16_t> body_chunk_;                  // per body: the chunk that owns it in the pass
  std::vector<std::vector<ContactRecord>> chunk_records_;
  std::vector<std::vector<DashpotRow>> chunk_rows_;
  std::vector<std::vector<ContactDissipation>> chunk_dissipation_;
  std::vector<Vec2> chunk_wall_force_;                     // N, per chunk and wall (c nw + w)
  std::vector<double> chunk_wall_stiffness_;               // N/m, per chunk and wall
  std::vector<ContactChunk> chunks_;
  std::vector<BodyRange> contact_ranges_, split_ranges_;  // body_ranges: the pass's chunks, or an even split
  std::vector<BodyRange> scan_ranges_;                     // update_broadphase: its shapes' ranges and threads
  std::size_t contact_threads_ = 0;                        // the threads of the last threaded contact pass
  ChunkQueue chunk_queue_;
  std::vector<std::vector<std::size_t>> range_moved_;     // update_broadphase: shapes that left their fat boxes
  std::vector<std::vector<Index>> thread_found_;          // update_broadphase: the moved proxies' overlaps
  std::vector<std::vector<std::size_t>> thread_found_end_;  // where each moved proxy's overlaps end in thread_found_
  // The implicit moment dashpots of the step (implicit_dashpots) and the
  // solver's vectors, per body (storage reused from step to step).
  std::vector<DashpotRow> rows_;
  struct DashpotSolve {
    // Per body, and one slot more for the walls (rate 0, never solved for):
    std::vector<double> x, rhs, r, z, p, ap;  // rad/s, N m, N m, rad/s, rad/s, N m: the unknown rates and CG's vectors
    std::vector<double> inertia_dt, precond;  // N m s/rad: I / dt, and the diagonal of I / dt + L
    std::vector<double> free;                 // 1: the rotation is integrated, 0: fixed (or the walls' slot)
    // Per row, the solve's copy of rows_: the bodies and c (0 once held at the cap).
    std::vector<Index> ra, rb;
    std::vector<double> rc;  // N m s/rad
  } dash_;
  std::vector<IntegratePartial> integrate_parts_;
  // The time-step estimate's per-body sums (estimate_critical_dt), kept to
  // reuse their storage.
  struct CriticalStepSums {
    std::vector<double> kt, kr, ct, cr;  // N/m, N m/rad, N s/m, N m s/rad
    std::vector<std::uint8_t> present, is_wall_material;  // per material
    std::vector<int> stack;  // per shape, clumps only: its body's shapes it coincides with (itself included)
  } dt_sums_;
  // Per body, mass / integration mass and inertia / integration inertia
  // (1 unless a dashpot needs more, raise_damped_inertia()); the integrator
  // reads them only while some body is raised.
  std::vector<double> inv_mass_factor_, inv_inertia_factor_;  // -, (0, 1]
  bool inertia_raised_ = false;
  bool initialized_ = false;
  bool plain_ = true;      // every body is one centred disc: shape i belongs to body i
  Index prefetch_from_ = -1;  // bodies, set_prefetch_from()
  double dt_ = 0.0;        // s
  double dt_crit_ = 0.0;   // s
  double time_ = 0.0;      // s
  std::int64_t step_ = 0;
  StepProfile profile_;
};

}  // namespace sb
