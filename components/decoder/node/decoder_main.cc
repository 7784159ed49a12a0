// mindstep-decoder: the motor-imagery decoder process (paper §4). Subscribes an EEG stream,
// publishes P(k=+1), the logit and the command c_t at 128 Hz. When the EEG source disappears
// (liveliness lost, or no chunk for stale_after_s) it keeps publishing at 128 Hz with c_t = 0 and
// status NO_INPUT, and resumes without a restart when data returns.
// Mode calibrate_then_online records a cued calibration from the stream, trains (eq. 4-5), saves
// the model and goes online on the same stream.

#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <mutex>
#include <optional>

#include "common/clock.h"
#include "decoder/decoder_model.h"
#include "decoder/evaluation.h"
#include "decoder/moabb_evaluation.h"
#include "decoder/node/decoder_config.h"
#include "decoder/online_decoder.h"
#include "decoder/trainer.h"
#include "decoder/trial_trainer.h"
#include "eeg/eeg_file_reader.h"
#include "mindstep/msg/DecoderOutputPubSubTypes.h"
#include "mindstep/msg/EegChunkPubSubTypes.h"
#include "mindstep/msg/EegStreamInfoPubSubTypes.h"
#include "mindstep/msg/MarkerPubSubTypes.h"
#include "runtime/component_main.h"
#include "runtime/heartbeat.h"
#include "runtime/periodic_loop.h"
#include "runtime/reader.h"
#include "runtime/shutdown.h"
#include "runtime/writer.h"

using namespace mindstep;

namespace {

class DecoderNode {
 public:
  DecoderNode(runtime::ComponentContext& ctx, decoder::DecoderNodeConfig cfg)
      : ctx_(ctx),
        cfg_(std::move(cfg)),
        participant_(ctx.dds, "decoder"),
        heartbeat_(participant_, "decoder", ctx.health),
        output_writer_(participant_, runtime::topics::kDecoderOutput),
        info_reader_(participant_, runtime::topics::kEegInfo),
        chunk_reader_(participant_, runtime::topics::kEegChunk,
                      {[this](const msg::EegChunk& c, const auto&) { on_chunk(c); },
                       [this](int alive) { on_liveliness(alive); },
                       [this] { ctx_.health.add_deadline_miss(); }}),
        marker_reader_(participant_, runtime::topics::kMarker,
                       {[this](const msg::Marker& m, const auto&) { on_marker(m); }, {}, {}}) {
    out_.decoder_id(cfg_.decoder_id);
  }

  int run() {
    wait_for_info();
    if (runtime::Shutdown::requested()) return 0;
    if (cfg_.mode == decoder::DecoderMode::Online) {
      const auto model = decoder::load_model(cfg_.model);
      std::lock_guard lock(mutex_);
      start_online(model);
    } else {
      std::lock_guard lock(mutex_);
      calibrating_ = true;
      spdlog::info("recording the calibration (ends at marker '{}'{})", cfg_.calibration_end_marker,
                   cfg_.calibration_duration_s > 0
                       ? fmt::format(" or after {} s", cfg_.calibration_duration_s)
                       : "");
    }
    ctx_.health.set_state(runtime::ComponentState::Running);
    runtime::PeriodicLoop loop(std::chrono::nanoseconds(7'812'500), &ctx_.health);  // 128 Hz
    loop.run([this](std::uint64_t) {
      watchdog_tick();
      if (calibration_done_.exchange(false)) train_and_go_online();
      return true;
    });
    spdlog::info("decoded {} outputs, {} while the input was missing, {} rejected chunks",
                 published_, published_no_input_, decoder_ ? decoder_->rejected_chunks() : 0);
    return 0;
  }

