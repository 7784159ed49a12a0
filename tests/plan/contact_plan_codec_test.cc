// The contact-plan codec: the committed plans survive plan -> message -> CDR bytes -> message ->
// plan unchanged to the last bit, and malformed messages or plans beyond the IDL's bounds are
// refused with the state and field named.

#include "plan/codec/contact_plan_codec.h"

#include <fastdds/rtps/common/SerializedPayload.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstring>
#include <string>

#include "mindstep/msg/ContactPlanPubSubTypes.h"
#include "plan/contact_plan.h"
#include "support/shared_data.h"

namespace mindstep::plans {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

msg::ContactPlan through_cdr(const msg::ContactPlan& in) {
  msg::ContactPlanPubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(
      type.getSerializedSizeProvider(const_cast<msg::ContactPlan*>(&in))());
  EXPECT_TRUE(type.serialize(const_cast<msg::ContactPlan*>(&in), &payload));
  msg::ContactPlan out;
  EXPECT_TRUE(type.deserialize(&payload, &out));
  return out;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void expect_identical(const ContactPlan& a, const ContactPlan& b) {
  EXPECT_EQ(a.plan_id, b.plan_id);
  EXPECT_EQ(a.robot, b.robot);
  EXPECT_EQ(a.scene, b.scene);
  EXPECT_EQ(a.joint_names, b.joint_names);
  EXPECT_EQ(a.complete, b.complete);
  EXPECT_EQ(a.report, b.report);
  ASSERT_EQ(a.states.size(), b.states.size());
  for (std::size_t i = 0; i < a.states.size(); ++i) {
    SCOPED_TRACE("state " + std::to_string(i));
    const PlanState& s = a.states[i];
    const PlanState& t = b.states[i];
    EXPECT_EQ(s.transition, t.transition);
    EXPECT_EQ(s.moved_surface, t.moved_surface);
    ASSERT_EQ(s.contacts.size(), t.contacts.size());
    for (std::size_t k = 0; k < s.contacts.size(); ++k) {
      EXPECT_EQ(s.contacts[k].robot_surface, t.contacts[k].robot_surface);
      EXPECT_EQ(s.contacts[k].scene_surface, t.contacts[k].scene_surface);
      EXPECT_TRUE(same_bits(s.contacts[k].x, t.contacts[k].x));
      EXPECT_TRUE(same_bits(s.contacts[k].y, t.contacts[k].y));
      EXPECT_TRUE(same_bits(s.contacts[k].yaw, t.contacts[k].yaw));
    }
    for (int d = 0; d < 3; ++d) {
      EXPECT_TRUE(same_bits(s.base_position[d], t.base_position[d]));
      EXPECT_TRUE(same_bits(s.com[d], t.com[d]));
    }
    EXPECT_TRUE(same_bits(s.base_orientation.w(), t.base_orientation.w()));
    EXPECT_TRUE(same_bits(s.base_orientation.x(), t.base_orientation.x()));
    EXPECT_TRUE(same_bits(s.base_orientation.y(), t.base_orientation.y()));
    EXPECT_TRUE(same_bits(s.base_orientation.z(), t.base_orientation.z()));
    ASSERT_EQ(s.joint_position.size(), t.joint_position.size());
    for (Eigen::Index j = 0; j < s.joint_position.size(); ++j) {
      EXPECT_TRUE(same_bits(s.joint_position[j], t.joint_position[j])) << "joint " << j;
    }
  }
}

class CommittedPlan : public ::testing::TestWithParam<std::string> {};

TEST_P(CommittedPlan, SurvivesTheTopicBitForBit) {
  const ContactPlan plan =
      load_contact_plan(mindstep::test::source_dir() / "models/plans" / (GetParam() + ".yaml"));
  ASSERT_GE(plan.states.size(), 2u);
  msg::ContactPlan m;
  plan_to_message(plan, m);
  // The message holds the plan's values, not defaults (an encoder that wrote nothing would
  // round-trip an empty plan into an empty plan).
  ASSERT_EQ(m.states().size(), plan.states.size());
  EXPECT_EQ(m.states()[1].moved_surface().to_string(), plan.states[1].moved_surface);
  EXPECT_DOUBLE_EQ(m.states().back().com()[2], plan.states.back().com.z());
  expect_identical(plan, plan_from_message(through_cdr(m)));
}

INSTANTIATE_TEST_SUITE_P(Plans, CommittedPlan,
                         ::testing::Values("stair", "stair_kerb", "stair_close"));

ContactPlan two_state_plan() {
  ContactPlan p;
  p.plan_id = "p";
  p.robot = "r";
  p.scene = "s";
  p.joint_names = {"j0", "j1"};
  PlanState a;
  a.contacts.push_back({"left_sole", "floor", 0.1, 0.2, 0.3});
  a.joint_position = Eigen::Vector2d(0.5, -0.5);
  PlanState b = a;
  b.transition = TransitionType::RemoveContact;
  b.moved_surface = "left_sole";
  p.states = {a, b};
  return p;
}

TEST(ContactPlanCodec, AnUnknownTransitionValueNamesTheState) {
  msg::ContactPlan m;
  plan_to_message(two_state_plan(), m);
  m.states()[1].transition(static_cast<msg::TransitionType>(7));
  EXPECT_THROW(
      {
        try {
          plan_from_message(m);
        } catch (const std::invalid_argument& e) {
          EXPECT_THAT(e.what(), AllOf(HasSubstr("states[1].transition"), HasSubstr("7")));
          throw;
        }
      },
      std::invalid_argument);
}

TEST(ContactPlanCodec, AJointCountThatDiffersFromTheNamesIsRefused) {
  msg::ContactPlan m;
  plan_to_message(two_state_plan(), m);
  m.states()[0].joint_position().push_back(1.0);
  try {
    plan_from_message(m);
    FAIL() << "a state with 3 joint values for 2 names was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(),
                AllOf(HasSubstr("states[0].joint_position"), HasSubstr("3 values for 2")));
  }
}

TEST(ContactPlanCodec, ANameLongerThanTheIdlBoundIsAnErrorNotACut) {
  ContactPlan p = two_state_plan();
  p.states[1].moved_surface = std::string(65, 'x');
  msg::ContactPlan m;
  try {
    plan_to_message(p, m);
    FAIL() << "a 65-character surface name was accepted by a string<64> field";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("moved_surface"));
  }
}

}  // namespace
}  // namespace mindstep::plans
