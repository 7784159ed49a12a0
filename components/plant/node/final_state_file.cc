#include "plant/node/final_state_file.h"

#include <cstdio>
#include <stdexcept>
#include <string>

namespace mindstep::plant {

void write_final_state(const PlantState& s, const RunStats& st, const std::filesystem::path& file) {
  FILE* f = std::fopen(file.c_str(), "w");
  if (f == nullptr) throw std::runtime_error(file.string() + ": cannot write the final state");
  // %.17g: every double round-trips, so two files are equal iff the states are bit-identical.
  std::fprintf(f, "step %llu\ntime %.17g\n", static_cast<unsigned long long>(s.step), s.time);
  const auto& r = s.robot;
  std::fprintf(f, "base_position %.17g %.17g %.17g\n", r.base_position.x(), r.base_position.y(),
               r.base_position.z());
  std::fprintf(f, "base_orientation %.17g %.17g %.17g %.17g\n", r.base_orientation.w(),
               r.base_orientation.x(), r.base_orientation.y(), r.base_orientation.z());
  std::fprintf(f, "joint_position");
  for (Eigen::Index j = 0; j < r.joint_positions.size(); ++j)
    std::fprintf(f, " %.17g", r.joint_positions[j]);
  std::fprintf(f, "\njoint_velocity");
  for (Eigen::Index j = 0; j < r.joint_velocities.size(); ++j)
    std::fprintf(f, " %.17g", r.joint_velocities[j]);
  std::fprintf(f, "\n");
  // Run figures after the state (they differ between runs; the state lines above must not).
  std::fprintf(
      f,
      "stats torques %llu rejected %llu missing %llu late %llu saturated %llu overruns %llu "
      "jitter_us %.3f max_period_us %.3f wall_s %.6f step_mean_us %.3f step_max_us %.3f\n",
      (unsigned long long)st.torques, (unsigned long long)st.rejected,
      (unsigned long long)st.missing, (unsigned long long)st.late, (unsigned long long)st.saturated,
      (unsigned long long)st.overruns, st.jitter_us, st.max_period_us, st.wall_s, st.step_mean_us,
      st.step_max_us);
  std::fclose(f);
}

}  // namespace mindstep::plant
