// RecordedTrialEeg: recorded trials played in the order the user intends. On small synthetic
// recordings whose every sample is unique, the output is checked row by row against the play
// order computed here independently (pure rows, the raised-cosine blends, a trial left off and
// continued); on PhysioNet S002R12 (skipped without ../shared) a Left stretch is made of T1 rows
// only, away from the splices, and the splices make no jump.
#include "eeg/recorded_trial_eeg.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "eeg/eeg_file_reader.h"
#include "eeg/random.h"
#include "support/allocation_counter.h"
#include "support/shared_data.h"

namespace mindstep::eeg {
namespace {

constexpr double kRate = 160.0;

// `trials` segments of `rows` rows each, alternating T1, T2, T0 annotations; samples Gaussian
// (seeded), so no two rows are equal.
Recording synthetic(const std::string& source, int trials, int rows, std::uint64_t seed,
                    int channels = 4) {
  Recording r;
  r.source = source;
  r.sample_rate_hz = kRate;
  for (int c = 0; c < channels; ++c) r.labels.push_back("C" + std::to_string(c + 1));
  r.units.assign(r.labels.size(), "uV");
  r.samples.resize(trials * 3 * rows, channels);
  Random rng(seed);
  for (Eigen::Index i = 0; i < r.samples.size(); ++i) r.samples.data()[i] = 20 * rng.gaussian();
  const char* texts[] = {"T1", "T2", "T0"};
  for (int t = 0; t < trials * 3; ++t) {
    r.annotations.push_back({t * rows / kRate, rows / kRate, texts[t % 3]});
  }
  return r;
}

std::string error_of(const std::vector<Recording>& recs, const RecordedTrialEegConfig& c = {}) {
  try {
    RecordedTrialEeg eeg(recs, c);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no error)";
}

Eigen::MatrixXd take(RecordedTrialEeg& eeg, Intent intent, Eigen::Index rows) {
  eeg.set_intent(intent);
  Eigen::MatrixXd out(rows, static_cast<Eigen::Index>(eeg.labels().size()));
  eeg.generate(out);
  return out;
}

double raised_cosine(double level, double steps) {
  return level >= steps ? 1.0 : 0.5 - 0.5 * std::cos(M_PI * level / steps);
}

TEST(RecordedTrialEeg, BadInputNamesTheFileTheClassAndTheField) {
  const Recording a = synthetic("a.edf", 2, 100, 1);
  Recording b = synthetic("b.edf", 2, 100, 2);
  b.sample_rate_hz = 128;
  const std::string rate = error_of({a, b});
  EXPECT_NE(rate.find("b.edf is sampled at 128"), std::string::npos) << rate;
  EXPECT_NE(rate.find("a.edf at 160"), std::string::npos) << rate;
  b = synthetic("b.edf", 2, 100, 2);
  b.labels[2] = "Cz";
  const std::string labels = error_of({a, b});
  EXPECT_NE(labels.find("b.edf channel 3 is 'Cz', in a.edf it is 'C3'"), std::string::npos)
      << labels;
  Recording no_left = synthetic("n.edf", 2, 100, 3);
  for (auto& an : no_left.annotations) {
    if (an.text == "T1") an.text = "T0";
  }
  const std::string left = error_of({no_left});
  EXPECT_NE(left.find("no left segment (annotation 'T1'"), std::string::npos) << left;
  EXPECT_NE(left.find("n.edf"), std::string::npos) << left;
  RecordedTrialEegConfig c;
  c.crossfade_s = 0;
  EXPECT_NE(error_of({a}, c).find("recorded_trial_eeg.crossfade_s"), std::string::npos);
  c = {};
  c.right_texts = {"T1"};
  EXPECT_NE(error_of({a}, c).find("'T1' is also in"), std::string::npos) << error_of({a}, c);
  EXPECT_NE(error_of({}).find("no recording"), std::string::npos);
}

// The play order of one intent, rebuilt from the pool: segment i starts o_i = o_{i-1} + L - F
// rows after the previous; rows [F, L - F) of a segment are copied, its last F rows blend into
// the next segment's first F with a raised cosine. Checked over three cycles of the pool.
TEST(RecordedTrialEeg, OneIntentPlaysItsPoolCyclicallyWithCrossfades) {
  const Recording rec = synthetic("a.edf", 4, 80, 5);
  RecordedTrialEegConfig cfg;
  cfg.crossfade_s = 8 / kRate;
  RecordedTrialEeg eeg({rec}, cfg);
  const Eigen::Index f = eeg.crossfade_rows(), l = 80;
  ASSERT_EQ(f, 8);
  const auto& pool = eeg.pool(Intent::Left);
  ASSERT_EQ(pool.size(), 4u);
  const Eigen::MatrixXd out = take(eeg, Intent::Left, 3 * 4 * (l - f) + f);
  auto row = [&](std::size_t seg, Eigen::Index p) {
    const auto& s = pool[seg % pool.size()];
    EXPECT_EQ(s.rows, l);
    return Eigen::RowVectorXd(rec.samples.row(s.first_row + p));
  };
  int pure = 0, blended = 0;
  for (std::size_t i = 0; i < 12; ++i) {
    const Eigen::Index o = static_cast<Eigen::Index>(i) * (l - f);
    for (Eigen::Index p = f; p < l - f; ++p) {
      ASSERT_EQ(out.row(o + p), row(i, p)) << "segment " << i << " row " << p;
      ++pure;
    }
    for (Eigen::Index q = 0; q < f; ++q) {
      const double w = raised_cosine(static_cast<double>(q + 1), static_cast<double>(f));
      const Eigen::RowVectorXd expected = (1 - w) * row(i, l - f + q) + w * row(i + 1, q);
      ASSERT_LT((out.row(o + l - f + q) - expected).cwiseAbs().maxCoeff(), 1e-9) << i << " " << q;
      ++blended;
    }
  }
  EXPECT_EQ(pure, 12 * (l - 2 * f));
  EXPECT_EQ(blended, 12 * f);
  EXPECT_EQ(eeg.segments_started(Intent::Left), 13u);
  // Left segments are T1 annotations.
  for (const auto& s : pool) {
    bool t1 = false;
    for (const auto& an : rec.annotations) {
      t1 |= an.text == "T1" && std::llround(an.onset_s * kRate) == s.first_row;
    }
    EXPECT_TRUE(t1) << s.first_row;
  }
}

// A trial left off continues where it was: Left for 30 rows, Right for 40, Left again. The left
// stream advanced during its own fade-out (F - 1 rows), then rests; when it is back at full
// weight, row j after the switch is row 30 + F - 1 + j of the same trial.
TEST(RecordedTrialEeg, ATrialLeftOffIsContinued) {
  const Recording rec = synthetic("a.edf", 3, 120, 6);
  RecordedTrialEegConfig cfg;
  cfg.crossfade_s = 0.05;  // 8 rows
  RecordedTrialEeg eeg({rec}, cfg);
  const Eigen::Index f = eeg.crossfade_rows();
  take(eeg, Intent::Left, 30);
  const Eigen::MatrixXd right = take(eeg, Intent::Right, 40);
  const Eigen::MatrixXd left = take(eeg, Intent::Left, 20);
  const auto& l0 = eeg.pool(Intent::Left)[0];
  const auto& r0 = eeg.pool(Intent::Right)[0];
  for (Eigen::Index j = f - 1; j < 20; ++j) {
    EXPECT_EQ(left.row(j), rec.samples.row(l0.first_row + 30 + f - 1 + j)) << j;
  }
  // The right stream started its first trial at the switch and was pure from row F - 1 on.
  for (Eigen::Index j = f - 1; j < 40; ++j) {
    EXPECT_EQ(right.row(j), rec.samples.row(r0.first_row + j)) << j;
  }
  EXPECT_EQ(eeg.segments_started(Intent::Left), 1u);
  // During a crossfade the weights of the two streams add to 1: row 0 of the switch back.
  const double w = raised_cosine(1, static_cast<double>(f));
  const Eigen::RowVectorXd mix =
      w * rec.samples.row(l0.first_row + 30 + f - 1) + (1 - w) * rec.samples.row(r0.first_row + 40);
  EXPECT_LT((left.row(0) - mix).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(RecordedTrialEeg, TheOrderIsTheSeedsAndGenerateDoesNotAllocate) {
  const Recording rec = synthetic("a.edf", 10, 60, 7);
  RecordedTrialEegConfig c;
  c.seed = 3;
  RecordedTrialEeg a({rec}, c), b({rec}, c);
  c.seed = 4;
  RecordedTrialEeg other({rec}, c);
  auto starts = [](const RecordedTrialEeg& e, Intent i) {
    std::vector<Eigen::Index> s;
    for (const auto& seg : e.pool(i)) s.push_back(seg.first_row);
    return s;
  };
  for (const Intent i : {Intent::Rest, Intent::Left, Intent::Right}) {
    EXPECT_EQ(starts(a, i), starts(b, i));
    EXPECT_EQ(starts(a, i).size(), 10u);
  }
  EXPECT_NE(starts(a, Intent::Left), starts(other, Intent::Left));
  Eigen::MatrixXd out(7, 4);
  long allocations = 0;
  {
    test::AllocationCounter counter;
    for (int k = 0; k < 300; ++k) {
      a.set_intent(static_cast<Intent>(k / 10 % 3));
      a.generate(out);
    }
    allocations = counter.count();
  }
  EXPECT_EQ(allocations, 0);
  // Same seed, same intents: the same samples.
  Eigen::MatrixXd x(50, 4), y(50, 4);
  for (int k = 0; k < 3; ++k) {
    b.set_intent(Intent::Right);
    b.generate(x);
  }
  RecordedTrialEegConfig same;
  same.seed = 3;
  RecordedTrialEeg d({rec}, same);
  for (int k = 0; k < 3; ++k) {
    d.set_intent(Intent::Right);
    d.generate(y);
  }
  EXPECT_EQ(x, y);
}

// --- PhysioNet eegmmidb S002R12 (imagery, left / right fist) -----------------------------

// Key of a row for exact look-up: its first eight channels (EDF samples are quantised, so a
// single channel repeats; eight together do not).
std::vector<double> key(const Eigen::Ref<const Eigen::RowVectorXd>& r) {
  return std::vector<double>(r.data(), r.data() + 8);
}

// 60 s alternating Left and Right, 5 s each, in 1/8-s chunks as the source sends them.
Eigen::MatrixXd alternating(RecordedTrialEeg& eeg, std::vector<Intent>& intent_of_row) {
  const Eigen::Index chunk = 20, per_stretch = 5 * 160;
  Eigen::MatrixXd out(60 * 160, static_cast<Eigen::Index>(eeg.labels().size()));
  for (Eigen::Index r = 0; r < out.rows(); r += chunk) {
    const Intent i = (r / per_stretch) % 2 == 0 ? Intent::Left : Intent::Right;
    eeg.set_intent(i);
    eeg.generate(out.middleRows(r, chunk));
    for (Eigen::Index k = 0; k < chunk; ++k) intent_of_row.push_back(i);
  }
  return out;
}

TEST(RecordedTrialEegS002, LeftStretchesAreT1RowsAwayFromSplices) {
  MINDSTEP_REQUIRE_SHARED(file, "data/eeg/eegmmidb/S002R12.edf");
  const Recording rec = read_recording(file);
  RecordedTrialEeg eeg({rec}, RecordedTrialEegConfig{.seed = 11});
  EXPECT_GE(eeg.pool(Intent::Left).size(), 6u);
  EXPECT_GE(eeg.pool(Intent::Right).size(), 6u);
  std::map<std::vector<double>, char> origin;  // row key -> annotation class of its segment
  for (const auto& an : rec.annotations) {
    const auto first = std::llround(an.onset_s * 160);
    const auto rows = std::llround(an.duration_s * 160);
    for (auto r = first; r < first + rows && r < rec.samples.rows(); ++r) {
      origin.emplace(key(rec.samples.row(r)), an.text[1]);
    }
  }
  std::vector<Intent> intent;
  const Eigen::MatrixXd out = alternating(eeg, intent);
  const Eigen::Index f = eeg.crossfade_rows();
  std::size_t from_own = 0, from_other = 0, blended = 0, longest_blend = 0, run = 0;
  for (Eigen::Index r = 0; r < out.rows(); ++r) {
    const bool after_switch = r % 800 < f;  // the intent's own crossfade
    const auto it = origin.find(key(out.row(r)));
    const char expected = intent[static_cast<std::size_t>(r)] == Intent::Left ? '1' : '2';
    if (it == origin.end()) {
      ++run;
      if (!after_switch) ++blended;
      longest_blend = std::max(longest_blend, run);
      continue;
    }
    run = 0;
    if (after_switch) continue;
    (it->second == expected ? from_own : from_other) += 1;
  }
  EXPECT_EQ(from_other, 0u);
  EXPECT_LE(longest_blend, static_cast<std::size_t>(f));
  // The blends between trials of a stretch: 12 stretches of 5 s over ~4.1-s trials give at most
  // two trial ends per stretch.
  EXPECT_LE(blended, 12u * 2 * static_cast<std::size_t>(f));
  EXPECT_GT(from_own, static_cast<std::size_t>(out.rows()) * 9 / 10);
}

// A splice is no jump. EEG is dominated by slow rhythms, so the step between consecutive samples
// is far smaller than the signal's range, and a hard cut between two trials jumps by the
// difference of two unrelated samples. Criterion, channel by channel: a step larger than the
// 99.5th percentile of the recording's own steps (0.5 % of the samples by definition). Measured
// (seed 11): 0.7 % of the steps at the crossfades (every row of a blend), 4.4 % at hard cuts of
// the same trials, so the check tells a splice from a cut.
TEST(RecordedTrialEegS002, SplicesMakeNoJump) {
  MINDSTEP_REQUIRE_SHARED(file, "data/eeg/eegmmidb/S002R12.edf");
  const Recording rec = read_recording(file);
  RecordedTrialEeg eeg({rec}, RecordedTrialEegConfig{.seed = 11});
  std::set<std::vector<double>> recorded;
  for (Eigen::Index r = 0; r < rec.samples.rows(); ++r) recorded.insert(key(rec.samples.row(r)));
  const Eigen::Index ch = rec.samples.cols();
  Eigen::RowVectorXd limit(ch);
  for (Eigen::Index c = 0; c < ch; ++c) {
    std::vector<double> steps;
    for (Eigen::Index r = 1; r < rec.samples.rows(); ++r) {
      steps.push_back(std::abs(rec.samples(r, c) - rec.samples(r - 1, c)));
    }
    std::sort(steps.begin(), steps.end());
    limit(c) = steps[steps.size() * 995 / 1000];
  }
  // Share of the channels whose step into row r exceeds the limit, over the given rows.
  auto exceeding = [&](const Eigen::MatrixXd& x, const std::vector<Eigen::Index>& rows) {
    double n = 0;
    for (const Eigen::Index r : rows) {
      n += static_cast<double>(
          ((x.row(r) - x.row(r - 1)).cwiseAbs().array() > limit.array()).count());
    }
    return n / static_cast<double>(rows.size() * static_cast<std::size_t>(ch));
  };
  std::vector<Intent> intent;
  const Eigen::MatrixXd out = alternating(eeg, intent);
  std::vector<Eigen::Index> blend_rows;  // rows (and the one after) that are not recorded rows
  for (Eigen::Index r = 1; r + 1 < out.rows(); ++r) {
    if (!recorded.count(key(out.row(r)))) {
      blend_rows.push_back(r);
      if (recorded.count(key(out.row(r + 1)))) blend_rows.push_back(r + 1);
    }
  }
  // The same material cut hard: whole T1 and T2 trials of the pools, alternating, end to end.
  Eigen::MatrixXd hard(out.rows(), ch);
  std::vector<Eigen::Index> cuts;
  const auto& left = eeg.pool(Intent::Left);
  const auto& right = eeg.pool(Intent::Right);
  Eigen::Index r = 0;
  for (std::size_t k = 0; r < hard.rows(); ++k) {
    const auto& s = k % 2 == 0 ? left[k / 2 % left.size()] : right[k / 2 % right.size()];
    const Eigen::Index n = std::min<Eigen::Index>(s.rows, hard.rows() - r);
    hard.middleRows(r, n) = rec.samples.middleRows(s.first_row, n);
    if (r > 0) cuts.push_back(r);
    r += n;
  }
  ASSERT_GT(blend_rows.size(), 12u * static_cast<std::size_t>(eeg.crossfade_rows()));
  const double at_blends = exceeding(out, blend_rows), at_cuts = exceeding(hard, cuts);
  RecordProperty("exceeding_at_blends_percent", static_cast<int>(at_blends * 100));
  RecordProperty("exceeding_at_cuts_percent", static_cast<int>(at_cuts * 100));
  EXPECT_LT(at_blends, 0.015) << "at blends " << at_blends << ", at hard cuts " << at_cuts;
  EXPECT_GT(at_cuts, 3 * at_blends) << "at blends " << at_blends << ", at hard cuts " << at_cuts;
}

}  // namespace
}  // namespace mindstep::eeg
