#pragma once
// Configuration of the decoder process (YAML section "decoder"), read strictly; its fields are
// declared once, in the Serialize functions below (loading, --help and the dump come from them).

#include <filesystem>
#include <string>

#include "common/config.h"
#include "common/config_archive.h"
#include "decoder/node/calibration_training.h"
#include "decoder/online_decoder.h"
#include "decoder/trainer.h"

namespace mindstep::decoder {

enum class DecoderMode { Online, CalibrateThenOnline };

inline const common::Choices<DecoderMode> kDecoderModes{
    {{"online", DecoderMode::Online}, {"calibrate_then_online", DecoderMode::CalibrateThenOnline}}};

/// What drives the decoder. Wall: the EEG, plus a 128-Hz wall-clock watchdog that publishes
/// c_t = 0 (NO_INPUT) while the input is missing; chunks arriving while there is no model yet are
/// dropped. Stream: the EEG alone (a lockstep deployment, every component on the simulated
/// clock): no wall-clock output, and no chunk dropped, those arriving before the stream info,
/// before the model or during the training being queued and decoded in order once it is ready;
/// the calibration ends at a sample index, not at an arrival. Runs are then bit-identical.
enum class DecoderClock { Wall, Stream };

inline const common::Choices<DecoderClock> kDecoderClocks{
    {{"wall", DecoderClock::Wall}, {"stream", DecoderClock::Stream}}};

/// `decoder.hysteresis` (eq. 7).
template <class Archive>
void Serialize(Archive* a, HysteresisConfig& h) {
  a->Visit("p_thresh", &h.p_thresh, "hysteresis threshold on p(k=+1), in [0.5, 1)");
  a->Visit("plus_command", &h.plus_command, "command sent for class k = +1: +1 or -1");
  a->Visit("refractory_s", &h.refractory_s,
           "after a command of one sign, none of that sign for this long, s; 0: eq. 7 literally",
           common::Range::at_least(0));
  a->Visit("rearm", &h.rearm,
           "after a command of class k, the next one only once P(k) has been <= p_thresh since");
  a->Visit("dwell_s", &h.dwell_s,
           "a command of class k only once P(k) has stayed above p_thresh this long, s; 0: eq. 7",
           common::Range::at_least(0));
}

/// The eq. 4-5 trainer's keys of `decoder.training`, also read by the train tool: a flat mapping
/// over the trainer's parts.
template <class Archive>
void Serialize(Archive* a, TrainerConfig& t) {
  a->Visit("lambda", &t.lambda, "lambda of eq. 4");
  a->Visit("covariance_window", &t.dataset.covariance_window, "N of eq. 6, 128-Hz steps");
  a->Visit("sample_stride", &t.dataset.sample_stride, "keep every stride-th step of an epoch");
  a->Visit("epoch_start_s", &t.dataset.epoch_start_s, "epoch start relative to the cue onset, s");
  a->Visit("epoch_length_s", &t.dataset.epoch_length_s,
           "epoch length, s; 0: the trial's annotated duration");
  a->Visit("plus_labels", &t.labels.plus_texts, "cue texts of class k = +1 (imagined left arm)");
  a->Visit("minus_labels", &t.labels.minus_texts, "cue texts of class k = -1 (imagined right arm)");
  a->Visit("channels", &t.channels,
           "10-10 labels to decode from; empty: every 10-10 electrode of the recording");
  a->Visit("band_low_hz", &t.preprocessing.band.low_hz, "band-pass lower -3 dB edge, Hz");
  a->Visit("band_high_hz", &t.preprocessing.band.high_hz, "band-pass upper -3 dB edge, Hz");
  a->Visit("max_iterations", &t.solver.max_iterations, "solver iterations at most");
}

/// `decoder.training` of the process: the method, then the eq. 4-5 trainer's keys.
template <class Archive>
void Serialize(Archive* a, NodeTrainingConfig& t) {
  a->Visit("method", &t.method,
           "calibration trainer: paper (eq. 4-5 on the keys below), or on [0, 3] s epochs at "
           "8-32 Hz: paper-literal, paper-whitened, csp-lda, selected-online (the best of "
           "csp-lda and paper-whitened by calibration CV)",
           kTrainingMethods);
  a->Visit("centre_on_rest", &t.centre_on_rest,
           "epoch methods: subtract the median online logit at rest (cues T0 / rest) from the "
           "bias, so that a resting user commands neither way");
  Serialize(a, static_cast<TrainerConfig&>(t));
}

/// The trainer of the decoder process: cue labels of both the synthetic paradigm ("left" /
/// "right") and PhysioNet/BCI2000 files ("T1" left fist, "T2" right fist), so streams and
/// recordings train without extra settings.
TrainerConfig node_trainer_defaults();

struct DecoderNodeConfig {
  std::string decoder_id = "decoder";
  std::string stream_id = "eeg";  ///< EEG stream to decode
  DecoderMode mode = DecoderMode::Online;
  DecoderClock clock = DecoderClock::Wall;
  std::filesystem::path model;   ///< online: model to load; calibrate: where to save it
  double stale_after_s = 0.05;   ///< no chunk for this long: output c_t = 0 (NO_INPUT)
  double info_timeout_s = 30.0;  ///< wait this long for the stream info
  /// The command rate users steer with (issue 20, measured with the simulated user by
  /// mindstep-brain): eq. 7 sends a command every other step while P stays above P_thresh;
  /// the node default lets one command through per refractory_s = 0.5 s (1 cm/s at δh = 5 mm)
  /// once P has held above P_thresh for dwell_s = 0.5 s. refractory_s: 0, dwell_s: 0 is eq. 7.
  OnlineDecoderConfig online = [] {
    OnlineDecoderConfig o;
    o.hysteresis.refractory_s = 0.5;
    o.hysteresis.dwell_s = 0.5;
    return o;
  }();
  NodeTrainingConfig trainer{node_trainer_defaults()};
  /// calibrate_then_online: the calibration ends at the marker with this label (sent by the
  /// source after the last cue), or after calibration_duration_s of EEG, whichever comes first.
  std::string calibration_end_marker = "calibration_end";
  double calibration_duration_s = 0.0;  ///< 0: only the marker ends it
  /// Written at exit, also after SIGINT/SIGTERM (decoder_run_summary.h); an output, relative to
  /// the working directory; empty: none.
  std::filesystem::path summary_file;

