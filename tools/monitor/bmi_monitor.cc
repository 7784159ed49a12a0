// mindstep-bmi-monitor: a viewer of the BMI half. Subscribes the source's markers and the
// decoder's output; at the end prints the decoded command timeline against the intended one
// (intent segments announced by the source as "intent:<left|right|rest>" markers), with command
// accuracy and end-to-end latency (EEG chunk publication -> decoder output received here).
// Scoring allows for physiology and the decoder's memory: ERD develops with a ~0.5-s time
// constant, the covariance of eq. 6 forgets with N/128 s (1 s by default) and the resampler adds
// ~0.11 s, so the cascade reaches ~80 % of a new intent about 2 s after it starts; during the
// first `grace` seconds of a segment the previous intent may still show, and commands there are
// listed but not scored.
// Rest segments are not scored either: the paper's two-class decoder has no rest class.
// Exits 0 when every intended segment got its command and none went the wrong way, 4 otherwise,
// so batch runs can count failures.

#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <mutex>
#include <vector>

#include "common/clock.h"
#include "mindstep/msg/DecoderOutputPubSubTypes.h"
#include "mindstep/msg/EegStreamInfoPubSubTypes.h"
#include "mindstep/msg/MarkerPubSubTypes.h"
#include "runtime/component_main.h"
#include "runtime/reader.h"
#include "runtime/shutdown.h"

using namespace mindstep;

namespace {

struct Segment {
  double start_s, end_s;
  std::string intent;
};
struct Command {
  double t_s;
  int c;
};

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const double idx = p * (v.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(idx));
  const auto hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (v[hi] - v[lo]) * (idx - lo);
}

