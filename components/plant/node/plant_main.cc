// mindstep-plant: the Simbody plant at 1 kHz, a drop-in for the robot's driver: it subscribes
// joint torques and publishes the robot state on the same topics a real robot would.

#include <utility>

#include "plant/node/plant_node.h"
#include "plant/node/plant_node_config.h"
#include "runtime/component_main.h"

using namespace mindstep;

int main(int argc, char** argv) {
  runtime::ComponentMain main{
      "plant", "Simbody plant of the humanoid at 1 kHz", {}, [](runtime::ComponentContext& ctx) {
        auto cfg = plant::read_plant_node_config(ctx.config, "plant");
        ctx.config.finish();
        plant::PlantNode node(ctx, std::move(cfg));
        return node.run();
      }};
  main.config_keys = [] { return plant::plant_node_config_keys("plant"); };
  main.effective_config = [](common::ConfigNode& root) {
    return plant::dump_plant_node_config(plant::read_plant_node_config(root, "plant"), "plant");
  };
  return runtime::run_component(main, argc, argv);
}
