#include "bench/checks/checks.hpp"

namespace hil::bench {

std::vector<std::unique_ptr<Check>> makeChecks(const ChecksDef& def, const fwif::Catalogue& catalogue,
                                               const plant::PlantDef& plant) {
  std::vector<std::unique_ptr<Check>> out;
  if (def.commands.enabled) out.push_back(makeCommandCheck(def.commands, plant));
  if (def.cycles.enabled) out.push_back(makeCycleCheck(def.cycles, catalogue));
  if (def.latency.enabled) out.push_back(makeLatencyCheck(def.latency));
  if (def.serve.enabled) out.push_back(makeServeCheck(def.serve));
  if (def.mission.enabled) out.push_back(makeMissionCheck(def.mission));
  if (def.estimator.enabled) out.push_back(makeEstimatorCheck(def.estimator));
  if (def.safety.enabled) out.push_back(makeSafetyCheck(def.safety));
  if (def.loop_time.enabled) out.push_back(makeLoopTimeCheck(def.loop_time));
  if (def.protocol.enabled) out.push_back(makeProtocolCheck(def.protocol));
  return out;
}

}  // namespace hil::bench
