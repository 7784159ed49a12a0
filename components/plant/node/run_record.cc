#include "plant/node/run_record.h"

#include <stdexcept>

namespace mindstep::plant {

RunRecord::RunRecord(const std::filesystem::path& file, const std::vector<std::string>& joints,
                     int every)
    : every_(static_cast<std::uint64_t>(every)) {
  file_.reset(std::fopen(file.c_str(), "w"));
  if (file_ == nullptr)
    throw std::runtime_error(file.string() + ": cannot open the run record for writing");
  std::fprintf(file_.get(), "t,x,y,z,qw,qx,qy,qz");
  for (const auto& j : joints) std::fprintf(file_.get(), ",%s", j.c_str());
  std::fprintf(file_.get(), "\n");
}

void RunRecord::row(const PlantState& state) {
  if (state.step % every_ != 0) return;
  FILE* f = file_.get();
  const auto& r = state.robot;
  std::fprintf(f, "%.6f,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g", state.time, r.base_position.x(),
               r.base_position.y(), r.base_position.z(), r.base_orientation.w(),
               r.base_orientation.x(), r.base_orientation.y(), r.base_orientation.z());
  for (Eigen::Index j = 0; j < r.joint_positions.size(); ++j)
    std::fprintf(f, ",%.9g", r.joint_positions[j]);
  std::fprintf(f, "\n");
}

bool RunRecord::close() { return std::fclose(file_.release()) == 0; }

}  // namespace mindstep::plant
