#pragma once
// Physical bounds on EEG streams, shared by everything that takes a rate or a channel count from
// outside (file headers, configuration, stream info): the EEG reader, the source backends and the
// decoder's filters. A value outside them is a broken file or a typo, and left unchecked it turns
// into filters of 1e8 taps, loops of 1e13 iterations or allocations of terabytes.

#include <cstddef>
#include <string>

namespace mindstep::eeg {

/// Lowest sampling rate accepted, Hz (below it there is no 7-30 Hz motor-imagery band to see).
inline constexpr double kMinSampleRateHz = 1.0;
/// Highest sampling rate accepted, Hz (EEG amplifiers stop at a few tens of kHz).
inline constexpr double kMaxSampleRateHz = 100e3;
/// Most channels (signals) of one stream or file.
inline constexpr std::size_t kMaxChannels = 4096;
/// Most values (samples x channels) of a recording held in memory: 2^29 doubles, 4 GiB.
inline constexpr std::size_t kMaxRecordingValues = std::size_t{1} << 29;

/// Throws std::invalid_argument "<what> = <hz> Hz is not an EEG sample rate (expected 1 ..
/// 100000 Hz)" unless kMinSampleRateHz <= hz <= kMaxSampleRateHz (NaN fails).
void check_sample_rate(double hz, const std::string& what);

/// Throws std::invalid_argument unless 1 <= n <= kMaxChannels; `what` names the caller's field.
void check_channel_count(std::size_t n, const std::string& what);

}  // namespace mindstep::eeg
