// mindstep-controller: the whole-body controller process (paper §3). It subscribes the robot
// state (from the Simbody plant or a robot driver), the decoder's output (c_t of eq. 7, applied
// to the way-point by eq. 9) and operator commands, executes a contact plan (a file, or the
// planner's transient-local topic), and answers every robot state with joint torques.
// Real-time mode answers the latest state (older ones are dropped: the plant holds the last
// torque); lockstep mode answers every state in order, which makes a run bit-reproducible.
// The node is controller/node/controller_node.h.

#include "controller/node/controller_node.h"
#include "controller/node/controller_node_config.h"
#include "runtime/component_main.h"

using namespace mindstep;

int main(int argc, char** argv) {
  runtime::ComponentMain main{"controller",
                              "Whole-body QP controller executing a contact plan",
                              {},
                              [](runtime::ComponentContext& ctx) {
                                controller::ControllerNodeConfig cfg =
                                    controller::read_controller_node_config(ctx.config);
                                ctx.config.finish();
                                return controller::ControllerNode(ctx, std::move(cfg)).run();
                              }};
  main.config_keys = controller::controller_node_config_keys;
  main.effective_config = [](common::ConfigNode& root) {
    return controller::dump_controller_node_config(controller::read_controller_node_config(root));
  };
  return runtime::run_component(main, argc, argv);
}
