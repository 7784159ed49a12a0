#include "decoder/node/decoder_node.h"

#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>

#include "common/clock.h"
#include "runtime/periodic_loop.h"
#include "runtime/shutdown.h"

namespace mindstep::decoder {

namespace {

// Source time of a sample index, as the source stamps its chunks (start + index / rate).
std::int64_t sample_time_ns(const msg::EegStreamInfo& info, std::uint64_t index) {
  return info.start_time_ns() + static_cast<std::int64_t>(std::llround(
                                    static_cast<double>(index) / info.sample_rate_hz() * 1e9));
}

// A chunk of rows [from_row, from_row + rows) of `samples` (sample-major), the first of which is
// sample `first_index` of the stream.
msg::EegChunk make_chunk(const msg::EegStreamInfo& info, const std::string& stream_id,
                         const float* samples, std::size_t rows, std::size_t channels,
                         std::uint64_t first_index, std::int64_t publish_ns) {
  msg::EegChunk c;
  c.stream_id(stream_id);
  c.first_sample_index(first_index);
  c.source_time_ns(sample_time_ns(info, first_index));
  c.publish_time_ns(publish_ns);
  c.channel_count(static_cast<std::uint32_t>(channels));
  c.sample_count(static_cast<std::uint32_t>(rows));
  c.samples().assign(samples, samples + rows * channels);
  return c;
}

}  // namespace

DecoderNode::DecoderNode(runtime::ComponentContext& ctx, DecoderNodeConfig cfg)
    : ctx_(ctx),
      cfg_(std::move(cfg)),
      participant_(ctx.dds, "decoder"),
      heartbeat_(participant_, "decoder", ctx.health),
      output_writer_(participant_, stream_clock() ? runtime::topics::kDecoderOutputStream
                                                  : runtime::topics::kDecoderOutput),
      info_reader_(participant_, runtime::topics::kEegInfo),
      chunk_reader_(participant_, runtime::topics::kEegChunk,
                    {[this](const msg::EegChunk& c, const auto&) { on_chunk(c); },
                     [this](int alive) { on_liveliness(alive); },
                     [this] { ctx_.health.add_deadline_miss(); }}),
      marker_reader_(participant_, runtime::topics::kMarker,
                     {[this](const msg::Marker& m, const auto&) { on_marker(m); }, {}, {}}) {
  out_.decoder_id(cfg_.decoder_id);
}

int DecoderNode::run() {
  int code = 0;
  try {
    code = run_loop();
  } catch (...) {
    write_summary_file();  // what the run did until the error
    throw;
  }
  // A summary that cannot be written fails the run (exit 1): a batch script reads it.
  if (!write_summary_file()) return 1;
  return code;
}

int DecoderNode::run_loop() {
  wait_for_info();
  if (runtime::Shutdown::requested()) return 0;
  if (cfg_.mode == DecoderMode::Online) {
    const auto model = load_model(cfg_.model);
    {
      std::lock_guard lock(mutex_);
      start_online(model);
      phase_ = Phase::Draining;
    }
    drain_pending();
  } else {
    std::lock_guard lock(mutex_);
    phase_ = Phase::Calibrating;
    spdlog::info("recording the calibration (ends at marker '{}'{})", cfg_.calibration_end_marker,
                 cfg_.calibration_duration_s > 0
                     ? fmt::format(" or after {} s", cfg_.calibration_duration_s)
                     : "");
    for (const auto& m : early_markers_) handle_marker(m);
    early_markers_.clear();
    replay_pending();
  }
  ctx_.health.set_state(runtime::ComponentState::Running);
  runtime::PeriodicLoop loop(std::chrono::nanoseconds(7'812'500), &ctx_.health);  // 128 Hz
  loop.run([this](std::uint64_t) {
    watchdog_tick();
    if (calibration_done_.exchange(false)) train_and_go_online();
    return true;
  });
  std::lock_guard lock(mutex_);
  spdlog::info("decoded {} outputs, {} while the input was missing, {} rejected chunks{}",
               published_, published_no_input_, decoder_ ? decoder_->rejected_chunks() : 0,
               pending_.empty() ? "" : fmt::format(", {} chunks never decoded", pending_.size()));
  return 0;
}

void DecoderNode::wait_for_info() {
  const auto end =
      std::chrono::steady_clock::now() + std::chrono::duration<double>(cfg_.info_timeout_s);
  msg::EegStreamInfo info;
  while (!runtime::Shutdown::requested()) {
    if (info_reader_.wait_take(info, std::chrono::milliseconds(100)) &&
        info.stream_id().to_string() == cfg_.stream_id) {
      std::lock_guard lock(mutex_);
      info_ = info;
      labels_.clear();
      for (const auto& c : info.channels()) labels_.push_back(c.label().to_string());
      spdlog::info("stream '{}': {} channels at {} Hz ({})", cfg_.stream_id, labels_.size(),
                   info.sample_rate_hz(), info.description().to_string());
      return;
    }
    if (std::chrono::steady_clock::now() > end) {
      throw std::runtime_error(
          "no EEG stream info for stream '" + cfg_.stream_id +
          "' within decoder.info_timeout_s = " + std::to_string(cfg_.info_timeout_s) + " s");
    }
  }
}

// A restarted or replaced source announces itself with new stream info: take its clock, and
// rebuild the pipeline when its channels or rate changed. Called with mutex_ held.
void DecoderNode::refresh_info() {
  msg::EegStreamInfo info;
  while (info_reader_.take(info)) {
    if (info.stream_id().to_string() != cfg_.stream_id) continue;
    std::vector<std::string> labels;
    for (const auto& c : info.channels()) labels.push_back(c.label().to_string());
    const bool changed = labels != labels_ || info.sample_rate_hz() != info_->sample_rate_hz();
    info_ = info;
    labels_ = labels;
    expected_sample_.reset();
    if (changed && model_) {
      spdlog::info("stream '{}' changed: {} channels at {} Hz; rebuilding the decoder",
                   cfg_.stream_id, labels_.size(), info.sample_rate_hz());
      try {
        start_online(*model_);
      } catch (const std::exception& e) {
        spdlog::error("cannot decode the new stream: {}", e.what());
        ctx_.health.set_message(e.what());
        if (decoder_) timing_of_replaced_ += decoder_->timing();
        decoder_.reset();
      }
    }
  }
}

// Called with mutex_ held.
void DecoderNode::start_online(const DecoderModel& model) {
  model_ = model;
  OnlineDecoderConfig oc = cfg_.online;
  oc.max_chunk_samples = std::max<std::size_t>(oc.max_chunk_samples, 4096);
  auto next = std::make_unique<OnlineDecoder>(model, labels_, info_->sample_rate_hz(), oc);
  if (decoder_) timing_of_replaced_ += decoder_->timing();
  decoder_ = std::move(next);
  expected_sample_.reset();  // a new pipeline starts on whatever sample comes next
  chunk_.resize(static_cast<Eigen::Index>(oc.max_chunk_samples),
                static_cast<Eigen::Index>(labels_.size()));
  spdlog::info("online: {} model with {} channels, lambda {}, rank {}, calibration CV AUC {}",
               model.method, model.channels.size(), model.training.lambda, model.training.rank,
               model.calibration_cv_auc);
  if (model.calibration_cv_auc > 0 && model.calibration_cv_auc < 0.6) {
    spdlog::warn(
        "the calibration CV AUC {:.2f} is near chance: this user's commands will be "
        "unreliable",
        model.calibration_cv_auc);
  }
}

double DecoderNode::stream_time_s(std::int64_t source_time_ns) const {
  return static_cast<double>(source_time_ns - info_->start_time_ns()) * 1e-9;
}

void DecoderNode::on_chunk(const msg::EegChunk& c) {
  std::lock_guard lock(mutex_);
  ctx_.health.add_in();
  if (c.stream_id().to_string() != cfg_.stream_id) return;
  last_chunk_ns_ = common::monotonic_ns();
  last_source_ns_ = c.source_time_ns();
  dispatch(c);
}

// Called with mutex_ held: a chunk, live or queued, in stream order.
void DecoderNode::dispatch(const msg::EegChunk& c, bool from_queue) {
  const bool online = phase_ == Phase::Online || (phase_ == Phase::Draining && from_queue);
  const bool ready = phase_ == Phase::Calibrating || (online && decoder_);
  if (!ready) {
    // Stream clock: kept for when the stream info, the model or the training is there, or
    // behind the queue being drained. Wall clock: dropped, as is a chunk of a stream that cannot
    // be decoded (online without a decoder).
    if (stream_clock() && !online) pending_.push_back(c);
    return;
  }
  if (!check_shape(c)) return;
  // A gap in sample indices (lost chunks, restarted source): restart filters and hysteresis,
  // whose state no longer matches the signal.
  if (expected_sample_ && c.first_sample_index() != *expected_sample_ && decoder_) {
    spdlog::warn("EEG sample gap: expected {}, got {}; decoder restarted", *expected_sample_,
                 c.first_sample_index());
    decoder_->reset();
  }
  expected_sample_ = c.first_sample_index() + c.sample_count();
  if (input_lost_) {
    spdlog::info("EEG input back");
    input_lost_ = false;
    if (decoder_) decoder_->reset();
  }
  if (phase_ == Phase::Calibrating) {
    record(c);
    return;
  }
  decode(c);
}

// Called with mutex_ held, when the calibration starts: the chunks that came before the stream
// info (few). One queued meanwhile (the calibration ending mid-replay) goes behind the ones
// replayed, so the order stays the stream's.
void DecoderNode::replay_pending() {
  std::deque<msg::EegChunk> queued;
  queued.swap(pending_);
  if (!queued.empty()) spdlog::info("recording {} queued chunks", queued.size());
  for (const auto& c : queued) dispatch(c);
}

// Called without mutex_, in the Draining phase: decodes the queue front to back, one chunk per
// lock, so the reader's callback is never held up for long (its history is bounded: a blocked
// callback would lose chunks) and the chunks arriving meanwhile join the back of the queue.
void DecoderNode::drain_pending() {
  std::size_t decoded = 0;
  for (;;) {
    std::lock_guard lock(mutex_);
    if (pending_.empty()) {
      phase_ = Phase::Online;
      if (decoded > 0) spdlog::info("decoded {} queued chunks", decoded);
      return;
    }
    const msg::EegChunk c = std::move(pending_.front());
    pending_.pop_front();
    dispatch(c, /*from_queue=*/true);
    ++decoded;
  }
}

bool DecoderNode::check_shape(const msg::EegChunk& c) {
  const auto n = static_cast<Eigen::Index>(c.sample_count());
  const auto ch = static_cast<Eigen::Index>(c.channel_count());
  if (ch == static_cast<Eigen::Index>(labels_.size()) &&
      c.samples().size() == std::size_t(n * ch)) {
    return true;
  }
  ++bad_shape_;
  ctx_.health.set_message("chunk " + std::to_string(c.sequence_number()) + ": " +
                          std::to_string(ch) + " channels x " + std::to_string(n) + " samples, " +
                          std::to_string(c.samples().size()) + " values; stream has " +
                          std::to_string(labels_.size()) + " channels");
  spdlog::warn("rejected chunk {}: shape does not match the stream info", c.sequence_number());
  publish_safe(msg::DECODER_BAD_INPUT, c.source_time_ns(), c.publish_time_ns());
  return false;
}

void DecoderNode::decode(const msg::EegChunk& c) {
  const auto n = static_cast<Eigen::Index>(c.sample_count());
  const auto ch = static_cast<Eigen::Index>(c.channel_count());
  if (n > chunk_.rows()) {
    publish_safe(msg::DECODER_BAD_INPUT, c.source_time_ns(), c.publish_time_ns());
    return;
  }
  const float* s = c.samples().data();
  for (Eigen::Index r = 0; r < n; ++r) {
    for (Eigen::Index k = 0; k < ch; ++k) chunk_(r, k) = s[r * ch + k];
  }
  const auto result = decoder_->process(chunk_.topRows(n), stream_time_s(c.source_time_ns()));
  if (result.status != ChunkStatus::kOk) {
    ++rejected_;
    if (rejected_ < 10 || rejected_ % 100 == 0) {
      spdlog::warn("rejected chunk {} ({}), {} so far; c_t = 0", c.sequence_number(),
                   to_string(result.status), rejected_);
    }
    ctx_.health.set_message(std::string("rejected chunk: ") + to_string(result.status));
  }
  for (const auto& o : result.outputs) publish(o, c.publish_time_ns());
}

void DecoderNode::publish(const DecoderOutput& o, std::int64_t input_publish_ns) {
  const int command = o.valid ? o.command : 0;
  out_.sequence_number(seq_++);
  out_.source_time_ns(info_->start_time_ns() +
                      static_cast<std::int64_t>(std::llround(o.source_time_s * 1e9)));
  out_.input_publish_time_ns(input_publish_ns);
  out_.p_plus(o.p_plus);
  out_.logit(o.logit);
  out_.command(static_cast<std::int16_t>(command));
  out_.status(o.valid ? msg::DECODER_OK : msg::DECODER_BAD_INPUT);
  out_.publish_time_ns(common::wall_time_ns());
  output_writer_.write(out_);
  ++published_;
  if (!o.valid) ++not_ok_;
  if (command > 0) ++commands_plus_;
  if (command < 0) ++commands_minus_;
  ctx_.health.add_out();
}

// Called with mutex_ held, in the Calibrating phase. With the stream clock the calibration ends
// at a sample index (the end marker's time, or calibration_duration_s after the first sample):
// rows past it are queued for decoding, so where the calibration ends does not depend on when
// the marker arrives relative to the chunks.
void DecoderNode::record(const msg::EegChunk& c) {
  const auto n = static_cast<std::size_t>(c.sample_count());
  const std::size_t ch = labels_.size();
  const double rate = info_->sample_rate_hz();
  if (calib_first_sample_ < 0)
    calib_first_sample_ = static_cast<std::int64_t>(c.first_sample_index());
  if (stream_clock() && cfg_.calibration_duration_s > 0) {
    const auto end =
        static_cast<std::uint64_t>(calib_first_sample_) +
        static_cast<std::uint64_t>(std::ceil(cfg_.calibration_duration_s * rate - 1e-9));
    if (!calib_end_sample_ || end < *calib_end_sample_) calib_end_sample_ = end;
  }
  std::size_t keep = n;
  if (stream_clock() && calib_end_sample_) {
    const std::uint64_t first = c.first_sample_index();
    keep = *calib_end_sample_ <= first ? 0 : std::min<std::uint64_t>(n, *calib_end_sample_ - first);
  }
  calib_samples_.insert(calib_samples_.end(), c.samples().begin(),
                        c.samples().begin() + static_cast<std::ptrdiff_t>(keep * ch));
  calib_rows_ += keep;
  if (stream_clock()) {
    if (keep < n) {
      pending_.push_back(make_chunk(*info_, cfg_.stream_id, c.samples().data() + keep * ch,
                                    n - keep, ch, c.first_sample_index() + keep,
                                    c.publish_time_ns()));
    }
    if (calib_end_sample_ && c.first_sample_index() + n >= *calib_end_sample_) end_calibration();
    return;
  }
  if (cfg_.calibration_duration_s > 0 && calib_rows_ >= cfg_.calibration_duration_s * rate) {
    end_calibration();
  }
}

void DecoderNode::on_marker(const msg::Marker& m) {
  std::lock_guard lock(mutex_);
  if (m.stream_id().to_string() != cfg_.stream_id) return;
  // The source sends its first cue with the stream info, on another topic: either may arrive
  // first. A cue that beat the info is kept for the calibration (it was dropped, and with it
  // the first rest or trial of some runs but not of others).
  if (phase_ == Phase::WaitingInfo) {
    early_markers_.push_back(m);
    return;
  }
  handle_marker(m);
}

// mutex_ held.
void DecoderNode::handle_marker(const msg::Marker& m) {
  if (phase_ != Phase::Calibrating || !info_) return;
  const std::string label = m.label().to_string();
  if (label != cfg_.calibration_end_marker) {
    // Stream time for now: the calibration's first sample may not have arrived yet (the source
    // sends a cue before the EEG it labels).
    calib_annotations_.push_back({stream_time_s(m.source_time_ns()), m.duration_s(), label});
    return;
  }
  if (!stream_clock()) {
    end_calibration();
    return;
  }
  const long long index = std::llround(stream_time_s(m.source_time_ns()) * info_->sample_rate_hz());
  set_calibration_end(index <= 0 ? 0 : static_cast<std::uint64_t>(index));
}

// Stream clock, mutex_ held: the calibration ends before sample `end_sample`; rows already
// recorded past it go back to the front of the queue.
void DecoderNode::set_calibration_end(std::uint64_t end_sample) {
  if (calib_end_sample_ && *calib_end_sample_ <= end_sample) return;
  calib_end_sample_ = end_sample;
  if (calib_first_sample_ < 0) return;  // nothing recorded yet: record() stops at the end
  const auto first = static_cast<std::uint64_t>(calib_first_sample_);
  const std::uint64_t recorded_end = first + calib_rows_;
  if (recorded_end < end_sample) return;  // record() ends it when the end arrives
  const std::size_t keep = end_sample <= first ? 0 : static_cast<std::size_t>(end_sample - first);
  const std::size_t ch = labels_.size();
  if (keep < calib_rows_) {
    pending_.push_front(make_chunk(*info_, cfg_.stream_id, calib_samples_.data() + keep * ch,
                                   calib_rows_ - keep, ch, first + keep, 0));
    calib_samples_.resize(keep * ch);
    calib_rows_ = keep;
  }
  end_calibration();
}

void DecoderNode::end_calibration() {
  if (phase_ != Phase::Calibrating) return;
  phase_ = Phase::Training;
  calibration_done_ = true;
}

// The samples are moved out under the lock and converted outside it (a long calibration is
// tens of MB), so the chunk callback keeps queueing meanwhile.
eeg::Recording DecoderNode::take_calibration() {
  eeg::Recording rec;
  std::vector<float> samples;
  std::size_t rows = 0;
  {
    std::lock_guard lock(mutex_);
    rec.source = "calibration stream '" + cfg_.stream_id + "'";
    rec.sample_rate_hz = info_->sample_rate_hz();
    rec.labels = labels_;
    const double first_s =
        calib_first_sample_ < 0 ? 0.0 : calib_first_sample_ / info_->sample_rate_hz();
    rec.annotations = calib_annotations_;
    for (auto& a : rec.annotations) a.onset_s -= first_s;
    samples.swap(calib_samples_);
    rows = calib_rows_;
  }
  rec.units.assign(rec.labels.size(), "uV");
  const auto ch = static_cast<Eigen::Index>(rec.labels.size());
  rec.samples =
      Eigen::Map<const Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
          samples.data(), static_cast<Eigen::Index>(rows), ch)
          .cast<double>();
  return rec;
}

