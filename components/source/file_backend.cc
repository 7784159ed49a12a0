#include "source/file_backend.h"

#include <algorithm>
#include <stdexcept>

#include "eeg/eeg_file_reader.h"
#include "eeg/eeg_limits.h"
#include "eeg/montage.h"

namespace mindstep::source {

int class_code(const std::string& class_name) {
  if (class_name == "rest") return 0;
  if (class_name == "left") return 1;
  if (class_name == "right") return 2;
  throw std::invalid_argument("class '" + class_name + "': expected rest, left or right");
}

FileBackend::FileBackend(const FileBackendConfig& config)
    : config_(config), recording_(eeg::read_recording(config.path)) {
  init();
}

FileBackend::FileBackend(eeg::Recording recording, const FileBackendConfig& config)
    : config_(config), recording_(std::move(recording)) {
  init();
}

void FileBackend::init() {
  if (recording_.sample_rate_hz <= 0 || recording_.samples.rows() == 0 ||
      recording_.samples.cols() == 0) {
    throw std::invalid_argument(recording_.source + ": recording has no samples");
  }
  // A recording built in memory has not been through the file reader's bounds.
  eeg::check_sample_rate(recording_.sample_rate_hz, recording_.source + ": sample_rate_hz");
  eeg::check_channel_count(static_cast<std::size_t>(recording_.samples.cols()),
                           recording_.source + ": channels");
  if (recording_.labels.size() != static_cast<std::size_t>(recording_.samples.cols())) {
    throw std::invalid_argument(recording_.source + ": " +
                                std::to_string(recording_.labels.size()) + " labels for " +
                                std::to_string(recording_.samples.cols()) + " sample columns");
  }
  description_.kind = "file";
  description_.description = config_.path.filename().string();
  description_.sample_rate_hz = recording_.sample_rate_hz;
  description_.labels = recording_.labels;
  description_.units = recording_.units;
  for (const auto& l : recording_.labels)
    description_.positions.push_back(eeg::position_10_10(eeg::canonical_label(l)));
  for (const auto& a : recording_.annotations) {
    SourceEvent e{a.onset_s, a.duration_s, a.text, -1};
    if (auto it = config_.class_labels.find(a.text); it != config_.class_labels.end()) {
      e.code = class_code(it->second);
      e.label = it->second;
    }
    events_.push_back(e);
  }
  std::stable_sort(events_.begin(), events_.end(), [](const SourceEvent& a, const SourceEvent& b) {
    return a.onset_s < b.onset_s;
  });
}

std::size_t FileBackend::read(Eigen::Ref<Eigen::MatrixXd> out) {
  if (out.cols() != recording_.samples.cols()) {
    throw std::invalid_argument("FileBackend::read: " + std::to_string(out.cols()) +
                                " columns given, recording has " +
                                std::to_string(recording_.samples.cols()) + " channels");
  }
  const std::size_t total = recording_.n_samples();
  std::size_t written = 0;
  while (written < static_cast<std::size_t>(out.rows())) {
    if (next_sample_ >= total) {
      if (!config_.loop) break;
      next_sample_ = 0;
      next_event_ = 0;
      ++pass_;
    }
    const std::size_t n = std::min<std::size_t>(out.rows() - written, total - next_sample_);
    out.middleRows(written, n) = recording_.samples.middleRows(next_sample_, n);
    next_sample_ += n;
    written += n;
  }
  return written;
}

void FileBackend::take_events(double until_s, std::vector<SourceEvent>& out) {
  const double offset = static_cast<double>(pass_) * recording_.duration_s();
  while (next_event_ < events_.size() && events_[next_event_].onset_s + offset < until_s) {
    SourceEvent e = events_[next_event_++];
    e.onset_s += offset;
    out.push_back(e);
  }
}

std::optional<double> FileBackend::duration_s() const {
  if (config_.loop) return std::nullopt;
  return recording_.duration_s();
}

}  // namespace mindstep::source