 private:
  void wait_for_info() {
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
  void refresh_info() {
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
          decoder_.reset();
        }
      }
    }
  }

  // Called with mutex_ held.
  void start_online(const decoder::DecoderModel& model) {
    model_ = model;
    decoder::OnlineDecoderConfig oc = cfg_.online;
    oc.max_chunk_samples = std::max<std::size_t>(oc.max_chunk_samples, 4096);
    decoder_ =
        std::make_unique<decoder::OnlineDecoder>(model, labels_, info_->sample_rate_hz(), oc);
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

  double stream_time_s(std::int64_t source_time_ns) const {
    return static_cast<double>(source_time_ns - info_->start_time_ns()) * 1e-9;
  }

  void on_chunk(const msg::EegChunk& c) {
    std::lock_guard lock(mutex_);
    ctx_.health.add_in();
    if (!info_ || c.stream_id().to_string() != cfg_.stream_id) return;
    last_chunk_ns_ = common::monotonic_ns();
    last_source_ns_ = c.source_time_ns();
    const auto n = static_cast<Eigen::Index>(c.sample_count());
    const auto ch = static_cast<Eigen::Index>(c.channel_count());
    if (ch != static_cast<Eigen::Index>(labels_.size()) ||
        c.samples().size() != std::size_t(n * ch)) {
      ++bad_shape_;
      ctx_.health.set_message(
          "chunk " + std::to_string(c.sequence_number()) + ": " + std::to_string(ch) +
          " channels x " + std::to_string(n) + " samples, " + std::to_string(c.samples().size()) +
          " values; stream has " + std::to_string(labels_.size()) + " channels");
      spdlog::warn("rejected chunk {}: shape does not match the stream info", c.sequence_number());
      publish_safe(msg::DECODER_BAD_INPUT, c.source_time_ns(), c.publish_time_ns());
      return;
    }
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
    if (calibrating_) {
      record(c);
      return;
    }
    if (!decoder_) return;
    if (n > chunk_.rows()) {
      publish_safe(msg::DECODER_BAD_INPUT, c.source_time_ns(), c.publish_time_ns());
      return;
    }
    const float* s = c.samples().data();
    for (Eigen::Index r = 0; r < n; ++r) {
      for (Eigen::Index k = 0; k < ch; ++k) chunk_(r, k) = s[r * ch + k];
    }
    const auto result = decoder_->process(chunk_.topRows(n), stream_time_s(c.source_time_ns()));
    if (result.status != decoder::ChunkStatus::kOk) {
      ++rejected_;
      if (rejected_ < 10 || rejected_ % 100 == 0) {
        spdlog::warn("rejected chunk {} ({}), {} so far; c_t = 0", c.sequence_number(),
                     decoder::to_string(result.status), rejected_);
      }
      ctx_.health.set_message(std::string("rejected chunk: ") + decoder::to_string(result.status));
    }
    for (const auto& o : result.outputs) {
      out_.sequence_number(seq_++);
      out_.source_time_ns(info_->start_time_ns() +
                          static_cast<std::int64_t>(std::llround(o.source_time_s * 1e9)));
      out_.input_publish_time_ns(c.publish_time_ns());
      out_.p_plus(o.p_plus);
      out_.logit(o.logit);
      out_.command(static_cast<std::int16_t>(o.valid ? o.command : 0));
      out_.status(o.valid ? msg::DECODER_OK : msg::DECODER_BAD_INPUT);
      out_.publish_time_ns(common::wall_time_ns());
      output_writer_.write(out_);
      ++published_;
      ctx_.health.add_out();
    }
  }

  void record(const msg::EegChunk& c) {
    const auto n = static_cast<std::size_t>(c.sample_count());
    if (calib_first_sample_ < 0)
      calib_first_sample_ = static_cast<std::int64_t>(c.first_sample_index());
    calib_samples_.insert(calib_samples_.end(), c.samples().begin(), c.samples().end());
    calib_rows_ += n;
    if (cfg_.calibration_duration_s > 0 &&
        calib_rows_ >= cfg_.calibration_duration_s * info_->sample_rate_hz()) {
      end_calibration();
    }
  }

  void on_marker(const msg::Marker& m) {
    std::lock_guard lock(mutex_);
    if (!calibrating_ || !info_ || m.stream_id().to_string() != cfg_.stream_id) return;
    const std::string label = m.label().to_string();
    if (label == cfg_.calibration_end_marker) {
      end_calibration();
      return;
    }
    const double first_s =
        calib_first_sample_ < 0 ? 0.0 : calib_first_sample_ / info_->sample_rate_hz();
    calib_annotations_.push_back(
        {stream_time_s(m.source_time_ns()) - first_s, m.duration_s(), label});
  }

  void end_calibration() {
    if (!calibrating_) return;
    calibrating_ = false;
    calibration_done_ = true;
  }

  void train_and_go_online() {
    eeg::Recording rec;
    {
      std::lock_guard lock(mutex_);
      rec.source = "calibration stream '" + cfg_.stream_id + "'";
      rec.sample_rate_hz = info_->sample_rate_hz();
      rec.labels = labels_;
      rec.units.assign(labels_.size(), "uV");
      const auto ch = static_cast<Eigen::Index>(labels_.size());
      rec.samples =
          Eigen::Map<const Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
              calib_samples_.data(), static_cast<Eigen::Index>(calib_rows_), ch)
              .cast<double>();
      rec.annotations = calib_annotations_;
      calib_samples_.clear();
      calib_samples_.shrink_to_fit();
    }
    spdlog::info("calibration: {:.1f} s of EEG, {} markers; training (lambda {})", rec.duration_s(),
                 rec.annotations.size(), cfg_.trainer.lambda);
    const auto t0 = common::monotonic_ns();
    decoder::DecoderModel model;
    try {
      model = decoder::train({rec}, cfg_.trainer);
    } catch (const decoder::StopRequested& e) {
      spdlog::info("{}; no model", e.what());
      return;
    }
    model.training.source_files = {rec.source};
    spdlog::info("trained in {:.2f} s: {} + / {} - trials, training accuracy {:.3f}, rank {}",
                 (common::monotonic_ns() - t0) * 1e-9, model.training.n_plus_trials,
                 model.training.n_minus_trials, model.training.training_accuracy,
                 model.training.rank);
    if (!cfg_.model.empty()) {
      decoder::save_model(model, cfg_.model);
      spdlog::info("model saved to {}", cfg_.model.string());
    }
    std::lock_guard lock(mutex_);
    start_online(model);
  }

  void on_liveliness(int alive) {
    std::lock_guard lock(mutex_);
    if (alive == 0 && info_) {
      spdlog::warn("EEG source lost (liveliness); c_t = 0 until data returns");
      input_lost_ = true;
    }
  }

  // Called with mutex_ held.
  void publish_safe(msg::DecoderStatus status, std::int64_t source_time_ns,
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
    ctx_.health.add_out();
  }

  void watchdog_tick() {
    std::lock_guard lock(mutex_);
    refresh_info();
    if (!decoder_) return;
    const bool stale = last_chunk_ns_ == 0 ||
                       (common::monotonic_ns() - last_chunk_ns_) * 1e-9 > cfg_.stale_after_s;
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

  runtime::ComponentContext& ctx_;
  decoder::DecoderNodeConfig cfg_;
  runtime::Participant participant_;
  runtime::HeartbeatPublisher heartbeat_;
  runtime::Writer<msg::DecoderOutputPubSubType> output_writer_;
  runtime::Reader<msg::EegStreamInfoPubSubType> info_reader_;

  std::mutex mutex_;
  std::optional<msg::EegStreamInfo> info_;
  std::vector<std::string> labels_;
  std::optional<decoder::DecoderModel> model_;
  std::unique_ptr<decoder::OnlineDecoder> decoder_;
  Eigen::MatrixXd chunk_;
  msg::DecoderOutput out_;
  std::uint64_t seq_ = 0, published_ = 0, published_no_input_ = 0, rejected_ = 0, bad_shape_ = 0;
  std::int64_t last_chunk_ns_ = 0;   // monotonic receive time of the last chunk
  std::int64_t last_source_ns_ = 0;  // source time of the last chunk
  std::optional<std::uint64_t> expected_sample_;
  bool input_lost_ = false;

  bool calibrating_ = false;
  std::atomic<bool> calibration_done_{false};
  std::vector<float> calib_samples_;
  std::size_t calib_rows_ = 0;
  std::int64_t calib_first_sample_ = -1;
  std::vector<eeg::Annotation> calib_annotations_;

  // Readers last: their callbacks use the members above, so they are destroyed first.
  runtime::Reader<msg::EegChunkPubSubType> chunk_reader_;
  runtime::Reader<msg::MarkerPubSubType> marker_reader_;
};

