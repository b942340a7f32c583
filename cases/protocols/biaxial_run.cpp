// Running the biaxial test: build the specimen, prepare it to the
// confining stress, install the lateral boundary, shear, measure.
//
// Stages (each reported in summary.json under "stages"):
//   1. expansion      (random specimens) radii grow from radius_scale to 1
//                     inside four servo walls, friction = preparation.friction
//   2. consolidation  servo on every boundary to the confining stress until
//                     the stresses are within preparation.tolerance and the
//                     unbalanced-force ratio below preparation.unbalanced
//   3. lateral        side walls replaced by membranes or by the pressure on
//                     the outermost grains, then consolidation again
//   4. shear          friction set to the shearing value; platens close at
//                     the axial strain rate (linear ramp over ramp_strain);
//                     drained: the lateral stress is held; constant volume:
//                     the specimen area is held (side walls moved
//                     kinematically, or the lateral pressure servo-adjusted)
// Conventions: x horizontal, y axial; compression positive; strains from
// the platen positions and the specimen area, engineering, compression
// positive, zero at the start of shearing.
//
// Where the parts are: the specimen and its box in
// cases/specimens/biaxial_specimen.cpp and scene.cpp; here the geometry,
// the boundary control, the measurement and stages 1-3; stage 4 in
// biaxial_shear.cpp; saving and resuming stage states in biaxial_states.cpp.
#include "cases/protocols/biaxial_run.h"

#include "analysis/fabric.h"
#include "analysis/stress.h"
#include "cases/outputs/output.h"
#include "cases/outputs/progress.h"
#include "cases/protocols/stop_request.h"
#include "core/controller.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

namespace sb::cases {

namespace {

// The preparation servo on every boundary wall (core/controller.h
// ServoLaw). No seed gives these values; they came with the runner and
// are kept. Each step the servo closes a twentieth of the stress error on
// the wall's measured stiffness (the sum of k_n over its contacts of the
// step, which underestimates it when contacts form as the wall moves: a
// small fraction does not overshoot), and a wall moves at most 1e-4 d50 in
// a step, a grain diameter in 1e4 steps, slow enough for the grains to
// follow.
constexpr double kServoRelax = 0.05;       // -, fraction of the stress error closed per step
constexpr double kServoMaxStepD50 = 1e-4;  // d50 per step: max_speed = kServoMaxStepD50 d50 / dt (m/s)

// Constant volume with a flexible boundary: each step the lateral pressure
// changes by kCvGain * p0 * (relative area error). 1.0 keeps the area of
// the test specimens within 0.05% (0.2 lags, 3 oscillates).
constexpr double kCvGain = 1.0;  // -

// The default strip height of the pressure on the outermost grains
// (boundary.grain_bin = 0): a quarter of the mean grain diameter, so an
// exposed grain meets about four rays per diameter it shows and its load
// follows the height it shows to a quarter diameter (core/grain_pressure.h).
constexpr double kGrainBinDiameters = 0.25;  // - of the mean grain diameter

// The inertial number I = eps_dot d sqrt(rho / p) (002 Eq. 2) with p at
// least this: finite (and huge) instead of infinite in a specimen that
// carries no stress.
constexpr double kTinyPressure = 1e-300;  // Pa

}  // namespace

nlohmann::json run_biaxial(const BiaxialCase& c, const RunOptions& opts, const nlohmann::json& echo) {
  BiaxialRun run(c, opts);
  return run.run(echo);
}

BiaxialRun::BiaxialRun(const BiaxialCase& c, const RunOptions& opts)
    : c_(c), opts_(opts), world_(c.world), wall_start_(std::chrono::steady_clock::now()) {
  p_lateral_ = c_.pressure;
  target_ = c_.pressure;
  last_checkpoint_ = wall_start_;
  if (!opts_.resume_from.empty()) {
    resume_checkpoint(opts_.resume_from);  // biaxial_checkpoint.cpp
  } else if (!c_.start_from.empty()) {
    resume(c_.start_from);  // the specimen and the stages so far come from the state
  } else {
    world_.set_law(prep_friction_law());
    if (c_.prep.local_damping >= 0.0) world_.set_local_damping(c_.prep.local_damping);
    build_specimen();
  }
  world_.set_controller([this](World& w) { control(w); });
  world_.set_loads([this](World& w) { loads(w); });
}

AnyLawTable BiaxialRun::prep_friction_law() const {
  const AnyLawTable law = c_.prep.friction >= 0.0 ? with_grain_friction(c_.law, c_.prep.friction) : c_.law;
  return c_.prep.free_rolling ? with_free_grain_rolling(law) : law;
}

double BiaxialRun::wall_time() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start_).count();
}

