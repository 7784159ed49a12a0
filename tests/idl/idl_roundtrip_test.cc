// Every IDL type survives CDR serialization and deserialization unchanged, including bounded
// sequences filled to their bound where that is cheap, and keyed types give stable keys.

#include <fastdds/rtps/common/SerializedPayload.h>
#include <gtest/gtest.h>

#include <limits>

#include "mindstep/msg/ContactPlanPubSubTypes.h"
#include "mindstep/msg/ControllerStatusPubSubTypes.h"
#include "mindstep/msg/DecoderOutputPubSubTypes.h"
#include "mindstep/msg/EegChunkPubSubTypes.h"
#include "mindstep/msg/EegStreamInfoPubSubTypes.h"
#include "mindstep/msg/HeartbeatPubSubTypes.h"
#include "mindstep/msg/JointTorquesPubSubTypes.h"
#include "mindstep/msg/MarkerPubSubTypes.h"
#include "mindstep/msg/OperatorCommandPubSubTypes.h"
#include "mindstep/msg/RobotStatePubSubTypes.h"

namespace msg = mindstep::msg;

namespace {

template <typename PubSub, typename T>
T round_trip(const T& in) {
  PubSub type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(
      type.getSerializedSizeProvider(const_cast<T*>(&in))());
  EXPECT_TRUE(type.serialize(const_cast<T*>(&in), &payload));
  EXPECT_LE(payload.length, payload.max_size);
  T out;
  EXPECT_TRUE(type.deserialize(&payload, &out));
  return out;
}

template <typename PubSub, typename T>
eprosima::fastrtps::rtps::InstanceHandle_t key_of(const T& in) {
  PubSub type;
  eprosima::fastrtps::rtps::InstanceHandle_t h;
  EXPECT_TRUE(type.getKey(const_cast<T*>(&in), &h, false));
  return h;
}

}  // namespace

TEST(IdlRoundTrip, EegStreamInfo) {
  msg::EegStreamInfo in;
  in.stream_id("synthetic-1");
  in.source_kind("synthetic");
  in.description("seed 7");
  in.sample_rate_hz(2048.0);
  in.chunk_samples(16);
  in.start_time_ns(123456789);
  for (int i = 0; i < 64; ++i) {
    msg::EegChannel c;
    c.label("C" + std::to_string(i));
    c.unit("uV");
    c.x(0.1 * i);
    c.y(-0.2);
    c.z(0.5);
    in.channels().push_back(c);
  }
  EXPECT_EQ(round_trip<msg::EegStreamInfoPubSubType>(in), in);
}

TEST(IdlRoundTrip, EegChunkAtItsBound) {
  msg::EegChunk in;
  in.stream_id("s");
  in.sequence_number(42);
  in.first_sample_index(42 * 16);
  in.source_time_ns(-5);
  in.publish_time_ns(99);
  in.channel_count(256);
  in.sample_count(256);
  in.samples().resize(msg::MAX_EEG_CHUNK);
  for (std::size_t i = 0; i < in.samples().size(); ++i) in.samples()[i] = 0.25f * i - 1000.f;
  const auto out = round_trip<msg::EegChunkPubSubType>(in);
  EXPECT_EQ(out, in);
  EXPECT_EQ(out.samples().size(), msg::MAX_EEG_CHUNK);
}

