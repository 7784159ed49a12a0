#pragma once
// The bias of a trained decoder centred on the user's rest (a "rest-centred" bias, as BCIs that
// steer a cursor adapt theirs): a left-against-right model has no rest class, and on real EEG
// rest reads as one side for most subjects (S004 of EEGMMIDB: rest decodes as "right", so a
// user who rests drives the way-point down). The online chain (OnlineDecoder: the same filters,
// the same sliding covariance) is run over the calibration recordings, and the median logit
// a_t of the outputs whose covariance has settled inside a rest annotation is subtracted from
// b, so that at rest P(k = +1 | C_t) is 0.5 on the median. Only calibration data is used.

#include <cstddef>
#include <string>
#include <vector>

#include "decoder/decoder_model.h"
#include "eeg/recording.h"

namespace mindstep::decoder {

struct RestLogits {
  double median = 0.0;       ///< median online logit at rest (0 without rest outputs)
  std::size_t count = 0;     ///< outputs inside rest annotations
  std::size_t segments = 0;  ///< rest annotations with at least one such output
};

/// The online logits of `model` at rest in `recordings`: the outputs (128 Hz) at least 2N steps
/// (N of eq. 6, its time constant), plus the preprocessing's delay, into an annotation whose text
/// is one of `rest_texts`, up to its end plus that delay; over `recordings` and then `more` (as
/// train_trial_decoder takes its calibration and train-only runs, without copying them into one
/// list). Throws std::invalid_argument for a stream the model cannot decode.
RestLogits rest_logits(const DecoderModel& model, const std::vector<eeg::Recording>& recordings,
                       const std::vector<std::string>& rest_texts,
                       const std::vector<eeg::Recording>& more = {});

}  // namespace mindstep::decoder