// --- building ----------------------------------------------------------------

// The specimen and its box (cases/specimens/biaxial_specimen.h); a clump
// specimen's discs are expanded first in a world of their own, with the
// preparation's friction and damping.
void BiaxialRun::build_specimen() {
  if (c_.specimen == SpecimenKind::kRandom) {
    DiscPreparation prep{c_.world, prep_friction_law(), c_.prep.expansion_steps};
    if (c_.prep.local_damping >= 0.0) prep.world.local_damping = c_.prep.local_damping;
    specimen_ = build_random_specimen(world_, c_.random, c_.clump, c_.info.seed, prep);
  } else {
    specimen_ = build_hex_specimen(world_, c_.hex);
  }
  is_grain_.assign(static_cast<std::size_t>(world_.bodies().size()), 0);
  for (Index b : specimen_.grains) is_grain_[static_cast<std::size_t>(b)] = 1;
}

// --- geometry ------------------------------------------------------------------

double BiaxialRun::y_bottom() const { return world_.walls().p0[static_cast<std::size_t>(box().bottom)].y(); }
double BiaxialRun::y_top() const { return world_.walls().p0[static_cast<std::size_t>(box().top)].y(); }

// The specimen outline, counter-clockwise: bottom platen, right boundary,
// top platen, left boundary.
std::vector<Vec2> BiaxialRun::outline() const {
  const double yb = y_bottom(), yt = y_top();
  std::vector<Vec2> left, right;
  if (lateral_ == Lateral::kWalls) {
    const double xl = world_.walls().p0[static_cast<std::size_t>(box().left)].x();
    const double xr = world_.walls().p0[static_cast<std::size_t>(box().right)].x();
    return {Vec2(xl, yb), Vec2(xr, yb), Vec2(xr, yt), Vec2(xl, yt)};
  }
  if (lateral_ == Lateral::kMembrane) {
    left = membrane_inner_line(world_, membrane_left_);
    right = membrane_inner_line(world_, membrane_right_);
  } else {
    grain_pressure_.outline(world_, yb, yt, left, right);
  }
  std::vector<Vec2> poly;
  poly.reserve(left.size() + right.size() + 4);
  poly.emplace_back(left.front().x(), yb);
  poly.emplace_back(right.front().x(), yb);
  poly.insert(poly.end(), right.begin(), right.end());
  poly.emplace_back(right.back().x(), yt);
  poly.emplace_back(left.back().x(), yt);
  poly.insert(poly.end(), left.rbegin(), left.rend());
  return poly;
}

double BiaxialRun::area() const { return polygon_area(outline()); }

// --- control -------------------------------------------------------------------

double BiaxialRun::platen_force() const {
  const Walls& w = world_.walls();
  return 0.5 * (w.force[static_cast<std::size_t>(box().top)].y() - w.force[static_cast<std::size_t>(box().bottom)].y());
}

double BiaxialRun::platen_stress() const {
  const double width = area() / (y_top() - y_bottom());
  return platen_force() / (width * world_.settings().thickness);
}

double BiaxialRun::wall_lateral_stress() const {
  const Walls& w = world_.walls();
  return 0.5 * (w.force[static_cast<std::size_t>(box().right)].x() - w.force[static_cast<std::size_t>(box().left)].x()) /
         ((y_top() - y_bottom()) * world_.settings().thickness);
}

