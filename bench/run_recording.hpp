#pragma once
// What `--record` writes beside a run's reports (issue 18), from the SignalTap's recording, the
// checks' evidence and the fault windows:
//   signals.csv  a row every 20 ms of simulated time: the truth, the estimate's error and the
//                latest value of every firmware signal (states by their DBC names), the faults
//                active then; one header row of "name [unit]".
//   run.mcap     for Foxglove (and any MCAP reader), on Foxglove's well-known JSON schemas:
//                /truth/pose and /firmware/pose (foxglove.PoseInFrame), /scene (the arena, its
//                obstacles, the balls on the floor and the robot: foxglove.SceneUpdate), /evidence
//                (each check's evidence and each fault window: foxglove.Log), /signals (the CSV's
//                row, nested by name), /can/to_firmware and /can/from_firmware (every frame).
// Times are simulated time from 0, so two runs of one seed give byte-identical files.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "bench/run.hpp"
#include "bench/taps/signal_tap.hpp"
#include "plant/plant_def.hpp"

namespace hil::bench {

std::string signalsCsv(const SignalRecording& rec, const std::vector<faults::AppliedWindow>& windows);
std::string runMcap(const SignalRecording& rec, const RunResult& r, const plant::PlantDef& plant);

}  // namespace hil::bench
