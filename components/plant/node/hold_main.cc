// mindstep-hold: a test torque publisher that holds the robot in its half-sitting posture (PD +
// gravity compensation distributed over the soles), answering every robot state it receives with
// the torque for that state. It exercises the plant over DDS exactly as a controller would.

#include <spdlog/spdlog.h>

#include <mutex>

#include "common/clock.h"
#include "dynamics/codec/robot_state_codec.h"
#include "dynamics/simbody_robot.h"
#include "mindstep/msg/JointTorquesPubSubTypes.h"
#include "mindstep/msg/RobotStatePubSubTypes.h"
#include "plant/node/plant_node_config.h"
#include "plant/standing_controller.h"
#include "robot/robot_model.h"
#include "runtime/component_main.h"
#include "runtime/heartbeat.h"
#include "runtime/reader.h"
#include "runtime/shutdown.h"
#include "runtime/writer.h"

using namespace mindstep;

namespace {

int run(runtime::ComponentContext& ctx) {
  const auto cfg = plant::read_plant_node_config(ctx.config, "hold");
  ctx.config.finish();
  const auto model = robot::load_robot(cfg.robot);
  for (const auto& s : cfg.hold_surfaces)
    (void)model.surface(s);  // throws naming an unknown surface
  dynamics::SimbodyRobot robot(model);
  plant::StandingController controller(robot, model.half_sitting_vector(), cfg.hold_surfaces,
                                       cfg.hold_kp_max);
  const bool lockstep = cfg.mode == plant::TimeMode::Lockstep;
  const std::size_t n = model.actuated_joints.size();

  runtime::Participant participant(ctx.dds, "hold");
  runtime::HeartbeatPublisher heartbeat(participant, "hold", ctx.health);
  runtime::Writer<msg::JointTorquesPubSubType> writer(
      participant,
      lockstep ? runtime::topics::kJointTorquesLockstep : runtime::topics::kJointTorques);
  std::mutex mutex;
  dynamics::FloatingBaseState state =
      dynamics::FloatingBaseState::zero(static_cast<Eigen::Index>(n));
  msg::JointTorques out;
  out.robot_id(cfg.robot_id);
  out.torque().resize(n);
  std::uint64_t answered = 0, bad = 0;
  runtime::Reader<msg::RobotStatePubSubType> reader(
      participant, lockstep ? runtime::topics::kRobotStateLockstep : runtime::topics::kRobotState,
      {[&](const msg::RobotState& s, const auto&) {
         std::lock_guard lock(mutex);
         ctx.health.add_in();
         std::string err;
         if (s.robot_id().to_string() != cfg.robot_id) return;
         if (!dynamics::from_message(s, n, state, err)) {
           // A bad state gets no torque: the plant holds the last one (real time) or times out.
           if (bad++ < 10) spdlog::warn("{}", err);
           return;
         }
         robot.set_state(state);
         const Eigen::VectorXd& tau = controller.torque(state);
         for (std::size_t j = 0; j < n; ++j) out.torque()[j] = tau[static_cast<Eigen::Index>(j)];
         out.answers_step(s.step());
         out.source_time_ns(s.source_time_ns());
         out.hold(false);
         out.publish_time_ns(common::wall_time_ns());
         writer.write(out);
         ++answered;
         ctx.health.add_out();
       },
       {},
       {}});
  ctx.health.set_state(runtime::ComponentState::Running);
  spdlog::info("holding {} in half-sitting ({} mode)", model.name,
               lockstep ? "lockstep" : "real-time");
  while (!runtime::Shutdown::wait_for(std::chrono::milliseconds(200))) {
  }
  std::lock_guard lock(mutex);
  spdlog::info("answered {} states, ignored {} bad ones", answered, bad);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  runtime::ComponentMain main{
      "hold", "Test torque publisher: holds the half-sitting posture", {}, run};
  main.config_keys = [] { return plant::plant_node_config_keys("hold"); };
  main.effective_config = [](common::ConfigNode& root) {
    return plant::dump_plant_node_config(plant::read_plant_node_config(root, "hold"), "hold");
  };
  return runtime::run_component(main, argc, argv);
}
