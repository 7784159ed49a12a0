// mindstep-source: publishes an EEG stream (stream info once, transient-local; chunks of
// 1/128 s; markers for cues and annotations) from a synthetic subject, a recording, or the
// simulated BMI user who watches the robot (backend user).

#include <utility>

#include "runtime/component_main.h"
#include "source/brain_source_node.h"
#include "source/source_config.h"
#include "source/source_node.h"

using namespace mindstep;

int main(int argc, char** argv) {
  runtime::ComponentMain main{
      "source",
      "EEG signal source: synthetic motor imagery, file replay, or the simulated BMI user",
      {},
      [](runtime::ComponentContext& ctx) {
        source::SourceConfig cfg = source::read_source_config(ctx.config);
        ctx.config.finish();
        if (cfg.backend == "user") {
          source::BrainSourceNode node(ctx, std::move(cfg));
          return node.run();
        }
        source::SourceNode node(ctx, std::move(cfg));
        return node.run();
      }};
  main.config_keys = source::source_config_keys;
  main.effective_config = [](common::ConfigNode& root) {
    return source::dump_source_config(source::read_source_config(root));
  };
  return runtime::run_component(main, argc, argv);
}
