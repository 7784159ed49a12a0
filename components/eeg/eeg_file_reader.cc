#include "eeg/eeg_file_reader.h"

#include <biosig.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <memory>
#include <mutex>
#include <numeric>
#include <optional>
#include <string_view>
#include <system_error>

#include "eeg/eeg_limits.h"
// biosig-dev.h defines isfinite() as a macro, which would break std::isfinite.
#undef isfinite
// libbiosig always defines its verbosity variable, but its header hides it behind a macro under
// NDEBUG; we need the variable to keep the library's debugging output off.
#ifdef VERBOSE_LEVEL
#undef VERBOSE_LEVEL
extern "C" int VERBOSE_LEVEL;
#endif

namespace mindstep::eeg {
namespace {

enum class Format { Edf, Bdf, Gdf };

const char* format_name(Format f) {
  switch (f) {
    case Format::Edf:
      return "EDF";
    case Format::Bdf:
      return "BDF";
    case Format::Gdf:
      return "GDF";
  }
  return "?";
}

[[noreturn]] void fail(const std::filesystem::path& file, const std::string& what) {
  throw EegFileError("EEG file '" + file.string() + "': " + what);
}

std::string trim(std::string_view s) {
  const auto is_space = [](char c) { return c == ' ' || c == '\0' || c == '\t'; };
  while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_space(s.back())) s.remove_suffix(1);
  return std::string(s);
}

// What the fixed header says about the data section, after validation against the file size.
struct HeaderFacts {
  Format format = Format::Edf;
  std::uint64_t header_bytes = 0;
  std::int64_t records = 0;
  double record_duration_s = 0;
  std::vector<std::string> labels;
  std::vector<std::uint64_t> samples_per_record;
};

std::vector<char> read_prefix(const std::filesystem::path& file, std::uint64_t n) {
  std::ifstream in(file, std::ios::binary);
  if (!in) fail(file, std::string("cannot be opened: ") + std::strerror(errno));
  std::vector<char> buf(n);
  in.read(buf.data(), static_cast<std::streamsize>(n));
  buf.resize(static_cast<std::size_t>(in.gcount()));
  return buf;
}

// ASCII header fields of EDF/BDF (space padded).
std::string field(const std::vector<char>& h, std::size_t offset, std::size_t len) {
  return trim(std::string_view(h.data() + offset, len));
}

std::int64_t ascii_int(const std::filesystem::path& file, const std::vector<char>& h,
                       std::size_t offset, std::size_t len, const std::string& name) {
  const std::string s = field(h, offset, len);
  std::int64_t v = 0;
  const char* end = s.data() + s.size();
  auto [ptr, ec] = std::from_chars(s.data(), end, v);
  if (s.empty() || ec != std::errc() || ptr != end) {
    fail(file, "header field '" + name + "' (bytes " + std::to_string(offset) + "-" +
                   std::to_string(offset + len - 1) + ") is '" + s + "', expected an integer");
  }
  return v;
}

double ascii_double(const std::filesystem::path& file, const std::vector<char>& h,
                    std::size_t offset, std::size_t len, const std::string& name) {
  const std::string s = field(h, offset, len);
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size() || !std::isfinite(v)) {
    fail(file, "header field '" + name + "' (bytes " + std::to_string(offset) + "-" +
                   std::to_string(offset + len - 1) + ") is '" + s + "', expected a number");
  }
  return v;
}

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

