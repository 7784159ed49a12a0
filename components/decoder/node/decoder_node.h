#pragma once
// The mindstep-decoder process's online side (paper §4): subscribes an EEG stream, publishes
// P(k=+1), the logit and the command c_t at 128 Hz on the stream's clock. Mode
// calibrate_then_online records a cued calibration from the stream, trains (decoder.training.
// method), saves the model and goes online on the same stream. decoder.clock says what drives
// it: the wall clock too (NO_INPUT outputs while the source is missing) or the stream alone
// (lockstep: nothing dropped, nothing on the wall clock). The DDS-free work is in OnlineDecoder,
// train_calibration and the run summary; this class maps topics onto them.

#include <Eigen/Core>
#include <atomic>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "decoder/node/decoder_config.h"
#include "decoder/node/decoder_run_summary.h"
#include "decoder/online_decoder.h"
#include "eeg/recording.h"
#include "mindstep/msg/DecoderOutputPubSubTypes.h"
#include "mindstep/msg/EegChunkPubSubTypes.h"
#include "mindstep/msg/EegStreamInfoPubSubTypes.h"
#include "mindstep/msg/MarkerPubSubTypes.h"
#include "runtime/component_main.h"
#include "runtime/heartbeat.h"
#include "runtime/reader.h"
#include "runtime/writer.h"

namespace mindstep::decoder {

class DecoderNode {
 public:
  DecoderNode(runtime::ComponentContext& ctx, DecoderNodeConfig cfg);
  /// Until shutdown; writes decoder.summary_file on the way out. Returns the exit code.
  int run();

 private:
  // Draining: online, but the chunks queued meanwhile (stream clock) are decoded first; a live
  // chunk joins the back of the queue until it is empty.
  enum class Phase { WaitingInfo, Calibrating, Training, Draining, Online };

  int run_loop();
  void wait_for_info();
  void refresh_info();
  void start_online(const DecoderModel& model);
  double stream_time_s(std::int64_t source_time_ns) const;
  bool stream_clock() const { return cfg_.clock == DecoderClock::Stream; }

  void on_chunk(const msg::EegChunk& c);
  void dispatch(const msg::EegChunk& c, bool from_queue = false);
  void replay_pending();
  void drain_pending();
  bool check_shape(const msg::EegChunk& c);
  void decode(const msg::EegChunk& c);
  void publish(const DecoderOutput& o, std::int64_t input_publish_ns);

  void record(const msg::EegChunk& c);
  void on_marker(const msg::Marker& m);
  void handle_marker(const msg::Marker& m);  // mutex_ held
  void set_calibration_end(std::uint64_t end_sample);
  void end_calibration();
  void train_and_go_online();
  eeg::Recording take_calibration();

  void on_liveliness(int alive);
  void publish_safe(msg::DecoderStatus status, std::int64_t source_time_ns,
                    std::int64_t input_publish_ns);
  void watchdog_tick();
  bool write_summary_file();  // false: it could not be written (logged)

  runtime::ComponentContext& ctx_;
  DecoderNodeConfig cfg_;
  runtime::Participant participant_;
  runtime::HeartbeatPublisher heartbeat_;
  runtime::Writer<msg::DecoderOutputPubSubType> output_writer_;
  runtime::Reader<msg::EegStreamInfoPubSubType> info_reader_;

  std::mutex mutex_;
  Phase phase_ = Phase::WaitingInfo;
  std::optional<msg::EegStreamInfo> info_;
  std::vector<std::string> labels_;
  std::optional<DecoderModel> model_;
  std::unique_ptr<OnlineDecoder> decoder_;
  DecoderTiming timing_of_replaced_;  // of decoders rebuilt for a changed stream
  Eigen::MatrixXd chunk_;
  msg::DecoderOutput out_;
  std::uint64_t seq_ = 0, published_ = 0, published_no_input_ = 0, rejected_ = 0, bad_shape_ = 0;
  std::uint64_t commands_plus_ = 0, commands_minus_ = 0, not_ok_ = 0;
  std::int64_t last_chunk_ns_ = 0;   // monotonic receive time of the last chunk
  std::int64_t last_source_ns_ = 0;  // source time of the last chunk
  std::optional<std::uint64_t> expected_sample_;
  bool input_lost_ = false;
  // Stream clock: chunks that cannot be handled yet (no stream info, no model, training), in
  // arrival order.
  std::deque<msg::EegChunk> pending_;

  std::atomic<bool> calibration_done_{false};
  std::vector<float> calib_samples_;
  std::size_t calib_rows_ = 0;
  std::int64_t calib_first_sample_ = -1;
  std::optional<std::uint64_t> calib_end_sample_;  // stream clock: first sample not calibrated
  std::vector<eeg::Annotation> calib_annotations_;
  std::vector<msg::Marker> early_markers_;  // received before the stream info
  CalibrationOutcome calibration_;
  std::uint64_t calibration_samples_ = 0;

  // Readers last: their callbacks use the members above, so they are destroyed first.
  runtime::Reader<msg::EegChunkPubSubType> chunk_reader_;
  runtime::Reader<msg::MarkerPubSubType> marker_reader_;
};

}  // namespace mindstep::decoder
