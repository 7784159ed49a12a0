// The real-EEG user (issue 20's acceptance): the brain in the loop in one process (tools/brain)
// with PhysioNet eegmmidb subjects S001-S006 in place of the synthetic subject. The decoder is
// trained on each subject's calibration runs (R04/R08, executed R03/R07/R11 train-only); online,
// the simulated user's "up" and rest play that subject's unseen R12 trials, so the subject's own
// decoding errors reach the way-point. Figure 9 on stair_kerb (user seed 1, 120 s simulated; the
// README table ran `mindstep-brain --task figure9 --real-eeg ... --time-limit 180`): every subject
// whose calibration CV AUC is >= 0.75 climbs; the others are reported (their AUC), not run. Prints
// the table. Skips without ../shared (the data are not in the repository). Two runs at a time:
// 81 s wall on the 2-core machine beside the rest of the suite (-j2).
// When written it failed on S004 (CV AUC 0.844, 0 of 5 user seeds climbed in 180 s): its rest
// decoded as "right" (median logit -5.6), so the way-point sat at its 2-cm floor. Since the
// trainer centres the bias on the calibration's rest (decoder/rest_centring.h) it climbs, 5 of 5.
// The acceptance is asserted as the issue states it for every subject but those in
// kKnownFailures (none now), which are asserted to fail still: the day one climbs, this test
// says to take it off the list (and the README's table).

#include <gtest/gtest.h>

#include <atomic>
#include <cstdio>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "brain/brain_run.h"
#include "support/shared_data.h"

namespace mindstep::brain {
namespace {

constexpr double kAucToClimb = 0.75;  // the acceptance threshold

// Subjects above the threshold that do not climb yet (issue 20 would stay open on them).
const std::set<std::string> kKnownFailures{};

struct Row {
  std::string subject;
  BrainRunResult result;
  std::string error;
};

TEST(BrainRealEeg, SubjectsWithACalibrationAucOf075OrMoreClimbTheKerb) {
  MINDSTEP_REQUIRE_SHARED(folder, "data/eeg/eegmmidb");
  std::vector<Row> rows;
  for (const char* s : {"S001", "S002", "S003", "S004", "S005", "S006"})
    rows.push_back({s, {}, {}});
  std::atomic<std::size_t> next{0};
  const auto worker = [&] {
    for (std::size_t i = next++; i < rows.size(); i = next++) {
      BrainRunConfig c = figure9_config(test::source_dir() / "models", 1);
      c.real_eeg = RealEegUser{folder, rows[i].subject};
      c.time_limit = 120.0;                 // the real user is slower than the synthetic one (60 s)
      c.min_calibration_auc = kAucToClimb;  // the others are not judged: their climbs are saved
      try {
        rows[i].result = run_brain(c);
      } catch (const std::exception& e) {
        rows[i].error = e.what();
      }
    }
  };
  std::thread other(worker);  // two runs at a time: the machine's two cores
  worker();
  other.join();

  std::printf(
      "| subject | calibration CV AUC | decoder | Figure 9 (seed 1) | up / down | stalls |\n");
  std::printf("| --- | --- | --- | --- | --- | --- |\n");
  for (const Row& row : rows) {
    const BrainRunResult& r = row.result;
    std::string decoder = r.decoder.substr(0, r.decoder.find(' '));
    if (!decoder.empty() && decoder.back() == ':') decoder.pop_back();
    if (!r.steered) {
      std::printf("| %s | %.3f | %s | not run (AUC < %.2f) | | |\n", row.subject.c_str(),
                  r.calibration_auc, decoder.c_str(), kAucToClimb);
      continue;
    }
    std::printf("| %s | %.3f | %s | %s at %.1f s | %d / %d | %d |\n", row.subject.c_str(),
                r.calibration_auc, decoder.c_str(), climb::to_string(r.outcome), r.time,
                r.commands_up, r.commands_down, r.stalls);
  }
  std::fflush(stdout);
  int judged = 0;
  for (const Row& row : rows) {
    ASSERT_TRUE(row.error.empty()) << row.subject << ": " << row.error;
    if (!row.result.steered) continue;
    ++judged;
    if (kKnownFailures.count(row.subject) > 0) {
      EXPECT_NE(row.result.outcome, climb::ClimbOutcome::Climbed)
          << row.subject << " climbs now: take it off kKnownFailures and the README's table";
      continue;
    }
    EXPECT_EQ(row.result.outcome, climb::ClimbOutcome::Climbed)
        << row.subject << " (CV AUC " << row.result.calibration_auc
        << "): " << climb::to_string(row.result.outcome) << " at " << row.result.time << " s "
        << row.result.detail;
    EXPECT_GE(row.result.user.user.pushes, 1) << row.subject << ": the user never saw a stall";
  }
  EXPECT_GE(judged, 1) << "no subject reached CV AUC " << kAucToClimb;
}

}  // namespace
}  // namespace mindstep::brain
