#include "source/source_node.h"

#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>

#include "common/clock.h"
#include "runtime/periodic_loop.h"
#include "runtime/shutdown.h"
#include "runtime/topics.h"

namespace mindstep::source {
SourceNode::SourceNode(runtime::ComponentContext& ctx, SourceConfig cfg)
    : ctx_(ctx),
      cfg_(std::move(cfg)),
      backend_(make_backend(cfg_)),
      fs_(backend_->description().sample_rate_hz),
      channels_(backend_->description().labels.size()),
      max_chunk_(checked_max_chunk(cfg_.chunk_duration_s, fs_, channels_)),
      participant_(ctx.dds, "source"),
      heartbeat_(participant_, "source", ctx.health),
      publisher_(participant_, cfg_.stream_id, channels_, max_chunk_) {}

int SourceNode::run() {
  if (cfg_.wait_for_readers > 0)
    publisher_.wait_for_readers(cfg_.wait_for_readers, cfg_.wait_timeout_s);
  start_stream();
  ctx_.health.set_state(runtime::ComponentState::Running);
  std::uint64_t k = 0;
  if (cfg_.pace == Pace::Fast) k = run_fast();
  if (!ended_ && (cfg_.pace == Pace::RealTime || cfg_.realtime_from_s >= 0)) run_realtime(k);
  finish();
  return 0;
}

void SourceNode::start_stream() {
  const auto& desc = backend_->description();
  const auto nominal_chunk = static_cast<std::size_t>(std::llround(cfg_.chunk_duration_s * fs_));
  publisher_.publish_info(desc, common::wall_time_ns(), nominal_chunk);
  spdlog::info("streaming '{}' ({}, {} channels at {} Hz, {} s chunks, {})", cfg_.stream_id,
               desc.description, channels_, fs_, cfg_.chunk_duration_s,
               cfg_.pace == Pace::RealTime ? "real time" : "fast");

  block_.resize(static_cast<Eigen::Index>(max_chunk_), static_cast<Eigen::Index>(channels_));
  events_.reserve(64);
}

// As fast as the readers take it (EegPublisher::pace_fast).
std::uint64_t SourceNode::run_fast() {
  std::uint64_t k = 0;
  for (; !runtime::Shutdown::requested(); ++k) {
    if (cfg_.realtime_from_s >= 0 &&
        static_cast<double>(sample_index_) / fs_ >= cfg_.realtime_from_s)
      break;
    if (!publish_chunk(k)) break;
    publisher_.pace_fast(k);
  }
  if (cfg_.realtime_from_s >= 0 && !ended_)
    spdlog::info("real time from stream time {:.2f} s", sample_index_ / fs_);
  return k;
}

void SourceNode::run_realtime(std::uint64_t first_chunk) {
  runtime::PeriodicLoop loop(std::chrono::duration_cast<std::chrono::nanoseconds>(
                                 std::chrono::duration<double>(cfg_.chunk_duration_s)),
                             &ctx_.health);
  loop.run([this, first_chunk](std::uint64_t i) { return publish_chunk(first_chunk + i); });
}

bool SourceNode::publish_chunk(std::uint64_t k) {
  const auto end_sample =
      static_cast<std::uint64_t>(std::floor((k + 1) * cfg_.chunk_duration_s * fs_ + 1e-9));
  const std::size_t want = static_cast<std::size_t>(end_sample - sample_index_);
  const std::size_t got = want == 0 ? 0 : backend_->read(block_.topRows(want));
  // Markers first, so a reader sees a cue no later than the EEG it labels.
  publish_markers(static_cast<double>(sample_index_ + got) / fs_);
  if (got > 0) publish_samples(k, got);
  if (want > 0 && got < want) ended_ = true;
  return !ended_;
}

void SourceNode::publish_markers(double until_s) {
  events_.clear();
  backend_->take_events(until_s, events_);
  for (const auto& e : events_) publisher_.publish_marker(e);
}

void SourceNode::publish_samples(std::uint64_t k, std::size_t count) {
  if (!publisher_.publish_chunk(block_, count, k, sample_index_))
    ctx_.health.set_message("chunk " + std::to_string(k) + " not written");
  ctx_.health.add_out();
  sample_index_ += count;
}

void SourceNode::finish() {
  // Delivery of the last chunks is worth 2 s at the end of a stream, not after a stop request,
  // when the process has a second to exit.
  const double ack_wait_s = runtime::Shutdown::requested() ? 0.3 : 2.0;
  publisher_.wait_for_acknowledgments(ack_wait_s);
  spdlog::info("published {} samples ({:.1f} s) in {} chunks", sample_index_, sample_index_ / fs_,
               publisher_.chunks_written());
  if (ended_ && !cfg_.exit_at_end) {
    while (!runtime::Shutdown::wait_for(std::chrono::seconds(1))) {
    }
  }
  ctx_.health.set_state(runtime::ComponentState::Stopping);
}

}  // namespace mindstep::source
