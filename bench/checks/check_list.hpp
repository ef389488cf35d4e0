#pragma once
// Every check of the bench, listed once, in report order. A new check is one pair of files in
// this folder — `<name>_check.hpp` with its budgets (kName, kAbout, describe(), validate()) and
// its makeCheck() factory, `<name>_check.cpp` with the Check (CMake picks it up) — and one
// entry in this list; its YAML keys, their docs (docs/scenario.md, checked by a test), their
// validation and its place in every run follow. A check that reads frames alone says
// kFramesOnly = true: it then judges an offline re-check without the run's truth too.

#include "bench/checks/check_set.hpp"
#include "bench/checks/command_check.hpp"
#include "bench/checks/cycle_check.hpp"
#include "bench/checks/estimator_check.hpp"
#include "bench/checks/latency_check.hpp"
#include "bench/checks/loop_time_check.hpp"
#include "bench/checks/map_check.hpp"
#include "bench/checks/mission_check.hpp"
#include "bench/checks/protocol_check.hpp"
#include "bench/checks/route_check.hpp"
#include "bench/checks/safety_check.hpp"
#include "bench/checks/serve_check.hpp"
#include "bench/checks/state_check.hpp"
#include "bench/checks/storage_check.hpp"

namespace hil::bench {

using ChecksDef = CheckSet<CommandCheckDef, CycleCheckDef, LatencyCheckDef, ServeCheckDef, MissionCheckDef, RouteCheckDef,
                           StateCheckDef, StorageCheckDef, EstimatorCheckDef, MapCheckDef, SafetyCheckDef, LoopTimeCheckDef,
                           ProtocolCheckDef>;

}  // namespace hil::bench
