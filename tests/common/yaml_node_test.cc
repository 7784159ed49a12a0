// YamlNode, the reader of free-form documents (manifests, scenes, plans): errors name the file,
// the element's path and its line; poses follow URDF's roll-pitch-yaw.

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <numbers>

#include "common/config.h"

namespace mindstep::common {
namespace {

using ::testing::HasSubstr;

/// A fresh folder per test under the system temp dir, removed at the end.
class ScratchDir {
 public:
  ScratchDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = std::filesystem::temp_directory_path() /
            ("mindstep_yaml_node_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path write(const std::string& name, const std::string& text) const {
    std::ofstream(path_ / name, std::ios::binary) << text;
    return path_ / name;
  }

 private:
  std::filesystem::path path_;
};

/// The message of the ConfigError `fn` throws ("" when it does not).
template <typename F>
std::string error_of(F&& fn) {
  try {
    fn();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(YamlNode, UnknownKeyNamesFilePathAndAllowedKeys) {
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

TEST(YamlNode, MissingKeyAndBadValuesAreNamed) {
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

TEST(YamlNode, MissingAndMalformedFilesAreErrors) {
  ScratchDir dir;
  EXPECT_THAT(error_of([&] { YamlNode::load_file(dir.path() / "nope.yaml"); }),
              HasSubstr("nope.yaml: cannot open file"));
  const auto bad = dir.write("bad.yaml", "a: [1, 2\n");
  EXPECT_THAT(error_of([&] { YamlNode::load_file(bad); }),
              HasSubstr("bad.yaml: YAML syntax error at line 2"));
}

TEST(YamlNode, PoseUsesUrdfRollPitchYaw) {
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

TEST(YamlNode, ADuplicateKeyInAModelFileIsAnError) {
  ScratchDir dir;
  const auto file = dir.write("scene.yaml", "bodies:\n  - name: a\n    pose: {}\n    name: b\n");
  EXPECT_EQ(error_of([&] { YamlNode::load_file(file); }),
            file.string() + ": bodies[0].name: duplicate key (lines 2 and 4)");
}

}  // namespace
}  // namespace mindstep::common
