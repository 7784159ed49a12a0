// The RobotState / JointTorques readers: a state survives message -> CDR bytes -> message ->
// FloatingBaseState with every value intact, and wrong sizes or non-finite values are refused with
// the sizes or the step named (a controller must never act on half a state).

#include "dynamics/codec/robot_state_codec.h"

#include <fastdds/rtps/common/SerializedPayload.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "mindstep/msg/JointTorquesPubSubTypes.h"
#include "mindstep/msg/RobotStatePubSubTypes.h"

namespace mindstep::dynamics {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

template <typename PubSub, typename T>
T through_cdr(const T& in) {
  PubSub type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(
      type.getSerializedSizeProvider(const_cast<T*>(&in))());
  EXPECT_TRUE(type.serialize(const_cast<T*>(&in), &payload));
  T out;
  EXPECT_TRUE(type.deserialize(&payload, &out));
  return out;
}

msg::RobotState random_state(std::size_t joints, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  msg::RobotState m;
  m.robot_id("hrp2");
  m.step(4711);
  m.base_position({u(rng), u(rng), u(rng)});
  // A unit quaternion: the reader normalizes, so a unit one must come back unchanged.
  Eigen::Quaterniond q(u(rng), u(rng), u(rng), u(rng));
  q.normalize();
  m.base_orientation({q.w(), q.x(), q.y(), q.z()});
  m.base_linear_velocity({u(rng), u(rng), u(rng)});
  m.base_angular_velocity({u(rng), u(rng), u(rng)});
  for (std::size_t j = 0; j < joints; ++j) {
    m.joint_position().push_back(u(rng));
    m.joint_velocity().push_back(u(rng));
  }
  return m;
}

TEST(RobotStateCodec, AStateSurvivesTheTopic) {
  std::mt19937 rng(12);
  const msg::RobotState m = random_state(36, rng);
  FloatingBaseState s;
  std::string error;
  ASSERT_TRUE(from_message(through_cdr<msg::RobotStatePubSubType>(m), 36, s, error)) << error;
  for (int d = 0; d < 3; ++d) {
    EXPECT_EQ(s.base_position[d], m.base_position()[d]);
    EXPECT_EQ(s.base_linear_velocity[d], m.base_linear_velocity()[d]);
    EXPECT_EQ(s.base_angular_velocity[d], m.base_angular_velocity()[d]);
  }
  EXPECT_NEAR(s.base_orientation.w(), m.base_orientation()[0], 1e-15);
  EXPECT_NEAR(s.base_orientation.x(), m.base_orientation()[1], 1e-15);
  EXPECT_NEAR(s.base_orientation.y(), m.base_orientation()[2], 1e-15);
  EXPECT_NEAR(s.base_orientation.z(), m.base_orientation()[3], 1e-15);
  ASSERT_EQ(s.joint_positions.size(), 36);
  for (std::size_t j = 0; j < 36; ++j) {
    EXPECT_EQ(s.joint_positions[static_cast<Eigen::Index>(j)], m.joint_position()[j]);
    EXPECT_EQ(s.joint_velocities[static_cast<Eigen::Index>(j)], m.joint_velocity()[j]);
  }
}

TEST(RobotStateCodec, AnUnnormalizedOrientationIsNormalized) {
  std::mt19937 rng(3);
  msg::RobotState m = random_state(2, rng);
  m.base_orientation({2.0, 0.0, 0.0, 2.0});
  FloatingBaseState s;
  std::string error;
  ASSERT_TRUE(from_message(m, 2, s, error)) << error;
  EXPECT_NEAR(s.base_orientation.norm(), 1.0, 1e-15);
  EXPECT_NEAR(s.base_orientation.w(), std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(s.base_orientation.z(), std::sqrt(0.5), 1e-15);
}

TEST(RobotStateCodec, AJointCountOtherThanTheModelsIsRefused) {
  std::mt19937 rng(5);
  const msg::RobotState m = random_state(35, rng);
  FloatingBaseState s;
  std::string error;
  EXPECT_FALSE(from_message(m, 36, s, error));
  EXPECT_THAT(error, AllOf(HasSubstr("35 joint positions"), HasSubstr("the model 36")));
}

TEST(RobotStateCodec, ANonFiniteValueIsRefusedWithItsStep) {
  std::mt19937 rng(7);
  for (int field = 0; field < 3; ++field) {
    msg::RobotState m = random_state(4, rng);
    const double bad = field == 1 ? std::numeric_limits<double>::infinity()
                                  : std::numeric_limits<double>::quiet_NaN();
    if (field == 0) m.base_position()[1] = bad;
    if (field == 1) m.joint_velocity()[3] = bad;
    if (field == 2) m.base_orientation()[0] = bad;
    FloatingBaseState s;
    std::string error;
    EXPECT_FALSE(from_message(m, 4, s, error)) << "field " << field;
    EXPECT_THAT(error, AllOf(HasSubstr("step 4711"), HasSubstr("non-finite")));
  }
}

TEST(JointTorquesCodec, TorquesSurviveTheTopicAndBadOnesAreRefused) {
  msg::JointTorques t;
  t.answers_step(99);
  for (int j = 0; j < 5; ++j) t.torque().push_back(0.25 * j - 0.5);
  const msg::JointTorques back = through_cdr<msg::JointTorquesPubSubType>(t);
  Eigen::VectorXd tau = Eigen::VectorXd::Constant(5, 42.0);
  std::string error;
  ASSERT_TRUE(torques_from_message(back, tau, error)) << error;
  for (int j = 0; j < 5; ++j) EXPECT_EQ(tau[j], 0.25 * j - 0.5);

  Eigen::VectorXd six = Eigen::VectorXd::Zero(6);
  EXPECT_FALSE(torques_from_message(t, six, error));
  EXPECT_THAT(error, AllOf(HasSubstr("5 torques"), HasSubstr("6 joints")));
  EXPECT_TRUE(six.isZero()) << "a refused message must leave the torques untouched";

  t.torque()[2] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(torques_from_message(t, tau, error));
  EXPECT_THAT(error, AllOf(HasSubstr("step 99"), HasSubstr("non-finite")));
}

}  // namespace
}  // namespace mindstep::dynamics
