#include "source/brain_source_node.h"

#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <stdexcept>
#include <thread>

#include "common/clock.h"
#include "runtime/periodic_loop.h"
#include "runtime/shutdown.h"
#include "runtime/topics.h"
#include "source/recorded_user_session.h"

namespace mindstep::source {

namespace {

eeg::UserView to_view(const msg::ControllerStatus& s) {
  eeg::UserView v;
  v.time = static_cast<double>(s.source_time_ns()) * 1e-9;
  v.moving = !s.moving_surface().to_string().empty();
  v.touching_down = s.touching_down();
  v.stalled = s.stalled();
  v.done = s.fsm_state() == msg::FSM_DONE;
  v.plan_state = static_cast<int>(s.plan_state_index());
  v.waypoint_height = s.waypoint_height();
  v.link_position =
      Eigen::Vector3d(s.link_position()[0], s.link_position()[1], s.link_position()[2]);
  return v;
}

BrainSessionConfig session_config(const UserSourceConfig& u) {
  BrainSessionConfig c;
  c.decision_period_s = u.decision_period_s;
  c.visual_latency_s = u.visual_latency_s;
  return c;
}

void write_user_summary(const std::filesystem::path& file, const BrainSessionReport& r,
                        const UserSourceConfig& u) {
  std::ofstream f(file);
  if (!f) throw std::runtime_error(file.string() + ": cannot write the user summary");
  f << "profile: " << u.profile << "\ngoal: " << u.goal << "\nseed: " << u.seed << '\n';
  f << "steered_start_s: " << r.steered_start_s << "\nsteered_end_s: " << r.steered_end_s << '\n';
  f << "imagined_up_s: " << r.up_s << "\nimagined_down_s: " << r.down_s << '\n';
  f << "lapses: " << r.user.lapses << "\nintent_changes: " << r.user.intent_changes
    << "\npushes: " << r.user.pushes << '\n';
  f << "intended_change_m: " << r.intended_change_m
    << "\nmax_final_error_m: " << r.max_final_error_m << '\n';
  f << "segments:" << (r.segments.empty() ? " []" : "") << '\n';
  for (const auto& s : r.segments) {
    f << "  - {start_s: " << s.start_s << ", end_s: " << s.end_s << ", wanted_m: " << s.wanted_m
      << ", final_m: " << s.final_m << ", mean_abs_error_m: " << s.mean_abs_error_m << "}\n";
  }
  if (!f) throw std::runtime_error(file.string() + ": write failed");
}

}  // namespace

std::unique_ptr<BrainSession> make_brain_session(const SourceConfig& cfg) {
  const UserSourceConfig& u = cfg.user;
  eeg::BmiUser user(make_user_goal(u), eeg::user_profile(u.profile), u.seed);
  if (u.eeg == "recorded") {
    // The trial order follows the user's seed: another user seed, another run of R12's trials.
    return make_recorded_session(u.recorded_folder, u.recorded_subject, std::move(user), u.seed,
                                 session_config(u));
  }
  return std::make_unique<BrainSession>(std::make_unique<eeg::SyntheticLiveEeg>(cfg.subject),
                                        cfg.calibration_cues, cfg.calibration_s, std::move(user),
                                        session_config(u));
}

BrainSourceNode::BrainSourceNode(runtime::ComponentContext& ctx, SourceConfig cfg)
    : ctx_(ctx),
      cfg_(std::move(cfg)),
      session_(make_brain_session(cfg_)),
      fs_(session_->sample_rate_hz()),
      channels_(session_->description().labels.size()),
      max_chunk_(checked_max_chunk(cfg_.chunk_duration_s, fs_, channels_)),
      participant_(ctx.dds, "source"),
      heartbeat_(participant_, "source", ctx.health),
      publisher_(participant_, cfg_.stream_id, channels_, max_chunk_) {
  block_.resize(static_cast<Eigen::Index>(max_chunk_), static_cast<Eigen::Index>(channels_));
  events_.reserve(64);
  status_reader_.emplace(
      participant_,
      cfg_.pace == Pace::Lockstep ? runtime::topics::kControllerStatusLockstep
                                  : runtime::topics::kControllerStatus,
      runtime::Reader<msg::ControllerStatusPubSubType>::Callbacks{
          [this](const msg::ControllerStatus& s, const auto&) { on_status(s); }, {}, {}});
}

void BrainSourceNode::on_status(const msg::ControllerStatus& s) {
  std::lock_guard lock(mutex_);
  statuses_.push_back(s);
  ++statuses_received_;
  status_time_ = std::max(status_time_, static_cast<double>(s.source_time_ns()) * 1e-9);
  any_status_ = true;
  last_status_ = std::chrono::steady_clock::now();
  if (s.fsm_state() == msg::FSM_DONE) done_seen_ = true;
  cv_.notify_all();
}

int BrainSourceNode::run() {
  if (cfg_.wait_for_readers > 0)
    publisher_.wait_for_readers(cfg_.wait_for_readers, cfg_.wait_timeout_s);
  const auto d = session_->description();
  const double calibration_s = static_cast<double>(session_->calibration_samples()) / fs_;
  // Online sample 0 is at robot time 0 in lockstep: the calibration happened before the robot
  // started, at negative robot times. In real time the stream clock is the wall clock.
  const std::int64_t start_ns = cfg_.pace == Pace::Lockstep
                                    ? -static_cast<std::int64_t>(std::llround(calibration_s * 1e9))
                                    : common::wall_time_ns();
  const auto nominal = static_cast<std::size_t>(std::llround(cfg_.chunk_duration_s * fs_));
  publisher_.publish_info(d, start_ns, nominal);
  spdlog::info(
      "streaming '{}' ({}, {} channels at {} Hz): {:.1f} s of calibration, then the user "
      "online ({})",
      cfg_.stream_id, d.description, channels_, fs_, calibration_s,
      cfg_.pace == Pace::Lockstep ? "lockstep on the robot's clock" : "real time");
  ctx_.health.set_state(runtime::ComponentState::Running);
  stream_calibration();
  const int rc = runtime::Shutdown::requested() ? 0
                 : cfg_.pace == Pace::Lockstep  ? run_lockstep()
                                                : run_realtime();
  finish();
  return rc;
}

void BrainSourceNode::publish(std::size_t count) {
  // Markers first, so a reader sees a cue no later than the EEG it labels.
  events_.clear();
  const auto first = session_->samples_generated();
  session_->take_events(static_cast<double>(first + count) / fs_, events_);
  for (const auto& e : events_) publisher_.publish_marker(e);
  session_->generate(block_.topRows(static_cast<Eigen::Index>(count)));
  if (!publisher_.publish_chunk(block_, count, chunk_, first))
    ctx_.health.set_message("chunk " + std::to_string(chunk_) + " not written");
  ++chunk_;
  ctx_.health.add_out();
}

// As fast as the decoder takes it (EegPublisher::pace_fast).
void BrainSourceNode::stream_calibration() {
  const std::uint64_t n_cal = session_->calibration_samples();
  std::uint64_t k = 0;
  while (session_->samples_generated() < n_cal && !runtime::Shutdown::requested()) {
    const auto end = std::min<std::uint64_t>(
        n_cal,
        static_cast<std::uint64_t>(std::floor((k + 1) * cfg_.chunk_duration_s * fs_ + 1e-9)));
    if (end > session_->samples_generated())
      publish(static_cast<std::size_t>(end - session_->samples_generated()));
    publisher_.pace_fast(k++);
  }
  // The end marker goes with the first online chunk; the decoder ends its calibration there.
  if (n_cal > 0) spdlog::info("calibration streamed ({} samples)", n_cal);
}

// Online chunk j holds the samples of robot time [j d, (j+1) d).
void BrainSourceNode::publish_online_chunk() {
  const std::uint64_t n_cal = session_->calibration_samples();
  const auto end = n_cal + static_cast<std::uint64_t>(std::floor(
                               (online_chunk_ + 1) * cfg_.chunk_duration_s * fs_ + 1e-9));
  if (end > session_->samples_generated())
    publish(static_cast<std::size_t>(end - session_->samples_generated()));
  ++online_chunk_;
}

void BrainSourceNode::hand_views_locked(double realtime_seen_at) {
  for (const auto& s : statuses_) {
    const eeg::UserView v = to_view(s);
    session_->add_view(realtime_seen_at >= 0.0 ? realtime_seen_at : v.time, v);
  }
  statuses_.clear();
}

int BrainSourceNode::run_lockstep() {
  const double lead = cfg_.user.lead_s;
  auto since = std::chrono::steady_clock::now();
  std::unique_lock lock(mutex_);
  while (!runtime::Shutdown::requested()) {
    const double chunk_end = static_cast<double>(online_chunk_ + 1) * cfg_.chunk_duration_s;
    if (chunk_end <= status_time_ + lead + 1e-12) {
      hand_views_locked(-1.0);
      lock.unlock();
      publish_online_chunk();
      lock.lock();
      since = std::chrono::steady_clock::now();
      continue;
    }
    // Quiet since the last chunk and the last status: the first status may come long after the
    // last chunk (the decoder trains in between).
    const double limit = any_status_ ? cfg_.user.status_timeout_s : cfg_.user.start_timeout_s;
    const auto quiet_since = any_status_ ? std::max(since, last_status_) : since;
    if (std::chrono::steady_clock::now() - quiet_since > std::chrono::duration<double>(limit)) {
      if (done_seen_) return 0;  // the controller finished and left
      spdlog::error("no controller status for {} s (newest at robot time {:.3f} s)", limit,
                    status_time_);
      return 1;
    }
    cv_.wait_for(lock, std::chrono::milliseconds(50));
  }
  return 0;
}

int BrainSourceNode::run_realtime() {
  const auto online_start = std::chrono::steady_clock::now();
  runtime::PeriodicLoop loop(std::chrono::duration_cast<std::chrono::nanoseconds>(
                                 std::chrono::duration<double>(cfg_.chunk_duration_s)),
                             &ctx_.health);
  loop.run([this, online_start](std::uint64_t) {
    {
      std::lock_guard lock(mutex_);
      hand_views_locked(
          std::chrono::duration<double>(std::chrono::steady_clock::now() - online_start).count());
    }
    publish_online_chunk();
    return true;
  });
  return 0;
}

void BrainSourceNode::finish() {
  publisher_.wait_for_acknowledgments(runtime::Shutdown::requested() ? 0.3 : 2.0);
  const BrainSessionReport r = session_->report();
  spdlog::info(
      "user ({}): imagined up {:.1f} s, down {:.1f} s, {} lapses, {} pushes; {} statuses seen; "
      "way-point: {} profile segments, largest final error {:.3f} m",
      cfg_.user.profile, r.up_s, r.down_s, r.user.lapses, r.user.pushes, statuses_received_,
      r.segments.size(), r.max_final_error_m);
  for (const auto& s : r.segments) {
    spdlog::info("  {:6.2f}-{:6.2f} s: wanted {:.3f} m, reached {:.3f} m (mean error {:.3f} m)",
                 s.start_s, s.end_s, s.wanted_m, s.final_m, s.mean_abs_error_m);
  }
  if (!cfg_.user.summary_file.empty()) write_user_summary(cfg_.user.summary_file, r, cfg_.user);
  ctx_.health.set_state(runtime::ComponentState::Stopping);
}

}  // namespace mindstep::source