// Offline modes: `train` fits W, b (eq. 4-5) on calibration recordings and saves the model;
// `evaluate` cross-validates the paper's classifier on a recording set. Both use the same
// "decoder.training" settings as the online process.
std::vector<eeg::Recording> read_all(const std::vector<std::string>& files) {
  std::vector<eeg::Recording> out;
  for (const auto& f : files) {
    if (runtime::Shutdown::requested()) decoder::StopCheck::throw_stopped("reading " + f);
    out.push_back(eeg::read_recording(f));
  }
  return out;
}

int train_files(decoder::DecoderNodeConfig& cfg, const std::vector<std::string>& inputs,
                const std::string& output) {
  const auto recs = read_all(inputs);
  const auto t0 = common::monotonic_ns();
  auto model = decoder::train(recs, cfg.trainer);
  model.training.source_files.clear();
  for (const auto& f : inputs)
    model.training.source_files.push_back(std::filesystem::path(f).filename().string());
  decoder::save_model(model, output);
  std::printf(
      "trained on %zu recording(s) in %.2f s: %zu + / %zu - trials, %zu pairs, training accuracy "
      "%.3f, "
      "rank %zu, lambda %g -> %s\n",
      recs.size(), (common::monotonic_ns() - t0) * 1e-9, model.training.n_plus_trials,
      model.training.n_minus_trials, model.training.n_samples, model.training.training_accuracy,
      model.training.rank, model.training.lambda, output.c_str());
  return 0;
}