void check_data_size(const std::filesystem::path& file, HeaderFacts& f, std::uint64_t file_size,
                     std::uint64_t record_bytes, bool exact) {
  if (record_bytes == 0) fail(file, "data records hold no samples (all signals have 0 samples)");
  if (file_size < f.header_bytes) {
    fail(file, "file size " + std::to_string(file_size) + " bytes is smaller than the " +
                   std::to_string(f.header_bytes) + " header bytes it declares (truncated?)");
  }
  const std::uint64_t data_bytes = file_size - f.header_bytes;
  if (f.records == -1) {
    // Record count left open by a writer that did not finish: derive it, but only if whole.
    if (exact && data_bytes % record_bytes != 0) {
      fail(file, "record count is -1 (unknown) and the " + std::to_string(data_bytes) +
                     " data bytes are not a whole number of " + std::to_string(record_bytes) +
                     "-byte records (truncated?)");
    }
    f.records = static_cast<std::int64_t>(data_bytes / record_bytes);
    return;
  }
  if (f.records < 0)
    fail(file, "record count " + std::to_string(f.records) + " (expected >= 0 or -1)");
  // records x record_bytes may not fit in 64 bits (an EDF may declare 99999999 records of
  // terabytes each): compare by division first.
  if (static_cast<std::uint64_t>(f.records) > data_bytes / record_bytes) {
    fail(file, "file size mismatch: header says " + std::to_string(f.header_bytes) +
                   " header bytes + " + std::to_string(f.records) + " records x " +
                   std::to_string(record_bytes) + " bytes = " +
                   number(static_cast<double>(f.header_bytes) +
                          static_cast<double>(f.records) * static_cast<double>(record_bytes)) +
                   " bytes, but the file has " + std::to_string(file_size) +
                   " bytes (truncated, or a damaged number of data records?)");
  }
  const std::uint64_t expected =
      f.header_bytes + static_cast<std::uint64_t>(f.records) * record_bytes;
  if (exact ? file_size != expected : file_size < expected) {
    fail(file, "file size mismatch: header says " + std::to_string(f.header_bytes) +
                   " header bytes + " + std::to_string(f.records) + " records x " +
                   std::to_string(record_bytes) + " bytes = " + std::to_string(expected) +
                   " bytes" + (exact ? "" : " at least") + ", but the file has " +
                   std::to_string(file_size) +
                   " bytes (truncated, or damaged by a text-mode "
                   "CR-LF transfer?)");
  }
}

bool is_annotation_signal(const std::string& label);

// Longest data record accepted, s: EDF writers use 1 s (up to a minute); a day is a damaged field.
constexpr double kMaxRecordDurationS = 86400.0;

void check_signal_count(const std::filesystem::path& file, std::uint64_t ns,
                        const std::string& field_name) {
  if (ns < 1 || ns > kMaxChannels) {
    fail(file, "header field '" + field_name + "' is " + std::to_string(ns) + " (expected 1 .. " +
                   std::to_string(kMaxChannels) + " signals)");
  }
}

void check_record_duration(const std::filesystem::path& file, double duration_s,
                           const std::string& field_name) {
  if (!(duration_s > 0 && duration_s <= kMaxRecordDurationS)) {
    fail(file, "header field '" + field_name + "' is " + number(duration_s) +
                   " s (expected 0 < duration <= " + number(kMaxRecordDurationS) + " s)");
  }
}

// The rate of a data signal is its samples per record over the record duration; annotation
// signals carry text, not samples, and have no rate.
void check_signal_rate(const std::filesystem::path& file, const std::string& signal,
                       std::uint64_t samples_per_record, double record_duration_s) {
  const double rate = static_cast<double>(samples_per_record) / record_duration_s;
  if (!(rate >= kMinSampleRateHz && rate <= kMaxSampleRateHz)) {
    fail(file, signal + "samples per record " + std::to_string(samples_per_record) +
                   " / duration of a data record " + number(record_duration_s) +
                   " s = " + number(rate) + " Hz is not an EEG sample rate (expected " +
                   number(kMinSampleRateHz) + " .. " + number(kMaxSampleRateHz) + " Hz)");
  }
}

// The samples the Recording will hold (and libbiosig allocates once more), bounded before any
// allocation so that a header declaring terabytes gives this message and not std::bad_alloc.
void check_recording_values(const std::filesystem::path& file, std::uint64_t records,
                            std::uint64_t values_per_record) {
  if (values_per_record != 0 && records > kMaxRecordingValues / values_per_record) {
    fail(file, std::to_string(records) + " records x " + std::to_string(values_per_record) +
                   " samples per record are more than the " + std::to_string(kMaxRecordingValues) +
                   " values a recording may hold in memory (split the file)");
  }
}

