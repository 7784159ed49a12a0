#include "decoder/online_decoder.h"

#include <chrono>
#include <cmath>
#include <stdexcept>

namespace mindstep::decoder {
namespace {
const DecoderModel& checked(const DecoderModel& m) {
  m.validate();
  return m;
}
// The scorer a model's kind does not use is built empty (no weights), so process() never
// allocates whichever kind runs.
Eigen::MatrixXd logit_weights(const DecoderModel& m) {
  if (m.kind != ModelKind::kCovarianceLogit) {
    const auto n = static_cast<Eigen::Index>(m.channels.size());
    return Eigen::MatrixXd::Zero(n, n);
  }
  return m.w / m.feature_scale;
}
Eigen::MatrixXd csp_filters(const DecoderModel& m) {
  return m.kind == ModelKind::kCspLda
             ? m.csp_filters
             : Eigen::MatrixXd(0, static_cast<Eigen::Index>(m.channels.size()));
}
Eigen::VectorXd lda_weights(const DecoderModel& m) {
  return m.kind == ModelKind::kCspLda ? m.lda_weights : Eigen::VectorXd(0);
}
// The hysteresis runs once per output of the preprocessor: its refractory time is in those steps.
HysteresisConfig with_step_rate(HysteresisConfig h, double output_rate_hz) {
  h.step_rate_hz = output_rate_hz;
  return h;
}
}  // namespace

namespace {
double mean_us(std::int64_t ns, std::uint64_t n) {
  return n == 0 ? 0.0 : static_cast<double>(ns) * 1e-3 / static_cast<double>(n);
}
std::int64_t ns_between(std::chrono::steady_clock::time_point a,
                        std::chrono::steady_clock::time_point b) {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(b - a).count();
}
}  // namespace

double DecoderTiming::mean_buffering_us() const { return mean_us(buffering_ns, samples); }
double DecoderTiming::mean_classify_no_command_us() const {
  return mean_us(classify_no_command_ns, steps_no_command);
}
double DecoderTiming::mean_classify_command_us() const {
  return mean_us(classify_command_ns, steps_command);
}
DecoderTiming& DecoderTiming::operator+=(const DecoderTiming& o) {
  samples += o.samples;
  buffering_ns += o.buffering_ns;
  steps_no_command += o.steps_no_command;
  classify_no_command_ns += o.classify_no_command_ns;
  steps_command += o.steps_command;
  classify_command_ns += o.classify_command_ns;
  return *this;
}

const char* to_string(ChunkStatus s) {
  switch (s) {
    case ChunkStatus::kOk:
      return "ok";
    case ChunkStatus::kNonFinite:
      return "non-finite samples";
    case ChunkStatus::kWrongChannelCount:
      return "wrong channel count";
    case ChunkStatus::kTooLong:
      return "chunk too long";
  }
  return "unknown";
}

OnlineDecoder::OnlineDecoder(const DecoderModel& model,
                             const std::vector<std::string>& stream_labels, double stream_rate_hz,
                             const OnlineDecoderConfig& config)
    : config_(config),
      preprocessor_(checked(model).preprocessing, model.channels, stream_labels, stream_rate_hz),
      covariance_(model.channels.size(), model.covariance_window),
      kind_(model.kind),
      logit_(logit_weights(model), model.b, model.covariance_window),
      csp_(csp_filters(model), lda_weights(model), model.b, model.covariance_window),
      hysteresis_(with_step_rate(config.hysteresis, model.preprocessing.output_rate_hz)) {
  if (config.max_chunk_samples == 0) {
    throw std::invalid_argument("online decoder: max_chunk_samples must be > 0");
  }
  x_.resize(model.channels.size() *
            static_cast<std::size_t>(preprocessor_.max_outputs_per_input()));
  // Outputs of a chunk of n inputs: at most ceil(n * up / down) + 1.
  const auto ratio = reduced_ratio(stream_rate_hz, model.preprocessing.output_rate_hz);
  const auto max_out =
      (static_cast<std::int64_t>(config.max_chunk_samples) * ratio.up + ratio.down - 1) /
          ratio.down +
      1;
  outputs_.resize(static_cast<std::size_t>(max_out));
}

ChunkResult OnlineDecoder::process(const Eigen::Ref<const Eigen::MatrixXd>& chunk, double t0) {
  if (static_cast<std::size_t>(chunk.cols()) != preprocessor_.n_stream_channels()) {
    ++rejected_chunks_;
    hysteresis_.force_zero();
    return {ChunkStatus::kWrongChannelCount, {}};
  }
  if (static_cast<std::size_t>(chunk.rows()) > config_.max_chunk_samples) {
    ++rejected_chunks_;
    hysteresis_.force_zero();
    return {ChunkStatus::kTooLong, {}};
  }
  const double dt = 1.0 / preprocessor_.input_rate_hz();
  std::size_t n_out = 0;
  if (!chunk.allFinite()) {
    ++rejected_chunks_;
    hysteresis_.force_zero();
    // Keep the 128-Hz grid: emit the outputs this chunk would have produced, flagged invalid.
    // Their times are approximate (spread over the chunk); the filters never saw the samples.
    const std::int64_t k = preprocessor_.skip(chunk.rows());
    hysteresis_.skip(k);
    for (std::int64_t i = 0; i < k; ++i) {
      DecoderOutput& o = outputs_[n_out++];
      o = DecoderOutput{};
      o.source_time_s =
          t0 + (static_cast<double>(i + 1) * chunk.rows() / static_cast<double>(k) - 1) * dt;
      o.valid = false;
    }
    outputs_emitted_ += n_out;
    return {ChunkStatus::kNonFinite, {outputs_.data(), n_out}};
  }
  const std::size_t n = covariance_.size();
  using Clock = std::chrono::steady_clock;
  for (Eigen::Index r = 0; r < chunk.rows(); ++r) {
    // One clock reading between parts: the end of one interval starts the next.
    const auto t_in = Clock::now();
    const int k = preprocessor_.push(chunk, r, x_.data());
    auto t_prev = Clock::now();
    timing_.buffering_ns += ns_between(t_in, t_prev);
    ++timing_.samples;
    for (int j = 0; j < k; ++j) {
      const double* x = x_.data() + static_cast<std::size_t>(j) * n;
      covariance_.update(x);
      const double a = kind_ == ModelKind::kCspLda ? csp_.update(x) : logit_.update(x);
      DecoderOutput& o = outputs_[n_out++];
      o.source_time_s = t0 + static_cast<double>(r) * dt;
      o.logit = a;
      o.p_plus = probability_plus(a);
      o.command = hysteresis_.update(o.p_plus, probability_minus(a));
      o.valid = true;
      const auto t_step = Clock::now();
      if (o.command == 0) {
        ++timing_.steps_no_command;
        timing_.classify_no_command_ns += ns_between(t_prev, t_step);
      } else {
        ++timing_.steps_command;
        timing_.classify_command_ns += ns_between(t_prev, t_step);
      }
      t_prev = t_step;
    }
  }
  outputs_emitted_ += n_out;
  return {ChunkStatus::kOk, {outputs_.data(), n_out}};
}

void OnlineDecoder::reset() {
  preprocessor_.reset();
  covariance_.reset();
  logit_.reset();
  csp_.reset();
  hysteresis_.reset();
  rejected_chunks_ = 0;
  outputs_emitted_ = 0;
}

}  // namespace mindstep::decoder