void DecoderNode::train_and_go_online() {
  const eeg::Recording rec = take_calibration();
  spdlog::info("calibration: {:.1f} s of EEG, {} markers; training ({})", rec.duration_s(),
               rec.annotations.size(), to_string(cfg_.trainer.method));
  CalibrationOutcome result;
  try {
    result = train_calibration({rec}, cfg_.trainer);
  } catch (const StopRequested& e) {
    spdlog::info("{}; no model", e.what());
    return;
  }
  result.model.training.source_files = {rec.source};
  const auto& t = result.model.training;
  spdlog::info("trained {} in {:.2f} s: {} + / {} - trials; {}", result.method, result.training_s,
               t.n_plus_trials, t.n_minus_trials, result.description);
  if (result.cross_validated) {
    spdlog::info("calibration CV: AUC {:.3f}, accuracy {:.3f} ({})", result.cv_auc,
                 result.cv_accuracy, result.chosen);
  } else {
    spdlog::info("calibration not cross-validated; training accuracy {:.3f}",
                 result.training_accuracy);
  }
  if (!cfg_.model.empty()) {
    save_model(result.model, cfg_.model);
    spdlog::info("model saved to {}", cfg_.model.string());
  }
  {
    std::lock_guard lock(mutex_);
    start_online(result.model);
    calibration_ = std::move(result);
    calibration_samples_ = rec.n_samples();
    phase_ = Phase::Draining;
  }
  drain_pending();
}

