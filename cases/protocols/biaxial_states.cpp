// Stage states of the biaxial test: saving the world and the protocol at
// the end of each preparation stage ([output] save_states) and resuming a
// case from one ([case] start_from). Split from biaxial_run.cpp.
#include "cases/protocols/biaxial_run.h"

#include "cases/outputs/output.h"

#include <fstream>
#include <sstream>

namespace sb::cases {

// --- stage states ------------------------------------------------------------------
//
// A stage state is one file: the world as World::save() writes it, with
// this runner's protocol state as the world's owner data, a JSON text
// (nlohmann writes doubles in the shortest form that reads back to the
// same bits, so the state comes back exactly). States are written only
// between preparation stages, where the shearing members (strain rate,
// references h0/a0/w0, ramp) are not yet set; shear()
// sets them as in a straight run.

namespace {

constexpr int kProtocolVersion = 1;
constexpr const char* kProtocolFormat = "shearband biaxial protocol";

const char* lateral_name(Lateral l) {
  return l == Lateral::kWalls ? "walls" : l == Lateral::kGrainPressure ? "grain_pressure" : "membrane";
}
const char* specimen_name(SpecimenKind k) { return k == SpecimenKind::kHex ? "hex" : "random"; }

// The case's name of a law alternative (core/laws.h's AnyLawTable order).

// The case-file table a pair of materials comes from (case_common.h).
std::string pair_label(int a, int b) {
  static const char* tables[] = {"contact", "contact.wall", "contact.membrane", "contact.side_wall"};
  static_assert(std::size(tables) == kMaterialCount, "name every material");
  if (a > b) std::swap(a, b);
  if (a == kGrain) return tables[b];
  return std::string(tables[a]) + " against " + tables[b];
}

// "text" (built by appending: GCC 12 warns, wrongly, on "\"" + s + "\"").
std::string quoted(const std::string& s) {
  std::string q(1, '"');
  q += s;
  q += '"';
  return q;
}

nlohmann::json membrane_json(const Membrane& m) { return {{"bodies", m.bodies}, {"side", m.side}, {"radius", m.radius}}; }
Membrane membrane_of(const nlohmann::json& j) {
  Membrane m;
  m.bodies = j.at("bodies").get<std::vector<Index>>();
  m.side = j.at("side").get<double>();
  m.radius = j.at("radius").get<double>();
  return m;
}

}  // namespace

const char* BiaxialRun::stage_name(Stage s) {
  switch (s) {
    case Stage::kNone: return "none";
    case Stage::kExpansion: return "expansion";
    case Stage::kConsolidation: return "consolidation";
    case Stage::kLateral: return "lateral";
  }
  return "unknown";
}

// Saving changes nothing in the world (core/world.h, save()): a run that
// saves its stage states, one that does not, and one resumed from a state
// continue alike, bit for bit.
void BiaxialRun::end_stage(Stage stage, const nlohmann::json& stages) {
  if (c_.save_states) save_state(stage, opts_.out / (std::string("state_") + stage_name(stage) + ".bin"), stages);
  done_ = stage;
  stages_done_ = stages;
  if (checkpointing()) write_checkpoint(nullptr);
}

void BiaxialRun::save_state(Stage stage, const std::filesystem::path& file, const nlohmann::json& stages) {
  std::ostringstream out;
  world_.save(out, protocol_state(stage, stages).dump());
  write_atomic(file, out.str());
  saved_states_.push_back(file.string());
}

nlohmann::json BiaxialRun::protocol_state(Stage stage, const nlohmann::json& stages) const {
  nlohmann::json j;
  j["format"] = kProtocolFormat;
  j["version"] = kProtocolVersion;
  j["stage"] = stage_name(stage);
  j["stages"] = stages;
  j["specimen_report"] = specimen_.report;
  // What the stages so far were run with, for check_state_fits().
  j["case"] = {{"name", c_.info.name},
               {"specimen", specimen_name(c_.specimen)},
               {"clump", c_.clump},
               {"count", c_.random.count},
               {"d50", c_.d50},
               {"density", c_.density},
               {"pressure", c_.pressure},
               {"lateral", lateral_name(c_.lateral)},
               {"membrane",
                {{"diameter", c_.membrane.diameter}, {"kn", c_.membrane.kn}, {"ks", c_.membrane.ks},
                 {"strength", c_.membrane.strength}, {"density", c_.membrane.density}}},
               {"grain_bin", c_.grain_bin}};
  j["grains"] = specimen_.grains;
  j["final_radius"] = specimen_.final_radius;
  j["is_grain"] = is_grain_;
  j["solid_area"] = specimen_.solid_area;
  j["mean_diameter"] = specimen_.mean_diameter;
  j["walls"] = {box().bottom, box().top, box().left, box().right};
  j["lateral_in_place"] = lateral_name(lateral_);
  j["membranes"] = {membrane_json(membrane_left_), membrane_json(membrane_right_)};
  j["grain_pressure"] = {{"bin", grain_pressure_.bin}, {"grains", grain_pressure_.grains}};
  j["p_lateral"] = p_lateral_;
  j["target"] = target_;
  j["load_moment"] = {load_moment_(0, 0), load_moment_(0, 1), load_moment_(1, 0), load_moment_(1, 1)};
  j["clump_growth"] = specimen_.clump_growth;
  return j;
}

// Restore the world (World::restore names the file's problems), then the
// protocol state; check that the case fits before any step; the stages
// still to run are preparation ones with the case's law and damping.
void BiaxialRun::resume(const std::string& file) {
  const std::string where = "case.start_from = \"" + file + "\": ";
  std::ifstream in(file, std::ios::binary);
  if (!in) throw CaseError(where + "cannot open the file");
  const std::string owner = world_.restore(in, file);
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(owner);
  } catch (const nlohmann::json::exception&) {
    throw CaseError(where + "the file holds a world but no biaxial protocol state (was it written by a biaxial run?)");
  }
  try {
    if (!j.is_object() || j.value("format", "") != kProtocolFormat)
      throw CaseError(where + "the file holds a world but no biaxial protocol state (was it written by a biaxial run?)");
    if (j.at("version").get<int>() != kProtocolVersion)
      throw CaseError(where + "biaxial protocol version " + j.at("version").dump() + "; this build reads " +
                      std::to_string(kProtocolVersion));
    read_protocol_state(j, file);
    check_state_fits(j.at("case"), file);
  } catch (const nlohmann::json::exception& e) {
    throw CaseError(where + "the biaxial protocol state is incomplete: " + e.what());
  }
  if (resumed_ < Stage::kLateral) {
    world_.update_law(prep_friction_law());
    world_.set_local_damping(c_.prep.local_damping >= 0.0 ? c_.prep.local_damping : c_.world.local_damping);
  }
}