// `train --method M` (M other than paper): a selectable decoder on fixed epochs (MOABB's 8-32 Hz,
// [0, 3] s), exported to the online model; selected-online says what it chose and its CV AUC.
int train_trial_files(decoder::DecoderNodeConfig& cfg, const std::vector<std::string>& inputs,
                      const std::vector<std::string>& train_only_files, const std::string& method,
                      const std::string& output) {
  const auto recs = read_all(inputs);
  const auto train_only = read_all(train_only_files);
  decoder::TrialTrainerConfig tc;
  tc.method = method;
  tc.covariance_window = cfg.trainer.dataset.covariance_window;
  const auto t0 = common::monotonic_ns();
  auto t = decoder::train_trial_decoder(recs, tc, train_only, cfg.trainer.stop);
  for (const auto& f : inputs) {
    t.model.training.source_files.push_back(std::filesystem::path(f).filename().string());
  }
  decoder::save_model(t.model, output);
  std::printf(
      "trained %s on %zu recording(s) (+%zu train-only) in %.2f s: %zu + / %zu - trials; %s -> "
      "%s\n",
      method.c_str(), recs.size(), train_only.size(), (common::monotonic_ns() - t0) * 1e-9,
      t.model.training.n_plus_trials, t.model.training.n_minus_trials, t.description.c_str(),
      output.c_str());
  return 0;
}

