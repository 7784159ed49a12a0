#pragma once
// What a signal source streams, independent of where the samples come from (synthetic subject,
// file replay, live device) and of DDS: the source node asks a backend for consecutive blocks of
// samples and for the events (cues, annotations, triggers) that fall before a stream time.

#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace mindstep::source {

struct StreamDescription {
  std::string kind;         ///< "synthetic", "file", "device"
  std::string description;  ///< file name, subject seed, device name
  double sample_rate_hz = 0.0;
  std::vector<std::string> labels;  ///< channel labels as the backend names them
  std::vector<std::string> units;   ///< per channel, "uV" for EEG
  std::vector<std::optional<Eigen::Vector3d>> positions;  ///< unit head sphere, if known
};

/// An event on the stream clock. code: 0 rest, 1 left, 2 right, -1 not a class.
struct SourceEvent {
  double onset_s = 0.0;
  double duration_s = 0.0;
  std::string label;
  int code = -1;
};

class EegBackend {
 public:
  virtual ~EegBackend() = default;
  virtual const StreamDescription& description() const = 0;
  /// Writes the next samples into out (rows = samples, cols = channels, physical units) and
  /// returns how many rows were written: fewer than out.rows() only at the end of a finite
  /// source, 0 after it. Called at the chunk rate; must not allocate.
  virtual std::size_t read(Eigen::Ref<Eigen::MatrixXd> out) = 0;
  /// Appends the not yet returned events with onset < until_s (stream time, s).
  virtual void take_events(double until_s, std::vector<SourceEvent>& out) = 0;
  /// Length of a finite source in seconds; nullopt for an endless one.
  virtual std::optional<double> duration_s() const = 0;
};

}  // namespace mindstep::source