HeaderFacts validate_edf_bdf(const std::filesystem::path& file, Format format,
                             std::uint64_t file_size) {
  std::vector<char> h = read_prefix(file, 256);
  if (h.size() < 256) {
    fail(file, std::string(format_name(format)) + " fixed header needs 256 bytes, file has " +
                   std::to_string(h.size()));
  }
  HeaderFacts f;
  f.format = format;
  if (field(h, 192, 5) == "EDF+D" || field(h, 192, 5) == "BDF+D") {
    fail(file, field(h, 192, 5) +
                   " (discontinuous recording) is not supported: its data records "
                   "are not contiguous in time");
  }
  const std::int64_t header_bytes = ascii_int(file, h, 184, 8, "number of header bytes");
  f.records = ascii_int(file, h, 236, 8, "number of data records");
  f.record_duration_s = ascii_double(file, h, 244, 8, "duration of a data record");
  const std::int64_t ns = ascii_int(file, h, 252, 4, "number of signals");
  if (ns <= 0) fail(file, "number of signals is " + std::to_string(ns) + " (expected > 0)");
  check_signal_count(file, static_cast<std::uint64_t>(ns), "number of signals");
  check_record_duration(file, f.record_duration_s, "duration of a data record");
  if (header_bytes != 256 * (ns + 1)) {
    fail(file, "header bytes field says " + std::to_string(header_bytes) + ", but " +
                   std::to_string(ns) + " signals need 256 x (1 + " + std::to_string(ns) +
                   ") = " + std::to_string(256 * (ns + 1)));
  }
  f.header_bytes = static_cast<std::uint64_t>(header_bytes);
  if (file_size < f.header_bytes) {
    fail(file, "file size " + std::to_string(file_size) + " bytes is smaller than its " +
                   std::to_string(f.header_bytes) + "-byte header (truncated?)");
  }
  h = read_prefix(file, f.header_bytes);
  const auto n = static_cast<std::size_t>(ns);
  std::uint64_t samples_per_record_total = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::string label = field(h, 256 + 16 * i, 16);
    const std::string sig = "signal " + std::to_string(i) + " ('" + label + "') ";
    const std::int64_t spr =
        ascii_int(file, h, 256 + 216 * n + 8 * i, 8, sig + "samples per record");
    if (spr <= 0)
      fail(file, sig + "has " + std::to_string(spr) + " samples per record (expected > 0)");
    const double pmin = ascii_double(file, h, 256 + 104 * n + 8 * i, 8, sig + "physical minimum");
    const double pmax = ascii_double(file, h, 256 + 112 * n + 8 * i, 8, sig + "physical maximum");
    const double dmin = ascii_double(file, h, 256 + 120 * n + 8 * i, 8, sig + "digital minimum");
    const double dmax = ascii_double(file, h, 256 + 128 * n + 8 * i, 8, sig + "digital maximum");
    if (!(dmax > dmin)) {
      fail(file, sig + "digital maximum " + std::to_string(dmax) + " <= digital minimum " +
                     std::to_string(dmin));
    }
    if (pmax == pmin) fail(file, sig + "physical minimum == physical maximum (no scale)");
    const double digital_limit = format == Format::Bdf ? 8388608.0 : 32768.0;
    if (dmin < -digital_limit || dmax > digital_limit - 1) {
      fail(file, sig + "digital range " + number(dmin) + " .. " + number(dmax) + " exceeds the " +
                     (format == Format::Bdf ? "24" : "16") + "-bit samples of " +
                     format_name(format) + " (" + number(-digital_limit) + " .. " +
                     number(digital_limit - 1) + ")");
    }
    if (!is_annotation_signal(label)) {
      check_signal_rate(file, sig, static_cast<std::uint64_t>(spr), f.record_duration_s);
    }
    f.labels.push_back(label);
    f.samples_per_record.push_back(static_cast<std::uint64_t>(spr));
    samples_per_record_total += static_cast<std::uint64_t>(spr);
  }
  const std::uint64_t bytes_per_sample = format == Format::Bdf ? 3 : 2;
  check_data_size(file, f, file_size, samples_per_record_total * bytes_per_sample, true);
  check_recording_values(file, static_cast<std::uint64_t>(f.records), samples_per_record_total);
  return f;
}

