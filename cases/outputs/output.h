// Output files of a run (README.md "Design: Outputs of a case run").
//
// Nothing good is overwritten by something bad: every file is written to
// "<name>.partial" and renamed over "<name>" only when the run (or the
// figure, or the field) completed. A run that stops on an error leaves its
// partial series beside the previous results and a failure.json saying why.
#pragma once

#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

namespace sb::cases {

// A CSV table written row by row to <path>.partial (flushed per row, so a
// long run can be watched), renamed to <path> by commit().
class SeriesWriter {
 public:
  SeriesWriter() = default;
  SeriesWriter(const std::filesystem::path& path, std::vector<std::string> columns);
  ~SeriesWriter();
  SeriesWriter(SeriesWriter&& o) noexcept;
  SeriesWriter& operator=(SeriesWriter&& o) noexcept;

  // Values in column order; every value must be finite (a NaN means the
  // run is broken: it throws instead of writing it).
  void row(const std::vector<double>& values);
  void commit();
  // For a checkpoint: the bytes written so far (rows flushed), and a copy
  // of them as <path> (a complete table of the rows so far), the writer
  // going on. reopen(): a writer that continues <path>.partial from a
  // checkpoint's bytes and rows (what came after them is dropped).
  std::uint64_t bytes_written() const;
  void copy_to_final() const;
  static SeriesWriter reopen(const std::filesystem::path& path, std::vector<std::string> columns, std::uint64_t bytes,
                             std::size_t rows);
  const std::vector<std::string>& columns() const { return columns_; }
  std::size_t rows() const { return rows_; }

 private:
  std::filesystem::path path_;
  std::vector<std::string> columns_;
  std::FILE* file_ = nullptr;
  std::size_t rows_ = 0;
};

// Write text to path atomically (temporary file, then rename).
void write_atomic(const std::filesystem::path& path, const std::string& text);
void write_json(const std::filesystem::path& path, const nlohmann::json& j);
// Read a JSON file; std::runtime_error naming the path if it is missing or
// not valid JSON.
nlohmann::json read_json(const std::filesystem::path& path);

// A pixel grid as the outputs' JSON records it ({x0, y0, pixel, nx, ny}:
// summary.json's outputs.dissipation_grid, a dissipation figure's grid):
// square pixels from the lower-left corner (x0, y0).
struct PixelGrid {
  int nx = 0, ny = 0;           // pixels
  double x0 = 0.0, y0 = 0.0;    // m, lower-left corner
  double pixel = 0.0;           // m, side
};
PixelGrid pixel_grid(const nlohmann::json& j);

// Shortest text that reads back to the same double (%.17g); used for every
// number written, so outputs are bit-identical between identical runs and
// fields keep full precision.
std::string format_double(double v);

// One number in a printf format (e.g. "%.3g"), for tables and messages
// meant for reading, not for reading back.
std::string format_number(const char* spec, double v);

}  // namespace sb::cases
