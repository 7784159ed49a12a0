#include "eeg/synthetic_recording.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>

namespace mindstep::eeg {
namespace {

Recording synthesize(const SyntheticEegConfig& config, double duration_s, std::size_t chunk,
                     const std::function<Intent(double)>& intent_at,
                     std::vector<Annotation> annotations) {
  if (chunk == 0) throw std::invalid_argument("synthesize_recording: chunk = 0 (expected >= 1)");
  if (!std::isfinite(duration_s) || duration_s < 0) {
    throw std::invalid_argument("synthesize_recording: duration_s = " + std::to_string(duration_s) +
                                " (expected a finite value >= 0)");
  }
  SyntheticEeg eeg(config);
  Recording rec;
  rec.source = "synthetic";
  rec.sample_rate_hz = config.sample_rate_hz;
  rec.labels = eeg.montage().labels();
  rec.units.assign(rec.labels.size(), "uV");
  const auto n = static_cast<Eigen::Index>(std::llround(duration_s * config.sample_rate_hz));
  rec.samples.resize(n, static_cast<Eigen::Index>(eeg.n_channels()));
  const auto step = static_cast<Eigen::Index>(chunk);
  for (Eigen::Index i = 0; i < n; i += step) {
    eeg.set_intent(intent_at(static_cast<double>(i) / config.sample_rate_hz));
    eeg.generate(rec.samples.middleRows(i, std::min(step, n - i)));
  }
  rec.annotations = std::move(annotations);
  return rec;
}

}  // namespace

Recording synthesize_recording(const SyntheticEegConfig& config, const CueParadigm& paradigm,
                               std::size_t chunk) {
  return synthesize(
      config, paradigm.duration_s(), chunk, [&](double t) { return paradigm.intent_at(t); },
      paradigm.annotations());
}

Recording synthesize_recording(const SyntheticEegConfig& config, const IntentScript& script,
                               double duration_s, std::size_t chunk) {
  std::vector<Annotation> annotations;
  const auto& segs = script.segments();
  for (std::size_t k = 0; k < segs.size() && segs[k].start_s < duration_s; ++k) {
    double end = k + 1 < segs.size() ? segs[k + 1].start_s : script.end_s().value_or(duration_s);
    end = std::min(end, duration_s);
    annotations.push_back({segs[k].start_s, end - segs[k].start_s, to_string(segs[k].intent)});
  }
  return synthesize(
      config, duration_s, chunk, [&](double t) { return script.intent_at(t); },
      std::move(annotations));
}

}  // namespace mindstep::eeg