template <typename T>
T little_endian(const std::vector<char>& h, std::size_t offset) {
  T v{};
  std::array<unsigned char, sizeof(T)> b{};
  std::memcpy(b.data(), h.data() + offset, sizeof(T));
  std::uint64_t u = 0;
  for (std::size_t i = 0; i < sizeof(T); ++i) u |= static_cast<std::uint64_t>(b[i]) << (8 * i);
  std::memcpy(&v, &u, sizeof(T));
  return v;
}

std::uint64_t gdf_type_bytes(std::uint32_t type) {
  switch (type) {
    case 1:
    case 2:
      return 1;  // int8, uint8
    case 3:
    case 4:
      return 2;  // int16, uint16
    case 5:
    case 6:
    case 16:
      return 4;  // int32, uint32, float32
    case 7:
    case 8:
    case 17:
      return 8;  // int64, uint64, float64
    case 279:
    case 535:
      return 3;  // int24, uint24
    default:
      return 0;
  }
}

HeaderFacts validate_gdf(const std::filesystem::path& file, std::uint64_t file_size) {
  std::vector<char> h = read_prefix(file, 256);
  if (h.size() < 256) {
    fail(file, "GDF fixed header needs 256 bytes, file has " + std::to_string(h.size()));
  }
  const std::string version_text = trim(std::string_view(h.data() + 4, 4));
  char* end = nullptr;
  const double version = std::strtod(version_text.c_str(), &end);
  if (version_text.empty() || end != version_text.c_str() + version_text.size() || version < 1 ||
      version >= 4) {
    fail(file, "GDF version '" + version_text + "' (expected 1.xx, 2.xx or 3.xx)");
  }
  HeaderFacts f;
  f.format = Format::Gdf;
  std::uint64_t ns = 0;
  if (version < 2) {
    const auto len = little_endian<std::int64_t>(h, 184);
    if (len < 256)
      fail(file, "GDF header length " + std::to_string(len) + " bytes (expected >= 256)");
    f.header_bytes = static_cast<std::uint64_t>(len);
    ns = little_endian<std::uint32_t>(h, 252);
  } else {
    f.header_bytes = 256ull * little_endian<std::uint16_t>(h, 184);
    ns = little_endian<std::uint16_t>(h, 252);
  }
  f.records = little_endian<std::int64_t>(h, 236);
  check_signal_count(file, ns, "GDF number of signals");
  // Record duration: a fraction of two uint32 before GDF 2.21, a float64 from 2.21 on.
  if (version < 2.21 - 1e-9) {
    const auto num = little_endian<std::uint32_t>(h, 244);
    const auto den = little_endian<std::uint32_t>(h, 248);
    if (num == 0 || den == 0) {
      fail(file, "GDF record duration " + std::to_string(num) + "/" + std::to_string(den) +
                     " s (expected a positive fraction)");
    }
    f.record_duration_s = static_cast<double>(num) / den;
  } else {
    f.record_duration_s = little_endian<double>(h, 244);
  }
  check_record_duration(file, f.record_duration_s, "GDF duration of a data record");
  if (f.header_bytes < 256 * (ns + 1)) {
    fail(file, "GDF header length " + std::to_string(f.header_bytes) + " bytes is too short for " +
                   std::to_string(ns) + " signals (needs at least " +
                   std::to_string(256 * (ns + 1)) + ")");
  }
  if (file_size < f.header_bytes) {
    fail(file, "file size " + std::to_string(file_size) + " bytes is smaller than its " +
                   std::to_string(f.header_bytes) + "-byte GDF header (truncated?)");
  }
  h = read_prefix(file, 256 * (ns + 1));
  std::uint64_t record_bytes = 0;
  std::uint64_t samples_per_record_total = 0;
  for (std::uint64_t i = 0; i < ns; ++i) {
    const std::string label = trim(std::string_view(h.data() + 256 + 16 * i, 16));
    const auto spr = little_endian<std::uint32_t>(h, 256 + 216 * ns + 4 * i);
    const auto type = little_endian<std::uint32_t>(h, 256 + 220 * ns + 4 * i);
    const std::uint64_t bytes = gdf_type_bytes(type);
    if (bytes == 0) {
      fail(file, "GDF signal " + std::to_string(i) + " ('" + label +
                     "') has unsupported data type " + std::to_string(type));
    }
    const std::string sig = "GDF signal " + std::to_string(i) + " ('" + label + "') ";
    if (spr > 0 && !is_annotation_signal(label)) {
      check_signal_rate(file, sig, spr, f.record_duration_s);
    }
    f.labels.push_back(label);
    f.samples_per_record.push_back(spr);
    // spr < 2^32, bytes <= 8 and ns <= kMaxChannels: the sum cannot overflow 64 bits.
    record_bytes += static_cast<std::uint64_t>(spr) * bytes;
    samples_per_record_total += spr;
  }
  // An event table may follow the data, so the file may be longer than header + data.
  check_data_size(file, f, file_size, record_bytes, false);
  check_recording_values(file, static_cast<std::uint64_t>(f.records), samples_per_record_total);
  return f;
}