void BiaxialRun::read_protocol_state(const nlohmann::json& j, const std::string& file) {
  const std::string where = "case.start_from = \"" + file + "\": ";
  const std::string stage = j.at("stage").get<std::string>();
  if (stage == "expansion")
    resumed_ = Stage::kExpansion;
  else if (stage == "consolidation")
    resumed_ = Stage::kConsolidation;
  else if (stage == "lateral")
    resumed_ = Stage::kLateral;
  else
    throw CaseError(where + "unknown stage '" + stage + "'");
  resumed_stages_ = j.at("stages");
  specimen_.report = j.at("specimen_report");
  specimen_.grains = j.at("grains").get<std::vector<Index>>();
  specimen_.final_radius = j.at("final_radius").get<std::vector<double>>();
  is_grain_ = j.at("is_grain").get<std::vector<std::uint8_t>>();
  specimen_.solid_area = j.at("solid_area").get<double>();
  specimen_.mean_diameter = j.at("mean_diameter").get<double>();
  const auto walls = j.at("walls").get<std::array<Index, 4>>();
  specimen_.walls = {walls[0], walls[1], walls[2], walls[3]};
  const std::string lateral = j.at("lateral_in_place").get<std::string>();
  if (lateral != "walls" && lateral != "membrane" && lateral != "grain_pressure")
    throw CaseError(where + "unknown lateral boundary '" + lateral + "'");
  lateral_ = lateral == "walls" ? Lateral::kWalls : lateral == "grain_pressure" ? Lateral::kGrainPressure : Lateral::kMembrane;
  membrane_left_ = membrane_of(j.at("membranes").at(0));
  membrane_right_ = membrane_of(j.at("membranes").at(1));
  grain_pressure_.bin = j.at("grain_pressure").at("bin").get<double>();
  grain_pressure_.grains = j.at("grain_pressure").at("grains").get<std::vector<Index>>();
  p_lateral_ = j.at("p_lateral").get<double>();
  target_ = j.at("target").get<double>();
  const auto m = j.at("load_moment").get<std::array<double, 4>>();
  load_moment_ << m[0], m[1], m[2], m[3];
  specimen_.clump_growth = j.at("clump_growth").get<bool>();

  // Every index the protocol follows must be in the restored world.
  const Index nb = world_.bodies().size(), nw = world_.walls().size();
  auto bodies_ok = [nb](const std::vector<Index>& v) {
    return std::all_of(v.begin(), v.end(), [nb](Index b) { return b >= 0 && b < nb; });
  };
  const bool ok = std::all_of(walls.begin(), walls.end(), [nw](Index w) { return w >= 0 && w < nw; }) &&
                  bodies_ok(specimen_.grains) && bodies_ok(membrane_left_.bodies) && bodies_ok(membrane_right_.bodies) &&
                  bodies_ok(grain_pressure_.grains) && is_grain_.size() == static_cast<std::size_t>(nb) &&
                  !specimen_.grains.empty();
  if (!ok) throw CaseError(where + "the biaxial protocol state does not match the world it was saved with");
}

