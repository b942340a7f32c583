// Loading and running a case file: `shearband run` and `shearband check`.
#pragma once

#include "cases/input/case_reader.h"
#include "cases/protocols/run_options.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace sb::cases {

// Validate the whole case (every key read, ranges checked, unknown keys
// rejected) without running it. Throws CaseError.
void check_case(CaseReader& reader);

// The case as given (the file's text and the --set list, kept in run
// checkpoints), and its reader with the overrides applied. CaseError if
// the file cannot be read.
CaseSource case_source(const std::string& file, const std::vector<std::string>& sets);
CaseReader reader_of(const CaseSource& source);

// An --out folder that holds another run's results (summary.json,
// series.csv, its partial file, a checkpoint) is refused, naming the file
// and the ways on (--force, `shearband resume`), unless `force`.
void refuse_used_out(const std::filesystem::path& out, bool force);

// Validate, then run; writes series.csv and summary.json (and the kind's
// other outputs) to opts.out and returns the summary.
nlohmann::json run_case(CaseReader& reader, const RunOptions& opts);

}  // namespace sb::cases
