#pragma once
// trajectory.png: the run seen from above, drawn with OpenCV — arena walls, obstacles, the
// clearing bin, the balls where they started, the robot's true path (blue) and its own estimate
// (orange), where balls were collected (green) and where serves started (red), the final pose.

#include <filesystem>

#include "bench/run.hpp"
#include "plant/plant_def.hpp"

namespace hil::bench {

// Throws std::runtime_error when the file cannot be written.
void drawTrajectory(const plant::PlantDef& plant, const Trajectory& t, const std::filesystem::path& png);

}  // namespace hil::bench
