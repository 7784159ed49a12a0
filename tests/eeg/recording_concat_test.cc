// concatenate(): recordings joined with a crossfade. Sample counts and annotation onsets are
// checked against the arithmetic of the parts' lengths done here (seconds, not the rows the
// implementation keeps), rows away from a join against the parts' own rows, and the join
// against a blend of the two; bad inputs name the recordings.
#include "eeg/recording_concat.h"

#include <gtest/gtest.h>

#include "eeg/random.h"

namespace mindstep::eeg {
namespace {

constexpr double kRate = 160.0;

// `seconds` long, a T0/T1/T2 annotation every 4 s from `first_onset_s`, Gaussian samples.
Recording part(const std::string& source, double seconds, std::uint64_t seed,
               double first_onset_s = 0.0) {
  Recording r;
  r.source = source;
  r.sample_rate_hz = kRate;
  r.labels = {"C3", "Cz", "C4"};
  r.units.assign(3, "uV");
  r.samples.resize(static_cast<Eigen::Index>(seconds * kRate), 3);
  Random rng(seed);
  for (Eigen::Index i = 0; i < r.samples.size(); ++i) r.samples.data()[i] = rng.gaussian();
  const char* texts[] = {"T0", "T1", "T2"};
  int k = 0;
  for (double t = first_onset_s; t < seconds; t += 4.0)
    r.annotations.push_back({t, 4.0, texts[k++ % 3]});
  return r;
}

std::string error_of(const std::vector<Recording>& parts, double crossfade_s = 0.1) {
  try {
    concatenate(parts, crossfade_s);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(RecordingConcat, LengthsAndOnsetsFollowThePartsLessOneCrossfadePerJoin) {
  const std::vector<Recording> parts = {part("R04", 125.0, 1), part("R08", 123.5, 2, 0.5),
                                        part("R03", 10.0, 3)};
  const double crossfade_s = 0.1;  // 16 samples at 160 Hz
  const Recording joined = concatenate(parts, crossfade_s);
  // 125 + 123.5 + 10 s of samples, less two crossfades.
  EXPECT_EQ(joined.n_samples(), static_cast<std::size_t>((125.0 + 123.5 + 10.0 - 0.2) * kRate));
  EXPECT_EQ(joined.source, "R04 + R08 + R03");
  EXPECT_EQ(joined.labels, parts[0].labels);
  EXPECT_EQ(joined.sample_rate_hz, kRate);
  // Part i starts at the sum of the earlier parts' durations less i crossfades.
  const double starts[] = {0.0, 125.0 - 0.1, 125.0 + 123.5 - 0.2};
  std::size_t n = 0;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    for (const Annotation& a : parts[i].annotations) {
      ASSERT_LT(n, joined.annotations.size());
      EXPECT_NEAR(joined.annotations[n].onset_s, starts[i] + a.onset_s, 1e-9) << "annotation " << n;
      EXPECT_EQ(joined.annotations[n].text, a.text);
      EXPECT_EQ(joined.annotations[n].duration_s, a.duration_s);
      ++n;
    }
  }
  EXPECT_EQ(n, joined.annotations.size());
  // Away from a join the rows are the parts' own; in it, between the two.
  const auto row = [&](double t) { return static_cast<Eigen::Index>(std::llround(t * kRate)); };
  EXPECT_EQ(joined.samples.row(row(50.0)), parts[0].samples.row(row(50.0)));
  EXPECT_EQ(joined.samples.row(row(starts[1] + 0.1)), parts[1].samples.row(row(0.1)));
  EXPECT_EQ(joined.samples.row(row(starts[2] + 5.0)), parts[2].samples.row(row(5.0)));
  EXPECT_EQ(joined.samples.bottomRows(1), parts[2].samples.bottomRows(1));
  for (Eigen::Index q = 0; q < 16; ++q) {
    const Eigen::Index r = row(starts[1]) + q;
    const double w = 0.5 - 0.5 * std::cos(M_PI * (q + 0.5) / 16.0);
    const Eigen::RowVectorXd expected =
        (1 - w) * parts[0].samples.row(row(125.0) - 16 + q) + w * parts[1].samples.row(q);
    EXPECT_LT((joined.samples.row(r) - expected).cwiseAbs().maxCoeff(), 1e-12) << "row " << q;
  }
}

TEST(RecordingConcat, WithoutCrossfadeThePartsFollowEachOther) {
  const std::vector<Recording> parts = {part("a", 3.0, 1), part("b", 2.0, 2)};
  const Recording joined = concatenate(parts, 0.0);
  ASSERT_EQ(joined.n_samples(), parts[0].n_samples() + parts[1].n_samples());
  EXPECT_EQ(joined.samples.topRows(480), parts[0].samples);
  EXPECT_EQ(joined.samples.bottomRows(320), parts[1].samples);
  EXPECT_DOUBLE_EQ(joined.annotations.back().onset_s, 3.0);  // b's only annotation, at 0 s
}

TEST(RecordingConcat, AnnotationsInTheOverlapStaySorted) {
  // a's last annotation is 0.05 s before its end, inside the 0.1-s overlap with b's first.
  Recording a = part("a", 3.0, 1);
  a.annotations.push_back({2.95, 0.0, "late"});
  const Recording joined = concatenate({a, part("b", 2.0, 2)}, 0.1);
  for (std::size_t i = 1; i < joined.annotations.size(); ++i)
    EXPECT_LE(joined.annotations[i - 1].onset_s, joined.annotations[i].onset_s) << i;
}

TEST(RecordingConcat, BadInputsNameTheRecordings) {
  EXPECT_EQ(error_of({}), "concatenate: no recording given");
  Recording fast = part("fast", 2.0, 2);
  fast.sample_rate_hz = 512.0;
  EXPECT_NE(error_of({part("a", 2.0, 1), fast}).find("fast and a: 512"), std::string::npos)
      << error_of({part("a", 2.0, 1), fast});
  Recording other = part("other", 2.0, 2);
  other.labels[1] = "Pz";
  EXPECT_NE(error_of({part("a", 2.0, 1), other}).find("other and a: different channels"),
            std::string::npos);
  Recording volts = part("volts", 2.0, 2);
  volts.units[0] = "V";
  EXPECT_NE(error_of({part("a", 2.0, 1), volts}).find("different units"), std::string::npos);
  EXPECT_NE(error_of({part("a", 2.0, 1), part("tiny", 0.05, 2)}).find("tiny has 8 samples"),
            std::string::npos);
  EXPECT_NE(error_of({part("a", 2.0, 1)}, -1.0).find("crossfade_s must be >= 0"),
            std::string::npos);
}

}  // namespace
}  // namespace mindstep::eeg