void BiaxialRun::control(World& w) {
  Walls& walls = w.walls();
  const double t = w.settings().thickness;
  const double height = y_top() - y_bottom();
  const double width = walls.active[static_cast<std::size_t>(box().left)]
                           ? walls.p0[static_cast<std::size_t>(box().right)].x() - walls.p0[static_cast<std::size_t>(box().left)].x()
                           : area() / height;
  // Servo on one wall along its inward direction (core/controller.h).
  const ServoLaw servo{kServoRelax, kServoMaxStepD50 * c_.d50 / w.dt()};
  // integral: the servo's integral part (drained shearing's side walls,
  // which must keep moving; core/controller.h), or none.
  auto hold = [&](Index wall, Vec2 inward, double length, double target, double* integral = nullptr) {
    const auto i = static_cast<std::size_t>(wall);
    const double area_w = length * t;
    const double stress = -walls.force[i].dot(inward) / area_w;
    walls.vel[i] = inward * servo.velocity(target - stress, walls.stiffness[i] / area_w, w.dt(), integral);
  };
  if (!shearing_) {
    hold(box().top, Vec2(0, -1), width, target_);
    hold(box().bottom, Vec2(0, 1), width, target_);
  } else {
    // Constant axial strain rate on the initial height, ramped linearly;
    // each platen takes half of the closing speed (m/s).
    const double ramp = ramp_time_ > 0.0 ? std::min(1.0, (w.time() - shear_t0_) / ramp_time_) : 1.0;
    const double v = 0.5 * ramp * strain_rate_ * h0_;
    walls.vel[static_cast<std::size_t>(box().top)] = Vec2(0, -v);
    walls.vel[static_cast<std::size_t>(box().bottom)] = Vec2(0, v);
  }
  if (walls.active[static_cast<std::size_t>(box().left)]) {
    if (shearing_ && c_.shear.mode == ShearMode::kConstantVolume) {
      // Width that keeps the area at its initial value after the platens'
      // next move; the side walls go there in one step.
      const double h_next = height - (walls.vel[static_cast<std::size_t>(box().bottom)].y() -
                                      walls.vel[static_cast<std::size_t>(box().top)].y()) * w.dt();
      const double dw = a0_ / h_next - width;
      walls.vel[static_cast<std::size_t>(box().right)] = Vec2(0.5 * dw / w.dt(), 0);
      walls.vel[static_cast<std::size_t>(box().left)] = Vec2(-0.5 * dw / w.dt(), 0);
    } else {
      // Drained shearing: the side walls follow the specimen's lateral
      // strain at the confining stress, with the integral part (a
      // proportional servo lags: core/controller.h). The preparation's
      // targets are still, and stay proportional.
      hold(box().left, Vec2(1, 0), height, shearing_ ? c_.pressure : target_, shearing_ ? &side_integral_[0] : nullptr);
      hold(box().right, Vec2(-1, 0), height, shearing_ ? c_.pressure : target_, shearing_ ? &side_integral_[1] : nullptr);
    }
  } else if (shearing_ && c_.shear.mode == ShearMode::kConstantVolume) {
    // Flexible boundary at constant volume: the lateral pressure is
    // servo-adjusted on the area error, a fraction per step (kCvGain).
    const double err = (area() - a0_) / a0_;
    p_lateral_ = std::max(0.0, p_lateral_ + kCvGain * c_.pressure * err);
  }
  // Membrane ends follow the platens.
  for (const Membrane* m : {&membrane_left_, &membrane_right_}) {
    if (m->bodies.empty()) continue;
    w.bodies().vel[static_cast<std::size_t>(m->bodies.front())].y() = walls.vel[static_cast<std::size_t>(box().bottom)].y();
    w.bodies().vel[static_cast<std::size_t>(m->bodies.back())].y() = walls.vel[static_cast<std::size_t>(box().top)].y();
  }
}

void BiaxialRun::loads(World& w) {
  if (lateral_ == Lateral::kMembrane && !membrane_left_.bodies.empty()) {
    apply_membrane_pressure(w, membrane_left_, p_lateral_);
    apply_membrane_pressure(w, membrane_right_, p_lateral_);
  } else if (lateral_ == Lateral::kGrainPressure) {
    load_moment_ = grain_pressure_.apply(w, p_lateral_, y_bottom(), y_top());
  }
}

// --- measuring -------------------------------------------------------------------

