#include "robot/yaml_reader.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "test_files.h"

namespace mindstep::robot {
namespace {

using test::error_of;
using test::ScratchDir;
using ::testing::HasSubstr;

TEST(YamlReader, UnknownKeyNamesFilePathAndAllowedKeys) {
  ScratchDir dir;
  const auto file =
      dir.write("stair.yaml", "bodies:\n  - {name: a}\n  - {name: b, halfextents: 1}\n");
  const YamlNode root = YamlNode::load_file(file);
  const YamlNode body = root.at("bodies")[1];
  const std::string msg = error_of([&] {
    body.expect_map({"name", "half_extents", "pose", "rgb"});
  });
  EXPECT_THAT(msg, HasSubstr("stair.yaml: bodies[1].halfextents"));
  EXPECT_THAT(msg, HasSubstr("unknown key (expected one of: name, half_extents, pose, rgb)"));
}

TEST(YamlReader, MissingKeyAndBadValuesAreNamed) {
  ScratchDir dir;
  const auto file = dir.write("f.yaml", "a: {x: abc, v: [1, 2], n: -1}\n");
  const YamlNode a = YamlNode::load_file(file).at("a");
  EXPECT_THAT(error_of([&] { a.at("missing"); }), HasSubstr("f.yaml: a.missing: missing"));
  EXPECT_THAT(error_of([&] { a.at("x").as_double(); }),
              HasSubstr("a.x (line 1): expected a number"));
  EXPECT_THAT(error_of([&] { a.at("v").as_vector3(); }),
              HasSubstr("a.v (line 1): expected a sequence of 3"));
  EXPECT_THAT(error_of([&] { a.at("n").as_positive(); }), HasSubstr("expected a positive number"));
}

TEST(YamlReader, MissingAndMalformedFilesAreErrors) {
  ScratchDir dir;
  EXPECT_THAT(error_of([&] { YamlNode::load_file(dir.path() / "nope.yaml"); }),
              HasSubstr("nope.yaml: cannot open file"));
  const auto bad = dir.write("bad.yaml", "a: [1, 2\n");
  EXPECT_THAT(error_of([&] { YamlNode::load_file(bad); }), HasSubstr("bad.yaml: invalid YAML"));
}

TEST(YamlReader, PoseUsesUrdfRollPitchYaw) {
  ScratchDir dir;
  const auto file = dir.write("p.yaml", "p: {xyz: [1, 2, 3], rpy: [0.3, -0.4, 1.1]}\nq: {}\n");
  const YamlNode root = YamlNode::load_file(file);
  const Eigen::Isometry3d p = root.at("p").as_pose();
  // Independent composition: URDF rpy = rotate about fixed X, then fixed Y, then fixed Z.
  const double r = 0.3, pi = -0.4, y = 1.1;
  Eigen::Matrix3d rx, ry, rz;
  rx << 1, 0, 0, 0, std::cos(r), -std::sin(r), 0, std::sin(r), std::cos(r);
  ry << std::cos(pi), 0, std::sin(pi), 0, 1, 0, -std::sin(pi), 0, std::cos(pi);
  rz << std::cos(y), -std::sin(y), 0, std::sin(y), std::cos(y), 0, 0, 0, 1;
  EXPECT_TRUE(p.linear().isApprox(rz * ry * rx, 1e-14));
  EXPECT_TRUE(p.translation().isApprox(Eigen::Vector3d(1, 2, 3)));
  EXPECT_TRUE(root.at("q").as_pose().isApprox(Eigen::Isometry3d::Identity()));
  // Roll by pi turns z downward and keeps x: the sole surfaces rely on it.
  const Eigen::Matrix3d flip = rotation_from_rpy({std::numbers::pi, 0, 0});
  EXPECT_TRUE((flip * Eigen::Vector3d::UnitZ()).isApprox(-Eigen::Vector3d::UnitZ()));
  EXPECT_TRUE((flip * Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d::UnitX()));
}

}  // namespace
}  // namespace mindstep::robot
