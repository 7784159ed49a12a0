#pragma once
// A multichannel EEG recording held in memory: samples in physical units plus its events.

#include <Eigen/Core>
#include <string>
#include <vector>

namespace mindstep::eeg {

/// One event of a recording. Sources: EDF+ TAL annotations ("T0", "T1", "T2" in PhysioNet
/// eegmmidb), BDF+ annotations, GDF events, and changes of a trigger/status channel
/// ("trigger:<value>", value = the channel's new integer value, duration = time it was held).
struct Annotation {
  double onset_s = 0.0;     ///< seconds from the first sample
  double duration_s = 0.0;  ///< seconds, 0 if the file gives none
  std::string text;
};

struct Recording {
  std::string source;           ///< file name, or "synthetic"
  double sample_rate_hz = 0.0;  ///< of every channel in samples
  std::vector<std::string>
      labels;  ///< as written in the file (padding trimmed); see canonical_label()
  std::vector<std::string> units;       ///< physical unit per channel, e.g. "uV"
  Eigen::MatrixXd samples;              ///< n_samples x n_channels, physical units (uV for EEG);
                                        ///< trigger/status and annotation signals excluded
  std::vector<Annotation> annotations;  ///< sorted by onset

  std::size_t n_channels() const { return static_cast<std::size_t>(samples.cols()); }
  std::size_t n_samples() const { return static_cast<std::size_t>(samples.rows()); }
  double duration_s() const { return sample_rate_hz > 0 ? samples.rows() / sample_rate_hz : 0.0; }
};

}  // namespace mindstep::eeg
