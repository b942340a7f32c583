// Run checkpoints of the biaxial test: `shearband run --checkpoint-every`
// writes <out>/checkpoint.bin at each preparation stage's end and while
// shearing; SIGINT / SIGTERM write one and stop; `shearband resume <out>`
// continues the run from it, bit for bit.
//
// The file is a world state (World::save: versioned, checksummed, and
// without touching the world, so a run that checkpoints is the run that
// does not) whose owner data is CBOR (nlohmann::json::to_cbor: doubles
// exactly, NaN included) of
//   format, version   kFormat, kVersion
//   source            the case as resolved: file name, text, --set list
//   options           the checkpoint interval (steps, seconds), the threads
//   protocol          the stage state (biaxial_states.cpp) as of the last
//                     preparation stage finished
//   shear             null, or the shearing state (biaxial_shear.cpp,
//                     shear_state): the runner's references, the ledger,
//                     the records' track, the bytes of series.csv.partial
//                     so far, the outputs' accumulators and saved states
// A checkpoint at a stage end resumes with the next stage; one in the
// shearing continues it after the checkpoint's step.
#include "cases/outputs/output.h"
#include "cases/protocols/biaxial_run.h"
#include "cases/protocols/stop_request.h"

#include <cstdio>
#include <fstream>
#include <sstream>

namespace sb::cases {

namespace {

constexpr const char* kFormat = "shearband run checkpoint";
constexpr int kVersion = 1;
constexpr const char* kFile = "checkpoint.bin";

nlohmann::json owner_of(const std::string& bytes, const std::string& file) {
  nlohmann::json j;
  try {
    j = nlohmann::json::from_cbor(bytes);
  } catch (const nlohmann::json::exception&) {
    throw CaseError(file + ": holds a world but no run checkpoint (a stage state? use case.start_from for those)");
  }
  if (!j.is_object() || j.value("format", "") != kFormat)
    throw CaseError(file + ": holds a world but no run checkpoint (a stage state? use case.start_from for those)");
  if (j.at("version").get<int>() != kVersion)
    throw CaseError(file + ": run checkpoint version " + j.at("version").dump() + "; this build reads " +
                    std::to_string(kVersion));
  return j;
}

}  // namespace

std::filesystem::path checkpoint_file(const std::filesystem::path& out) { return out / kFile; }

ResumeSource read_checkpoint_source(const std::filesystem::path& out) {
  const std::filesystem::path file = checkpoint_file(out);
  std::ifstream in(file, std::ios::binary);
  if (!in)
    throw CaseError(file.string() + ": no checkpoint to resume from (the run was started without --checkpoint-every, "
                                    "or it finished)");
  World scratch;
  const nlohmann::json j = owner_of(scratch.restore(in, file.string()), file.string());
  try {
    ResumeSource r;
    const nlohmann::json& s = j.at("source");
    r.source = {s.at("name").get<std::string>(), s.at("text").get<std::string>(), s.at("sets").get<std::vector<std::string>>()};
    r.checkpoint_every_steps = j.at("options").at("steps").get<std::int64_t>();
    r.checkpoint_every_s = j.at("options").at("seconds").get<double>();
    r.threads = j.at("options").value("threads", 1);  // checkpoints before --threads: one
    return r;
  } catch (const nlohmann::json::exception& e) {
    throw CaseError(file.string() + ": the run checkpoint is incomplete: " + e.what());
  }
}

bool BiaxialRun::checkpoint_due(std::int64_t shear_steps_done) const {
  if (opts_.checkpoint_every_steps > 0 && shear_steps_done % opts_.checkpoint_every_steps == 0) return true;
  return opts_.checkpoint_every_s > 0.0 &&
         std::chrono::duration<double>(std::chrono::steady_clock::now() - last_checkpoint_).count() >= opts_.checkpoint_every_s;
}

void BiaxialRun::write_checkpoint(const nlohmann::json* shear) {
  nlohmann::json j;
  j["format"] = kFormat;
  j["version"] = kVersion;
  j["source"] = {{"name", opts_.source.name}, {"text", opts_.source.text}, {"sets", opts_.source.sets}};
  j["options"] = {
      {"steps", opts_.checkpoint_every_steps}, {"seconds", opts_.checkpoint_every_s}, {"threads", opts_.threads}};
  j["protocol"] = protocol_state(done_, stages_done_);
  j["shear"] = shear ? *shear : nlohmann::json(nullptr);
  const std::vector<std::uint8_t> cbor = nlohmann::json::to_cbor(j);
  std::ostringstream out;
  world_.save(out, std::string_view(reinterpret_cast<const char*>(cbor.data()), cbor.size()));
  write_atomic(checkpoint_file(opts_.out), out.str());
  last_checkpoint_ = std::chrono::steady_clock::now();
}

// The world, then the protocol state as a stage state would give it (the
// stages done and their reports), then the shearing state if there is one.
// The case is the checkpoint's own (read_checkpoint_source), so it fits.
void BiaxialRun::resume_checkpoint(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw CaseError(file.string() + ": cannot open the checkpoint");
  const nlohmann::json j = owner_of(world_.restore(in, file.string()), file.string());
  try {
    read_protocol_state(j.at("protocol"), file.string());
    done_ = resumed_;
    stages_done_ = resumed_stages_;
    shear_resume_ = j.at("shear");
  } catch (const nlohmann::json::exception& e) {
    throw CaseError(file.string() + ": the run checkpoint is incomplete: " + e.what());
  }
  if (shear_resume_.is_null() && resumed_ < Stage::kLateral) {
    world_.update_law(prep_friction_law());
    world_.set_local_damping(c_.prep.local_damping >= 0.0 ? c_.prep.local_damping : c_.world.local_damping);
  }
}

// A checkpoint of what has run (the shearing loop has copied the rows so
// far to series.csv; the partial file goes on for the resumed run), and
// one line on how to go on.
void BiaxialRun::stop_on_request(const nlohmann::json* shear) {
  // While preparing, the world is inside a stage: the checkpoint to resume
  // from is the last stage end's, written only when checkpointing.
  const bool can_resume = shear || (done_ != Stage::kNone && checkpointing());
  if (shear) write_checkpoint(shear);
  std::ostringstream m;
  m << "stopped by signal " << stop_signal() << " at step " << world_.step_index();
  if (shear) m << " (shearing, series.csv holds the records so far)";
  else m << " (preparing, after stage '" << stage_name(done_) << "')";
  if (can_resume)
    m << "; continue with: shearband resume " << opts_.out.string();
  else
    m << " before the first checkpoint: run the case again";
  throw StopRequested(m.str());
}

}  // namespace sb::cases
