#pragma once
// Reading EEG files (EDF, EDF+, BDF, BDF+, GDF) into a Recording through libbiosig.

#include <filesystem>
#include <stdexcept>
#include <string>

#include "common/exit_code.h"
#include "eeg/recording.h"

namespace mindstep::eeg {

/// A file that cannot be read as EEG: missing, not a regular file, empty, unknown format, damaged
/// (size does not match the header), inconsistent header fields, header values outside the bounds
/// of eeg/eeg_limits.h (signals, sample rate, record duration, values held in memory), or
/// non-finite samples. The message names the file, the header field and the expected range.
class EegFileError : public common::InputError {
 public:
  using common::InputError::InputError;
};

/// Reads a whole recording. The file's header is validated here before libbiosig sees the file,
/// because libbiosig accepts truncated or CR-LF-damaged files (EDF/BDF: header bytes == 256 ×
/// (signals + 1), file size == header bytes + records × record bytes; GDF: magic, header length
/// and data length against the file size). libbiosig's own diagnostics (it writes to stderr) are
/// captured and only reported inside an EegFileError if it fails.
///
/// EDF+/BDF+ annotation signals become Annotations and are excluded from the samples; so is a
/// trigger/status channel ("Status" in BDF, or a channel labelled "TRIGGER"/"STI 014"), whose value
/// changes become Annotations "trigger:<value>" (BioSemi: low 16 bits of Status). All remaining
/// channels must share one sampling rate. Samples are calibrated to physical units. EDF+D/BDF+D
/// (discontinuous) files are rejected.
///
/// Serialized internally: libbiosig keeps global state, and file descriptor 2 is redirected while
/// it runs (whatever other threads write to stderr during those milliseconds is discarded too).
Recording read_recording(const std::filesystem::path& file);

}  // namespace mindstep::eeg