// Average stress of the grains over the specimen area A (compression
// positive), sigma_ij = (1/(A t)) sum f_i l_j with, per contact, f the force
// on the grain and l the vector to the grain centre from the other grain's
// centre (002 Eq. 3) or, for a boundary contact (platen, side wall,
// membrane disc) and for a boundary-grain load, from the point where the
// boundary acts. In static equilibrium this equals the mean boundary
// traction exactly; the particle-particle sum alone (002 Eq. 3 as written,
// the *_pp columns) misses the boundary layer, about r/L of the stress on
// each side of a specimen L wide.
BiaxialRun::State BiaxialRun::measure() const {
  State s;
  const World& w = world_;
  const double t = w.settings().thickness;
  s.height = y_top() - y_bottom();
  s.area = area();
  s.width = s.area / s.height;
  const auto& body = w.shapes().body;
  const auto& pos = w.bodies().pos;
  Mat2 full = Mat2::Zero();
  std::vector<ContactRecord> gg;
  gg.reserve(w.recorded_contacts().size());
  double fsum = 0.0;
  std::size_t nf = 0;
  for (const ContactRecord& r : w.recorded_contacts()) {
    const Vec2 f = r.fn * r.normal + r.ft * perp(r.normal);  // on b
    const auto bb = static_cast<std::size_t>(body[static_cast<std::size_t>(r.b)]);
    if (r.a < 0) {  // wall -> grain (b)
      if (!is_grain_[bb]) continue;
      full += f * (pos[bb] - r.point).transpose();
    } else {
      const auto ba = static_cast<std::size_t>(body[static_cast<std::size_t>(r.a)]);
      if (is_grain_[ba] && is_grain_[bb]) {
        gg.push_back(r);
        full += f * (pos[bb] - pos[ba]).transpose();
      } else if (is_grain_[bb]) {
        full += f * (pos[bb] - r.point).transpose();
      } else if (is_grain_[ba]) {
        full += (-f) * (pos[ba] - r.point).transpose();
      } else {
        continue;
      }
    }
    fsum += f.norm();
    ++nf;
  }
  if (lateral_ == Lateral::kGrainPressure) full += load_moment_;  // the loads of the last step
  s.stress = stress_state(full / (s.area * t));
  s.stress_pp = stress_state(average_stress(gg, s.area, t));
  s.sigma_platen = platen_stress();
  s.sigma_lateral = lateral_ == Lateral::kWalls ? wall_lateral_stress() : p_lateral_;
  s.porosity = 1.0 - specimen_.solid_area / s.area;
  s.coordination = 2.0 * static_cast<double>(gg.size()) / static_cast<double>(specimen_.grains.size());
  s.fabric_deviator = gg.empty() ? 0.0 : fabric_tensor(gg).deviator;
  // Unbalanced-force ratio (PFC): mean |net force| on the grains over the
  // mean contact force on the grains.
  double unbalanced = 0.0;
  for (Index b : specimen_.grains) unbalanced += w.bodies().force[static_cast<std::size_t>(b)].norm();
  unbalanced /= static_cast<double>(specimen_.grains.size());
  s.unbalanced = nf == 0 ? 0.0 : unbalanced / (fsum / static_cast<double>(nf));
  s.inertial = inertial_number(current_rate_, c_.d50, c_.density, std::max(s.stress.p, kTinyPressure));
  return s;
}

// --- stages ------------------------------------------------------------------------

void BiaxialRun::step_recording() {
  world_.record_contacts_next_step();
  world_.measure_elastic_next_step();
  world_.step();
}

// Run the servo until the platen (and side-wall) stresses are within
// tolerance of the target and the unbalanced ratio below its limit, at two
// checks in a row.
nlohmann::json BiaxialRun::consolidate(const std::string& stage, std::int64_t min_steps) {
  Progress progress(opts_.quiet, c_.output.progress_every);
  const std::int64_t start = world_.step_index();
  int ok = 0;
  State s;
  for (;;) {
    if (stop_requested(world_.step_index())) stop_on_request(nullptr);
    const std::int64_t done = world_.step_index() - start;
    if (done % c_.prep.check_every == 0 && done >= min_steps) {
      step_recording();
      s = measure();
      // On the boundary stresses: the average stress inside differs from
      // them by the shear tractions of rough platens (end restraint).
      const double tol = c_.prep.tolerance * target_;
      const bool converged = std::fabs(s.sigma_platen - target_) < tol && s.unbalanced < c_.prep.unbalanced &&
                             (lateral_ != Lateral::kWalls || std::fabs(s.sigma_lateral - target_) < tol);
      ok = converged ? ok + 1 : 0;
      if (ok >= 2) break;
      std::ostringstream m;
      m << "sxx " << s.stress.sigma(0, 0) / 1e3 << " kPa, syy " << s.stress.sigma(1, 1) / 1e3 << " kPa, platen "
        << s.sigma_platen / 1e3 << " kPa, unbalanced " << s.unbalanced;
      progress.update(stage, std::min(1.0, static_cast<double>(done) / static_cast<double>(c_.prep.max_steps)),
                      world_.step_index(), m.str());
    } else {
      world_.step();
    }
    if (done > c_.prep.max_steps) {
      std::ostringstream m;
      m << "stage " << stage << " did not converge in preparation.max_steps = " << c_.prep.max_steps
        << " steps: sxx " << s.stress.sigma(0, 0) << " Pa, syy " << s.stress.sigma(1, 1) << " Pa, platen "
        << s.sigma_platen << " Pa for a target of " << target_ << " Pa, unbalanced ratio " << s.unbalanced
        << "; raise max_steps or the tolerances, or check the stiffness against the pressure";
      throw InstabilityError(m.str());
    }
  }
  return {{"steps", world_.step_index() - start}, {"porosity", s.porosity}, {"coordination", s.coordination},
          {"sxx", s.stress.sigma(0, 0)}, {"syy", s.stress.sigma(1, 1)}, {"sigma_platen", s.sigma_platen},
          {"unbalanced_ratio", s.unbalanced}, {"width", s.width}, {"height", s.height}};
}