int evaluate_files(decoder::DecoderNodeConfig& cfg, const std::vector<std::string>& inputs,
                   std::size_t folds, std::uint64_t seed) {
  const auto recs = read_all(inputs);
  decoder::EvaluationConfig ec;
  ec.folds = folds;
  ec.seed = seed;
  ec.hysteresis = cfg.online.hysteresis;
  const auto data = decoder::prepare_calibration(recs, cfg.trainer);
  if (data.dataset.dropped_trials > 0) {
    std::printf(
        "warning: %zu cue(s) dropped: their epoch runs past the end of the recording (set "
        "decoder.training.epoch_length_s, e.g. 3, or use --protocol moabb)\n",
        data.dataset.dropped_trials);
  }
  const auto r = decoder::cross_validate(data.dataset, data.signals, cfg.trainer, ec);
  std::printf("%zu-fold CV over %zu trials (%zu +, %zu -) of %zu recording(s)\n", folds, r.n_trials,
              r.n_plus, r.n_minus, recs.size());
  std::printf(
      "trial-wise ROC AUC / accuracy: epoch covariance %.3f / %.3f, mean logit %.3f / %.3f, end "
      "logit %.3f / %.3f\n",
      r.epoch_covariance.auc, r.epoch_covariance.accuracy, r.mean_logit.auc, r.mean_logit.accuracy,
      r.end_logit.auc, r.end_logit.accuracy);
  std::printf(
      "(each AUC is the mean over the test folds; the trial-wise figure comparable with MOABB is "
      "the epoch covariance one; --protocol moabb runs the community protocol itself)\n");
  std::printf(
      "sample-wise accuracy %.3f; commands at P_thresh %.2f: %.1f per minute, %zu of %zu in the "
      "wrong direction\n",
      r.sample_accuracy, ec.hysteresis.p_thresh, r.commands_per_minute, r.wrong_direction_commands,
      r.commands);
  return 0;
}

