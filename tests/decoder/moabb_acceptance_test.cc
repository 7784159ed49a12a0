// Acceptance on real EEG under the MOABB within-session protocol (issue 19): PhysioNet eegmmidb
// S001-S006, imagined left vs right fist (R04/R08/R12), epochs [0, 3] s after the cue at 8-32 Hz,
// 5-fold stratified shuffled CV within each subject with seed 42, score = mean over the folds of
// the ROC AUC within each test fold. Every decoder sees the same trials and folds. The executed-
// movement runs (R03/R07/R11) are calibration data only: they join every training fold and are
// never tested. Figures: tools/moabb-table.py (README, "Decoder on real EEG").
#include <gtest/gtest.h>

#include <atomic>
#include <cstdio>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include "decoder/decoder_registry.h"
#include "decoder/model_selection.h"
#include "decoder/trial_epochs.h"
#include "eeg/eeg_file_reader.h"
#include "support/shared_data.h"

namespace mindstep::decoder {
namespace {

constexpr std::uint64_t kSeed = 42;

struct Subject {
  std::string name;
  TrialCovariances imagined;       ///< R04/R08/R12
  TrialCovariances with_executed;  ///< the same plus R03/R07/R11 as train-only trials
};

std::vector<eeg::Recording> read_runs(const std::string& subject,
                                      const std::vector<std::string>& runs) {
  std::vector<eeg::Recording> recs;
  for (const auto& run : runs) {
    const auto path = test::shared_path("data/eeg/eegmmidb/" + subject + run + ".edf");
    if (path.empty()) return {};
    recs.push_back(eeg::read_recording(path));
  }
  return recs;
}

// Read once for all tests of the binary (reading and filtering is ~1 s per subject).
const std::vector<Subject>& subjects() {
  static const std::vector<Subject> all = [] {
    std::vector<Subject> out;
    for (int s = 1; s <= 6; ++s) {
      char name[8];
      std::snprintf(name, sizeof name, "S%03d", s);
      const auto imagined = read_runs(name, {"R04", "R08", "R12"});
      const auto executed = read_runs(name, {"R03", "R07", "R11"});
      if (imagined.empty() || executed.empty()) return std::vector<Subject>{};
      const EpochSet set = epoch_covariances(imagined, EpochConfig{});
      EpochConfig ec;
      ec.channels = set.channels;
      Subject subj{name, set.trials, set.trials};
      subj.with_executed.append_train_only(epoch_covariances(executed, ec).trials);
      out.push_back(std::move(subj));
    }
    return out;
  }();
  return all;
}

#define REQUIRE_SUBJECTS()                                                \
  MINDSTEP_REQUIRE_SHARED(dir, "data/eeg/eegmmidb/S006R12.edf");          \
  MINDSTEP_REQUIRE_SHARED(dir_executed, "data/eeg/eegmmidb/S006R11.edf"); \
  ASSERT_EQ(subjects().size(), 6u) << "runs R03/R04/R07/R08/R11/R12 of S001-S006 needed"

// Mean AUC of a decoder over the six subjects, printing the per-subject figures. Two subjects at a
// time (the machine's two cores; each subject's folds are independent of the others'), which
// halves the slowest test of the suite when nothing else runs beside it.
double mean_auc(const std::string& decoder, bool with_executed) {
  const auto& all = subjects();
  std::vector<double> auc(all.size(), 0.0);
  std::atomic<std::size_t> next{0};
  const auto worker = [&] {
    const auto proto = make_trial_classifier(decoder);
    for (std::size_t i = next++; i < all.size(); i = next++) {
      const auto& trials = with_executed ? all[i].with_executed : all[i].imagined;
      auc[i] = cross_validate_trials(*proto, trials, 5, kSeed).auc;
    }
  };
  std::thread other(worker);
  worker();
  other.join();
  double sum = 0;
  std::printf("%-15s%s", decoder.c_str(), with_executed ? " (+executed)" : "            ");
  for (std::size_t i = 0; i < all.size(); ++i) {
    std::printf("  %s %.3f", all[i].name.c_str(), auc[i]);
    sum += auc[i];
  }
  const double mean = sum / static_cast<double>(all.size());
  std::printf("  mean %.3f\n", mean);
  std::fflush(stdout);
  return mean;
}

TEST(DecoderMoabb, EveryImageryTrialIsKept) {
  REQUIRE_SUBJECTS();
  for (const auto& s : subjects()) {
    EXPECT_EQ(s.imagined.size(), 45u) << s.name;  // 15 cues per run; none dropped at the end
    EXPECT_EQ(s.with_executed.size(), 90u) << s.name;
  }
}

TEST(DecoderMoabb, ReferencePipelinesReproduceTheBallpark) {
  REQUIRE_SUBJECTS();
  // The figures on these subjects and folds: TS+LR 0.67, CSP+LDA 0.66 (MOABB, 109
  // subjects: 0.673 and 0.658).
  EXPECT_GE(mean_auc("ts-lr", false), 0.65);
  EXPECT_GE(mean_auc("csp-lda", false), 0.58);
}

TEST(DecoderMoabb, ThePaperClassifierDoneRightIsOnParWithCspLda) {
  REQUIRE_SUBJECTS();
  // eq. 4-5 on tangent-space features, lambda by inner CV, calibrated on imagery + executed
  // movement, against CSP + LDA given the same calibration.
  const double paper = mean_auc("paper-tangent", true);
  const double csp = mean_auc("csp-lda", true);
  EXPECT_GE(paper, csp);
  // The literal method stays selectable; it is no better than the reference here.
  EXPECT_LT(mean_auc("paper-literal", true), paper);
}

TEST(DecoderMoabb, SelectedDecoderReachesPointSevenWithNestedCv) {
  REQUIRE_SUBJECTS();
  // The selection cross-validates its candidates inside each outer training fold only.
  EXPECT_GE(mean_auc("selected", true), 0.70);
}

}  // namespace
}  // namespace mindstep::decoder
