// mindstep-operator: sends one operator command (idl/OperatorCommand.idl) to the components of a
// deployment, as the paper's operator did when they "externally (manually) triggered the FSM
// transition to the following step" after the brain-controlled phase:
//   mindstep-operator next-step --domain 31        # touch-down after the brain-controlled phase
//   mindstep-operator pause | resume | stop [--target controller]
// The topic is reliable and transient-local, so a controller that starts later still gets the
// last command. Exits 0 once a reader acknowledged it, 1 when none did within --wait seconds.

#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <map>
#include <memory>
#include <string>
#include <thread>

#include "common/clock.h"
#include "common/exit_code.h"
#include "mindstep/msg/OperatorCommandPubSubTypes.h"
#include "runtime/component_main.h"
#include "runtime/participant.h"
#include "runtime/shutdown.h"
#include "runtime/topics.h"
#include "runtime/writer.h"

using namespace mindstep;

namespace {

struct Options {
  std::string action;
  std::string target = "*";
  double wait_s = 5.0;
};

const std::map<std::string, msg::OperatorAction> kActions{{"start", msg::OPERATOR_START},
                                                          {"pause", msg::OPERATOR_PAUSE},
                                                          {"resume", msg::OPERATOR_RESUME},
                                                          {"next-step", msg::OPERATOR_NEXT_STEP},
                                                          {"stop", msg::OPERATOR_STOP}};

int send(runtime::ComponentContext& ctx, const Options& o) {
  ctx.config.finish();
  runtime::Participant participant(ctx.dds, "operator");
  runtime::Writer<msg::OperatorCommandPubSubType> writer(participant,
                                                         runtime::topics::kOperatorCommand);
  // Wait for a reader first: a command written before anyone listens reaches only late joiners.
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(o.wait_s);
  while (writer.matched() == 0 && std::chrono::steady_clock::now() < until &&
         !runtime::Shutdown::requested()) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  msg::OperatorCommand c;
  c.target(o.target);
  c.sequence_number(static_cast<std::uint64_t>(common::wall_time_ns()));
  c.action(kActions.at(o.action));
  c.publish_time_ns(common::wall_time_ns());
  writer.write(c);
  if (writer.matched() == 0 || !writer.wait_for_acknowledgments(o.wait_s)) {
    spdlog::error(
        "'{}' to '{}': no component acknowledged it within {} s (is the deployment on "
        "this domain?)",
        o.action, o.target, o.wait_s);
    return common::kExitRuntime;
  }
  spdlog::info("'{}' sent to '{}' ({} reader(s))", o.action, o.target, writer.matched());
  return common::kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  auto o = std::make_shared<Options>();
  runtime::ComponentMain main{
      "operator", "Send an operator command: start, pause, resume, next-step, stop",
      [o](CLI::App& app) {
        app.add_option("action", o->action, "start, pause, resume, next-step or stop")
            ->required()
            ->check(CLI::IsMember({"start", "pause", "resume", "next-step", "stop"}));
        app.add_option("--target", o->target, "component name or controller id; * for all")
            ->capture_default_str();
        app.add_option("--wait", o->wait_s, "wait this long for a reader and its ack, s")
            ->check(CLI::Range(0.0, 600.0))
            ->capture_default_str();
      },
      [o](runtime::ComponentContext& ctx) { return send(ctx, *o); }};
  return runtime::run_component(main, argc, argv);
}