void DecoderNode::on_liveliness(int alive) {
  std::lock_guard lock(mutex_);
  if (alive != 0 || !info_) return;
  if (stream_clock()) {
    // Driven by the stream alone: a lost writer changes nothing until its samples say so.
    spdlog::info("EEG source lost (liveliness); waiting for its samples");
    return;
  }
  spdlog::warn("EEG source lost (liveliness); c_t = 0 until data returns");
  input_lost_ = true;
}

// Called with mutex_ held.
void DecoderNode::publish_safe(msg::DecoderStatus status, std::int64_t source_time_ns,
                               std::int64_t input_publish_ns) {
  out_.sequence_number(seq_++);
  out_.source_time_ns(source_time_ns);
  out_.input_publish_time_ns(input_publish_ns);
  out_.p_plus(0.5);
  out_.logit(0.0);
  out_.command(0);
  out_.status(status);
  out_.publish_time_ns(common::wall_time_ns());
  output_writer_.write(out_);
  ++published_;
  ++not_ok_;
  ctx_.health.add_out();
}

void DecoderNode::watchdog_tick() {
  std::lock_guard lock(mutex_);
  refresh_info();
  // Stream clock: nothing is published on the wall clock (stale_after_s does not apply).
  if (stream_clock() || !decoder_) return;
  const bool stale =
      last_chunk_ns_ == 0 || (common::monotonic_ns() - last_chunk_ns_) * 1e-9 > cfg_.stale_after_s;
  if (stale || input_lost_) {
    if (!input_lost_) {
      spdlog::warn("no EEG for {} s; c_t = 0 until data returns", cfg_.stale_after_s);
      input_lost_ = true;
    }
    // Stamp on the stream's clock: the last source time seen, advanced by the time since.
    const std::int64_t source_ns =
        last_source_ns_ == 0 ? 0 : last_source_ns_ + (common::monotonic_ns() - last_chunk_ns_);
    publish_safe(msg::DECODER_NO_INPUT, source_ns, 0);
    ++published_no_input_;
  }
}

bool DecoderNode::write_summary_file() {
  if (cfg_.summary_file.empty()) return true;
  DecoderRunSummary s;
  {
    std::lock_guard lock(mutex_);
    s.clock = stream_clock() ? "stream" : "wall";
    s.mode = cfg_.mode == DecoderMode::Online ? "online" : "calibrate_then_online";
    s.outputs = published_;
    s.commands_plus = commands_plus_;
    s.commands_minus = commands_minus_;
    s.not_ok = not_ok_;
    s.no_input = published_no_input_;
    s.write_failed = output_writer_.failed();
    s.rejected_chunks = rejected_ + bad_shape_;
    s.calibration = calibration_;
    s.calibration_samples = calibration_samples_;
    s.calibration.model = DecoderModel{};  // the model file has it; the summary has figures
    s.timing = timing_of_replaced_;
    if (decoder_) s.timing += decoder_->timing();
  }
  try {
    write_summary(cfg_.summary_file, s, dump_decoder_config(cfg_));
    spdlog::info("run summary written to {}", cfg_.summary_file.string());
    return true;
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return false;
  }
}

}  // namespace mindstep::decoder
