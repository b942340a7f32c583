// What a biaxial run writes besides series.csv and summary.json: fields
// (analysis/) at requested axial strains, the peak and the end, per-step
// accumulators (dissipation maps, polar dissipation), extra series columns
// (fabric and force anisotropy, contact statistics), and figures (render/).
//
//   <out>/fields/<name>_<tag>.csv   per grain, per pixel, per sector or per contact
//                                   (formats: cases/outputs/outputs_fields.h)
//   <out>/figures.json              the figures drawn and how (cases/outputs/outputs_figures.h)
//   <out>/figures/<name>_<tag>.png  and the curves
//   <out>/vtk/*.vtp, *.vti, states.pvd   with output.vtk: every state for ParaView
//                                   (cases/outputs/outputs_vtk.h)
//   summary.json "outputs"          states written (strain, step, q, anisotropy, contact
//                                   statistics, dissipation totals), energy-ratio table
// <tag>: "0.0200" (a requested strain or a multiple of fields.every_strain, 4
// decimals), "peak" (largest q), "end". The every_strain states get no
// per-state figures (`shearband movie` draws them, outputs_movie.h).
//
// The case asks for them in [fields] and [figures] (keys and units:
// cases/input/outputs_spec.h); nothing is computed or attached that the case does
// not ask for, except the series columns a_c, a_n, a_t, stress_ratio_sff
// (fields.anisotropy, on by default).
#pragma once

#include "cases/input/case_common.h"
#include "cases/input/case_reader.h"
#include "core/world.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace sb::cases {

struct OutputsSpec;  // read from [fields] and [figures] (cases/input/outputs_spec.h)

class BiaxialOutputs {
 public:
  BiaxialOutputs(std::shared_ptr<const OutputsSpec> spec, std::filesystem::path out, const CaseInfo& info);
  ~BiaxialOutputs();
  BiaxialOutputs(const BiaxialOutputs&) = delete;
  BiaxialOutputs& operator=(const BiaxialOutputs&) = delete;

  // Start of shearing: the reference state (positions, angles, contacts
  // recorded at this step). grains: the specimen's bodies (membrane discs
  // and walls are not grains); friction: the grain-grain sliding friction;
  // regions: the specimen's imperfections (bands are checked against them).
  void begin(World& world, const std::vector<Index>& grains, double friction,
             std::vector<Circle> regions = {});
  // Extra columns of series.csv, after the fixed ones.
  std::vector<std::string> columns() const;
  // At every record (contacts recorded at this step): the values of
  // columns(); writes fields and figures when a requested strain is passed.
  std::vector<double> record(const World& world, double axial_strain, double q, double stress_ratio);
  // End of shearing: fields and figures at the end and at the peak; adds
  // its figures and numbers to the summary.
  void finish(const World& world, double axial_strain, nlohmann::json& summary);

  // A run checkpoint (cases/protocols/biaxial_checkpoint.cpp): what begin()
  // and the records so far have gathered, and taking it up again on the
  // restored world instead of begin() (the accumulators attached to it).
  nlohmann::json checkpoint() const;
  void resume(World& world, const nlohmann::json& j, std::vector<Circle> regions);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// `shearband render <out-dir>`: redraw the figures of a finished run from
// its saved fields and series, byte for byte.
void render_outputs(const std::filesystem::path& out_dir);

}  // namespace sb::cases
