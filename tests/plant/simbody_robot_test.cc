// The Simbody model builder against an independent Newton–Euler implementation, finite
// differences and physical invariants; and its errors for unsupported or broken models.

#include <gtest/gtest.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "dynamics/simbody_robot_internals.h"
#include "plant_fixtures.h"
#include "reference_dynamics.h"
#include "support/shared_data.h"

namespace mindstep::plant {
namespace {

using test::ReferenceDynamics;

double relative_error(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).cwiseAbs().maxCoeff() / std::max(1e-300, b.cwiseAbs().maxCoeff());
}

// M, h, g and inverse dynamics of the Simbody model against the reference at random states.
void check_against_reference(const robot::RobotModel& model, dynamics::MimicMode mode,
                             int expected_nv) {
  dynamics::SimbodyRobotOptions options;
  options.mimic_mode = mode;
  dynamics::SimbodyRobot robot(model, options);
  ASSERT_EQ(robot.num_velocities(), expected_nv);
  const ReferenceDynamics ref(model, mode == dynamics::MimicMode::Lock);
  EXPECT_NEAR(robot.total_mass(), ref.total_mass(), 1e-12 * ref.total_mass());
  std::mt19937 rng(20240611);
  std::uniform_real_distribution<double> acc(-2.0, 2.0);
  const int nv = robot.num_velocities();
  Eigen::MatrixXd M(nv, nv);
  Eigen::VectorXd h(nv), g(nv), tau(nv), nudot(nv);
  for (int trial = 0; trial < 5; ++trial) {
    const dynamics::FloatingBaseState s = test::random_state(robot, rng, 1.5);
    robot.set_state(s);
    for (int i = 0; i < nv; ++i) nudot[i] = acc(rng);

    robot.mass_matrix(M);
    const Eigen::MatrixXd M_ref = ref.mass_matrix(s);
    EXPECT_LT(relative_error(M, M_ref), 1e-9) << "trial " << trial;
    EXPECT_LT(relative_error(M, M.transpose()), 1e-12);
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(M).eigenvalues().minCoeff(), 0.0);

    const Eigen::Vector3d gravity = options.gravity;
    robot.bias_forces(h);
    const Eigen::VectorXd h_ref = ref.inverse_dynamics(s, Eigen::VectorXd::Zero(nv), gravity);
    EXPECT_LT(relative_error(h, h_ref), 1e-9) << "trial " << trial;

    robot.inverse_dynamics(nudot, tau);
    const Eigen::VectorXd tau_ref = ref.inverse_dynamics(s, nudot, gravity);
    EXPECT_LT(relative_error(tau, tau_ref), 1e-9) << "trial " << trial;
    EXPECT_LT(relative_error(tau, M * nudot + h), 1e-9);

    robot.gravity_forces(g);
    dynamics::FloatingBaseState still = s;
    still.base_linear_velocity.setZero();
    still.base_angular_velocity.setZero();
    still.joint_velocities.setZero();
    const Eigen::VectorXd g_ref = ref.inverse_dynamics(still, Eigen::VectorXd::Zero(nv), gravity);
    EXPECT_LT(relative_error(g, g_ref), 1e-9) << "trial " << trial;

    // Kinetic energy of the Simbody state equals nu^T M nu / 2 in the wire convention.
    Eigen::VectorXd nu(nv);
    s.generalized_velocity(nu);
    EXPECT_NEAR(robot.kinetic_energy(), 0.5 * nu.dot(M * nu), 1e-9 * robot.kinetic_energy());
    EXPECT_LT((robot.center_of_mass() - ref.center_of_mass(s)).norm(), 1e-12);

    // Link poses against the reference forward kinematics.
    const std::vector<Eigen::Isometry3d> poses = ref.link_poses(s);
    for (std::size_t l = 0; l < ref.link_names().size(); ++l) {
      const Eigen::Isometry3d X = robot.link_pose(robot.link_index(ref.link_names()[l]));
      EXPECT_LT((X.matrix() - poses[l].matrix()).cwiseAbs().maxCoeff(), 1e-12)
          << ref.link_names()[l];
    }
  }
}

TEST(SimbodyRobotTest, Hrp2DynamicsMatchReferenceNewtonEuler) {
  const robot::RobotModel model = test::hrp2_model();
  check_against_reference(model, dynamics::MimicMode::Couple, 36);
}

