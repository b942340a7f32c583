// The energy bookkeeping of one step (World::track_work): the state it
// carries from step to step and the work it adds up at the step's fixed
// points. core/energy_ledger.h sums the StepWork it produces over steps.
//
// Who adds what (World::step(), core/world.h, gives the order):
//   begin_step        a new StepWork; decides whether the stored energy is
//                     summed this step (elastic_now)
//   contact_forces    add_contacts(): slip, roll, visc, elastic per loop
//   bond_forces       add_elastic(): the bonds' springs
//   wall_work         the walls' boundary work (after apply_loads, before
//                     integrate moves the walls)
//   integrate         prev_forces(), add_integration(): kinetic, damping,
//                     gravity and the boundary work of loads and kinematic
//                     bodies
//   observe           end_step(): remembers dt, checks the energy balance
// The loops add their terms inside the loops (that is where the data is),
// behind compile-time switches (kWork), so a step without tracking pays
// nothing. Every sum keeps the order it had inside World before this type
// gathered it: the ledger is bit for bit the same.
#pragma once

#include "core/contact_law.h"
#include "core/types.h"
#include "core/walls.h"

#include <cstdint>
#include <vector>

namespace sb {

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

// Per-body forces of the previous tracked step (the trapezoid's other end).
// The forces first, then the moments: 80 bytes, where each moment after
// its (16-byte aligned) force took 96; the integrator streams one a body.
struct PrevForces {
  Vec2 damp{0.0, 0.0};      // N, local damping force
  Vec2 ext{0.0, 0.0};       // N, external load (World::loads())
  Vec2 reaction{0.0, 0.0};  // N, contact force on a kinematic (fixed-DOF) body
  double damp_m = 0.0;      // N m
  double ext_m = 0.0;       // N m
  double reaction_m = 0.0;  // N m
};

// The integrator's sums over its bodies (one range, or one per range of
// World::body_ranges, combined in range order).
struct IntegrateWork {
  double kinetic = 0.0;   // J, K_n
  double damp = 0.0;      // J, local damping
  double body = 0.0;      // J, gravity
  double boundary = 0.0;  // J, loads and kinematic bodies
};

class WorkTracker {
 public:
  // --- the switches (World::track_work and friends forward here) ----------
  bool on() const { return on_; }
  void set_on(bool on) {
    if (on && !on_) {  // the next step is a first step again
      work_ = StepWork{};
      started_ = false;
    }
    on_ = on;
  }
  // The stored energy every step, or only on the first tracked step and
  // after measure_elastic_next_step() (World::elastic_energy_every_step).
  void elastic_every_step(bool every_step) { elastic_every_ = every_step; }
  void measure_elastic_next_step() { elastic_next_ = true; }
  const StepWork& work() const { return work_; }

  // --- the step's fixed points (only while on()) ----------------------------
  // Opens the step's StepWork; returns whether the stored energy is summed
  // this step (otherwise StepWork::elastic keeps the last measured value).
  bool begin_step();
  // Boundary work of the walls over [x_{n-1}, x_n], then remembers the
  // walls' force and velocity of this step. Between apply_loads and
  // integrate: the walls' forces are complete and they have not moved yet.
  void wall_work(const Walls& walls);
  // After integrate and the observers: remembers this step's dt and stops
  // the run if kinetic energy appears from nothing (InstabilityError naming
  // `step`).
  void end_step(double dt, std::int64_t step);

  // --- the terms the loops add -------------------------------------------
  void add_contacts(const ContactWork& w) {
    work_.slip += w.slip;
    work_.roll += w.roll;
    work_.visc += w.visc;
    work_.elastic += w.elastic;
  }
  void add_elastic(double e) { work_.elastic += e; }
  bool first() const { return work_.first; }
  double prev_dt() const { return prev_dt_; }  // s, the step of the interval [x_{n-1}, x_n]
  // The previous step's forces of n bodies (made on the first use; bodies
  // added later start from zero forces).
  PrevForces* prev_forces(std::size_t n) {
    prev_.resize(n);
    return prev_.data();
  }
  void add_integration(const IntegrateWork& w) {
    work_.kinetic = w.kinetic;
    work_.damp = w.damp;
    work_.body = w.body;
    work_.boundary += w.boundary;
  }

  // --- checkpoints (world_io.cpp, section WORK) --------------------------
  // The state in file order. The switches elastic_every / elastic_next are
  // the owner's choice, set again on a restored world, and not saved.
  template <class F>
  void checkpoint_fields(F&& f) {
    f(on_, started_, work_, prev_, prev_wall_force_, prev_wall_vel_, prev_dt_, energy_in_, elastic_every_, elastic_next_);
  }
  // What of a restored state does not fit a world of `bodies` bodies and
  // `walls` walls; nullptr when it all fits.
  const char* mismatch(std::size_t bodies, std::size_t walls) const {
    if (!(prev_.empty() || prev_.size() == bodies)) return "the energy bookkeeping does not match the bodies";
    if (!(prev_wall_force_.empty() || prev_wall_force_.size() == walls) ||
        prev_wall_vel_.size() != prev_wall_force_.size())
      return "the energy bookkeeping does not match the walls";
    return nullptr;
  }

 private:
  bool on_ = false;
  bool started_ = false;  // a tracked step has run since set_on(true)
  bool elastic_every_ = true, elastic_next_ = false;
  StepWork work_;
  std::vector<PrevForces> prev_;                      // per body
  std::vector<Vec2> prev_wall_force_, prev_wall_vel_;  // N (on the wall), m/s; per wall
  double prev_dt_ = 0.0;                               // s
  double energy_in_ = 0.0;  // J, initial energy plus input work since tracking began
};

}  // namespace sb
