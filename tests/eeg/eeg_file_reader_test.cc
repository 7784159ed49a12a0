#include "eeg/eeg_file_reader.h"

#include <biosig.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>
#include <vector>

#include "eeg/montage.h"
#include "support/edf_writer.h"
#include "support/shared_data.h"

namespace mindstep::eeg {
namespace {

namespace fs = std::filesystem;

std::vector<char> slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

double ascii_field(const std::vector<char>& h, std::size_t offset, std::size_t len) {
  return std::stod(std::string(h.data() + offset, len));
}

// A scratch directory for files written by one test, removed afterwards.
class TempDir {
 public:
  TempDir() {
    path_ = fs::temp_directory_path() /
            ("mindstep_eeg_reader_" +
             std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

std::string error_of(const fs::path& p) {
  try {
    (void)read_recording(p);
  } catch (const EegFileError& e) {
    return e.what();
  }
  return "";
}

TEST(EegFileReader, PhysioNetEdfPlusMotorImageryRun) {
  MINDSTEP_REQUIRE_SHARED(file, "data/eeg/eegmmidb/S001R04.edf");
  const Recording rec = read_recording(file);
  EXPECT_EQ(rec.source, "S001R04.edf");
  EXPECT_DOUBLE_EQ(rec.sample_rate_hz, 160.0);
  ASSERT_EQ(rec.labels.size(), 64u);
  ASSERT_EQ(rec.units.size(), 64u);
  EXPECT_EQ(rec.labels[0], "Fc5.");
  EXPECT_EQ(rec.labels[63], "Iz..");
  for (std::size_t i = 0; i < 64; ++i) {
    EXPECT_EQ(canonical_label(rec.labels[i]), physionet64_labels()[i]);
    EXPECT_EQ(rec.units[i], "uV");
  }
  // Record count from the header: 125 one-second records of 160 samples.
  const std::vector<char> header = slurp(file);
  const auto records = static_cast<Eigen::Index>(ascii_field(header, 236, 8));
  EXPECT_EQ(records, 125);
  EXPECT_EQ(rec.samples.rows(), records * 160);
  EXPECT_EQ(rec.samples.cols(), 64);

  int t0 = 0, t1 = 0, t2 = 0;
  std::vector<double> task_onsets;
  for (const Annotation& a : rec.annotations) {
    if (a.text == "T0") ++t0;
    if (a.text == "T1") ++t1;
    if (a.text == "T2") ++t2;
    if (a.text == "T1" || a.text == "T2") {
      task_onsets.push_back(a.onset_s);
      EXPECT_NEAR(a.duration_s, 4.1, 0.05);
    }
    EXPECT_GE(a.onset_s, 0.0);
    EXPECT_LE(a.onset_s, rec.duration_s());
  }
  EXPECT_EQ(t1 + t2, 15);
  EXPECT_GE(t1, 5);
  EXPECT_GE(t2, 5);
  EXPECT_EQ(t0, 15);
  // Trials alternate with ~4.2 s rests: successive task cues ~8.3 s apart.
  for (std::size_t i = 1; i < task_onsets.size(); ++i) {
    EXPECT_NEAR(task_onsets[i] - task_onsets[i - 1], 8.3, 0.3);
  }
  EXPECT_DOUBLE_EQ(rec.annotations.front().onset_s, 0.0);
  // Rest and task periods alternate back to back, ~4.1-4.2 s each.
  for (std::size_t i = 1; i < rec.annotations.size(); ++i) {
    const Annotation& prev = rec.annotations[i - 1];
    EXPECT_NEAR(rec.annotations[i].onset_s - prev.onset_s, 4.15, 0.1) << i;
    EXPECT_NEAR(rec.annotations[i].onset_s, prev.onset_s + prev.duration_s, 1e-9) << i;
    EXPECT_NE(rec.annotations[i].text == "T0", prev.text == "T0") << i;
  }

  for (Eigen::Index c = 0; c < rec.samples.cols(); ++c) {
    const Eigen::VectorXd x = rec.samples.col(c);
    const double sd = std::sqrt((x.array() - x.mean()).square().mean());
    EXPECT_GT(sd, 5.0) << rec.labels[c];
    EXPECT_LT(sd, 200.0) << rec.labels[c];
  }
}

TEST(EegFileReader, EdfRecordZeroMatchesHandDecoding) {
  MINDSTEP_REQUIRE_SHARED(file, "data/eeg/eegmmidb/S001R04.edf");
  const Recording rec = read_recording(file);
  const std::vector<char> raw = slurp(file);
  const auto header_bytes = static_cast<std::size_t>(ascii_field(raw, 184, 8));
  const auto ns = static_cast<std::size_t>(ascii_field(raw, 252, 4));
  ASSERT_EQ(ns, 65u);
  std::size_t offset = header_bytes;  // start of record 0, signals one after another
  for (std::size_t s = 0; s < 64; ++s) {
    const double pmin = ascii_field(raw, 256 + 104 * ns + 8 * s, 8);
    const double pmax = ascii_field(raw, 256 + 112 * ns + 8 * s, 8);
    const double dmin = ascii_field(raw, 256 + 120 * ns + 8 * s, 8);
    const double dmax = ascii_field(raw, 256 + 128 * ns + 8 * s, 8);
    const auto spr = static_cast<std::size_t>(ascii_field(raw, 256 + 216 * ns + 8 * s, 8));
    ASSERT_EQ(spr, 160u);
    const double scale = (pmax - pmin) / (dmax - dmin);
    for (std::size_t i = 0; i < spr; ++i) {
      const auto lo = static_cast<unsigned char>(raw[offset + 2 * i]);
      const auto hi = static_cast<unsigned char>(raw[offset + 2 * i + 1]);
      const auto digital = static_cast<std::int16_t>(static_cast<std::uint16_t>(lo | (hi << 8)));
      const double expected = pmin + (digital - dmin) * scale;
      ASSERT_NEAR(rec.samples(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(s)), expected,
                  1e-9)
          << "signal " << s << " sample " << i;
    }
    offset += 2 * spr;
  }
}

TEST(EegFileReader, RejectsCrLfDamagedCopy) {
  MINDSTEP_REQUIRE_SHARED(file, "data/eeg/fixtures/corrupted_crlf_S001R04.edf");
  const std::string msg = error_of(file);
  EXPECT_NE(msg.find("size mismatch"), std::string::npos) << msg;
  EXPECT_NE(msg.find("2596896"), std::string::npos) << msg;  // expected size
  EXPECT_NE(msg.find(std::to_string(fs::file_size(file))), std::string::npos) << msg;
  EXPECT_NE(msg.find("corrupted_crlf_S001R04.edf"), std::string::npos) << msg;
}

TEST(EegFileReader, RejectsTruncatedCopy) {
  MINDSTEP_REQUIRE_SHARED(file, "data/eeg/eegmmidb/S001R04.edf");
  TempDir dir;
  std::vector<char> bytes = slurp(file);
  bytes.resize(bytes.size() - 1000);
  const fs::path cut = dir.path() / "truncated.edf";
  std::ofstream(cut, std::ios::binary)
      .write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  const std::string msg = error_of(cut);
  EXPECT_NE(msg.find("size mismatch"), std::string::npos) << msg;
  EXPECT_NE(msg.find(std::to_string(bytes.size())), std::string::npos) << msg;

  // Cut inside the header.
  bytes.resize(3000);
  std::ofstream(cut, std::ios::binary | std::ios::trunc)
      .write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  EXPECT_NE(error_of(cut).find("smaller than"), std::string::npos) << error_of(cut);
}

TEST(EegFileReader, RejectsInconsistentHeaderFields) {
  MINDSTEP_REQUIRE_SHARED(file, "data/eeg/eegmmidb/S001R04.edf");
  TempDir dir;
  const std::vector<char> original = slurp(file);
  const fs::path bad = dir.path() / "bad.edf";
  auto write_with = [&](std::size_t offset, const std::string& text) {
    std::vector<char> b = original;
    std::memcpy(b.data() + offset, text.data(), text.size());
    std::ofstream(bad, std::ios::binary | std::ios::trunc)
        .write(b.data(), static_cast<std::streamsize>(b.size()));
  };
  write_with(252, "0   ");  // number of signals
  EXPECT_NE(error_of(bad).find("number of signals is 0"), std::string::npos) << error_of(bad);
  write_with(244, "0       ");  // record duration
  EXPECT_NE(error_of(bad).find("duration of a data record"), std::string::npos) << error_of(bad);
  write_with(184, "16640   ");  // header bytes inconsistent with 65 signals
  EXPECT_NE(error_of(bad).find("header bytes field says 16640"), std::string::npos)
      << error_of(bad);
  write_with(236, "12x     ");  // record count not a number
  EXPECT_NE(error_of(bad).find("'12x'"), std::string::npos) << error_of(bad);
  write_with(236, "124     ");  // one record fewer than the data hold
  EXPECT_NE(error_of(bad).find("size mismatch"), std::string::npos) << error_of(bad);
}

TEST(EegFileReader, RejectsNonEegFiles) {
  TempDir dir;
  const fs::path text = dir.path() / "notes.edf";
  std::ofstream(text) << "this is a text file, not a recording\n";
  EXPECT_NE(error_of(text).find("unknown format"), std::string::npos) << error_of(text);
  const fs::path empty = dir.path() / "empty.bdf";
  std::ofstream{empty};
  EXPECT_NE(error_of(empty).find("empty"), std::string::npos) << error_of(empty);
  EXPECT_NE(error_of(dir.path()).find("not a regular file"), std::string::npos);
  EXPECT_NE(error_of(dir.path() / "missing.edf").find("does not exist"), std::string::npos);
}

TEST(EegFileReader, BioSemiBdfWithStatusChannel) {
  MINDSTEP_REQUIRE_SHARED(file, "data/eeg/fixtures/Newtest17-256.bdf");
  const Recording rec = read_recording(file);
  EXPECT_DOUBLE_EQ(rec.sample_rate_hz, 256.0);
  ASSERT_EQ(rec.labels.size(), 16u);
  EXPECT_EQ(rec.labels[0], "A1");
  EXPECT_EQ(rec.labels[15], "A16");
  for (const std::string& l : rec.labels) EXPECT_NE(l, "Status");
  EXPECT_EQ(rec.samples.rows(), 60 * 256);
  int triggers = 0;
  for (const Annotation& a : rec.annotations) {
    if (a.text.rfind("trigger:", 0) == 0) {
      ++triggers;
      EXPECT_TRUE(a.text == "trigger:254" || a.text == "trigger:255") << a.text;
      EXPECT_GT(a.duration_s, 0.0);
    }
  }
  EXPECT_GT(triggers, 20);

  // Independent decoding of record 1 of channel A3: 24-bit little-endian two's complement, scaled
  // by the header's physical/digital ranges (not 1:1 here, unlike the PhysioNet files).
  const std::vector<char> raw = slurp(file);
  const auto header_bytes = static_cast<std::size_t>(ascii_field(raw, 184, 8));
  const std::size_t ns = 17, s = 2, spr = 256, record = 1;
  const double pmin = ascii_field(raw, 256 + 104 * ns + 8 * s, 8);
  const double pmax = ascii_field(raw, 256 + 112 * ns + 8 * s, 8);
  const double dmin = ascii_field(raw, 256 + 120 * ns + 8 * s, 8);
  const double dmax = ascii_field(raw, 256 + 128 * ns + 8 * s, 8);
  ASSERT_NE((pmax - pmin) / (dmax - dmin), 1.0);
  const std::size_t base = header_bytes + record * ns * spr * 3 + s * spr * 3;
  for (std::size_t i = 0; i < spr; ++i) {
    const auto* b = reinterpret_cast<const unsigned char*>(raw.data() + base + 3 * i);
    std::int32_t d = b[0] | (b[1] << 8) | (b[2] << 16);
    if (d & 0x800000) d -= 0x1000000;
    const double expected = pmin + (d - dmin) * (pmax - pmin) / (dmax - dmin);
    ASSERT_NEAR(rec.samples(static_cast<Eigen::Index>(record * spr + i), 2), expected, 1e-6) << i;
  }
}

// Status values decoded by hand: 24-bit little-endian words of the last signal, low 16 bits.
std::vector<std::pair<std::size_t, int>> hand_decoded_trigger_onsets(const fs::path& file) {
  const std::vector<char> raw = slurp(file);
  const auto header_bytes = static_cast<std::size_t>(ascii_field(raw, 184, 8));
  const auto ns = static_cast<std::size_t>(ascii_field(raw, 252, 4));
  const auto records = static_cast<std::size_t>(ascii_field(raw, 236, 8));
  std::vector<std::size_t> spr(ns);
  std::size_t record_samples = 0;
  for (std::size_t s = 0; s < ns; ++s) {
    spr[s] = static_cast<std::size_t>(ascii_field(raw, 256 + 216 * ns + 8 * s, 8));
    record_samples += spr[s];
  }
  std::vector<int> status;
  for (std::size_t r = 0; r < records; ++r) {
    const std::size_t base =
        header_bytes + r * record_samples * 3 + (record_samples - spr.back()) * 3;
    for (std::size_t i = 0; i < spr.back(); ++i) {
      const auto* b = reinterpret_cast<const unsigned char*>(raw.data() + base + 3 * i);
      status.push_back((b[0] | (b[1] << 8) | (b[2] << 16)) & 0xFFFF);
    }
  }
  std::vector<std::pair<std::size_t, int>> onsets;
  for (std::size_t i = 1; i < status.size(); ++i) {
    if (status[i] != status[i - 1] && status[i] != 0) onsets.emplace_back(i, status[i]);
  }
  return onsets;
}

TEST(EegFileReader, StimChannelTriggersMatchHandDecoding) {
  MINDSTEP_REQUIRE_SHARED(file, "data/eeg/fixtures/test_bdf_stim_channel.bdf");
  const Recording rec = read_recording(file);
  EXPECT_DOUBLE_EQ(rec.sample_rate_hz, 500.0);
  EXPECT_EQ(rec.labels, (std::vector<std::string>{"C3", "C4", "Cz"}));
  EXPECT_EQ(rec.samples.rows(), 5000);
  const auto expected = hand_decoded_trigger_onsets(file);
  ASSERT_EQ(expected.size(), 9u);
  std::vector<Annotation> triggers;
  for (const Annotation& a : rec.annotations) {
    if (a.text.rfind("trigger:", 0) == 0) triggers.push_back(a);
  }
  ASSERT_EQ(triggers.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_NEAR(triggers[i].onset_s, expected[i].first / 500.0, 1e-12);
    EXPECT_EQ(triggers[i].text, "trigger:" + std::to_string(expected[i].second));
  }
  EXPECT_EQ(triggers[0].text, "trigger:4");
}

TEST(EegFileReader, BdfPlusAnnotations) {
  MINDSTEP_REQUIRE_SHARED(file, "data/eeg/fixtures/test_generator_2.bdf");
  const Recording rec = read_recording(file);
  EXPECT_DOUBLE_EQ(rec.sample_rate_hz, 200.0);
  EXPECT_NEAR(rec.duration_s(), 600.0, 1e-9);
  EXPECT_EQ(rec.labels.size(), 11u);  // the "BDF Annotations" signal is not a channel
  for (const std::string& l : rec.labels) EXPECT_NE(l, "BDF Annotations");
  ASSERT_EQ(rec.annotations.size(), 2u);
  EXPECT_EQ(rec.annotations[0].text, "RECORD START");
  EXPECT_DOUBLE_EQ(rec.annotations[0].onset_s, 0.0);
  EXPECT_EQ(rec.annotations[1].text, "REC STOP");
  EXPECT_DOUBLE_EQ(rec.annotations[1].onset_s, 600.0);
  // The generator's "sine 17 Hz" channel: amplitude within its declared +-1000 uV range and a
  // period of 200/17 samples (zero crossings ~34 per second).
  Eigen::Index sine = -1;
  for (std::size_t i = 0; i < rec.labels.size(); ++i) {
    if (rec.labels[i] == "sine 17 Hz") sine = static_cast<Eigen::Index>(i);
  }
  ASSERT_GE(sine, 0);
  int crossings = 0;
  for (Eigen::Index i = 1; i < 2000; ++i) {
    if ((rec.samples(i - 1, sine) < 0) != (rec.samples(i, sine) < 0)) ++crossings;
  }
  EXPECT_NEAR(crossings, 340, 4);
}

// GDF: no shared fixture, so write one with libbiosig's writer (an independent code path from
// the reader's validation) and read it back. Channel k, sample i holds value(k, i).
template <typename Value>
void write_gdf(const fs::path& file, int channels, int records, int spr, std::uint16_t gdf_type,
               Value value) {
  HDRTYPE* hdr = constructHDR(static_cast<unsigned>(channels), 2);
  hdr->TYPE = GDF;
  hdr->VERSION = 3.0;
  hdr->SampleRate = 250;
  hdr->NRec = records;
  hdr->SPR = static_cast<std::uint32_t>(spr);
  hdr->FLAG.UCAL = 0;
  hdr->FLAG.ROW_BASED_CHANNELS = 0;
  const char* labels[] = {"C3", "Cz", "C4"};
  for (int k = 0; k < channels; ++k) {
    CHANNEL_TYPE* c = hdr->CHANNEL + k;
    std::strcpy(c->Label, labels[k % 3]);
    c->OnOff = 1;
    c->SPR = static_cast<std::uint32_t>(spr);
    c->GDFTYP = gdf_type;
    c->PhysMin = -3276.8;
    c->PhysMax = 3276.7;
    c->DigMin = gdf_type == 16 ? -3276.8 : -32768;
    c->DigMax = gdf_type == 16 ? 3276.7 : 32767;
    c->Cal = (c->PhysMax - c->PhysMin) / (c->DigMax - c->DigMin);
    c->Off = c->PhysMin - c->Cal * c->DigMin;
    c->PhysDimCode = PhysDimCode("uV");
  }
  hdr->EVENT.SampleRate = 250;
  hdr->EVENT.N = 2;
  const std::uint16_t types[] = {0x0301, 0x0302};  // GDF codes: class 1 (left), class 2 (right)
  const std::uint32_t positions[] = {50, 200};
  for (int e = 0; e < 2; ++e) {
    hdr->EVENT.TYP[e] = types[e];
    hdr->EVENT.POS[e] = positions[e];
    hdr->EVENT.DUR[e] = 25;
    hdr->EVENT.CHN[e] = 0;
  }
  const int n = records * spr;
  std::vector<double> data(static_cast<std::size_t>(channels * n));
  for (int k = 0; k < channels; ++k) {
    for (int i = 0; i < n; ++i) data[static_cast<std::size_t>(k * n + i)] = value(k, i);
  }
  hdr = sopen(file.c_str(), "w", hdr);
  ASSERT_EQ(hdr->AS.B4C_ERRNUM, B4C_NO_ERROR);
  ASSERT_EQ(swrite(data.data(), static_cast<std::size_t>(records), hdr),
            static_cast<std::size_t>(records));
  sclose(hdr);
  destructHDR(hdr);
}

TEST(EegFileReader, GdfWrittenByBiosigRoundTrips) {
  TempDir dir;
  const fs::path file = dir.path() / "roundtrip.gdf";
  constexpr int kChannels = 3, kRecords = 4, kSpr = 100, kN = kRecords * kSpr;
  auto value = [](int k, int i) { return std::round(100 * std::sin(0.1 * i + k)) / 10.0; };
  write_gdf(file, kChannels, kRecords, kSpr, 3 /* int16 */, value);

  const Recording rec = read_recording(file);
  EXPECT_DOUBLE_EQ(rec.sample_rate_hz, 250.0);
  EXPECT_EQ(rec.labels, (std::vector<std::string>{"C3", "Cz", "C4"}));
  EXPECT_EQ(rec.units[0], "uV");
  ASSERT_EQ(rec.samples.rows(), kN);
  for (int k = 0; k < kChannels; ++k) {
    for (int i = 0; i < kN; ++i) ASSERT_NEAR(rec.samples(i, k), value(k, i), 1e-9);
  }
  ASSERT_EQ(rec.annotations.size(), 2u);
  EXPECT_DOUBLE_EQ(rec.annotations[0].onset_s, 0.2);
  EXPECT_DOUBLE_EQ(rec.annotations[0].duration_s, 0.1);
  EXPECT_DOUBLE_EQ(rec.annotations[1].onset_s, 0.8);
  EXPECT_FALSE(rec.annotations[0].text.empty());

  // Truncate the data section: rejected before libbiosig reads it.
  const auto size = fs::file_size(file);
  fs::resize_file(file, size - 500);
  EXPECT_NE(error_of(file).find("size mismatch"), std::string::npos) << error_of(file);
}

TEST(EegFileReader, RejectsNonFiniteSamples) {
  TempDir dir;
  const fs::path file = dir.path() / "nan.gdf";
  write_gdf(file, 3, 2, 100, 16 /* float32 */, [](int k, int i) {
    return k == 1 && i == 123 ? std::numeric_limits<double>::quiet_NaN() : 1.0;
  });
  const std::string msg = error_of(file);
  EXPECT_NE(msg.find("non-finite"), std::string::npos) << msg;
  EXPECT_NE(msg.find("'Cz'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("index 123"), std::string::npos) << msg;
}

TEST(EegFileReader, RejectsDiscontinuousEdf) {
  MINDSTEP_REQUIRE_SHARED(file, "data/eeg/eegmmidb/S001R04.edf");
  TempDir dir;
  std::vector<char> bytes = slurp(file);
  bytes[196] = 'D';  // "EDF+C" -> "EDF+D"
  const fs::path d = dir.path() / "discontinuous.edf";
  std::ofstream(d, std::ios::binary)
      .write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  EXPECT_NE(error_of(d).find("EDF+D"), std::string::npos) << error_of(d);
}

}  // namespace
}  // namespace mindstep::eeg

namespace mindstep::eeg {
namespace {

// Header values outside the physical bounds (eeg/eeg_limits.h), each found by fuzzing: before
// these checks they became filters of 1e8 taps, terabyte allocations or overflowed size checks.
class EegFileReaderBounds : public ::testing::Test {
 protected:
  std::string error_with(const test::EdfSpec& spec) {
    test::write_file(path_, test::edf_bytes(spec));
    return error_of(path_);
  }
  // One file per test and process: CTest runs the tests of this fixture in parallel processes.
  std::filesystem::path path_ =
      fs::temp_directory_path() /
      ("mindstep_eeg_reader_bounds_" +
       std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" +
       std::to_string(::getpid()) + ".edf");
  void TearDown() override { fs::remove(path_); }
};

TEST_F(EegFileReaderBounds, SelfWrittenEdfReadsBack) {
  test::EdfSpec spec;
  spec.signals = {{"C3", 16}, {"C4", 16}};
  test::write_file(path_, test::edf_bytes(spec));
  const Recording rec = read_recording(path_);
  EXPECT_DOUBLE_EQ(rec.sample_rate_hz, 128.0);  // 16 samples per 0.125-s record
  ASSERT_EQ(rec.samples.rows(), 64);
  ASSERT_EQ(rec.samples.cols(), 2);
  // Digital (100 s + i) % 2000 - 1000 at 0.1 uV per unit (+-3276.8 uV over the int16 range).
  for (Eigen::Index i = 0; i < 64; ++i) {
    EXPECT_NEAR(rec.samples(i, 0), 0.1 * static_cast<double>(i - 1000), 1e-9) << i;
    EXPECT_NEAR(rec.samples(i, 1), 0.1 * static_cast<double>(100 + i - 1000), 1e-9) << i;
  }
}

TEST_F(EegFileReaderBounds, OneSampleAtOneGigahertzIsRejected) {
  // The 514-byte file of the fuzzing report: 1 record of 1 sample lasting 1 ns.
  test::EdfSpec spec;
  spec.signals = {{"C3", 1}};
  spec.records = 1;
  spec.record_duration = "1e-9";
  test::write_file(path_, test::edf_bytes(spec));
  ASSERT_EQ(fs::file_size(path_), 514u);
  const std::string msg = error_of(path_);
  EXPECT_NE(msg.find("signal 0 ('C3') samples per record 1 / duration of a data record 1e-09 s = "
                     "1e+09 Hz is not an EEG sample rate (expected 1 .. 100000 Hz)"),
            std::string::npos)
      << msg;
  EXPECT_NE(msg.find(path_.string()), std::string::npos) << msg;
}

TEST_F(EegFileReaderBounds, RatesAndDurationsOutsideTheBoundsAreRejected) {
  test::EdfSpec spec;
  spec.signals = {{"C3", 160}};
  spec.record_duration = "1e-9";  // 1.6e11 Hz
  EXPECT_NE(error_with(spec).find("= 1.6e+11 Hz is not an EEG sample rate"), std::string::npos)
      << error_with(spec);
  spec.signals = {{"C3", 1}};
  spec.record_duration = "10";  // 0.1 Hz
  EXPECT_NE(error_with(spec).find("= 0.1 Hz is not an EEG sample rate (expected 1 .. 100000 Hz)"),
            std::string::npos)
      << error_with(spec);
  spec.signals = {{"C3", 160}};
  spec.record_duration = "1e8";  // 1.6e-6 Hz, and a record of three years
  EXPECT_NE(error_with(spec).find("header field 'duration of a data record' is 1e+08 s (expected "
                                  "0 < duration <= 86400 s)"),
            std::string::npos)
      << error_with(spec);
  spec.record_duration = "nan";
  EXPECT_NE(error_with(spec).find("'duration of a data record' (bytes 244-251) is 'nan', expected "
                                  "a number"),
            std::string::npos)
      << error_with(spec);
}

TEST_F(EegFileReaderBounds, SignalCountAndDigitalRangeAreBounded) {
  test::EdfSpec spec;
  std::vector<char> bytes = test::edf_bytes(spec);
  test::set_edf_field(bytes, test::kEdfSignalsField, 4, "5000");
  test::set_edf_field(bytes, test::kEdfHeaderBytesField, 8, std::to_string(256 * 5001));
  test::write_file(path_, bytes);
  EXPECT_NE(error_of(path_).find("header field 'number of signals' is 5000 (expected 1 .. 4096 "
                                 "signals)"),
            std::string::npos)
      << error_of(path_);

  spec.signals[0].digital_max = 40000;
  EXPECT_NE(error_with(spec).find("signal 0 ('C3') digital range -32768 .. 40000 exceeds the "
                                  "16-bit samples of EDF (-32768 .. 32767)"),
            std::string::npos)
      << error_with(spec);
}

TEST_F(EegFileReaderBounds, SizeCheckDoesNotOverflow) {
  // 1000 signals x 99999999 samples x 2 bytes x 99999999 records = 2e19 bytes: more than 2^64,
  // so the product wrapped around in the old check. The file is only the 256256-byte header.
  test::EdfSpec spec;
  spec.signals.assign(1000, test::EdfSignal{"C3", 99999999});
  spec.records = 0;
  spec.record_duration = "86400";
  std::vector<char> bytes = test::edf_bytes(spec);
  test::set_edf_field(bytes, test::kEdfRecordsField, 8, "99999999");
  test::write_file(path_, bytes);
  const std::string msg = error_of(path_);
  EXPECT_NE(msg.find("file size mismatch: header says 256256 header bytes + 99999999 records x "
                     "199999998000 bytes = 2e+19 bytes, but the file has 256256 bytes"),
            std::string::npos)
      << msg;
}

TEST_F(EegFileReaderBounds, RecordingTooLargeForMemoryIsRejectedBeforeAllocating) {
  // 5369 one-second records of 100000 samples: 536900000 values, just over the 2^29 bound. The
  // file is sparse (1 GB of holes), so the test costs no disk space.
  test::EdfSpec spec;
  spec.signals = {{"C3", 100000}};
  spec.records = 0;
  spec.record_duration = "1";
  std::vector<char> bytes = test::edf_bytes(spec);
  test::set_edf_field(bytes, test::kEdfRecordsField, 8, "5369");
  test::write_file(path_, bytes);
  fs::resize_file(path_, 512 + 5369ull * 200000);
  const std::string msg = error_of(path_);
  EXPECT_NE(msg.find("5369 records x 100000 samples per record are more than the 536870912 values "
                     "a recording may hold in memory"),
            std::string::npos)
      << msg;
}

}  // namespace
}  // namespace mindstep::eeg
