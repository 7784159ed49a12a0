// mindstep-scripted-decoder: a scripted decoder output in place of the EEG decoder.
// It publishes DecoderOutput on the decoder's topic with the decoder's QoS at the decoder's rate
// (128 Hz, wall clock), so the controller cannot tell it from mindstep-decoder, and its commands
// c_t come from a command script (scripted_decoder/command_script.h) whose rules react to the
// controller's status: robot time, stall reports, the start of each "Move contact link".
// It exits 0 a grace period after the controller reports the plan done, when max_duration_s
// passes, or on SIGINT/SIGTERM.

#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <mutex>

#include "common/clock.h"
#include "mindstep/msg/ControllerStatusPubSubTypes.h"
#include "mindstep/msg/DecoderOutputPubSubTypes.h"
#include "runtime/component_main.h"
#include "runtime/heartbeat.h"
#include "runtime/periodic_loop.h"
#include "runtime/reader.h"
#include "runtime/shutdown.h"
#include "runtime/writer.h"
#include "scripted_decoder/command_script.h"
#include "scripted_decoder/node/scripted_decoder_config.h"

using namespace mindstep;
using scripted_decoder::ControllerFsm;

namespace {

constexpr std::chrono::nanoseconds kDecoderPeriod{7'812'500};  // 128 Hz, as mindstep-decoder

// A P(k = +1) past which the real decoder emits such a command with its default hysteresis
// (eq. 7: p_thresh 0.6, plus_command +1), so viewers plotting p_plus or the logit see them.
double p_plus_of(int command) { return command > 0 ? 0.9 : (command < 0 ? 0.1 : 0.5); }

ControllerFsm fsm_of(msg::FsmState s) {
  switch (s) {
    case msg::FSM_IDLE:
      return ControllerFsm::kIdle;
    case msg::FSM_SHIFT_COM:
      return ControllerFsm::kShiftCom;
    case msg::FSM_MOVE_TO_WAYPOINT:
      return ControllerFsm::kMoveToWaypoint;
    case msg::FSM_MOVE_TO_GOAL:
      return ControllerFsm::kMoveToGoal;
    case msg::FSM_HOLD:
      return ControllerFsm::kHold;
    case msg::FSM_DONE:
      return ControllerFsm::kDone;
    case msg::FSM_STALLED:
      return ControllerFsm::kStalled;
  }
  return ControllerFsm::kIdle;
}

struct Counters {
  std::uint64_t ticks = 0, plus = 0, minus = 0, statuses = 0, bursts = 0, write_failures = 0;
};

class ScriptedDecoderNode {
 public:
  ScriptedDecoderNode(runtime::ComponentContext& ctx, scripted_decoder::ScriptedDecoderConfig cfg)
      : ctx_(ctx),
        cfg_(std::move(cfg)),
        script_(cfg_.rules),
        participant_(ctx.dds, "scripted_decoder"),
        heartbeat_(participant_, "scripted_decoder", ctx.health),
        output_writer_(participant_, runtime::topics::kDecoderOutput),
        status_reader_(
            participant_, runtime::topics::kControllerStatus,
            {[this](const msg::ControllerStatus& s, const auto&) { on_status(s); }, {}, {}}) {
    out_.decoder_id(cfg_.decoder_id);
  }

  int run() {
    spdlog::info("scripted decoder '{}': {} rule(s), following controller '{}'", cfg_.decoder_id,
                 cfg_.rules.size(), cfg_.controller_id);
    for (std::size_t i = 0; i < cfg_.rules.size(); ++i) {
      const auto& r = cfg_.rules[i];
      spdlog::info("  rule {}: {}{} -> {} x {:+d}", i, scripted_decoder::trigger_name(r.trigger),
                   r.trigger == scripted_decoder::Trigger::kAtTime ? fmt::format(" {} s", r.at_s)
                                                                   : std::string(),
                   r.count, r.command);
    }
    ctx_.health.set_state(runtime::ComponentState::Running);
    const std::int64_t start_ns = common::monotonic_ns();
    std::string reason = "stopped";
    runtime::PeriodicLoop loop(kDecoderPeriod, &ctx_.health);
    loop.run([&](std::uint64_t) {
      const std::int64_t now = common::monotonic_ns();
      std::lock_guard lock(mutex_);
      publish(script_.tick());
      if (done_seen_ns_ > 0 && (now - done_seen_ns_) * 1e-9 >= cfg_.done_grace_s) {
        reason = "plan done";
        return false;
      }
      if (cfg_.max_duration_s > 0 && (now - start_ns) * 1e-9 >= cfg_.max_duration_s) {
        reason = "max_duration_s";
        spdlog::warn("scripted_decoder.max_duration_s = {} s passed; exiting", cfg_.max_duration_s);
        return false;
      }
      return true;
    });
    // The last commands must reach the controller before the writer goes away.
    output_writer_.wait_for_acknowledgments(0.5);
    std::lock_guard lock(mutex_);
    spdlog::info(
        "scripted decoder ended ({}): {} outputs, {} up and {} down commands in {} burst(s), {} "
        "statuses, {} still queued",
        reason, n_.ticks, n_.plus, n_.minus, n_.bursts, n_.statuses, script_.pending());
    if (!cfg_.summary_file.empty()) write_summary(reason);
    return 0;
  }

