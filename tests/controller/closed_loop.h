#pragma once
// The closed-loop harness of the stair-climb, way-point and push tests: climb::ClosedLoop (tools/
// climb) on the repository's models.

#include <string>

#include "climb/closed_loop.h"
#include "support/shared_data.h"

namespace mindstep::controller::test {

struct ClosedLoop : climb::ClosedLoop {
  /// `plan_file` under models/plans.
  ClosedLoop(const std::string& scene_name, const std::string& plan_file,
             const WholeBodyControllerConfig& config = {})
      : climb::ClosedLoop(models(), scene_name,
                          plans::load_contact_plan(models() / "plans" / plan_file), config) {}
  /// A plan made in memory (e.g. by the planner).
  ClosedLoop(const std::string& scene_name, const plans::ContactPlan& contact_plan,
             const WholeBodyControllerConfig& config = {})
      : climb::ClosedLoop(models(), scene_name, contact_plan, config) {}

  static std::filesystem::path models() { return mindstep::test::source_dir() / "models"; }
};

using climb::surface_pose;

}  // namespace mindstep::controller::test