// Captures everything written to file descriptor 2 while alive (libbiosig reports problems by
// printing to stderr; our callers should see one clear exception instead).
class StderrCapture {
 public:
  StderrCapture() {
    std::fflush(stderr);
    sink_ = std::tmpfile();
    saved_ = ::dup(2);
    if (sink_ != nullptr && saved_ >= 0) active_ = ::dup2(::fileno(sink_), 2) >= 0;
  }
  StderrCapture(const StderrCapture&) = delete;
  StderrCapture& operator=(const StderrCapture&) = delete;
  ~StderrCapture() {
    restore();
    if (sink_ != nullptr) std::fclose(sink_);
  }
  // Restores stderr and returns what was captured (at most the last `max_chars`).
  std::string finish(std::size_t max_chars = 600) {
    restore();
    std::string text;
    if (sink_ == nullptr) return text;
    std::rewind(sink_);
    char buf[4096];
    std::size_t n = 0;
    while ((n = std::fread(buf, 1, sizeof buf, sink_)) > 0) text.append(buf, n);
    if (text.size() > max_chars) text = "..." + text.substr(text.size() - max_chars);
    return text;
  }

 private:
  void restore() {
    if (saved_ >= 0) {
      std::fflush(stderr);
      if (active_) ::dup2(saved_, 2);
      ::close(saved_);
      saved_ = -1;
      active_ = false;
    }
  }
  std::FILE* sink_ = nullptr;
  int saved_ = -1;
  bool active_ = false;
};

struct HdrDeleter {
  void operator()(HDRTYPE* h) const {
    if (h == nullptr) return;
    if (h->FILE.OPEN != 0) sclose(h);
    destructHDR(h);
  }
};

std::string upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

bool is_annotation_signal(const std::string& label) {
  const std::string u = upper(label);
  return u == "EDF ANNOTATIONS" || u == "BDF ANNOTATIONS";
}

bool is_trigger_signal(const std::string& label) {
  const std::string u = upper(label);
  return u == "STATUS" || u == "TRIGGER" || u == "STI 014" || u == "STI014";
}

std::string event_text(HDRTYPE* hdr, std::size_t i) {
  const std::uint16_t typ = hdr->EVENT.TYP[i];
  if (typ < hdr->EVENT.LenCodeDesc && hdr->EVENT.CodeDesc != nullptr &&
      hdr->EVENT.CodeDesc[typ] != nullptr) {
    return hdr->EVENT.CodeDesc[typ];
  }
  if (const char* d = GetEventDescription(hdr, i); d != nullptr && *d != '\0') return d;
  char buf[32];
  std::snprintf(buf, sizeof buf, "event:0x%04x", static_cast<unsigned>(typ));
  return buf;
}

// The size of a file that exists, is a regular file and is not empty.
std::uint64_t checked_file_size(const std::filesystem::path& file) {
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) fail(file, "does not exist");
  if (!std::filesystem::is_regular_file(file, ec)) fail(file, "is not a regular file");
  const std::uint64_t file_size = std::filesystem::file_size(file, ec);
  if (ec) fail(file, "cannot get its size: " + ec.message());
  if (file_size == 0) fail(file, "is empty (0 bytes)");
  return file_size;
}

