// `shearband movie <out-dir> --field <name> --out band.mp4`: a particle
// field of a finished run as an MP4, one frame per saved field state in time
// (state_timeline, outputs_vtk.h), encoded by Debian's ffmpeg.
//
// Frames are the field figures (cases/outputs/outputs_figures.h, drawn from
// the saved fields) with what a movie needs to be read: one colour scale
// over all frames (--range, else the 2-98 percentile of every frame's
// values pooled, in the plotted units: rotation clockwise positive), one
// specimen box (the union of the states' discs, 2% around), and the axial
// strain and stress ratio (series.csv's row at the state's step) as the
// title of each. Many states come from [fields] every_strain (those states
// have no figures of their own).
//
// Encoding: RGBA frames are piped to `ffmpeg -f rawvideo`, H.264
// (libx264, CRF 18) where the ffmpeg build has it, else MPEG-4 part 2
// (ffmpeg's own mpeg4, -q:v 3); yuv420p for players, which needs even
// width and height. The MP4 is written as <out>.partial and renamed.
#pragma once

#include <nlohmann/json.hpp>

#include <filesystem>
#include <optional>
#include <string>
#include <utility>

namespace sb::cases {

struct MovieOptions {
  std::filesystem::path run;        // a finished run's folder
  std::string field;                // a per-grain field saved at the states (outputs_spec.h)
  std::filesystem::path out;        // the .mp4 to write
  int fps = 10;                     // frames per second
  int width = 720, height = 960;    // px, even
  int supersample = 2;              // 1..8
  std::optional<std::pair<double, double>> range;  // plotted units; default: pooled 2-98 percentile
};

// Writes the movie; returns its numbers (file, frames, states, range,
// encoder, size). Throws naming the cause: ffmpeg missing, a field not
// saved, no renderer.
nlohmann::json write_movie(const MovieOptions& o);

}  // namespace sb::cases
