#pragma once
// The run recording: a CSV of the base pose and joint positions (t, x, y, z, qw, qx, qy, qz,
// joints in actuated order), the format mindstep-render --run reads.

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "plant/plant_simulation.h"

namespace mindstep::plant {

class RunRecord {
 public:
  /// Opens `file` and writes the header; throws std::runtime_error when it cannot be opened.
  RunRecord(const std::filesystem::path& file, const std::vector<std::string>& joints, int every);

  /// Appends a row for `state` when its step is a multiple of `every`.
  void row(const PlantState& state);

  /// Closes the file; false when the buffered writes failed.
  bool close();

 private:
  // Recording is buffered by stdio and flushed at the end; a row is ~600 bytes, so 100 Hz over
  // the paper's 5-min phase stays under 20 MB.
  // Owned so that a run ended by an exception (e.g. divergence) still flushes what it recorded.
  std::unique_ptr<FILE, int (*)(FILE*)> file_{nullptr, &std::fclose};
  std::uint64_t every_;
};

}  // namespace mindstep::plant
