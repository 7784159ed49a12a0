#include "eeg/eeg_limits.h"

#include <sstream>
#include <stdexcept>

namespace mindstep::eeg {

void check_sample_rate(double hz, const std::string& what) {
  if (hz >= kMinSampleRateHz && hz <= kMaxSampleRateHz) return;
  std::ostringstream err;
  err << what << " = " << hz << " Hz is not an EEG sample rate (expected " << kMinSampleRateHz
      << " .. " << kMaxSampleRateHz << " Hz)";
  throw std::invalid_argument(err.str());
}

void check_channel_count(std::size_t n, const std::string& what) {
  if (n >= 1 && n <= kMaxChannels) return;
  throw std::invalid_argument(what + " = " + std::to_string(n) + " channels (expected 1 .. " +
                              std::to_string(kMaxChannels) + ")");
}

}  // namespace mindstep::eeg
