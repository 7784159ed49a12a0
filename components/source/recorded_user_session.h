#pragma once
// The real-EEG user of a brain-in-the-loop session (source.user.eeg: recorded): one PhysioNet
// eegmmidb subject's runs (eeg::read_subject_session). The calibration the source streams is
// the subject's calibration runs R04, R08 then the executed-movement runs R03, R07, R11 joined
// into one recording (eeg::concatenate, 0.1-s crossfades; T1/T2 annotations as the stream's
// markers), which the decoder process records and trains on as it does any cued calibration;
// online, the simulated user's intents pick trials of the unseen run R12 (eeg::RecordedTrialEeg,
// its pool order seeded by the user's seed). The EEG is the recording's, 160 Hz. DDS-free.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>

#include "eeg/bmi_user.h"
#include "eeg/recorded_trial_eeg.h"
#include "source/brain_session.h"

namespace mindstep::source {

/// Whether `subject` is an eegmmidb subject name: "S" and three digits ("S001").
bool is_eegmmidb_subject(const std::string& subject);

/// Splice length between the calibration runs and between online trials, s.
inline constexpr double kRecordedCrossfadeS = 0.1;

/// The subject's calibration as the source streams it: calibration runs then train-only runs,
/// joined (source "S001R04.edf + S001R08.edf + ...").
eeg::Recording streamed_calibration(const eeg::SubjectSession& runs);

/// The live EEG of the online phase: trials of the online runs in the order the user intends.
std::unique_ptr<eeg::RecordedTrialEeg> online_trials(std::vector<eeg::Recording> online,
                                                     std::uint64_t seed);

/// The session of `subject` in `folder` (see the header): calibration streamed, then online.
/// Throws std::invalid_argument naming a missing or unreadable file (read_recording's errors).
std::unique_ptr<BrainSession> make_recorded_session(const std::filesystem::path& folder,
                                                    const std::string& subject, eeg::BmiUser user,
                                                    std::uint64_t trial_seed,
                                                    BrainSessionConfig config);

}  // namespace mindstep::source
