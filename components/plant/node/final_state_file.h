#pragma once
// The plant's final state as text, written at the end of a run: two lockstep runs are compared
// by comparing their files.

#include <cstdint>
#include <filesystem>

#include "plant/plant_simulation.h"

namespace mindstep::plant {

/// Figures of a run, written after the state.
struct RunStats {
  std::uint64_t torques = 0, rejected = 0, missing = 0, late = 0, saturated = 0, overruns = 0;
  double jitter_us = 0, max_period_us = 0, wall_s = 0;
  /// Cost of one simulation step (PlantSimulation::step: dynamics, contact, integration), us.
  double step_mean_us = 0, step_max_us = 0;
};

/// Writes `state` and `stats` to `file`; throws std::runtime_error when it cannot be opened.
void write_final_state(const PlantState& state, const RunStats& stats,
                       const std::filesystem::path& file);

}  // namespace mindstep::plant