// The keys the stages held by the state used must still describe it
// (biaxial_case.h, "Stage states"); the first that does not is named.
void BiaxialRun::check_state_fits(const nlohmann::json& saved, const std::string& file) const {
  auto differs = [&](const std::string& key, const std::string& in_case, const std::string& in_state) {
    throw CaseError("case.start_from = \"" + file + "\": " + key + " = " + in_case + " in the case, " + in_state +
                    " in the saved state (prepared up to the end of stage '" + stage_name(resumed_) +
                    "'); keep what those stages used, or prepare the specimen again");
  };
  auto number = [&](const std::string& key, double in_case, double in_state) {
    if (in_case != in_state) differs(key, format_double(in_case), format_double(in_state));
  };
  auto text = [&](const std::string& key, const std::string& in_case, const std::string& in_state) {
    if (in_case != in_state) differs(key, quoted(in_case), quoted(in_state));
  };
  text("specimen.kind", specimen_name(c_.specimen), saved.at("specimen").get<std::string>());
  text("specimen.clump", c_.clump, saved.at("clump").get<std::string>());
  if (c_.specimen == SpecimenKind::kRandom)
    number("specimen.count", c_.random.count, saved.at("count").get<double>());
  number("specimen: the median grain diameter d50", c_.d50, saved.at("d50").get<double>());
  number("specimen.density", c_.density, saved.at("density").get<double>());

  const WorldSettings& w = world_.settings();  // as saved
  const WorldSettings& cw = c_.world;
  number("world.thickness", cw.thickness, w.thickness);
  number("world.gravity (x)", cw.gravity.x(), w.gravity.x());
  number("world.gravity (y)", cw.gravity.y(), w.gravity.y());
  number("world.dt", cw.dt, w.dt);
  number("world.dt_safety", cw.dt_safety, w.dt_safety);
  number("world.skin_ratio", cw.skin_ratio, w.skin_ratio);
  number("world.max_overlap_ratio", cw.max_overlap_ratio, w.max_overlap_ratio);
  if (cw.scale_damped_inertia != w.scale_damped_inertia)
    differs("world.scale_damped_inertia", cw.scale_damped_inertia ? "true" : "false",
            w.scale_damped_inertia ? "true" : "false");
  if (cw.implicit_dashpots != w.implicit_dashpots)
    differs("world.implicit_dashpots", cw.implicit_dashpots ? "true" : "false", w.implicit_dashpots ? "true" : "false");
  number("world (skin)", cw.skin, w.skin);
  number("world (dt_interval)", cw.dt_interval, w.dt_interval);
  number("world (max_move_ratio)", cw.max_move_ratio, w.max_move_ratio);

  // The contact springs of the state were built with these stiffnesses.
  if (world_.law().index() != c_.law.index())
    differs("contact.law", quoted(law_label(c_.law)), quoted(law_label(world_.law())));
  std::visit(
      [&](const auto& state_law) {
        const auto& case_law = std::get<std::decay_t<decltype(state_law)>>(c_.law);
        number("contact: the number of materials", case_law.n_materials, state_law.n_materials);
        for (int a = 0; a < case_law.n_materials; ++a)
          for (int b = a; b < case_law.n_materials; ++b) {
            number(pair_label(a, b) + ".kn", case_law.at(a, b).normal.kn, state_law.at(a, b).normal.kn);
            number(pair_label(a, b) + ".ks", case_law.at(a, b).tangential.ks, state_law.at(a, b).tangential.ks);
          }
      },
      world_.law());

  if (resumed_ >= Stage::kConsolidation) number("boundary.pressure", c_.pressure, saved.at("pressure").get<double>());
  if (resumed_ >= Stage::kLateral) {
    text("boundary.lateral", lateral_name(c_.lateral), saved.at("lateral").get<std::string>());
    if (c_.lateral == Lateral::kMembrane) {
      const nlohmann::json& m = saved.at("membrane");
      number("membrane.diameter", c_.membrane.diameter, m.at("diameter").get<double>());
      number("membrane.kn", c_.membrane.kn, m.at("kn").get<double>());
      number("membrane.ks", c_.membrane.ks, m.at("ks").get<double>());
      number("membrane.strength", c_.membrane.strength, m.at("strength").get<double>());
      number("membrane.density", c_.membrane.density, m.at("density").get<double>());
    }
    if (c_.lateral == Lateral::kGrainPressure)
      number("boundary.grain_bin", c_.grain_bin, saved.at("grain_bin").get<double>());
  }
}

}  // namespace sb::cases
