#include "cases/app/run.h"

#include "cases/input/case_common.h"
#include "cases/outputs/output.h"
#include "cases/protocols/biaxial_run.h"
#include "cases/protocols/compression_case.h"

#include <toml++/toml.h>

#include <fstream>
#include <sstream>

namespace sb::cases {

namespace {

const std::vector<std::string> kKinds = {"biaxial", "compression"};

// The case as read (after overrides), echoed into summary.json.
nlohmann::json echo_of(const CaseReader& r) {
  std::ostringstream s;
  s << toml::json_formatter{r.table()};
  return nlohmann::json::parse(s.str());
}

}  // namespace

CaseSource case_source(const std::string& file, const std::vector<std::string>& sets) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw CaseError(file + ": cannot open the case file");
  std::ostringstream text;
  text << in.rdbuf();
  return {file, text.str(), sets};
}

CaseReader reader_of(const CaseSource& source) {
  auto r = CaseReader::from_string(source.text, source.name);
  for (const auto& s : source.sets) r.set(s);
  return r;
}

void refuse_used_out(const std::filesystem::path& out, bool force) {
  if (force) return;
  for (const char* f : {"summary.json", "series.csv", "series.csv.partial", "checkpoint.bin"})
    if (std::filesystem::exists(out / f))
      throw CaseError("--out " + out.string() + " holds another run's results (" + f +
                      "): pass --force to write over them, or `shearband resume " + out.string() +
                      "` to continue a stopped run");
}

void check_case(CaseReader& r) {
  const CaseInfo info = read_case_info(r, kKinds);
  if (info.kind == "compression") load_compression(r, info);
  if (info.kind == "biaxial") load_biaxial(r, info);
  r.finish();
}

nlohmann::json run_case(CaseReader& r, const RunOptions& opts) {
  const CaseInfo info = read_case_info(r, kKinds);
  const nlohmann::json echo = echo_of(r);
  if (info.kind == "compression") {
    CompressionCase c = load_compression(r, info);
    r.finish();
    c.world.threads = opts.threads;
    return run_compression(c, opts, echo);
  }
  if (info.kind == "biaxial") {
    BiaxialCase c = load_biaxial(r, info);
    r.finish();
    c.world.threads = opts.threads;
    return run_biaxial(c, opts, echo);
  }
  r.fail("case.kind", "unknown case kind");
}

}  // namespace sb::cases
