// The values a run checkpoint keeps beside the world (shearband run
// --checkpoint-every, cases/protocols/biaxial_checkpoint.cpp), as JSON.
// The checkpoint stores the JSON as CBOR (nlohmann::json::to_cbor): every
// double goes through exactly, NaN included (a clump's snapshot radius),
// which JSON text cannot hold. Each reader throws nlohmann::json's
// exception on a missing or mistyped member; the caller names the file.
#pragma once

#include "analysis/dissipation_map.h"
#include "analysis/polar_histogram.h"
#include "analysis/snapshot.h"
#include "analysis/stress.h"
#include "core/energy_ledger.h"
#include "core/world.h"

#include <nlohmann/json.hpp>

#include <vector>

namespace sb::cases::checkpoint {

nlohmann::json of(const Vec2& v);
Vec2 vec2(const nlohmann::json& j);
nlohmann::json of(const std::vector<Vec2>& v);
std::vector<Vec2> vec2s(const nlohmann::json& j);

nlohmann::json of(const Snapshot& s);
Snapshot snapshot(const nlohmann::json& j);

nlohmann::json of(const StressState& s);
StressState stress(const nlohmann::json& j);

nlohmann::json of(const EnergyLedger& e);
EnergyLedger ledger(const nlohmann::json& j);

nlohmann::json of(const DissipationMap& m);
DissipationMap dissipation_map(const nlohmann::json& j);
nlohmann::json of(const PolarAccumulator& p);
PolarAccumulator polar(const nlohmann::json& j);

}  // namespace sb::cases::checkpoint