// Radius expansion (cases/specimens/scene.h): the discs from the
// generation scale, or the clumps from their insertion scale (at least one
// step), to full size.
void BiaxialRun::grow_clumps() {
  grow_bodies(world_, specimen_.grains, kClumpInsertScale, std::max(1, c_.prep.expansion_steps));
}

void BiaxialRun::expand() {
  expand_radii(world_, specimen_.grains, specimen_.final_radius, c_.random.radius_scale, c_.prep.expansion_steps,
               c_.density);
  is_grain_.resize(static_cast<std::size_t>(world_.bodies().size()), 0);
}

void BiaxialRun::install_lateral() {
  lateral_ = c_.lateral;
  if (lateral_ == Lateral::kWalls) return;
  const double xl = world_.walls().p0[static_cast<std::size_t>(box().left)].x();
  const double xr = world_.walls().p0[static_cast<std::size_t>(box().right)].x();
  world_.disable_wall(box().left);
  world_.disable_wall(box().right);
  if (lateral_ == Lateral::kMembrane) {
    membrane_left_ = build_membrane(world_, xl, y_bottom(), y_top(), -1.0, c_.membrane);
    membrane_right_ = build_membrane(world_, xr, y_bottom(), y_top(), 1.0, c_.membrane);
  } else {
    grain_pressure_.bin = c_.grain_bin > 0.0 ? c_.grain_bin : kGrainBinDiameters * specimen_.mean_diameter;
    grain_pressure_.grains = specimen_.grains;
  }
  is_grain_.resize(static_cast<std::size_t>(world_.bodies().size()), 0);
}

// The stages after the one the run resumed from (all of them for a run
// that built its specimen), each ending in end_stage().
nlohmann::json BiaxialRun::run(const nlohmann::json& echo) {
  nlohmann::json stages = resumed_stages_;
  if (c_.specimen == SpecimenKind::kRandom && resumed_ < Stage::kExpansion) {
    if (specimen_.clump_growth)
      grow_clumps();
    else
      expand();
    stages["expansion"] = {{"steps", c_.prep.expansion_steps}};
    end_stage(Stage::kExpansion, stages);
  }
  if (resumed_ < Stage::kConsolidation) {
    stages["consolidation"] = consolidate("consolidation", 0);
    end_stage(Stage::kConsolidation, stages);
  }
  if (c_.lateral != Lateral::kWalls) {
    if (resumed_ < Stage::kLateral) {
      install_lateral();
      // At least two checks' worth of steps: the new boundary must have
      // acted before convergence can count (two converged checks in a row).
      stages["lateral"] = consolidate("lateral", 2 * c_.prep.check_every);
      end_stage(Stage::kLateral, stages);
    }
  } else {
    lateral_ = Lateral::kWalls;
  }
  if (shear_resume_.is_null()) {  // a checkpoint's world was saved with them
    world_.update_law(c_.law);
    world_.set_local_damping(c_.world.local_damping);
  }
  nlohmann::json summary = shear();
  summary["stages"] = stages;
  summary["case"] = echo;
  if (!specimen_.report.is_null()) summary["specimen"] = specimen_.report;
  if (!c_.start_from.empty()) summary["start_from"] = {{"file", c_.start_from}, {"stage", stage_name(resumed_)}};
  if (!saved_states_.empty()) summary["states"] = saved_states_;
  summary["wall_s"] = wall_time();
  write_json(opts_.out / "summary.json", summary);
  // Finished: nothing is left to resume.
  std::filesystem::remove(checkpoint_file(opts_.out));
  return summary;
}

}  // namespace sb::cases
