#pragma once
// The bench's checks, built from a scenario's budgets. Each lives in its own file.

#include <memory>
#include <vector>

#include "bench/checks/check.hpp"
#include "bench/checks/check_defs.hpp"
#include "firmware_iface/catalogue.hpp"
#include "plant/plant_def.hpp"

namespace hil::bench {

std::unique_ptr<Check> makeCommandCheck(const CommandCheckDef& def, const plant::PlantDef& plant);
std::unique_ptr<Check> makeCycleCheck(const CycleCheckDef& def, const fwif::Catalogue& catalogue);
std::unique_ptr<Check> makeLatencyCheck(const LatencyCheckDef& def);
std::unique_ptr<Check> makeServeCheck(const ServeCheckDef& def);
std::unique_ptr<Check> makeMissionCheck(const MissionCheckDef& def);
std::unique_ptr<Check> makeEstimatorCheck(const EstimatorCheckDef& def);
std::unique_ptr<Check> makeSafetyCheck(const SafetyCheckDef& def);
std::unique_ptr<Check> makeLoopTimeCheck(const LoopTimeCheckDef& def);
std::unique_ptr<Check> makeProtocolCheck(const ProtocolCheckDef& def);

// Every enabled check of `def`, in report order.
std::vector<std::unique_ptr<Check>> makeChecks(const ChecksDef& def, const fwif::Catalogue& catalogue,
                                               const plant::PlantDef& plant);

}  // namespace hil::bench
