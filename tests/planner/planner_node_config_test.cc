// The planner process's configuration: the stair deployment reads as written, inputs next to the
// file, misspelt keys and bad values name the file and the key path.

#include "planner/node/planner_node_config.h"

#include <gtest/gtest.h>

#include "support/shared_data.h"

namespace mindstep::planner {
namespace {

std::string error_of(const std::string& yaml) {
  try {
    auto root = common::ConfigNode::load_string(yaml, "planner.yaml");
    read_planner_node_config(root);
  } catch (const common::ConfigError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(PlannerNodeConfig, TheStairDeploymentReadsAsWritten) {
  const auto file = test::source_dir() / "deploy/config/planner_stair.yaml";
  auto root = common::ConfigNode::load_file(file);
  const auto c = read_planner_node_config(root);
  EXPECT_EQ(c.robot, file.parent_path() / "../../models/hrp2/robot.yaml");
  EXPECT_TRUE(std::filesystem::is_directory(c.scenes_dir)) << c.scenes_dir;
  EXPECT_EQ(c.output_file, "planned_plan.yaml");
  EXPECT_EQ(c.ack_timeout_s, 2.0);
  EXPECT_EQ(c.search.max_posture_calls, 60);
  EXPECT_EQ(c.search.max_expansions, 100);
  EXPECT_EQ(c.search.seed, 1u);
  EXPECT_EQ(c.search.robot_surfaces,
            (std::vector<std::string>{"LeftSole", "RightSole", "LeftPalm", "RightPalm"}));
  EXPECT_EQ(c.search.posture.support_margin, 0.015);
  EXPECT_EQ(c.search.posture.collision_margin, 0.02);
  EXPECT_EQ(c.search.com_lead, 0.04);
  // Untouched: the search's own posture defaults, not the generator's.
  EXPECT_EQ(c.search.posture.weight_position,
            ContactPlannerConfig::search_posture_defaults().weight_position);
}

TEST(PlannerNodeConfig, DefaultsWithoutTheSection) {
  auto root = common::ConfigNode::load_string("dds: {domain_id: 3}", "planner.yaml");
  const auto c = read_planner_node_config(root);
  EXPECT_EQ(c.robot, "models/hrp2/robot.yaml");  // a default is not moved next to the file
  EXPECT_EQ(c.scenes_dir, "models/scenes");
}

TEST(PlannerNodeConfig, MisspeltKeysAndBadValuesNameTheirPath) {
  EXPECT_EQ(
      error_of("planner: {search: {max_posture_cals: 3}}")
          .find("planner.yaml: planner.search.max_posture_cals: unknown key (expected one of: "),
      0u);
  EXPECT_EQ(error_of("planner: {search: {seed: -1}}"),
            "planner.yaml: planner.search.seed: '-1': expected >= 0");
  EXPECT_EQ(error_of("planner: {ack_timeout_s: .nan}"),
            "planner.yaml: planner.ack_timeout_s: '.nan': expected >= 0");
  EXPECT_EQ(error_of("planner: {search: {max_contacts: three}}"),
            "planner.yaml: planner.search.max_contacts: cannot convert 'three' to an integer");
  EXPECT_EQ(error_of("planner: {search: {max_contacts: 0}}").find("planner.yaml: planner.search: "),
            0u);
}

TEST(PlannerNodeConfig, TheDumpReadsBackToTheSameConfiguration) {
  auto root =
      common::ConfigNode::load_file(test::source_dir() / "deploy/config/planner_stair.yaml");
  const auto c = read_planner_node_config(root);
  const std::string text = common::to_yaml_text(dump_planner_node_config(c));
  auto again = common::ConfigNode::load_string(text, "<dump>");
  const auto r = read_planner_node_config(again);
  EXPECT_EQ(common::to_yaml_text(dump_planner_node_config(r)), text);
  EXPECT_EQ(r.search.goal_yaw_tolerance, c.search.goal_yaw_tolerance);
}

}  // namespace
}  // namespace mindstep::planner