// `evaluate --protocol moabb`: every listed decoder on the same epochs and folds; the figure that
// counts is the AUC (mean over the test folds of the AUC within each fold, as MOABB scores).
int evaluate_moabb_files(const std::vector<std::string>& inputs, std::size_t folds,
                         std::uint64_t seed, const std::vector<std::string>& decoders,
                         const std::vector<std::string>& train_only_files) {
  const auto recs = read_all(inputs);
  const auto train_only = read_all(train_only_files);
  decoder::MoabbConfig mc;
  mc.folds = folds;
  mc.seed = seed;
  if (!decoders.empty()) mc.decoders = decoders;
  decoder::StopCheck stop;
  stop.requested = &runtime::Shutdown::requested;
  const auto r = decoder::evaluate_moabb(recs, mc, stop, train_only);
  std::printf(
      "MOABB within-session: %zu-fold stratified shuffled CV (seed %llu) over %zu trials (%zu +, "
      "%zu -) of %zu recording(s); epochs [%g, %g] s after the cue (+%.3f s filter delay), "
      "%g-%g Hz\n",
      folds, static_cast<unsigned long long>(seed), r.trials, r.plus, r.minus, recs.size(),
      mc.epochs.start_s, mc.epochs.start_s + mc.epochs.length_s, r.delay_s,
      mc.epochs.preprocessing.band.low_hz, mc.epochs.preprocessing.band.high_hz);
  if (r.train_only_trials > 0) {
    std::printf("plus %zu train-only trials from %zu recording(s) in every training fold\n",
                r.train_only_trials, train_only.size());
  }
  if (r.dropped > 0) {
    std::printf("warning: %zu of %zu cues dropped (epoch past the end of the recording)\n",
                r.dropped, r.cues);
  }
  std::printf("decoder          AUC    accuracy  seconds   (AUC = mean of the per-fold ROC AUC)\n");
  for (const auto& d : r.decoders) {
    std::printf("%-15s  %.3f  %.3f     %6.2f\n", d.decoder.c_str(), d.figures.auc,
                d.figures.accuracy, d.seconds);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  struct Offline {
    std::vector<std::string> inputs;
    std::string output;
    std::size_t folds = 5;
    std::uint64_t seed = 1;
    std::string protocol = "paper";
    std::string method = "paper";
    std::vector<std::string> decoders;
    std::vector<std::string> train_only;
    CLI::App* train = nullptr;
    CLI::App* evaluate = nullptr;
  };
  auto off = std::make_shared<Offline>();
  runtime::ComponentMain main{
      "decoder", "Motor-imagery EEG decoder (paper section 4): online, train, evaluate",
      [off](CLI::App& app) {
        off->train = app.add_subcommand(
            "train", "fit W, b (eq. 4-5) on calibration recordings and save the model");
        off->train
            ->fallthrough();  // --config/--set after the subcommand still reach the main options
        off->train->add_option("inputs", off->inputs, "EDF/BDF/GDF recordings with cue annotations")
            ->required()
            ->check(CLI::ExistingFile);
        off->train->add_option("-o,--output", off->output, "model file to write")->required();
        off->train
            ->add_option("--method", off->method,
                         "paper: eq. 4-5 on the decoder.training settings; paper-literal, "
                         "paper-whitened, csp-lda, selected-online: on [0, 3] s epochs at 8-32 Hz")
            ->check(CLI::IsMember(
                {"paper", "paper-literal", "paper-whitened", "csp-lda", "selected-online"}));
        off->train
            ->add_option("--train-only", off->train_only,
                         "with --method other than paper: more calibration recordings (e.g. the "
                         "executed-movement runs)")
            ->check(CLI::ExistingFile);
        off->evaluate =
            app.add_subcommand("evaluate", "cross-validate the classifier on recordings");
        off->evaluate->fallthrough();
        off->evaluate
            ->add_option("inputs", off->inputs, "EDF/BDF/GDF recordings with cue annotations")
            ->required()
            ->check(CLI::ExistingFile);
        off->evaluate->add_option("--folds", off->folds, "number of folds")
            ->check(CLI::Range(2, 100));
        off->evaluate->add_option("--seed", off->seed, "seed of the fold assignment");
        off->evaluate
            ->add_option("--protocol", off->protocol,
                         "paper: the eq. 4 trainer on its own settings (three trial scores); "
                         "moabb: every --decoders entry on fixed epochs, one AUC each")
            ->check(CLI::IsMember({"paper", "moabb"}));
        off->evaluate
            ->add_option("--decoders", off->decoders,
                         "with --protocol moabb: paper-literal, paper-trace, paper-whitened, "
                         "paper-tangent, ts-lr, csp-lda, mdm, selected")
            ->delimiter(',');
        off->evaluate
            ->add_option("--train-only", off->train_only,
                         "with --protocol moabb: recordings whose cued trials join every training "
                         "fold and are never tested (e.g. the executed-movement runs)")
            ->check(CLI::ExistingFile);
      },
      [off](runtime::ComponentContext& ctx) {
        auto cfg = decoder::read_decoder_config(
            ctx.config, /*model_required=*/!(*off->train || *off->evaluate));
        ctx.config.finish();
        cfg.trainer.stop.requested = &runtime::Shutdown::requested;
        if (*off->train && off->method != "paper") {
          return train_trial_files(cfg, off->inputs, off->train_only, off->method, off->output);
        }
        if (*off->train) return train_files(cfg, off->inputs, off->output);
        if (*off->evaluate && off->protocol == "moabb") {
          return evaluate_moabb_files(off->inputs, off->folds, off->seed, off->decoders,
                                      off->train_only);
        }
        if (*off->evaluate) return evaluate_files(cfg, off->inputs, off->folds, off->seed);
        DecoderNode node(ctx, std::move(cfg));
        return node.run();
      }};
  main.config_keys = decoder::decoder_config_keys;
  main.effective_config = [off](common::ConfigNode& root) {
    return decoder::dump_decoder_config(
        decoder::read_decoder_config(root, !(*off->train || *off->evaluate)));
  };
  return runtime::run_component(main, argc, argv);
}
