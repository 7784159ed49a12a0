// mindstep-source: publishes an EEG stream (stream info once, transient-local; chunks of
// 1/128 s; markers for cues and annotations) from a synthetic subject or a recording.

#include <spdlog/spdlog.h>

#include <cmath>
#include <thread>

#include "common/clock.h"
#include "eeg/montage.h"
#include "mindstep/msg/EegChunkPubSubTypes.h"
#include "mindstep/msg/EegStreamInfoPubSubTypes.h"
#include "mindstep/msg/MarkerPubSubTypes.h"
#include "runtime/component_main.h"
#include "runtime/heartbeat.h"
#include "runtime/periodic_loop.h"
#include "runtime/shutdown.h"
#include "runtime/writer.h"
#include "source/source_config.h"

using namespace mindstep;

namespace {

msg::EegStreamInfo make_info(const source::SourceConfig& cfg, const source::StreamDescription& d,
                             std::int64_t start_ns, std::size_t nominal_chunk) {
  msg::EegStreamInfo info;
  info.stream_id(cfg.stream_id);
  info.source_kind(d.kind);
  info.description(d.description.substr(0, 255));
  info.sample_rate_hz(d.sample_rate_hz);
  info.chunk_samples(static_cast<std::uint32_t>(nominal_chunk));
  info.start_time_ns(start_ns);
  for (std::size_t i = 0; i < d.labels.size(); ++i) {
    msg::EegChannel c;
    c.label(d.labels[i].substr(0, 63));
    c.unit(i < d.units.size() ? d.units[i].substr(0, 15) : "uV");
    const auto& p = d.positions[i];
    c.x(p ? p->x() : std::nan(""));
    c.y(p ? p->y() : std::nan(""));
    c.z(p ? p->z() : std::nan(""));
    info.channels().push_back(c);
  }
  return info;
}

int run(runtime::ComponentContext& ctx) {
  const source::SourceConfig cfg = source::read_source_config(ctx.config);
  ctx.config.finish();
  auto backend = source::make_backend(cfg);
  const auto& desc = backend->description();
  const double fs = desc.sample_rate_hz;
  const std::size_t channels = desc.labels.size();
  if (channels > msg::MAX_EEG_CHANNELS) {
    throw std::invalid_argument(std::to_string(channels) + " channels: more than the " +
                                std::to_string(msg::MAX_EEG_CHANNELS) + " an EEG stream may carry");
  }
  const auto max_chunk = static_cast<std::size_t>(std::ceil(cfg.chunk_duration_s * fs)) + 1;
  if (max_chunk * channels > msg::MAX_EEG_CHUNK) {
    throw std::invalid_argument("source.chunk_duration_s: " + std::to_string(cfg.chunk_duration_s) +
                                " s x " + std::to_string(channels) +
                                " channels exceeds the chunk bound of " +
                                std::to_string(msg::MAX_EEG_CHUNK) + " values");
  }

  runtime::Participant participant(ctx.dds, "source");
  runtime::HeartbeatPublisher heartbeat(participant, "source", ctx.health);
  runtime::Writer<msg::EegStreamInfoPubSubType> info_writer(participant, runtime::topics::kEegInfo);
  runtime::Writer<msg::EegChunkPubSubType> chunk_writer(participant, runtime::topics::kEegChunk);
  runtime::Writer<msg::MarkerPubSubType> marker_writer(participant, runtime::topics::kMarker);

  if (cfg.wait_for_readers > 0) {
    spdlog::info("waiting for {} EEG reader(s)", cfg.wait_for_readers);
    const auto end =
        std::chrono::steady_clock::now() + std::chrono::duration<double>(cfg.wait_timeout_s);
    while (chunk_writer.matched() < cfg.wait_for_readers && !runtime::Shutdown::requested()) {
      if (std::chrono::steady_clock::now() > end) {
        throw std::runtime_error("no EEG reader matched within source.wait_timeout_s = " +
                                 std::to_string(cfg.wait_timeout_s) + " s");
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  }

  const std::int64_t start_ns = common::wall_time_ns();
  const auto nominal_chunk = static_cast<std::size_t>(std::llround(cfg.chunk_duration_s * fs));
  auto info = make_info(cfg, desc, start_ns, nominal_chunk);
  info_writer.write(info);
  spdlog::info("streaming '{}' ({}, {} channels at {} Hz, {} s chunks, {})", cfg.stream_id,
               desc.description, channels, fs, cfg.chunk_duration_s,
               cfg.pace == source::Pace::RealTime ? "real time" : "fast");

  Eigen::MatrixXd block(max_chunk, channels);
  msg::EegChunk chunk;
  chunk.stream_id(cfg.stream_id);
  chunk.channel_count(static_cast<std::uint32_t>(channels));
  chunk.samples().reserve(max_chunk * channels);
  std::vector<source::SourceEvent> events;
  events.reserve(64);
  msg::Marker marker;
  marker.stream_id(cfg.stream_id);
  std::uint64_t marker_seq = 0;
  std::uint64_t sample_index = 0;
  bool ended = false;
  ctx.health.set_state(runtime::ComponentState::Running);

  auto publish_chunk = [&](std::uint64_t k) -> bool {
    const auto end_sample =
        static_cast<std::uint64_t>(std::floor((k + 1) * cfg.chunk_duration_s * fs + 1e-9));
    const std::size_t want = static_cast<std::size_t>(end_sample - sample_index);
    const std::size_t got = want == 0 ? 0 : backend->read(block.topRows(want));
    const double t_first = static_cast<double>(sample_index) / fs;
    // Markers first, so a reader sees a cue no later than the EEG it labels.
    events.clear();
    backend->take_events(static_cast<double>(sample_index + got) / fs, events);
    for (const auto& e : events) {
      marker.sequence_number(marker_seq++);
      marker.source_time_ns(start_ns + static_cast<std::int64_t>(std::llround(e.onset_s * 1e9)));
      marker.duration_s(e.duration_s);
      marker.label(e.label.substr(0, 63));
      marker.code(e.code);
      marker.publish_time_ns(common::wall_time_ns());
      marker_writer.write(marker);
    }
    if (got > 0) {
      auto& s = chunk.samples();
      s.resize(got * channels);
      for (std::size_t r = 0; r < got; ++r) {
        for (std::size_t c = 0; c < channels; ++c)
          s[r * channels + c] = static_cast<float>(block(r, c));
      }
      chunk.sequence_number(k);
      chunk.first_sample_index(sample_index);
      chunk.sample_count(static_cast<std::uint32_t>(got));
      chunk.source_time_ns(start_ns + static_cast<std::int64_t>(std::llround(t_first * 1e9)));
      chunk.publish_time_ns(common::wall_time_ns());
      if (!chunk_writer.write(chunk))
        ctx.health.set_message("chunk " + std::to_string(k) + " not written");
      ctx.health.add_out();
      sample_index += got;
    }
    if (want > 0 && got < want) ended = true;
    return !ended;
  };

  std::uint64_t k = 0;
  if (cfg.pace == source::Pace::Fast) {
    // As fast as the readers take it: reliable history is bounded, so wait for acknowledgment
    // every 16 chunks instead of overwriting samples a reader has not received.
    for (; !runtime::Shutdown::requested(); ++k) {
      if (cfg.realtime_from_s >= 0 && static_cast<double>(sample_index) / fs >= cfg.realtime_from_s)
        break;
      if (!publish_chunk(k)) break;
      // In slices, so that a stop request is seen within 0.1 s even when no reader acknowledges.
      if (k % 16 == 15) {
        for (int slice = 0; slice < 50 && !runtime::Shutdown::requested(); ++slice) {
          if (chunk_writer.wait_for_acknowledgments(0.1)) break;
        }
      }
    }
    if (cfg.realtime_from_s >= 0 && !ended)
      spdlog::info("real time from stream time {:.2f} s", sample_index / fs);
  }
  if (!ended && (cfg.pace == source::Pace::RealTime || cfg.realtime_from_s >= 0)) {
    runtime::PeriodicLoop loop(std::chrono::duration_cast<std::chrono::nanoseconds>(
                                   std::chrono::duration<double>(cfg.chunk_duration_s)),
                               &ctx.health);
    loop.run([&](std::uint64_t i) { return publish_chunk(k + i); });
  }
  // Delivery of the last chunks is worth 2 s at the end of a stream, not after a stop request,
  // when the process has a second to exit.
  const double ack_wait_s = runtime::Shutdown::requested() ? 0.3 : 2.0;
  chunk_writer.wait_for_acknowledgments(ack_wait_s);
  marker_writer.wait_for_acknowledgments(ack_wait_s);
  spdlog::info("published {} samples ({:.1f} s) in {} chunks", sample_index, sample_index / fs,
               chunk_writer.written());
  if (ended && !cfg.exit_at_end) {
    while (!runtime::Shutdown::wait_for(std::chrono::seconds(1))) {
    }
  }
  ctx.health.set_state(runtime::ComponentState::Stopping);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  runtime::ComponentMain main{
      "source", "EEG signal source: synthetic motor imagery or file replay", {}, run};
  main.config_keys = source::source_config_keys;
  main.effective_config = [](common::ConfigNode& root) {
    return source::dump_source_config(source::read_source_config(root));
  };
  return runtime::run_component(main, argc, argv);
}
