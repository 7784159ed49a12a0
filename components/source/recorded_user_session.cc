#include "source/recorded_user_session.h"

#include <cctype>

#include "eeg/recording_concat.h"

namespace mindstep::source {

bool is_eegmmidb_subject(const std::string& s) {
  if (s.size() != 4 || s[0] != 'S') return false;
  for (std::size_t i = 1; i < 4; ++i) {
    if (!std::isdigit(static_cast<unsigned char>(s[i]))) return false;
  }
  return true;
}

eeg::Recording streamed_calibration(const eeg::SubjectSession& runs) {
  std::vector<eeg::Recording> parts = runs.calibration;
  parts.insert(parts.end(), runs.train_only.begin(), runs.train_only.end());
  return eeg::concatenate(parts, kRecordedCrossfadeS);
}

std::unique_ptr<eeg::RecordedTrialEeg> online_trials(std::vector<eeg::Recording> online,
                                                     std::uint64_t seed) {
  eeg::RecordedTrialEegConfig c;
  c.crossfade_s = kRecordedCrossfadeS;
  c.seed = seed;
  return std::make_unique<eeg::RecordedTrialEeg>(std::move(online), c);
}

std::unique_ptr<BrainSession> make_recorded_session(const std::filesystem::path& folder,
                                                    const std::string& subject, eeg::BmiUser user,
                                                    std::uint64_t trial_seed,
                                                    BrainSessionConfig config) {
  eeg::SubjectSession runs = eeg::read_subject_session(folder, subject);
  eeg::Recording calibration = streamed_calibration(runs);
  return std::make_unique<BrainSession>(online_trials(std::move(runs.online), trial_seed),
                                        std::move(calibration), std::move(user), config);
}

}  // namespace mindstep::source
