// The biaxial test runner (stages and conventions in biaxial_run.cpp).
#pragma once

#include "analysis/stress.h"
#include "cases/outputs/biaxial_series.h"
#include "cases/protocols/biaxial_case.h"
#include "cases/specimens/biaxial_specimen.h"
#include "core/grain_pressure.h"
#include "core/membrane.h"
#include "core/world.h"

#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

namespace sb::cases {

class BiaxialRun {
 public:
  BiaxialRun(const BiaxialCase& c, const RunOptions& opts);
  // The run keeps a reference to its case: a temporary would dangle.
  BiaxialRun(BiaxialCase&&, const RunOptions&) = delete;
  // All stages; writes series.csv and summary.json; returns the summary.
  nlohmann::json run(const nlohmann::json& echo);

  // The measured state at the last recorded step.
  struct State {
    double height = 0.0, width = 0.0, area = 0.0;  // m, m, m^2 (width = area / height)
    StressState stress;                            // average stress of the grains, boundary contacts included
    StressState stress_pp;                         // 002 Eq. 3, grain-grain contacts only
    double sigma_platen = 0.0;                     // Pa
    double sigma_lateral = 0.0;                    // Pa
    double porosity = 0.0, coordination = 0.0, unbalanced = 0.0, inertial = 0.0;  // -
    double fabric_deviator = 0.0;  // -, f1 - f2 of the grain-grain fabric tensor (002 Eq. 6, analysis/fabric.h)
  };

  // For tests: the world and the stages one by one.
  World& world() { return world_; }
  void expand();
  void grow_clumps();
  nlohmann::json consolidate(const std::string& stage, std::int64_t min_steps);
  void install_lateral();
  nlohmann::json shear();  // biaxial_shear.cpp
  void step_recording();
  State measure() const;
  std::vector<Vec2> outline() const;
  double area() const;
  const std::vector<Index>& grains() const { return specimen_.grains; }
  const Membrane& membrane(bool right) const { return right ? membrane_right_ : membrane_left_; }
  double lateral_pressure() const { return p_lateral_; }
  // Target of the preparation servos (the confining stress unless changed).
  void set_target_stress(double s) { target_ = s; }
  double platen_force() const;   // N, the mean of the two platens' axial forces (compression > 0)
  double platen_stress() const;

  // Preparation stages in order: a state saved at the end of one resumes
  // with the next (biaxial_case.h, "Stage states").
  enum class Stage { kNone, kExpansion, kConsolidation, kLateral };
  static const char* stage_name(Stage s);
  // Write the world and the protocol state as the end of `stage`
  // (`stages`: the reports of the stages run so far, for the summary).
  void save_state(Stage stage, const std::filesystem::path& file, const nlohmann::json& stages);

 private:
  AnyLawTable prep_friction_law() const;
  double wall_time() const;
  void build_specimen();
  const BoxWalls& box() const { return specimen_.walls; }
  double y_bottom() const;
  double y_top() const;
  double wall_lateral_stress() const;
  void control(World& w);
  void loads(World& w);

  // The shearing stage in named pieces (biaxial_shear.cpp).
  struct ShearTrack;
  struct Shearing;
  void begin_shear(Shearing& sh);
  SeriesRow series_row(const State& s, double axial, const EnergyLedger& ledger) const;
  void record(Shearing& sh);
  void shear_steps(Shearing& sh);
  nlohmann::json shear_summary(Shearing& sh);
  nlohmann::json quasi_static_report(const ShearTrack& track) const;

  // Run checkpoints (biaxial_checkpoint.cpp; the shearing part's state in
  // biaxial_shear.cpp): written at stage ends and while shearing, taken up
  // by `shearband resume`.
  bool checkpointing() const { return opts_.checkpoint_every_steps > 0 || opts_.checkpoint_every_s > 0.0; }
  bool checkpoint_due(std::int64_t shear_steps_done) const;
  void write_checkpoint(const nlohmann::json* shear);
  void resume_checkpoint(const std::filesystem::path& file);
  [[noreturn]] void stop_on_request(const nlohmann::json* shear);
  nlohmann::json shear_state(const Shearing& sh) const;
  void restore_shear(Shearing& sh, const nlohmann::json& j);

  // Stage states (biaxial_states.cpp).
  void end_stage(Stage stage, const nlohmann::json& stages);
  nlohmann::json protocol_state(Stage stage, const nlohmann::json& stages) const;
  void resume(const std::string& file);
  void read_protocol_state(const nlohmann::json& j, const std::string& file);
  void check_state_fits(const nlohmann::json& saved_case, const std::string& file) const;

  const BiaxialCase& c_;
  RunOptions opts_;
  World world_;
  std::chrono::steady_clock::time_point wall_start_;
  Specimen specimen_;                  // the grains and their box, as built (or restored)
  std::vector<std::uint8_t> is_grain_; // per body
  Lateral lateral_ = Lateral::kWalls;  // the boundary in place now (walls until install_lateral)
  Membrane membrane_left_, membrane_right_;
  GrainPressure grain_pressure_;
  double p_lateral_ = 0.0;             // Pa, applied by membranes / grain pressure
  Mat2 load_moment_ = Mat2::Zero();    // N m, grain-pressure loads' part of the average stress
  double target_ = 0.0;                // Pa, of the preparation servos
  bool shearing_ = false;
  double side_integral_[2] = {0.0, 0.0};  // m/s, the side-wall servos' integral parts (left, right), when shearing drained
  double strain_rate_ = 0.0;           // 1/s
  double current_rate_ = 0.0;          // 1/s, of the platens now
  double ramp_time_ = 0.0;             // s
  double shear_t0_ = 0.0;              // s
  double h0_ = 0.0, a0_ = 0.0, w0_ = 0.0;  // m, m^2, m: height, area and width at the start of shearing
  Stage resumed_ = Stage::kNone;               // the stage whose state the run started from
  nlohmann::json resumed_stages_;              // that run's stage reports
  std::vector<std::string> saved_states_;      // files written by save_state
  Stage done_ = Stage::kNone;                  // the last preparation stage finished (for checkpoints)
  nlohmann::json stages_done_;                 // their reports
  nlohmann::json shear_resume_;                // a checkpoint's shearing state, taken up by shear()
  std::chrono::steady_clock::time_point last_checkpoint_;
};

// A run checkpoint's file in an output directory, and what `shearband
// resume` needs before the case is read (biaxial_checkpoint.cpp): the case
// as the run resolved it and the checkpoint interval.
std::filesystem::path checkpoint_file(const std::filesystem::path& out);
struct ResumeSource {
  CaseSource source;
  std::int64_t checkpoint_every_steps = 0;
  double checkpoint_every_s = 0.0;  // s
  int threads = 1;
};
ResumeSource read_checkpoint_source(const std::filesystem::path& out);

// Run a biaxial case (all stages, BiaxialRun::run); `echo` is the case as
// read, for the summary.
nlohmann::json run_biaxial(const BiaxialCase& c, const RunOptions& opts, const nlohmann::json& echo);

}  // namespace sb::cases
