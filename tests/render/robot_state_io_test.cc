// State files and recorded runs: values land in the right joints, and malformed files give errors
// naming the file, line/element and what was expected.

#include "render/robot_state_io.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "support/shared_data.h"

namespace mindstep::render {
namespace {

class RobotStateIo : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto root = test::source_dir();
    robot_ = robot::load_robot(root / "models/hrp2/robot.yaml");
    scene_ = robot::load_scene(root / "models/scenes/stair.yaml", robot_);
    tree_ = std::make_unique<robot::KinematicTree>(robot_);
    dir_ = std::filesystem::temp_directory_path() /
           ("mindstep_render_state_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    std::filesystem::create_directories(dir_);
  }

  std::filesystem::path write(const std::string& name, const std::string& text) const {
    const auto file = dir_ / name;
    std::ofstream(file) << text;
    return file;
  }

  // One CSV row: t, base xyz, quaternion wxyz, joints (q_i = 0.01 * i + offset).
  std::string row(double t, double offset,
                  const Eigen::Quaterniond& quat = Eigen::Quaterniond::Identity()) const {
    std::ostringstream out;
    out.precision(17);
    out << t << ", 0.1, 0.2, " << 0.6 + offset << ", " << quat.w() << ", " << quat.x() << ", "
        << quat.y() << ", " << quat.z();
    for (std::size_t i = 0; i < robot_.actuated_joints.size(); ++i)
      out << ", " << 0.01 * static_cast<double>(i) + offset;
    return out.str();
  }

  std::string header() const {
    std::string h = "t,x,y,z,qw,qx,qy,qz";
    for (const auto& j : robot_.actuated_joints) h += "," + j;
    return h;
  }

  void expect_error(const std::filesystem::path& file, const std::string& fragment) const {
    try {
      load_run_csv(file, robot_);
      FAIL() << "expected an error containing '" << fragment << "'";
    } catch (const std::runtime_error& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(file.string()), std::string::npos) << what;
      EXPECT_NE(what.find(fragment), std::string::npos) << what;
    }
  }

  robot::RobotModel robot_;
  robot::Scene scene_;
  std::unique_ptr<robot::KinematicTree> tree_;
  std::filesystem::path dir_;
};

TEST_F(RobotStateIo, InitialStateIsTheScenes) {
  const RobotState state = initial_state(scene_, *tree_);
  EXPECT_TRUE(state.base_pose.isApprox(scene_.base_pose));
  EXPECT_TRUE(state.q.isApprox(robot_.half_sitting_vector()));
  EXPECT_TRUE(named_posture("zero", robot_, *tree_).isZero());
  EXPECT_THROW(named_posture("crouching", robot_, *tree_), std::invalid_argument);
}

TEST_F(RobotStateIo, RunCsvWithHeaderParsesEveryRow) {
  const Eigen::Quaterniond turned(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()));
  const auto file = write("run.csv", header() + "\n# comment\n" + row(0.0, 0.0) + "\n\n" +
                                         row(0.01, 0.05, turned) + "\n" + row(0.02, 0.1) + "\n");
  const std::vector<RobotState> states = load_run_csv(file, robot_);
  ASSERT_EQ(states.size(), 3u);
  EXPECT_DOUBLE_EQ(states[1].t, 0.01);
  EXPECT_TRUE(states[1].base_pose.translation().isApprox(Eigen::Vector3d(0.1, 0.2, 0.65)));
  EXPECT_TRUE(states[1].base_pose.linear().isApprox(turned.toRotationMatrix(), 1e-12));
  ASSERT_EQ(static_cast<std::size_t>(states[2].q.size()), robot_.actuated_joints.size());
  EXPECT_DOUBLE_EQ(states[2].q[3], 0.13);
}

TEST_F(RobotStateIo, RunCsvErrorsNameFileLineAndProblem) {
  std::string bad_header = header();
  bad_header.replace(bad_header.find(robot_.actuated_joints[1]), robot_.actuated_joints[1].size(),
                     "ELBOW");
  expect_error(write("header.csv", bad_header + "\n" + row(0, 0) + "\n"), "column 10 is 'ELBOW'");
  expect_error(write("short.csv", row(0, 0) + "\n0, 1, 2\n"), ":2: 3 columns, expected");
  expect_error(write("quat.csv", row(0, 0, Eigen::Quaterniond(2, 0, 0, 0)) + "\n"), "norm 2");
  expect_error(write("time.csv", row(1.0, 0) + "\n" + row(0.5, 0) + "\n"), ":2: time");
  expect_error(write("nan.csv", row(0, 0) + ", \n"), "columns");
  std::string text = row(0, 0);
  text.replace(text.find("0.1"), 3, "abc");
  expect_error(write("word.csv", text + "\n"), "column 2: 'abc' is not a finite number");
  expect_error(write("empty.csv", "# nothing\n"), "no data rows");
}

TEST_F(RobotStateIo, StateYamlOverridesJointsOnTopOfThePosture) {
  const auto file = write("state.yaml",
                          "base_pose: {xyz: [0.2, 0.0, 0.7], rpy: [0, 0, 0.5]}\n"
                          "posture: half_sitting\n"
                          "joints: {LLEG_JOINT3: 1.2, RARM_JOINT0: -0.5}\n");
  const RobotState state = load_state_yaml(file, robot_, *tree_, initial_state(scene_, *tree_));
  EXPECT_TRUE(state.base_pose.translation().isApprox(Eigen::Vector3d(0.2, 0.0, 0.7)));
  EXPECT_NEAR(Eigen::AngleAxisd(state.base_pose.linear()).angle(), 0.5, 1e-12);
  Eigen::VectorXd expected = robot_.half_sitting_vector();
  expected[static_cast<Eigen::Index>(robot_.actuated_index("LLEG_JOINT3"))] = 1.2;
  expected[static_cast<Eigen::Index>(robot_.actuated_index("RARM_JOINT0"))] = -0.5;
  EXPECT_TRUE(state.q.isApprox(expected));
}

TEST_F(RobotStateIo, StateYamlErrorsNameFileAndElement) {
  const RobotState fallback = initial_state(scene_, *tree_);
  auto expect_yaml_error = [&](const std::string& name, const std::string& text,
                               const std::string& fragment) {
    const auto file = write(name, text);
    try {
      load_state_yaml(file, robot_, *tree_, fallback);
      FAIL() << "expected an error containing '" << fragment << "'";
    } catch (const std::runtime_error& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(name), std::string::npos) << what;
      EXPECT_NE(what.find(fragment), std::string::npos) << what;
    }
  };
  expect_yaml_error("unknown_key.yaml", "base: {xyz: [0, 0, 1]}\n", "base");
  expect_yaml_error("unknown_joint.yaml", "joints: {KNEE: 0.1}\n",
                    "'KNEE' is not an actuated joint");
  expect_yaml_error("limit.yaml", "joints: {LLEG_JOINT3: 3.0}\n", "joints.LLEG_JOINT3");
  expect_yaml_error("partial.yaml", "posture: {LLEG_JOINT3: 0.5}\n", "missing actuated joint");
  expect_yaml_error("name.yaml", "posture: kneeling\n", "unknown posture 'kneeling'");
}

}  // namespace
}  // namespace mindstep::render