int run(runtime::ComponentContext& ctx, double duration_s, const std::string& stream_id,
        double grace_s) {
  ctx.config.finish();
  runtime::Participant participant(ctx.dds, "bmi-monitor");
  std::mutex m;
  std::optional<std::int64_t> start_ns;
  std::vector<Segment> segments;
  std::vector<Command> commands;
  std::vector<double> latency_us;
  std::uint64_t outputs = 0, no_input = 0, gaps = 0, last_seq = 0;
  double max_interval_ms = 0;
  std::int64_t last_rx = 0;
  runtime::Reader<msg::EegStreamInfoPubSubType> info(
      participant, runtime::topics::kEegInfo,
      {[&](const msg::EegStreamInfo& i, const auto&) {
         std::lock_guard l(m);
         if (i.stream_id().to_string() == stream_id) start_ns = i.start_time_ns();
       },
       {},
       {}});
  runtime::Reader<msg::MarkerPubSubType> markers(
      participant, runtime::topics::kMarker,
      {[&](const msg::Marker& mk, const auto&) {
         std::lock_guard l(m);
         const std::string label = mk.label().to_string();
         if (!start_ns || label.rfind("intent:", 0) != 0) return;
         const double t = (mk.source_time_ns() - *start_ns) * 1e-9;
         segments.push_back({t, t + mk.duration_s(), label.substr(7)});
       },
       {},
       {}});
  runtime::Reader<msg::DecoderOutputPubSubType> out(
      participant, runtime::topics::kDecoderOutput,
      {[&](const msg::DecoderOutput& o, const auto&) {
         const std::int64_t rx = common::wall_time_ns();
         std::lock_guard l(m);
         if (outputs > 0 && o.sequence_number() != last_seq + 1) ++gaps;
         last_seq = o.sequence_number();
         if (last_rx != 0) max_interval_ms = std::max(max_interval_ms, (rx - last_rx) * 1e-6);
         last_rx = rx;
         ++outputs;
         if (o.status() == msg::DECODER_NO_INPUT) ++no_input;
         if (o.input_publish_time_ns() > 0)
           latency_us.push_back((rx - o.input_publish_time_ns()) * 1e-3);
         if (o.command() != 0 && start_ns)
           commands.push_back({(o.source_time_ns() - *start_ns) * 1e-9, o.command()});
       },
       {},
       {}});
  spdlog::info("monitoring decoder output{}",
               duration_s > 0 ? fmt::format(" for {} s", duration_s) : "");
  runtime::Shutdown::wait_for(std::chrono::duration_cast<std::chrono::nanoseconds>(
      std::chrono::duration<double>(duration_s > 0 ? duration_s : 1e9)));

  std::lock_guard l(m);
  std::printf("\n=== BMI run summary ===\n");
  std::printf(
      "decoder outputs received: %llu (sequence gaps %llu, max interval %.1f ms, %llu while input "
      "missing)\n",
      (unsigned long long)outputs, (unsigned long long)gaps, max_interval_ms,
      (unsigned long long)no_input);
  std::printf("\n%-10s %-10s %-8s %-10s %s\n", "start [s]", "end [s]", "intent", "expected",
              "decoded commands (t s: c)");
  int wrong = 0, hit = 0, active = 0;
  for (const auto& s : segments) {
    const int expected = s.intent == "left" ? +1 : (s.intent == "right" ? -1 : 0);
    std::string cmds;
    bool got_expected = false;
    std::size_t listed = 0, ups = 0, downs = 0;
    for (const auto& c : commands) {
      if (c.t_s < s.start_s || c.t_s >= s.end_s) continue;
      const bool scored = expected != 0 && c.t_s >= s.start_s + grace_s;
      if (scored && c.c == -expected) ++wrong;
      if (scored && c.c == expected) got_expected = true;
      ++listed;
      (c.c > 0 ? ups : downs) += 1;
      if (listed <= 6) cmds += fmt::format(" {:.2f}:{:+d}{}", c.t_s, c.c, scored ? "" : "*");
    }
    if (listed > 6) cmds += " ...";
    if (listed > 0) cmds += fmt::format("  [+1 x {}, -1 x {}]", ups, downs);
    if (expected != 0) {
      ++active;
      hit += got_expected ? 1 : 0;
    }
    std::printf("%-10.2f %-10.2f %-8s %-10s%s\n", s.start_s, s.end_s, s.intent.c_str(),
                expected == 0 ? "none" : (expected > 0 ? "+1 (up)" : "-1 (down)"),
                cmds.empty() ? " -" : cmds.c_str());
  }
  std::printf("(* = within %.1f s of the segment start: not scored)\n", grace_s);
  std::printf(
      "\nintended commands reproduced: %d of %d segments; wrong-direction commands (scored): %d; "
      "total commands %zu\n",
      hit, active, wrong, commands.size());
  std::printf(
      "latency EEG chunk published -> decoder output received: median %.0f us, p99 %.0f us, max "
      "%.0f us (n = %zu)\n",
      percentile(latency_us, 0.5), percentile(latency_us, 0.99), percentile(latency_us, 1.0),
      latency_us.size());
  const bool ok = outputs > 0 && wrong == 0 && hit == active && active > 0;
  std::printf("result: %s\n", ok ? "OK" : "NOT OK");
  return ok ? 0 : 4;
}

}  // namespace

int main(int argc, char** argv) {
  auto duration = std::make_shared<double>(0.0);
  auto stream = std::make_shared<std::string>("eeg");
  auto grace = std::make_shared<double>(2.0);
  runtime::ComponentMain main{
      "bmi-monitor", "Prints decoded commands against intended ones, with accuracy and latency",
      [=](CLI::App& app) {
        app.add_option("--duration", *duration, "seconds to monitor (0: until stopped)");
        app.add_option("--stream", *stream, "EEG stream id");
        app.add_option("--grace", *grace, "seconds at the start of a segment that are not scored");
      },
      [=](runtime::ComponentContext& ctx) { return run(ctx, *duration, *stream, *grace); }};
  return runtime::run_component(main, argc, argv);
}