TEST(SimbodyRobotTest, Jvrc1DynamicsMatchReferenceWithCoupledMimicJoints) {
  const auto model = test::jvrc1_model();
  if (!model) GTEST_SKIP() << "shared data missing: models/jvrc1 (set MINDSTEP_SHARED_DIR)";
  check_against_reference(*model, dynamics::MimicMode::Couple, 40);
}

TEST(SimbodyRobotTest, Jvrc1DynamicsMatchReferenceWithLockedMimicJoints) {
  const auto model = test::jvrc1_model();
  if (!model) GTEST_SKIP() << "shared data missing: models/jvrc1 (set MINDSTEP_SHARED_DIR)";
  check_against_reference(*model, dynamics::MimicMode::Lock, 40);
}

TEST(SimbodyRobotTest, Jvrc1MergesMasslessFixedLinksIntoTheirParents) {
  const auto model = test::jvrc1_model();
  if (!model) GTEST_SKIP() << "shared data missing: models/jvrc1 (set MINDSTEP_SHARED_DIR)";
  dynamics::SimbodyRobot robot(*model);
  EXPECT_NEAR(robot.total_mass(), 62.4, 1e-9);
  EXPECT_EQ(robot.num_joints(), 34);
  EXPECT_TRUE(robot.has_constraints());
  // The massless root and the sensor links ride on their parents' bodies.
  const auto body_of = [&](const char* link) {
    return robot.link_frame(robot.link_index(link)).body;
  };
  EXPECT_EQ(body_of("base_link"), body_of("PELVIS_S"));
  EXPECT_EQ(body_of("gsensor"), body_of("PELVIS_S"));
  EXPECT_EQ(body_of("r_wrist"), body_of("R_WRIST_Y_S"));
  EXPECT_NE(body_of("R_HIP_P_S"), body_of("PELVIS_S"));
  // 1 free base + 44 revolute joints (34 independent + 10 coupled mimic) = 45 bodies + Ground.
  EXPECT_EQ(robot.matter().getNumBodies(), 46);
}

TEST(SimbodyRobotTest, WireStateRoundTripsThroughSimbody) {
  dynamics::SimbodyRobot robot(test::hrp2_model());
  std::mt19937 rng(7);
  const dynamics::FloatingBaseState s = test::random_state(robot, rng, 2.0);
  robot.set_state(s);
  dynamics::FloatingBaseState back;
  robot.get_state(back);
  EXPECT_LT((back.base_position - s.base_position).norm(), 1e-15);
  EXPECT_LT(back.base_orientation.angularDistance(s.base_orientation), 1e-12);
  EXPECT_LT((back.base_linear_velocity - s.base_linear_velocity).norm(), 1e-15);
  EXPECT_LT((back.base_angular_velocity - s.base_angular_velocity).norm(), 1e-15);
  EXPECT_EQ(back.joint_positions, s.joint_positions);
  EXPECT_EQ(back.joint_velocities, s.joint_velocities);
  // The base link pose is the wire base pose.
  const Eigen::Isometry3d X = robot.link_pose(robot.link_index(robot.model().root_link()));
  EXPECT_LT((X.translation() - s.base_position).norm(), 1e-15);
  EXPECT_LT((X.linear() - s.base_orientation.toRotationMatrix()).norm(), 1e-14);
}

// Moves a state along nu for dt (base rotation by the exact exponential).
dynamics::FloatingBaseState advance(const dynamics::FloatingBaseState& s, double dt) {
  dynamics::FloatingBaseState out = s;
  out.base_position += dt * s.base_linear_velocity;
  const double angle = s.base_angular_velocity.norm() * dt;
  if (angle != 0.0) {
    out.base_orientation =
        Eigen::Quaterniond(Eigen::AngleAxisd(angle, s.base_angular_velocity.normalized())) *
        s.base_orientation;
  }
  out.joint_positions += dt * s.joint_velocities;
  return out;
}