 private:
  void on_status(const msg::ControllerStatus& s) {
    if (s.controller_id().to_string() != cfg_.controller_id) return;
    std::lock_guard lock(mutex_);
    ctx_.health.add_in();
    ++n_.statuses;
    last_status_time_ns_ = s.source_time_ns();
    last_status_publish_ns_ = s.publish_time_ns();
    const scripted_decoder::ControllerReport report{static_cast<double>(s.source_time_ns()) * 1e-9,
                                                    fsm_of(s.fsm_state()), s.plan_state_index()};
    for (const scripted_decoder::Burst& b : script_.observe(report)) {
      ++n_.bursts;
      spdlog::info("t = {:.3f} s: rule {} ({}) fired: {} x {:+d} queued, {} pending",
                   b.robot_time_s, b.rule, scripted_decoder::trigger_name(b.trigger), b.count,
                   b.command, script_.pending());
    }
    if (script_.done_reported() && done_seen_ns_ == 0) {
      done_seen_ns_ = common::monotonic_ns();
      spdlog::info("t = {:.3f} s: controller reports the plan done; exiting in {} s",
                   report.robot_time_s, cfg_.done_grace_s);
    }
  }

  // Called with mutex_ held, once per tick.
  void publish(int command) {
    const double p = p_plus_of(command);
    out_.sequence_number(seq_++);
    // No EEG here: a command derives from the script and the last controller status, so it
    // carries that status's robot time, and its publish time for latency.
    out_.source_time_ns(last_status_time_ns_);
    out_.input_publish_time_ns(last_status_publish_ns_);
    out_.p_plus(p);
    out_.logit(std::log(p / (1.0 - p)));
    out_.command(static_cast<std::int16_t>(command));
    out_.status(msg::DECODER_OK);
    out_.publish_time_ns(common::wall_time_ns());
    if (!output_writer_.write(out_)) ++n_.write_failures;
    ++n_.ticks;
    if (command > 0) ++n_.plus;
    if (command < 0) ++n_.minus;
    ctx_.health.add_out();
  }

  void write_summary(const std::string& reason) const {
    FILE* f = std::fopen(cfg_.summary_file.c_str(), "w");
    if (f == nullptr) {
      spdlog::error("{}: cannot write the summary", cfg_.summary_file.string());
      return;
    }
    std::fprintf(
        f, "reason: %s\noutputs: %llu\nup_commands: %llu\ndown_commands: %llu\nbursts: %llu\n",
        reason.c_str(), (unsigned long long)n_.ticks, (unsigned long long)n_.plus,
        (unsigned long long)n_.minus, (unsigned long long)n_.bursts);
    std::fprintf(f, "statuses: %llu\npending: %zu\nwrite_failures: %llu\ndone_reported: %s\n",
                 (unsigned long long)n_.statuses, script_.pending(),
                 (unsigned long long)n_.write_failures, script_.done_reported() ? "true" : "false");
    YAML::Node effective = scripted_decoder::dump_scripted_decoder_config(cfg_);
    effective["dds"] = runtime::dump_dds_settings(ctx_.dds);
    std::fprintf(f, "%s\n", runtime::config_summary_line(effective).c_str());
    std::fclose(f);
  }

  runtime::ComponentContext& ctx_;
  scripted_decoder::ScriptedDecoderConfig cfg_;
  std::mutex mutex_;
  scripted_decoder::CommandScript script_;
  msg::DecoderOutput out_;
  std::uint64_t seq_ = 0;
  std::int64_t last_status_time_ns_ = 0, last_status_publish_ns_ = 0;
  std::int64_t done_seen_ns_ = 0;  // monotonic time of the first FSM_DONE report; 0: none yet
  Counters n_;
  runtime::Participant participant_;
  runtime::HeartbeatPublisher heartbeat_;
  runtime::Writer<msg::DecoderOutputPubSubType> output_writer_;
  // Last: its callback uses the members above, so it is destroyed first.
  runtime::Reader<msg::ControllerStatusPubSubType> status_reader_;
};

}  // namespace

int main(int argc, char** argv) {
  runtime::ComponentMain main{"scripted_decoder",
                              "Scripted decoder output: scheduled c_t in place of the EEG decoder",
                              {},
                              [](runtime::ComponentContext& ctx) {
                                auto cfg =
                                    scripted_decoder::read_scripted_decoder_config(ctx.config);
                                ctx.config.finish();
                                ScriptedDecoderNode node(ctx, std::move(cfg));
                                return node.run();
                              }};
  main.config_keys = scripted_decoder::scripted_decoder_config_keys;
  main.effective_config = [](common::ConfigNode& root) {
    return scripted_decoder::dump_scripted_decoder_config(
        scripted_decoder::read_scripted_decoder_config(root));
  };
  return runtime::run_component(main, argc, argv);
}
