#include "eeg/recording_concat.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace mindstep::eeg {

namespace {

void check_same_stream(const Recording& a, const Recording& b) {
  const std::string which = "concatenate: " + b.source + " and " + a.source + ": ";
  if (b.sample_rate_hz != a.sample_rate_hz) {
    throw std::invalid_argument(which + std::to_string(b.sample_rate_hz) + " Hz against " +
                                std::to_string(a.sample_rate_hz) + " Hz (expected one rate)");
  }
  if (b.labels != a.labels || b.n_channels() != a.labels.size()) {
    throw std::invalid_argument(which + "different channels (" + std::to_string(b.n_channels()) +
                                " against " + std::to_string(a.labels.size()) +
                                "; expected the same labels in the same order)");
  }
  if (b.units != a.units) {
    throw std::invalid_argument(which + "different units (expected the same unit per channel)");
  }
}

// Weight of the incoming part at overlap row q of `fade` rows: raised cosine, above 0 at the
// first row and below 1 at the last, so neither part's edge sample is dropped outright.
double overlap_weight(Eigen::Index q, Eigen::Index fade) {
  return 0.5 - 0.5 * std::cos(M_PI * (static_cast<double>(q) + 0.5) / static_cast<double>(fade));
}

}  // namespace

Eigen::Index crossfade_rows(double crossfade_s, double sample_rate_hz) {
  if (crossfade_s <= 0) return 0;
  return std::max<Eigen::Index>(1, std::llround(crossfade_s * sample_rate_hz));
}

Recording concatenate(const std::vector<Recording>& parts, double crossfade_s) {
  if (parts.empty()) throw std::invalid_argument("concatenate: no recording given");
  if (!(std::isfinite(crossfade_s) && crossfade_s >= 0)) {
    throw std::invalid_argument("concatenate: crossfade_s must be >= 0 s, got " +
                                std::to_string(crossfade_s));
  }
  const Recording& first = parts.front();
  const Eigen::Index fade = crossfade_rows(crossfade_s, first.sample_rate_hz);
  Eigen::Index total = 0;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    check_same_stream(first, parts[i]);
    const auto n = static_cast<Eigen::Index>(parts[i].n_samples());
    if (parts.size() > 1 && n <= fade) {
      throw std::invalid_argument("concatenate: " + parts[i].source + " has " + std::to_string(n) +
                                  " samples, expected more than the crossfade's " +
                                  std::to_string(fade));
    }
    total += i == 0 ? n : n - fade;
  }
  Recording out;
  out.sample_rate_hz = first.sample_rate_hz;
  out.labels = first.labels;
  out.units = first.units;
  out.samples.resize(total, static_cast<Eigen::Index>(first.n_channels()));
  Eigen::Index start = 0;  // row of the joined recording where part i begins
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const Recording& p = parts[i];
    const auto n = static_cast<Eigen::Index>(p.n_samples());
    const Eigen::Index overlap = i == 0 ? 0 : fade;
    for (Eigen::Index q = 0; q < overlap; ++q) {
      const double w = overlap_weight(q, fade);
      out.samples.row(start + q) = (1.0 - w) * out.samples.row(start + q) + w * p.samples.row(q);
    }
    out.samples.middleRows(start + overlap, n - overlap) = p.samples.bottomRows(n - overlap);
    const double offset_s = static_cast<double>(start) / p.sample_rate_hz;
    for (const Annotation& a : p.annotations) {
      out.annotations.push_back({a.onset_s + offset_s, a.duration_s, a.text});
    }
    out.source += (i == 0 ? "" : " + ") + p.source;
    start += n - fade;
  }
  // A part's last annotations may fall in the overlap, after the next part's first ones.
  std::stable_sort(out.annotations.begin(), out.annotations.end(),
                   [](const Annotation& a, const Annotation& b) { return a.onset_s < b.onset_s; });
  return out;
}

}  // namespace mindstep::eeg