TEST(SimbodyRobotTest, JacobiansMatchFiniteDifferencesOfTheKinematics) {
  dynamics::SimbodyRobot robot(test::hrp2_model());
  const int nv = robot.num_velocities();
  std::mt19937 rng(11);
  const dynamics::FloatingBaseState s = test::random_state(robot, rng, 1.0);
  Eigen::VectorXd nu(nv);
  s.generalized_velocity(nu);
  const double eps = 1e-6;
  const Eigen::Vector3d point(0.03, -0.02, -0.1);
  Eigen::MatrixXd J(6, nv), Jp(6, nv), Jm(6, nv), Jcom(3, nv);
  for (const char* link : {"RLEG_LINK5", "LARM_LINK5", "HEAD_LINK1", "WAIST"}) {
    const int l = robot.link_index(link);
    robot.set_state(advance(s, eps));
    const Eigen::Isometry3d Xp = robot.link_pose(l);
    robot.frame_jacobian(l, point, Jp);
    robot.set_state(advance(s, -eps));
    const Eigen::Isometry3d Xm = robot.link_pose(l);
    robot.frame_jacobian(l, point, Jm);
    robot.set_state(s);
    robot.frame_jacobian(l, point, J);
    const Eigen::Vector3d v_fd = (Xp * point - Xm * point) / (2 * eps);
    const Eigen::Matrix3d dR = (Xp.linear() - Xm.linear()) / (2 * eps);
    const Eigen::Matrix3d W = dR * robot.link_pose(l).linear().transpose();  // skew(omega)
    const Eigen::Vector3d w_fd(W(2, 1), W(0, 2), W(1, 0));
    const Eigen::Matrix<double, 6, 1> V = J * nu;
    EXPECT_LT((V.head<3>() - v_fd).norm(), 1e-7 * (1 + v_fd.norm())) << link;
    EXPECT_LT((V.tail<3>() - w_fd).norm(), 1e-7 * (1 + w_fd.norm())) << link;
    EXPECT_LT((robot.frame_velocity(l, point) - V).norm(), 1e-12 * (1 + V.norm())) << link;
    // Jdot nu along the motion with nudot = 0.
    const Eigen::Matrix<double, 6, 1> a_fd = (Jp * nu - Jm * nu) / (2 * eps);
    EXPECT_LT((robot.frame_bias_acceleration(l, point) - a_fd).norm(), 1e-5 * (1 + a_fd.norm()))
        << link;
  }
  robot.set_state(advance(s, eps));
  const Eigen::Vector3d cp = robot.center_of_mass();
  robot.set_state(advance(s, -eps));
  const Eigen::Vector3d cm = robot.center_of_mass();
  robot.set_state(s);
  robot.com_jacobian(Jcom);
  const Eigen::Vector3d vc_fd = (cp - cm) / (2 * eps);
  EXPECT_LT((Jcom * nu - vc_fd).norm(), 1e-7 * (1 + vc_fd.norm()));
}

TEST(SimbodyRobotTest, QueriesCheckOutputSizes) {
  dynamics::SimbodyRobot robot(test::hrp2_model());
  Eigen::MatrixXd M(35, 36);
  EXPECT_THROW(robot.mass_matrix(M), std::invalid_argument);
  Eigen::VectorXd h(30);
  try {
    robot.bias_forces(h);
    FAIL() << "expected an exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("30"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("36"), std::string::npos);
  }
  dynamics::FloatingBaseState s = dynamics::FloatingBaseState::zero(29);
  EXPECT_THROW(robot.set_state(s), std::invalid_argument);
  EXPECT_THROW(robot.link_index("NO_SUCH_LINK"), std::out_of_range);
}

TEST(SimbodyRobotTest, JointStopsAreCappedForStabilityAndDampingComesFromTheUrdf) {
  dynamics::SimbodyRobotOptions options;
  dynamics::SimbodyRobot robot(test::hrp2_model(), options);
  ASSERT_EQ(robot.passive_joints().size(), 30u);
  for (const dynamics::JointPassiveParameters& p : robot.passive_joints()) {
    EXPECT_TRUE(p.limited);
    EXPECT_LE(p.limit_stiffness, options.limit_stiffness);
    EXPECT_GT(p.limit_stiffness, 0.0);
  }
  const robot::JointInfo& j0 = robot.model().joint(robot.joint_names()[0]);
  EXPECT_EQ(robot.passive_joints()[0].damping, j0.damping);
  EXPECT_EQ(robot.passive_joints()[0].friction, j0.friction);
}

// ---- errors ----

