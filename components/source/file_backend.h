#pragma once
// Replay of an EEG recording (EDF, EDF+, BDF, BDF+, GDF read through libbiosig by
// eeg::read_recording, which validates the file first). Annotations and trigger changes become
// events; labels listed in `class_labels` become class events (code 0 rest, 1 left, 2 right).

#include <filesystem>
#include <map>

#include "eeg/recording.h"
#include "source/eeg_backend.h"

namespace mindstep::source {

struct FileBackendConfig {
  std::filesystem::path path;
  /// Annotation text -> class name ("rest", "left", "right"). Default: PhysioNet eegmmidb
  /// imagery/movement runs (T0 rest, T1 left fist, T2 right fist).
  std::map<std::string, std::string> class_labels{{"T0", "rest"}, {"T1", "left"}, {"T2", "right"}};
  bool loop = false;  ///< start again at the end (events repeat with shifted onsets)
};

/// "rest" -> 0, "left" -> 1, "right" -> 2; throws std::invalid_argument otherwise.
int class_code(const std::string& class_name);

class FileBackend final : public EegBackend {
 public:
  /// Reads the whole recording; throws eeg::EegFileError for a damaged or unknown file.
  explicit FileBackend(const FileBackendConfig& config);
  /// From a recording already in memory (tests, tools).
  FileBackend(eeg::Recording recording, const FileBackendConfig& config);

  const StreamDescription& description() const override { return description_; }
  std::size_t read(Eigen::Ref<Eigen::MatrixXd> out) override;
  void take_events(double until_s, std::vector<SourceEvent>& out) override;
  std::optional<double> duration_s() const override;

 private:
  void init();

  FileBackendConfig config_;
  eeg::Recording recording_;
  StreamDescription description_;
  std::vector<SourceEvent> events_;
  std::size_t next_sample_ = 0;  // within the current pass
  std::size_t next_event_ = 0;
  std::size_t pass_ = 0;
};

}  // namespace mindstep::source
