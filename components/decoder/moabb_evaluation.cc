#include "decoder/moabb_evaluation.h"

#include <chrono>

#include "decoder/decoder_registry.h"

namespace mindstep::decoder {

MoabbResult evaluate_moabb(const std::vector<eeg::Recording>& recordings, const MoabbConfig& config,
                           const StopCheck& stop, const std::vector<eeg::Recording>& train_only) {
  std::vector<std::unique_ptr<TrialClassifier>> models;
  for (const auto& name : config.decoders) models.push_back(make_trial_classifier(name));
  EpochSet set = epoch_covariances(recordings, config.epochs, stop);
  MoabbResult out;
  if (!train_only.empty()) {
    EpochConfig extra = config.epochs;
    extra.channels = set.channels;
    const EpochSet more = epoch_covariances(train_only, extra, stop);
    out.train_only_trials = more.trials.size();
    set.trials.append_train_only(more.trials);
  }
  for (std::size_t i = 0; i < set.trials.size(); ++i) {
    if (!set.trials.is_train_only(i)) (set.trials.labels[i] > 0 ? out.plus : out.minus) += 1;
  }
  out.trials = out.plus + out.minus;
  out.cues = set.cues;
  out.dropped = set.dropped;
  out.delay_s = set.delay_s;
  for (std::size_t d = 0; d < models.size(); ++d) {
    stop.poll("cross-validating the decoders");
    const auto t0 = std::chrono::steady_clock::now();
    MoabbDecoderResult r;
    r.decoder = config.decoders[d];
    r.figures = cross_validate_trials(*models[d], set.trials, config.folds, config.seed);
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    out.decoders.push_back(std::move(r));
  }
  return out;
}

}  // namespace mindstep::decoder