// The format of the file's signature (its first bytes).
Format detect_format(const std::filesystem::path& file) {
  const std::vector<char> magic = read_prefix(file, 8);
  if (magic.size() == 8 && std::string_view(magic.data(), 8) == "0       ") return Format::Edf;
  if (magic.size() == 8 && static_cast<unsigned char>(magic[0]) == 0xFF &&
      std::string_view(magic.data() + 1, 7) == "BIOSEMI") {
    return Format::Bdf;
  }
  if (magic.size() >= 4 && std::string_view(magic.data(), 4) == "GDF ") return Format::Gdf;
  fail(file,
       "unknown format: the first bytes are neither an EDF/EDF+ ('0       '), BDF/BDF+ "
       "(0xFF 'BIOSEMI') nor a GDF ('GDF ') signature");
}

using Hdr = std::unique_ptr<HDRTYPE, HdrDeleter>;

// Opens the file with libbiosig (under the caller's lock and stderr capture, which the failure
// message quotes).
Hdr open_with_biosig(const std::filesystem::path& file, Format format, StderrCapture& capture) {
  Hdr hdr(constructHDR(0, 0));
  if (!hdr) fail(file, "libbiosig could not allocate a header");
  hdr->FLAG.UCAL = 0;               // calibrated physical values
  hdr->FLAG.OVERFLOWDETECTION = 0;  // keep clipped values rather than turning them into NaN
  hdr->FLAG.ROW_BASED_CHANNELS = 0;
  HDRTYPE* opened = sopen(file.c_str(), "r", hdr.get());
  if (opened != hdr.get()) hdr.reset(opened);
  if (!hdr || hdr->AS.B4C_ERRNUM != B4C_NO_ERROR || hdr->FILE.OPEN == 0) {
    const std::string msg = hdr && hdr->AS.B4C_ERRMSG ? hdr->AS.B4C_ERRMSG : "";
    const std::string noise = capture.finish();
    fail(file, "libbiosig cannot open it as " + std::string(format_name(format)) +
                   (msg.empty() ? "" : ": " + msg) + (noise.empty() ? "" : " [" + noise + "]"));
  }
  return hdr;
}

// The channels a Recording is made of, at one rate: the data channels and the first trigger
// channel.
struct ChannelSelection {
  std::vector<std::size_t> data_channels;
  std::optional<std::size_t> trigger_channel;
  std::uint32_t spr = 0;  // samples per record
};

// Select data channels and the trigger channel; annotation signals are read by biosig as events.
// Switches on (OnOff) the selected channels only.
ChannelSelection select_channels(const std::filesystem::path& file, HDRTYPE* hdr) {
  ChannelSelection s;
  std::vector<std::size_t>& data_channels = s.data_channels;
  std::optional<std::size_t>& trigger_channel = s.trigger_channel;
  for (std::size_t k = 0; k < hdr->NS; ++k) {
    CHANNEL_TYPE& ch = hdr->CHANNEL[k];
    const std::string label = trim(ch.Label);
    ch.OnOff = 0;
    if (is_annotation_signal(label)) continue;
    if (is_trigger_signal(label) && !trigger_channel) {
      trigger_channel = k;
    } else {
      data_channels.push_back(k);
    }
  }
  if (data_channels.empty()) fail(file, "holds no data channels (only annotations/triggers)");
  const std::uint32_t spr = hdr->CHANNEL[data_channels.front()].SPR;
  for (std::size_t k : data_channels) {
    if (hdr->CHANNEL[k].SPR != spr) {
      fail(file, "channels have different sampling rates ('" + trim(hdr->CHANNEL[k].Label) +
                     "' has " + std::to_string(hdr->CHANNEL[k].SPR) + " samples per record, '" +
                     trim(hdr->CHANNEL[data_channels.front()].Label) + "' has " +
                     std::to_string(spr) + "); a Recording needs one rate");
    }
  }
  if (trigger_channel && hdr->CHANNEL[*trigger_channel].SPR != spr) {
    fail(file, "trigger channel '" + trim(hdr->CHANNEL[*trigger_channel].Label) + "' has " +
                   std::to_string(hdr->CHANNEL[*trigger_channel].SPR) +
                   " samples per record, the data channels " + std::to_string(spr));
  }
  for (std::size_t k : data_channels) hdr->CHANNEL[k].OnOff = 1;
  if (trigger_channel) hdr->CHANNEL[*trigger_channel].OnOff = 1;
  s.spr = spr;
  return s;
}

