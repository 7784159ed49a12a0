#include "decoder/rest_centring.h"

#include <algorithm>

#include "decoder/online_decoder.h"
#include "decoder/trial_epochs.h"

namespace mindstep::decoder {

namespace {
constexpr double kSettleTimeConstants = 2.0;
}  // namespace

RestLogits rest_logits(const DecoderModel& model, const std::vector<eeg::Recording>& recordings,
                       const std::vector<std::string>& rest_texts,
                       const std::vector<eeg::Recording>& more) {
  std::vector<double> logits;
  RestLogits out;
  std::vector<const eeg::Recording*> all;
  for (const auto* list : {&recordings, &more})
    for (const eeg::Recording& r : *list) all.push_back(&r);
  for (const eeg::Recording* recording : all) {
    const eeg::Recording& rec = *recording;
    struct Span {
      double begin, end;
    };
    // An output at time t holds the samples up to t - delay. Eq. 6 forgets exponentially with a
    // time constant of N steps, so an output is "at rest" once 2N steps of the annotation are in
    // it (what came before weighs e^-2 = 14 %; 3N would leave ~1 s of EEGMMIDB's 4.1-s rests).
    const double delay = chain_delay_s(model.preprocessing, rec.sample_rate_hz);
    const double settle =
        kSettleTimeConstants * model.covariance_window / model.preprocessing.output_rate_hz;
    std::vector<Span> rest;
    for (const auto& a : rec.annotations) {
      if (std::find(rest_texts.begin(), rest_texts.end(), a.text) == rest_texts.end()) continue;
      if (a.duration_s <= settle) continue;
      rest.push_back({a.onset_s + settle + delay, a.onset_s + a.duration_s + delay});
    }
    if (rest.empty()) continue;
    OnlineDecoder dec(model, rec.labels, rec.sample_rate_hz);
    const Eigen::Index chunk = 1024;  // below OnlineDecoderConfig::max_chunk_samples
    std::size_t next = 0;             // first rest span not yet passed
    std::vector<bool> used(rest.size(), false);
    for (Eigen::Index r0 = 0; r0 < rec.samples.rows(); r0 += chunk) {
      const Eigen::Index rows = std::min(chunk, rec.samples.rows() - r0);
      const auto res = dec.process(rec.samples.middleRows(r0, rows),
                                   static_cast<double>(r0) / rec.sample_rate_hz);
      for (const DecoderOutput& o : res.outputs) {
        while (next < rest.size() && o.source_time_s > rest[next].end) ++next;
        if (next == rest.size() || !o.valid || o.source_time_s < rest[next].begin) continue;
        logits.push_back(o.logit);
        used[next] = true;
      }
    }
    out.segments += static_cast<std::size_t>(std::count(used.begin(), used.end(), true));
  }
  out.count = logits.size();
  if (logits.empty()) return out;
  const auto mid = logits.begin() + static_cast<std::ptrdiff_t>(logits.size() / 2);
  std::nth_element(logits.begin(), mid, logits.end());
  out.median = *mid;
  return out;
}

}  // namespace mindstep::decoder
