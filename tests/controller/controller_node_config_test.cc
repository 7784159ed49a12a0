// The controller process's configuration: the deployment files read as written, defaults stay
// the core's, misspelt keys and bad values are errors naming the file and the key path, and an
// empty --set restores a default.

#include "controller/node/controller_node_config.h"

#include <gtest/gtest.h>

#include "support/shared_data.h"

namespace mindstep::controller {
namespace {

std::filesystem::path deploy(const std::string& name) {
  return test::source_dir() / "deploy/config" / name;
}

ControllerNodeConfig read_file(const std::filesystem::path& file) {
  auto root = common::ConfigNode::load_file(file);
  return read_controller_node_config(root);
}

std::string error_of(const std::string& yaml) {
  try {
    auto root = common::ConfigNode::load_string(yaml, "controller.yaml");
    read_controller_node_config(root);
  } catch (const common::ConfigError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(ControllerNodeConfig, TheStairDeploymentReadsAsWritten) {
  const auto file = deploy("controller_stair.yaml");
  const auto c = read_file(file);
  // Inputs are relative to the file's folder.
  EXPECT_EQ(c.robot, file.parent_path() / "../../models/hrp2/robot.yaml");
  EXPECT_EQ(c.scene, file.parent_path() / "../../models/scenes/stair.yaml");
  EXPECT_EQ(c.plan_file, file.parent_path() / "../../models/plans/stair.yaml");
  EXPECT_TRUE(std::filesystem::exists(c.robot)) << c.robot;
  EXPECT_TRUE(std::filesystem::exists(c.plan_file)) << c.plan_file;
  EXPECT_EQ(c.mode, NodeTimeMode::Lockstep);
  EXPECT_TRUE(c.use_decoder);
  EXPECT_EQ(c.exit_after_done_s, 2.0);
  EXPECT_EQ(c.give_up_after_s, 60.0);
  EXPECT_EQ(c.summary_file, "stair_summary.yaml");  // an output: as written
  EXPECT_EQ(c.core.fsm.waypoint.height, 0.10);
  EXPECT_EQ(c.core.fsm.waypoint.height_step, 0.005);
  EXPECT_EQ(c.core.fsm.waypoint.max_height, 0.40);
  // What the file leaves out keeps the core's defaults.
  const WholeBodyControllerConfig core;
  EXPECT_EQ(c.core.fsm.release_force, core.fsm.release_force);
  EXPECT_EQ(c.core.qp.com_kp, core.qp.com_kp);
  EXPECT_EQ(c.core.shaper.com_max_speed, core.shaper.com_max_speed);
  EXPECT_EQ(c.state_timeout_s, 5.0);
}

TEST(ControllerNodeConfig, TheKerbDeploymentReadsAsWritten) {
  const auto c = read_file(deploy("controller_kerb.yaml"));
  EXPECT_EQ(c.scene.filename(), "stair_kerb.yaml");
  EXPECT_EQ(c.summary_file, "kerb_summary.yaml");
  EXPECT_EQ(c.core.fsm.waypoint.min_height, 0.02);
}

TEST(ControllerNodeConfig, MisspeltKeysNameTheirPath) {
  const std::string e = error_of("controller: {robot: r, scene: s, fsm: {relase_force: 3}}");
  EXPECT_EQ(e.find("controller.yaml: controller.fsm.relase_force: unknown key (expected one of: "),
            0u)
      << e;
  EXPECT_NE(e.find("release_force"), std::string::npos) << e;
  EXPECT_EQ(error_of("controller: {robot: r, scene: s, plan: p}")
                .find("controller.yaml: controller.plan: unknown key"),
            0u);
  EXPECT_EQ(error_of("controller: {scene: s}"),
            "controller.yaml: controller.robot: missing required key");
}

TEST(ControllerNodeConfig, BadValuesNameTheKeyAndTheBound) {
  EXPECT_EQ(error_of("controller: {robot: r, scene: s, mode: batch}"),
            "controller.yaml: controller.mode: 'batch': expected realtime or lockstep");
  EXPECT_EQ(error_of("controller: {robot: r, scene: s, state_timeout_s: .nan}"),
            "controller.yaml: controller.state_timeout_s: '.nan': expected > 0");
  EXPECT_EQ(error_of("controller: {robot: r, scene: s, give_up_after_s: -1}"),
            "controller.yaml: controller.give_up_after_s: '-1': expected >= 0");
  EXPECT_EQ(error_of("controller: {robot: r, scene: s, qp: {com_kp: .inf}}"),
            "controller.yaml: controller.qp.com_kp: '.inf': expected a finite number");
  // The core's own checks still apply, prefixed with the section.
  const std::string e =
      error_of("controller: {robot: r, scene: s, waypoint: {height: 0.5, max_height: 0.4}}");
  EXPECT_EQ(e.find("controller.yaml: controller: "), 0u) << e;
}

TEST(ControllerNodeConfig, EmptySetOfThePlanFileWaitsForThePlanner) {
  YAML::Node root = common::ConfigNode::load_file(deploy("controller_stair.yaml")).yaml();
  common::apply_override(root, "controller.plan_file=");
  common::ConfigNode node(root, deploy("controller_stair.yaml").string(), "");
  const auto c = read_controller_node_config(node);
  EXPECT_TRUE(c.plan_file.empty()) << c.plan_file;  // it was the file "null" next to the config
}

TEST(ControllerNodeConfig, TheDumpReadsBackToTheSameConfiguration) {
  const auto c = read_file(deploy("controller_kerb.yaml"));
  const std::string text = common::to_yaml_text(dump_controller_node_config(c));
  auto root = common::ConfigNode::load_string(text, "<dump>");
  const auto r = read_controller_node_config(root);
  EXPECT_EQ(common::to_yaml_text(dump_controller_node_config(r)), text);
  EXPECT_EQ(r.robot, c.robot);
  EXPECT_EQ(r.core.fsm.waypoint.height_step, c.core.fsm.waypoint.height_step);
  EXPECT_EQ(r.core.qp.friction_margin, c.core.qp.friction_margin);
  EXPECT_EQ(r.mode, c.mode);
}

TEST(ControllerNodeConfig, HelpListsTheKeysWithTheCoreDefaults) {
  const std::string help = controller_node_config_keys();
  EXPECT_NE(help.find("  controller.waypoint.height = 0.1 "), std::string::npos) << help;
  EXPECT_NE(help.find("  controller.fsm.stall_time = 1 "), std::string::npos) << help;
  EXPECT_NE(help.find("  controller.mode = realtime "), std::string::npos) << help;
  EXPECT_NE(help.find("  controller.robot "), std::string::npos) << help;
}

}  // namespace
}  // namespace mindstep::controller