// Reads all records of the selected channels (then ends the stderr capture); checks that
// libbiosig agrees with the header on the record count and returns the rows of the sample block.
std::size_t read_records(const std::filesystem::path& file, HDRTYPE* hdr, const HeaderFacts& facts,
                         const ChannelSelection& selected, StderrCapture& capture) {
  if (hdr->NRec != facts.records) {
    fail(file, "libbiosig sees " + std::to_string(hdr->NRec) + " records, the header " +
                   std::to_string(facts.records));
  }
  const std::size_t records = static_cast<std::size_t>(facts.records);
  const std::size_t got = records > 0 ? sread(nullptr, 0, records, hdr) : 0;
  const std::string noise = capture.finish();
  if (got != records || hdr->AS.B4C_ERRNUM != B4C_NO_ERROR) {
    const std::string msg = hdr->AS.B4C_ERRMSG ? hdr->AS.B4C_ERRMSG : "";
    fail(file, "libbiosig read " + std::to_string(got) + " of " + std::to_string(records) +
                   " records" + (msg.empty() ? "" : ": " + msg) +
                   (noise.empty() ? "" : " [" + noise + "]"));
  }
  const std::uint32_t spr = selected.spr;
  const std::size_t n_out = selected.data_channels.size() + (selected.trigger_channel ? 1 : 0);
  const std::size_t rows = records > 0 ? hdr->data.size[0] : 0;
  if (records > 0 && (hdr->data.size[1] != n_out || rows != records * spr)) {
    fail(file, "libbiosig returned " + std::to_string(rows) + " x " +
                   std::to_string(hdr->data.size[1]) + " samples, expected " +
                   std::to_string(records * spr) + " x " + std::to_string(n_out));
  }
  return rows;
}

// Copies the data channels' samples (finite only), labels and units into `rec`, whose sample
// matrix is sized; returns the trigger channel's digital values (empty without one).
std::vector<std::int64_t> copy_channels(const std::filesystem::path& file, HDRTYPE* hdr,
                                        Format format, const ChannelSelection& selected,
                                        std::size_t rows, Recording& rec) {
  const std::optional<std::size_t>& trigger_channel = selected.trigger_channel;
  // biosig returns channel-major blocks (one column per enabled channel, in channel order).
  const double* block = hdr->data.block;
  std::size_t column = 0;
  std::vector<std::int64_t> trigger;
  for (std::size_t k = 0; k < hdr->NS; ++k) {
    const CHANNEL_TYPE& ch = hdr->CHANNEL[k];
    if (ch.OnOff == 0) continue;
    const double* src = block + column * rows;
    if (trigger_channel && k == *trigger_channel) {
      trigger.resize(rows);
      const double cal = ch.Cal != 0 ? ch.Cal : 1.0;
      for (std::size_t i = 0; i < rows; ++i) {
        // Back to the digital value: trigger bits are integers, whatever scale the writer gave.
        const auto digital = static_cast<std::int64_t>(std::llround((src[i] - ch.Off) / cal));
        trigger[i] = format == Format::Bdf ? (digital & 0xFFFF) : digital;
      }
    } else {
      const auto c = static_cast<Eigen::Index>(rec.labels.size());
      for (std::size_t i = 0; i < rows; ++i) {
        if (!std::isfinite(src[i])) {
          fail(file, "channel '" + trim(ch.Label) + "' has a non-finite sample (" +
                         std::to_string(src[i]) + ") at index " + std::to_string(i) +
                         " (t = " + std::to_string(i / rec.sample_rate_hz) + " s)");
        }
        rec.samples(static_cast<Eigen::Index>(i), c) = src[i];
      }
      rec.labels.push_back(trim(ch.Label));
      const char* unit = PhysDim3(ch.PhysDimCode);
      rec.units.push_back(unit != nullptr ? unit : "");
    }
    ++column;
  }
  return trigger;
}