std::filesystem::path write_file(const std::string& name, const std::string& text) {
  const std::filesystem::path p = std::filesystem::path(::testing::TempDir()) / name;
  std::ofstream(p) << text;
  return p;
}

std::string link(const std::string& name) {
  return "<link name='" + name +
         "'><inertial><mass value='1'/><inertia ixx='0.01' ixy='0' ixz='0' iyy='0.01' iyz='0' "
         "izz='0.01'/></inertial></link>";
}

std::string expect_error(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected std::invalid_argument";
  return {};
}

TEST(SimbodyRobotTest, FloatingJointInTheTreeIsAnErrorNamingIt) {
  // Built by hand: the strict robot loader already rejects this file, the builder must too.
  const std::string xml = "<robot name='bad'>" + link("a") + link("b") +
                          "<joint name='loose' type='floating'><parent link='a'/><child "
                          "link='b'/></joint></robot>";
  robot::RobotModel model;
  model.name = "bad";
  model.urdf = urdf::parseURDF(xml);
  ASSERT_TRUE(model.urdf);
  const std::string msg = expect_error([&] { dynamics::SimbodyRobot r(model); });
  EXPECT_NE(msg.find("'loose'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("floating"), std::string::npos) << msg;
}

TEST(SimbodyRobotTest, MasslessMovedLeafLinkIsAnErrorUnlessGivenAMass) {
  const std::string xml =
      "<robot name='leaf'>" + link("base") +
      "<link name='tip'/><joint name='tip_joint' type='revolute'><parent link='base'/>"
      "<child link='tip'/><axis xyz='0 0 1'/><limit lower='-1' upper='1' effort='10' "
      "velocity='1'/></joint></robot>";
  const robot::RobotModel model = robot::load_robot_urdf(write_file("leaf.urdf", xml));
  const std::string msg = expect_error([&] { dynamics::SimbodyRobot r(model); });
  EXPECT_NE(msg.find("'tip'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("tip_joint"), std::string::npos) << msg;
  dynamics::SimbodyRobotOptions options;
  options.massless_link_mass = 1e-3;
  dynamics::SimbodyRobot r(model, options);
  EXPECT_NEAR(r.total_mass(), 1.001, 1e-12);
}

TEST(SimbodyRobotTest, BadInertiaAndEffortAndOptionsAreErrorsNamingThem) {
  const std::string bad_inertia =
      "<robot name='bi'><link name='base'><inertial><mass value='1'/><inertia ixx='0.01' "
      "ixy='0' ixz='0' iyy='0.01' iyz='0' izz='0.05'/></inertial></link></robot>";
  // Built by hand: the strict robot loader already rejects this inertia, the builder must too.
  robot::RobotModel bi;
  bi.name = "bi";
  bi.urdf = urdf::parseURDF(bad_inertia);
  ASSERT_TRUE(bi.urdf);
  const std::string msg = expect_error([&] { dynamics::SimbodyRobot r(bi); });
  EXPECT_NE(msg.find("'base'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("triangle"), std::string::npos) << msg;

  const std::string zero_effort =
      "<robot name='ze'>" + link("base") + link("arm") +
      "<joint name='shoulder' type='revolute'><parent link='base'/><child link='arm'/>"
      "<axis xyz='0 1 0'/><limit lower='-1' upper='1' effort='0' velocity='1'/></joint></robot>";
  const std::string msg2 = expect_error([&] {
    dynamics::SimbodyRobot r(robot::load_robot_urdf(write_file("ze.urdf", zero_effort)));
  });
  EXPECT_NE(msg2.find("'shoulder'"), std::string::npos) << msg2;
  EXPECT_NE(msg2.find("effort"), std::string::npos) << msg2;

  dynamics::SimbodyRobotOptions options;
  options.time_step = 0.0;
  const std::string msg3 =
      expect_error([&] { dynamics::SimbodyRobot r(test::hrp2_model(), options); });
  EXPECT_NE(msg3.find("time_step"), std::string::npos) << msg3;

  // A damping far too high for the explicit 1-ms step.
  const std::string stiff =
      "<robot name='sd'>" + link("base") + link("arm") +
      "<joint name='elbow' type='revolute'><parent link='base'/><child link='arm'/>"
      "<origin xyz='0 0 0'/><axis xyz='0 1 0'/><limit lower='-1' upper='1' effort='10' "
      "velocity='1'/><dynamics damping='1000'/></joint></robot>";
  const std::string msg4 = expect_error(
      [&] { dynamics::SimbodyRobot r(robot::load_robot_urdf(write_file("sd.urdf", stiff))); });
  EXPECT_NE(msg4.find("'elbow'"), std::string::npos) << msg4;
  EXPECT_NE(msg4.find("damping"), std::string::npos) << msg4;
}

// frame_jacobian_row (a transposed product through Simbody's body forces) against the explicit
// Jacobian, which the finite-difference test above checks against the kinematics: random states,
// links, points and directions, into a contiguous row and into a strided row of a column-major
// matrix (how the collision dampers call it); with coupled mimic joints when JVRC-1 is available.
void check_jacobian_rows(const robot::RobotModel& model, const std::vector<std::string>& links) {
  dynamics::SimbodyRobot robot(model);
  const int nv = robot.num_velocities();
  std::mt19937 rng(20261213);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::MatrixXd J(6, nv);
  Eigen::RowVectorXd row(nv);
  Eigen::MatrixXd rows(3, nv);
  Eigen::VectorXd nu(nv);
  for (int trial = 0; trial < 4; ++trial) {
    const dynamics::FloatingBaseState s = test::random_state(robot, rng, 1.0);
    robot.set_state(s);
    s.generalized_velocity(nu);
    for (const std::string& link : links) {
      const int l = robot.link_index(link);
      const Eigen::Vector3d point(0.2 * u(rng), 0.2 * u(rng), 0.2 * u(rng));
      const Eigen::Vector3d d = Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized() * 1.7;
      robot.frame_jacobian(l, point, J);
      const Eigen::RowVectorXd expected = d.transpose() * J.topRows<3>();
      const double scale = expected.cwiseAbs().maxCoeff();
      ASSERT_GT(scale, 0.0) << link;
      robot.frame_jacobian_row(l, point, d, row);
      EXPECT_LT((row - expected).cwiseAbs().maxCoeff(), 1e-12 * scale)
          << link << " trial " << trial;
      rows.setConstant(7.0);
      robot.frame_jacobian_row(l, point, d, rows.row(1));
      EXPECT_LT((rows.row(1) - expected).cwiseAbs().maxCoeff(), 1e-12 * scale) << link;
      EXPECT_EQ(rows.row(0), Eigen::RowVectorXd::Constant(nv, 7.0)) << "wrote outside its row";
      EXPECT_EQ(rows.row(2), Eigen::RowVectorXd::Constant(nv, 7.0)) << "wrote outside its row";
      // The row maps nu to the velocity of the point along d.
      const double v = d.dot(robot.frame_velocity(l, point).head<3>());
      EXPECT_NEAR(row.dot(nu), v, 1e-12 * (1.0 + std::abs(v))) << link;
      // A second call on another link sees no force left over from the first.
      robot.frame_jacobian_row(robot.link_index(links.front()), point, d, row);
      robot.frame_jacobian(robot.link_index(links.front()), point, J);
      EXPECT_LT((row - d.transpose() * J.topRows<3>()).cwiseAbs().maxCoeff(),
                1e-12 * (1.0 + scale));
    }
  }
  Eigen::RowVectorXd wrong(nv - 1);
  try {
    robot.frame_jacobian_row(0, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX(), wrong);
    FAIL() << "expected an exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(std::to_string(nv - 1)), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(std::to_string(nv)), std::string::npos) << e.what();
  }
}

TEST(SimbodyRobotTest, JacobianRowEqualsTheDirectionTimesTheLinearJacobian) {
  const robot::RobotModel model = test::hrp2_model();
  check_jacobian_rows(model, dynamics::SimbodyRobot(model).link_names());  // every link
}

TEST(SimbodyRobotTest, JacobianRowWithCoupledMimicJoints) {
  const auto model = test::jvrc1_model();
  if (!model) GTEST_SKIP() << "shared data missing: models/jvrc1 (set MINDSTEP_SHARED_DIR)";
  check_jacobian_rows(*model,
                      dynamics::SimbodyRobot(*model).link_names());  // mimic-driven links included
}

}  // namespace
}  // namespace mindstep::plant