  template <class Archive>
  void Serialize(Archive* a) {
    using common::Range;
    a->Visit(MINDSTEP_NVP(decoder_id), "key of the DecoderOutput samples");
    a->Visit(MINDSTEP_NVP(stream_id), "EEG stream to decode");
    a->Visit(MINDSTEP_NVP(mode), "online, or calibrate on the stream's cues first", kDecoderModes);
    a->Visit(MINDSTEP_NVP(clock),
             "wall: NO_INPUT outputs at 128 Hz while the EEG is missing; stream: driven by the EEG "
             "alone, nothing dropped (lockstep)",
             kDecoderClocks);
    a->Visit(
        MINDSTEP_NVP(model),
        "online: model to load (relative to the configuration file); calibrate: where to save it "
        "(relative to the working directory)");
    a->Visit(MINDSTEP_NVP(stale_after_s),
             "no chunk for this long: c_t = 0 (NO_INPUT), s; ignored with clock stream",
             Range::above(0));
    a->Visit(MINDSTEP_NVP(info_timeout_s), "wait this long for the stream info, s");
    a->Visit("hysteresis", &online.hysteresis, "hysteresis of eq. 7");
    a->Visit("training", &trainer, "calibration training");
    a->Visit(MINDSTEP_NVP(calibration_end_marker), "marker label that ends the calibration");
    a->Visit(MINDSTEP_NVP(calibration_duration_s),
             "or this much EEG ends it, s; 0: only the marker", Range::at_least(0));
    a->Visit(MINDSTEP_NVP(summary_file),
             "run summary written at exit (YAML, working directory); empty: none");
  }
};

/// model_required: the online mode needs decoder.model; the offline train/evaluate modes do not.
DecoderNodeConfig read_decoder_config(common::ConfigNode& root, bool model_required = true);

/// Shared by the process and the train tool: reads a trainer mapping (lambda, covariance_window,
/// sample_stride, plus_labels, minus_labels, epoch_start_s, epoch_length_s).
void read_trainer_config(common::ConfigNode node, TrainerConfig& config);

/// Every key of the `decoder:` section with its default and doc string (for --help).
std::string decoder_config_keys();

/// The effective `decoder:` section as YAML, `{decoder: {...}}`.
YAML::Node dump_decoder_config(const DecoderNodeConfig& config);

}  // namespace mindstep::decoder
