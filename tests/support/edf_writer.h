#pragma once
// Writing small EDF files byte by byte (EDF spec, Kemp et al. 1992), independent of libbiosig, so
// reader tests can build exactly the header they need and run without ../shared.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace mindstep::test {

struct EdfSignal {
  std::string label = "C3";
  int samples_per_record = 16;
  double physical_min = -3276.8, physical_max = 3276.7;  ///< uV
  int digital_min = -32768, digital_max = 32767;
};

struct EdfSpec {
  std::vector<EdfSignal> signals{EdfSignal{}};
  int records = 4;
  std::string record_duration = "0.125";  ///< header text, s (kept as text to write any value)
  /// Digital value of sample i (0-based within the signal) of signal s.
  std::int16_t (*sample)(std::size_t s, std::size_t i) = nullptr;
};

/// The bytes of an EDF file: 256-byte fixed header, 256 bytes per signal, then `records` data
/// records of int16 little-endian samples (signal after signal within a record). Without a
/// `sample` function sample i of signal s is (100 * s + i) % 2000 - 1000.
std::vector<char> edf_bytes(const EdfSpec& spec);

/// Writes bytes to a file (replacing it).
void write_file(const std::filesystem::path& path, const std::vector<char>& bytes);

/// Offsets of fixed-header fields (bytes from the start of the file).
inline constexpr std::size_t kEdfHeaderBytesField = 184;
inline constexpr std::size_t kEdfRecordsField = 236;
inline constexpr std::size_t kEdfDurationField = 244;
inline constexpr std::size_t kEdfSignalsField = 252;
/// Offset of signal s's samples-per-record field in a file with ns signals.
inline std::size_t edf_samples_per_record_field(std::size_t ns, std::size_t s) {
  return 256 + 216 * ns + 8 * s;
}

/// Overwrites an ASCII header field of `width` bytes with `text`, space padded.
void set_edf_field(std::vector<char>& bytes, std::size_t offset, std::size_t width,
                   const std::string& text);

}  // namespace mindstep::test
