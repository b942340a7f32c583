// Figures of a biaxial run, drawn from the saved files only.
//
// The run writes <out>/figures.json, a manifest with one entry per figure
// (file, kind, field, state, title, size, colour range, PNG metadata, the
// input files), then draws every entry with draw_figures(). `shearband
// render <out>` reads the manifest and calls the same draw_figures(): both
// paths read the same CSV files (full precision), so they write the same
// bytes. Figure files, in <out>/figures/:
//   <particle field>_<tag>.png   field plot (rotation shown clockwise positive, as 003 Fig. 6)
//   dissipation_<tag>.png        pixel map (001 Fig. 6/7)
//   polar_dissipation_<tag>.png  rose of the normalised dissipation (001 Fig. 9)
//   contact_normals_<tag>.png    rose of the contact-normal density with its R&B fit
//   force_chains_<tag>.png       grain-grain normal forces (004 Fig. 4)
//   deformed_<tag>.png           initial row bands and the initial outline (003 Figs. 4, 13)
//   curve_q.png, curve_stress_ratio.png, curve_volumetric_strain.png   from series.csv
//   energy_ratios.png            from fields/energy_ratios.csv (001 Fig. 5)
// PNG metadata (tEXt): case, field, strain (axial strain of the state, or
// "series"), state, version; no time stamp.
#pragma once

#include "cases/input/case_common.h"
#include "cases/input/outputs_spec.h"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace sb::cases {

// "shearband 0.1.0" (CMake PROJECT_VERSION).
std::string code_version();
// Whether this build can draw (render/ was built: SHEARBAND_HAVE_RENDER).
bool have_renderer();

// A state whose fields were written.
struct StateInfo {
  std::string tag;            // "0.0200", "peak", "end"
  double axial_strain = 0.0;  // -, of the record
  std::int64_t step = 0;
  double q = 0.0;             // Pa
  bool dissipated = false;    // polar accumulator non-zero (a rose can be drawn)
  nlohmann::json bands;       // per field, the bands found (outputs_bands.h); null: none measured
  bool frame = false;         // written for fields.every_strain only: no per-state figure, not in the
                              // strips (`shearband movie` draws these, outputs_movie.h)
};

// The manifest of the figures the spec asks for. grid: the dissipation
// map's {x0, y0, pixel, nx, ny} (null without the map).
nlohmann::json figure_manifest(const OutputsSpec& spec, const CaseInfo& info, const std::vector<StateInfo>& states,
                               const nlohmann::json& grid, bool energy_ratios);

// Draw every figure of the manifest into out/; returns the files written
// (relative to out). Throws when the build has no renderer.
std::vector<std::string> draw_figures(const std::filesystem::path& out, const nlohmann::json& manifest);

// One manifest entry drawn, not written (a movie frame, outputs_movie.h).
// A "particle_field" entry may give "view": [x0, y0, x1, y1] (m), the
// specimen box shown (default: the state's discs and 2% around them).
struct FigureImage {
  int width = 0, height = 0;       // px
  std::vector<std::uint8_t> rgba;  // R, G, B, A per pixel, rows top to bottom
};
FigureImage draw_figure(const std::filesystem::path& out, const nlohmann::json& entry);

// How a particle field is plotted: its colour-bar label with units, and the
// sign of the plotted value against the file's (-1 for rotation: files CCW+,
// plots clockwise positive as 003 Fig. 6).
std::string field_label(const std::string& field);
double plotted_sign(const std::string& field);

}  // namespace sb::cases
