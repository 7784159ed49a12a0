// The plant and hold processes' configuration: the deployment files read as written, pushes are
// checked field by field, misspelt keys and bad values name the file and the key path.

#include "plant/node/plant_node_config.h"

#include <gtest/gtest.h>

#include "support/shared_data.h"

namespace mindstep::plant {
namespace {

std::filesystem::path deploy(const std::string& name) {
  return test::source_dir() / "deploy/config" / name;
}

PlantNodeConfig read_file(const std::string& name, const std::string& section) {
  auto root = common::ConfigNode::load_file(deploy(name));
  return read_plant_node_config(root, section);
}

std::string error_of(const std::string& yaml, const std::string& section = "plant") {
  try {
    auto root = common::ConfigNode::load_string(yaml, "plant.yaml");
    read_plant_node_config(root, section);
  } catch (const common::ConfigError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(PlantNodeConfig, TheDeploymentFilesReadAsWritten) {
  const auto stair = read_file("plant_stair.yaml", "plant");
  EXPECT_EQ(stair.robot, deploy("plant_stair.yaml").parent_path() / "../../models/hrp2/robot.yaml");
  EXPECT_TRUE(std::filesystem::exists(stair.scene)) << stair.scene;
  EXPECT_EQ(stair.mode, TimeMode::Lockstep);
  EXPECT_EQ(stair.torque_timeout_s, 10.0);
  EXPECT_EQ(stair.final_state_file, "stair_final_state.txt");
  EXPECT_EQ(stair.duration_s, 0.0);
  EXPECT_EQ(stair.record_every, 10);

  const auto push = read_file("plant_push.yaml", "plant");
  EXPECT_EQ(push.mode, TimeMode::RealTime);
  ASSERT_EQ(push.pushes.size(), 2u);
  EXPECT_EQ(push.pushes[0].link, "WAIST");
  EXPECT_EQ(push.pushes[0].start_s, 5.0);
  EXPECT_EQ(push.pushes[0].duration_s, 0.1);
  EXPECT_EQ(push.pushes[0].force_n, Eigen::Vector3d(60, 0, 0));
  EXPECT_EQ(push.pushes[1].force_n, Eigen::Vector3d(0, 60, 0));
  EXPECT_EQ(push.pushes[1].impulse().y(), 60 * 0.1);

  const auto hold = read_file("hold_hrp2.yaml", "hold");
  EXPECT_EQ(hold.hold_surfaces, (std::vector<std::string>{"LeftSole", "RightSole"}));
  EXPECT_EQ(hold.hold_kp_max, 2000.0);
  EXPECT_TRUE(hold.scene.empty());

  for (const char* f : {"plant_flat_ground.yaml", "plant_kerb.yaml"})
    EXPECT_NO_THROW(read_file(f, "plant")) << f;
}

TEST(PlantNodeConfig, MisspeltKeysNameTheirPath) {
  EXPECT_EQ(error_of("plant: {robot: r, scene: s, duration: 3}")
                .find("plant.yaml: plant.duration: unknown key"),
            0u);
  // A hold section has no scene.
  EXPECT_EQ(
      error_of("hold: {robot: r, scene: s}", "hold").find("plant.yaml: hold.scene: unknown key"),
      0u);
  // A misspelt push field is reported as such, not as the missing force_n.
  EXPECT_EQ(error_of("plant: {robot: r, scene: s, pushes: [{link: W, start_s: 0, duration_s: 1, "
                     "force: [1, 0, 0]}]}")
                .find("plant.yaml: plant.pushes[0].force: unknown key"),
            0u);
  EXPECT_EQ(error_of("plant: {robot: r, scene: s, pushes: [{link: W, start_s: 0, duration_s: 1}]}"),
            "plant.yaml: plant.pushes[0].force_n: missing required key");
}

TEST(PlantNodeConfig, NonFiniteAndOutOfRangeValuesAreErrors) {
  // NaN passed the old `duration_s < 0` and `torque_timeout_s <= 0` checks.
  EXPECT_EQ(error_of("plant: {robot: r, scene: s, duration_s: .nan}"),
            "plant.yaml: plant.duration_s: '.nan': expected >= 0");
  EXPECT_EQ(error_of("plant: {robot: r, scene: s, torque_timeout_s: .nan}"),
            "plant.yaml: plant.torque_timeout_s: '.nan': expected > 0");
  EXPECT_EQ(error_of("plant: {robot: r, scene: s, record_every: 0}"),
            "plant.yaml: plant.record_every: '0': expected >= 1");
  EXPECT_EQ(error_of("plant: {robot: r, scene: s, pushes: [{link: W, start_s: -1, duration_s: 1, "
                     "force_n: [1, 0, 0]}]}")
                .find("plant.yaml: plant.pushes[0]"),
            0u);
  EXPECT_EQ(
      error_of("plant: {robot: r, scene: s, pushes: [{link: W, start_s: 0, duration_s: 1, force_n: "
               "[1, 0]}]}"),
      "plant.yaml: plant.pushes[0].force_n: expected a sequence of 3 numbers, got 2 elements");
  EXPECT_EQ(error_of("hold: {robot: r, kp_max: 0}", "hold"),
            "plant.yaml: hold.kp_max: '0': expected > 0");
}

TEST(PlantNodeConfig, TheDumpReadsBackToTheSameConfiguration) {
  const auto c = read_file("plant_push.yaml", "plant");
  const YAML::Node dump = dump_plant_node_config(c, "plant");
  auto root = common::ConfigNode::load_string(common::to_yaml_text(dump), "<dump>");
  const auto r = read_plant_node_config(root, "plant");
  EXPECT_EQ(common::to_yaml_text(dump_plant_node_config(r, "plant")), common::to_yaml_text(dump));
  ASSERT_EQ(r.pushes.size(), 2u);
  EXPECT_EQ(r.pushes[1].force_n, c.pushes[1].force_n);
  EXPECT_EQ(r.pushes[1].point_m, c.pushes[1].point_m);
  EXPECT_EQ(r.robot, c.robot);
}

}  // namespace
}  // namespace mindstep::plant
