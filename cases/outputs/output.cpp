#include "cases/outputs/output.h"

#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <stdexcept>

namespace sb::cases {

namespace fs = std::filesystem;

namespace {

// Every output is written to <path>.partial first, then renamed.
fs::path partial_of(const fs::path& path) { return path.string() + ".partial"; }

// A write that failed (a full disk, a file-size limit): the run stops here.
[[noreturn]] void write_failed(const fs::path& file) {
  throw std::runtime_error(file.string() + ": write failed (" + std::strerror(errno) +
                           "): the run is stopped; the files written before are intact");
}

}  // namespace

std::string format_double(double v) {
  char buf[32];
  // Shortest of %.15g / %.16g / %.17g that reads back exactly, by
  // to_chars in the general format with a precision (specified as printf's
  // %.*g, so the same text) and from_chars (strtod's value): snprintf and
  // strtod were 2.5% of a 001 case's shearing samples on the first thread.
  char* end = buf;
  for (int prec = 15; prec <= 17; ++prec) {
    end = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, prec).ptr;
    double back = 0.0;
    if (std::from_chars(buf, end, back).ec == std::errc() && back == v) break;
  }
  return std::string(buf, end);
}

std::string format_number(const char* spec, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, spec, v);
  return buf;
}

SeriesWriter::SeriesWriter(const fs::path& path, std::vector<std::string> columns)
    : path_(path), columns_(std::move(columns)) {
  fs::create_directories(path_.parent_path().empty() ? fs::path(".") : path_.parent_path());
  const fs::path tmp = partial_of(path_);
  file_ = std::fopen(tmp.c_str(), "w");
  if (!file_) throw std::runtime_error(tmp.string() + ": cannot open for writing: " + std::strerror(errno));
  for (std::size_t i = 0; i < columns_.size(); ++i) std::fprintf(file_, "%s%s", i ? "," : "", columns_[i].c_str());
  std::fputc('\n', file_);
}

SeriesWriter::~SeriesWriter() {
  if (file_) std::fclose(file_);
}

SeriesWriter::SeriesWriter(SeriesWriter&& o) noexcept
    : path_(std::move(o.path_)), columns_(std::move(o.columns_)), file_(o.file_), rows_(o.rows_) {
  o.file_ = nullptr;
}

SeriesWriter& SeriesWriter::operator=(SeriesWriter&& o) noexcept {
  if (this != &o) {
    if (file_) std::fclose(file_);
    path_ = std::move(o.path_);
    columns_ = std::move(o.columns_);
    file_ = o.file_;
    rows_ = o.rows_;
    o.file_ = nullptr;
  }
  return *this;
}

void SeriesWriter::row(const std::vector<double>& values) {
  if (values.size() != columns_.size())
    throw std::logic_error("series row has " + std::to_string(values.size()) + " values for " +
                           std::to_string(columns_.size()) + " columns");
  for (std::size_t i = 0; i < values.size(); ++i)
    if (!std::isfinite(values[i]))
      throw std::runtime_error("series value '" + columns_[i] + "' is not finite at row " + std::to_string(rows_) +
                               "; the run is stopped rather than writing it");
  std::string line;
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i) line += ',';
    line += format_double(values[i]);
  }
  line += '\n';
  // A full disk (or a file-size limit) stops the run here, naming the file.
  if (std::fputs(line.c_str(), file_) < 0 || std::fflush(file_) != 0) write_failed(partial_of(path_));
  ++rows_;
}

std::uint64_t SeriesWriter::bytes_written() const {
  if (!file_) throw std::logic_error("series writer not open");
  const long at = std::ftell(file_);
  if (at < 0) throw std::runtime_error(partial_of(path_).string() + ": " + std::strerror(errno));
  return static_cast<std::uint64_t>(at);
}

void SeriesWriter::copy_to_final() const {
  fs::copy_file(partial_of(path_), path_, fs::copy_options::overwrite_existing);
}

SeriesWriter SeriesWriter::reopen(const fs::path& path, std::vector<std::string> columns, std::uint64_t bytes,
                                  std::size_t rows) {
  const fs::path tmp = partial_of(path);
  std::error_code ec;
  const std::uintmax_t have = fs::file_size(tmp, ec);
  if (ec || have < bytes)
    throw std::runtime_error(tmp.string() + ": holds " + (ec ? std::string("nothing") : std::to_string(have) + " bytes") +
                             ", the checkpoint counts " + std::to_string(bytes) + ": the series of this run is lost");
  fs::resize_file(tmp, bytes);
  SeriesWriter w;
  w.path_ = path;
  w.columns_ = std::move(columns);
  w.rows_ = rows;
  w.file_ = std::fopen(tmp.c_str(), "a");
  if (!w.file_) throw std::runtime_error(tmp.string() + ": cannot open for writing: " + std::strerror(errno));
  return w;
}

void SeriesWriter::commit() {
  if (!file_) return;
  if (std::fclose(file_) != 0) write_failed(partial_of(path_));
  file_ = nullptr;
  fs::rename(partial_of(path_), path_);
}

void write_atomic(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path().empty() ? fs::path(".") : path.parent_path());
  const fs::path tmp = partial_of(path);
  {
    std::ofstream out(tmp, std::ios::binary);
    if (!out) throw std::runtime_error(tmp.string() + ": cannot open for writing");
    out << text;
    out.flush();
    if (!out) write_failed(tmp);
  }
  fs::rename(tmp, path);
}

void write_json(const fs::path& path, const nlohmann::json& j) { write_atomic(path, j.dump(2) + "\n"); }

nlohmann::json read_json(const fs::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path.string() + ": cannot be read");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(path.string() + ": not valid JSON: " + e.what());
  }
}

PixelGrid pixel_grid(const nlohmann::json& j) {
  return {j.at("nx").get<int>(), j.at("ny").get<int>(), j.at("x0").get<double>(), j.at("y0").get<double>(),
          j.at("pixel").get<double>()};
}

}  // namespace sb::cases