// Trigger channel: one annotation per change to a non-zero value, lasting until the next change.
// A value present from the first sample is the line's resting state, not an event. Returns the
// onsets (sample indices, ascending).
std::vector<std::size_t> add_trigger_annotations(const std::vector<std::int64_t>& trigger,
                                                 Recording& rec) {
  std::vector<std::size_t> trigger_onsets;
  for (std::size_t i = 1; i < trigger.size(); ++i) {
    if (trigger[i] == trigger[i - 1] || trigger[i] == 0) continue;
    std::size_t j = i + 1;
    while (j < trigger.size() && trigger[j] == trigger[i]) ++j;
    rec.annotations.push_back({i / rec.sample_rate_hz, (j - i) / rec.sample_rate_hz,
                               "trigger:" + std::to_string(trigger[i])});
    trigger_onsets.push_back(i);
  }
  return trigger_onsets;
}

// The file's events (EDF+/BDF+ annotations, GDF event table) as annotations, except those
// libbiosig made from a BDF trigger channel that add_trigger_annotations decoded already.
void add_event_annotations(HDRTYPE* hdr, Format format, bool has_trigger_channel,
                           const std::vector<std::int64_t>& trigger,
                           const std::vector<std::size_t>& trigger_onsets, Recording& rec) {
  const double event_rate = hdr->EVENT.SampleRate > 0 ? hdr->EVENT.SampleRate : rec.sample_rate_hz;
  for (std::size_t i = 0; i < hdr->EVENT.N; ++i) {
    const std::uint16_t typ = hdr->EVENT.TYP[i];
    const bool free_text = typ > 0 && typ < hdr->EVENT.LenCodeDesc;
    // libbiosig also turns a BDF Status channel into events; those we decoded ourselves above.
    if (format == Format::Bdf && has_trigger_channel) {
      if (!free_text) continue;
      const auto pos = static_cast<std::size_t>(
          std::llround(hdr->EVENT.POS[i] * rec.sample_rate_hz / event_rate));
      if (std::binary_search(trigger_onsets.begin(), trigger_onsets.end(), pos) &&
          pos < trigger.size() && trigger[pos] == typ) {
        continue;
      }
    }
    const double dur = hdr->EVENT.DUR != nullptr ? hdr->EVENT.DUR[i] / event_rate : 0.0;
    rec.annotations.push_back({hdr->EVENT.POS[i] / event_rate, dur, event_text(hdr, i)});
  }
}

Recording read_checked_recording(const std::filesystem::path& file) {
  const std::uint64_t file_size = checked_file_size(file);
  const Format format = detect_format(file);
  HeaderFacts facts = format == Format::Gdf ? validate_gdf(file, file_size)
                                            : validate_edf_bdf(file, format, file_size);

  static std::mutex biosig_mutex;
  const std::lock_guard<std::mutex> lock(biosig_mutex);
  VERBOSE_LEVEL = 0;
  StderrCapture capture;
  const Hdr hdr = open_with_biosig(file, format, capture);
  const ChannelSelection selected = select_channels(file, hdr.get());
  const std::size_t rows = read_records(file, hdr.get(), facts, selected, capture);

  const std::size_t records = static_cast<std::size_t>(facts.records);
  Recording rec;
  rec.source = file.filename().string();
  rec.sample_rate_hz = selected.spr / facts.record_duration_s;
  rec.samples.resize(static_cast<Eigen::Index>(records * selected.spr),
                     static_cast<Eigen::Index>(selected.data_channels.size()));
  const std::vector<std::int64_t> trigger =
      copy_channels(file, hdr.get(), format, selected, rows, rec);
  const std::vector<std::size_t> trigger_onsets = add_trigger_annotations(trigger, rec);
  add_event_annotations(hdr.get(), format, selected.trigger_channel.has_value(), trigger,
                        trigger_onsets, rec);
  std::stable_sort(rec.annotations.begin(), rec.annotations.end(),
                   [](const Annotation& a, const Annotation& b) { return a.onset_s < b.onset_s; });
  return rec;
}

}  // namespace

Recording read_recording(const std::filesystem::path& file) {
  try {
    return read_checked_recording(file);
  } catch (const std::bad_alloc&) {
    // The header bounds keep a recording under kMaxRecordingValues, but that may still exceed
    // the memory of a small machine.
    fail(file, "out of memory while reading it (the header bounds it to " +
                   std::to_string(kMaxRecordingValues) + " values)");
  }
}

}  // namespace mindstep::eeg