TEST(IdlRoundTrip, Marker) {
  msg::Marker in;
  in.stream_id("s");
  in.sequence_number(3);
  in.source_time_ns(1'000'000'000);
  in.duration_s(4.1);
  in.label("left");
  in.code(1);
  in.publish_time_ns(7);
  EXPECT_EQ(round_trip<msg::MarkerPubSubType>(in), in);
}

TEST(IdlRoundTrip, DecoderOutput) {
  msg::DecoderOutput in;
  in.decoder_id("decoder");
  in.sequence_number(128);
  in.source_time_ns(1);
  in.publish_time_ns(2);
  in.input_publish_time_ns(3);
  in.p_plus(0.73);
  in.logit(0.994);
  in.command(-1);
  in.status(msg::DECODER_NO_INPUT);
  EXPECT_EQ(round_trip<msg::DecoderOutputPubSubType>(in), in);
}

TEST(IdlRoundTrip, ContactPlanAndRequest) {
  msg::ContactPlan in;
  in.plan_id("stair");
  in.robot("hrp2");
  in.scene("stair");
  for (int j = 0; j < 30; ++j) in.joint_names().push_back("J" + std::to_string(j));
  for (int s = 0; s < 5; ++s) {
    msg::PlanState st;
    st.transition(s == 0 ? msg::TRANSITION_INITIAL : msg::TRANSITION_ADD_CONTACT);
    st.moved_surface(s == 0 ? "" : "LeftSole");
    msg::ContactPlacement p;
    p.robot_surface("LeftSole");
    p.scene_surface("StairTop");
    p.x(0.1 * s);
    p.y(0.095);
    p.yaw(0.01);
    st.contacts().push_back(p);
    st.base_position({0.0, 0.1, 0.648702});
    st.base_orientation({1.0, 0.0, 0.0, 0.0});
    for (int j = 0; j < 30; ++j) st.joint_position().push_back(0.01 * j * s);
    st.com({0.01, 0.0, 0.8});
    in.states().push_back(st);
  }
  in.complete(true);
  in.report("5 states");
  in.publish_time_ns(11);
  EXPECT_EQ(round_trip<msg::ContactPlanPubSubType>(in), in);

  msg::PlanRequest req;
  req.request_id("r1");
  req.scene("stair");
  req.use_scene_initial_state(true);
  req.goal_contacts().push_back(in.states()[1].contacts()[0]);
  EXPECT_EQ(round_trip<msg::PlanRequestPubSubType>(req), req);
}

TEST(IdlRoundTrip, RobotStateAndTorques) {
  msg::RobotState in;
  in.robot_id("hrp2");
  in.step(1000);
  in.source_time_ns(1'000'000'000);
  in.publish_time_ns(5);
  in.base_position({0.0, 0.0, 0.648702});
  in.base_orientation({0.999, 0.01, -0.02, 0.03});
  in.base_linear_velocity({0.1, 0.2, 0.3});
  in.base_angular_velocity({-0.1, -0.2, -0.3});
  for (std::size_t j = 0; j < msg::MAX_JOINTS; ++j) {
    in.joint_position().push_back(0.001 * j);
    in.joint_velocity().push_back(-0.002 * j);
  }
  msg::ContactWrench w;
  w.surface("RightSole");
  w.in_contact(true);
  w.force({1.0, 2.0, 284.0});
  w.torque({0.1, 0.2, 0.3});
  in.contacts().push_back(w);
  EXPECT_EQ(round_trip<msg::RobotStatePubSubType>(in), in);

  msg::JointTorques tau;
  tau.robot_id("hrp2");
  tau.answers_step(1000);
  tau.source_time_ns(in.source_time_ns());
  tau.publish_time_ns(6);
  for (int j = 0; j < 30; ++j) tau.torque().push_back(j - 15.5);
  tau.hold(false);
  EXPECT_EQ(round_trip<msg::JointTorquesPubSubType>(tau), tau);
}

TEST(IdlRoundTrip, ControllerStatus) {
  msg::ControllerStatus in;
  in.controller_id("wbc");
  in.fsm_state(msg::FSM_MOVE_TO_WAYPOINT);
  in.plan_state_index(2);
  in.moving_surface("LeftSole");
  in.waypoint({0.3, 0.095, 0.35});
  in.waypoint_height(0.2);
  in.threshold_point({0.25, 0.0, 0.2});
  in.threshold_normal({1.0, 0.0, 0.0});
  in.com_error(0.001);
  in.solve_time_us(120.5);
  in.qp_iterations(9);
  in.qp_status(0);
  in.last_command(1);
  in.commands_applied(8);
  in.commands_clipped(1);
  EXPECT_EQ(round_trip<msg::ControllerStatusPubSubType>(in), in);
}

TEST(IdlRoundTrip, HeartbeatAndOperatorCommand) {
  msg::Heartbeat hb;
  hb.component_name("decoder");
  hb.instance_name("host-1234");
  hb.state(msg::COMPONENT_RUNNING);
  hb.loop_rate_hz(128.0);
  hb.period_mean_us(7812.5);
  hb.period_jitter_us(12.0);
  hb.period_max_us(7900.0);
  hb.overruns(1);
  hb.deadline_misses(2);
  hb.samples_in(3);
  hb.samples_out(4);
  hb.message("ok");
  EXPECT_EQ(round_trip<msg::HeartbeatPubSubType>(hb), hb);

  msg::OperatorCommand cmd;
  cmd.target("*");
  cmd.sequence_number(1);
  cmd.action(msg::OPERATOR_NEXT_STEP);
  cmd.argument("");
  EXPECT_EQ(round_trip<msg::OperatorCommandPubSubType>(cmd), cmd);
}

TEST(IdlKeys, KeyDependsOnlyOnKeyFields) {
  msg::EegChunk a;
  a.stream_id("alpha");
  a.sequence_number(1);
  msg::EegChunk b = a;
  b.sequence_number(2);
  msg::EegChunk c = a;
  c.stream_id("beta");
  EXPECT_EQ(key_of<msg::EegChunkPubSubType>(a), key_of<msg::EegChunkPubSubType>(b));
  EXPECT_NE(key_of<msg::EegChunkPubSubType>(a), key_of<msg::EegChunkPubSubType>(c));
}
