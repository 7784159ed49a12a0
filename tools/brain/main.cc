// mindstep-brain: brain-in-the-loop runs in one process, lockstep and deterministic: the simulated
// BMI user is calibrated, the decoder trained, and the user steers the climb through the decoder
// — Figure 6 on the stair (raise, lower, raise the way-point of the first contact-adding step,
// then the operator's next step) or Figure 9 on stair_kerb (imagine "up" when the foot stalls
// against the kerb). Prints, per user seed, the outcome, the commands and how the way-point
// followed what the user wanted.
//   mindstep-brain --task figure6 --seeds 10
//   mindstep-brain --task figure9 --seeds 10 --profile poor
//   mindstep-brain --task figure9 --seeds 5 --real-eeg ../shared/data/eeg/eegmmidb --subject S002
// Exit codes as every mindstep program: 0 when every run climbed (and, for figure6, the
// way-point ended each profile segment within --tolerance), 1 otherwise, 2 bad model files or a
// --real-eeg folder without the subject's runs, 3 bad command line.

#include <CLI/CLI.hpp>
#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "brain/brain_run.h"
#include "common/exit_code.h"
#include "eeg/recorded_trial_eeg.h"
#include "source/recorded_user_session.h"

namespace {

namespace brain = mindstep::brain;
namespace fs = std::filesystem;

struct Args {
  std::string models;
  std::string task = "figure6";
  std::string profile = "average";
  int seeds = 1, first_seed = 1, jobs = 2;
  int sessions = 1, trials_per_class = 20;
  double sample_rate = 512.0;
  std::string method = "selected-online";
  bool no_rest_centre = false;
  double refractory = 0.5;
  double p_thresh = 0.6;
  double dwell = 0.5;
  double anticipation = -1.0;  // < 0: the profile's
  double trace = 0.0;
  bool passive = false;
  double window = 128.0;
  bool rearm = false;
  double tolerance = 0.02;
  double operator_after = 40.0;
  double time_limit = -1.0;  // < 0: the task's
  std::string real_eeg;      // eegmmidb folder: the real-EEG user instead of the synthetic subject
  std::string subject;
};

fs::path models_folder(const Args& args) {
  if (!args.models.empty()) return args.models;
  if (const char* env = std::getenv("MINDSTEP_SOURCE_DIR"); env != nullptr && *env != '\0') {
    return fs::path(env) / "models";
  }
  return "models";
}

brain::BrainRunConfig make_config(const Args& a, const fs::path& models, int seed) {
  brain::BrainRunConfig c = a.task == "figure6" ? brain::figure6_config(models, seed)
                                                : brain::figure9_config(models, seed);
  c.profile = mindstep::eeg::user_profile(a.profile);
  if (a.anticipation >= 0.0) c.profile.anticipation_s = a.anticipation;
  c.subject.sample_rate_hz = a.sample_rate;
  c.calibration.sessions = a.sessions;
  c.calibration.trials_per_class = a.trials_per_class;
  c.decoder_method = a.method;
  c.centre_on_rest = !a.no_rest_centre;
  c.covariance_window = a.window;
  c.trace_period_s = a.trace;
  if (a.passive) c.goal.plan_state = 1000000;  // a step that never comes: the user only rests
  c.hysteresis.refractory_s = a.refractory;
  c.hysteresis.p_thresh = a.p_thresh;
  c.hysteresis.dwell_s = a.dwell;
  c.hysteresis.rearm = a.rearm;
  if (!a.real_eeg.empty()) c.real_eeg = brain::RealEegUser{a.real_eeg, a.subject};
  if (a.task == "figure6") {
    c.controller.fsm.operator_after_s = a.operator_after;
    c.time_limit = a.operator_after + 40.0;
  }
  if (a.time_limit > 0.0) c.time_limit = a.time_limit;
  return c;
}

struct Run {
  int seed = 0;
  brain::BrainRunResult result;
  std::string error;
  bool ok = false;
};

void print_run(const Args& a, const Run& run) {
  const brain::BrainRunResult& r = run.result;
  if (!run.error.empty()) {
    std::printf("seed %d: error: %s\n", run.seed, run.error.c_str());
    return;
  }
  std::printf(
      "seed %d: %s at t = %.2f s%s%s; calibration CV AUC %.3f (%s); commands up %d / down %d, "
      "%d stalls, way-point max %.3f m; imagined up %.1f s, down %.1f s, %d lapses\n",
      run.seed, mindstep::climb::to_string(r.outcome), r.time, r.detail.empty() ? "" : ": ",
      r.detail.c_str(), r.calibration_auc, r.decoder.c_str(), r.commands_up, r.commands_down,
      r.stalls, r.max_waypoint_height, r.user.up_s, r.user.down_s, r.user.user.lapses);
  for (const auto& s : r.user.segments) {
    std::printf("    %6.2f-%6.2f s: wanted %.3f m, reached %.3f m, mean error %.3f m\n", s.start_s,
                s.end_s, s.wanted_m, s.final_m, s.mean_abs_error_m);
  }
  (void)a;
}

int run_all(const Args& a, const fs::path& models) {
  std::vector<Run> runs;
  for (int s = 0; s < a.seeds; ++s) runs.push_back({a.first_seed + s, {}, {}, false});
  std::atomic<std::size_t> next{0};
  std::mutex print;
  const auto worker = [&] {
    for (std::size_t i = next++; i < runs.size(); i = next++) {
      Run& run = runs[i];
      try {
        run.result = brain::run_brain(make_config(a, models, run.seed));
        run.ok = run.result.outcome == mindstep::climb::ClimbOutcome::Climbed &&
                 (a.task != "figure6" || run.result.user.max_final_error_m <= a.tolerance);
      } catch (const std::exception& e) {
        run.error = e.what();
      }
      const std::lock_guard<std::mutex> lock(print);
      print_run(a, run);
    }
  };
  std::vector<std::thread> threads;
  for (int t = 0; t < std::min<int>(a.jobs, static_cast<int>(runs.size())); ++t)
    threads.emplace_back(worker);
  for (std::thread& t : threads) t.join();
  int ok = 0;
  for (const Run& r : runs) ok += r.ok ? 1 : 0;
  std::printf("%s, %s user%s%s: %d of %d runs climbed%s\n", a.task.c_str(), a.profile.c_str(),
              a.subject.empty() ? "" : " on the real EEG of ", a.subject.c_str(), ok, a.seeds,
              a.task == "figure6" ? " with every profile segment reached" : "");
  return ok == a.seeds ? mindstep::common::kExitOk : mindstep::common::kExitRuntime;
}

}  // namespace

int main(int argc, char** argv) {
  namespace common = mindstep::common;
  CLI::App app{
      "Brain-in-the-loop climbs in one process (simulated user, decoder, controller, "
      "plant; lockstep)"};
  Args a;
  app.add_option("--models", a.models, "models folder; default $MINDSTEP_SOURCE_DIR/models");
  app.add_option("--task", a.task, "figure6 (stair, up/down/up) or figure9 (stair_kerb)")
      ->check(CLI::IsMember({"figure6", "figure9"}))
      ->capture_default_str();
  app.add_option("--profile", a.profile, "good, average or poor BCI performer")
      ->check(CLI::IsMember({"good", "average", "poor"}))
      ->capture_default_str();
  app.add_option("--seeds", a.seeds, "runs, user seeds first-seed ...")
      ->check(CLI::Range(1, 10000))
      ->capture_default_str();
  app.add_option("--first-seed", a.first_seed, "first user seed")->capture_default_str();
  app.add_option("--jobs", a.jobs, "runs at a time")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  app.add_option("--sessions", a.sessions, "calibration sessions")
      ->check(CLI::Range(1, 10))
      ->capture_default_str();
  app.add_option("--trials-per-class", a.trials_per_class,
                 "calibration trials per class and session")
      ->check(CLI::Range(5, 200))
      ->capture_default_str();
  app.add_option("--sample-rate", a.sample_rate, "synthetic EEG rate, Hz")
      ->check(CLI::Range(128.0, 4096.0))
      ->capture_default_str();
  app.add_option("--method", a.method, "decoder training method")->capture_default_str();
  app.add_flag("--no-rest-centre", a.no_rest_centre,
               "keep the trained bias (do not centre the logit on the calibration's rest)");
  app.add_option("--refractory", a.refractory, "decoder.hysteresis.refractory_s")
      ->check(CLI::Range(0.0, 10.0))
      ->capture_default_str();
  app.add_flag("--rearm", a.rearm, "decoder.hysteresis.rearm");
  app.add_option("--window", a.window, "N of eq. 6 online (128-Hz steps)")
      ->check(CLI::Range(16.0, 2048.0))
      ->capture_default_str();
  app.add_flag("--passive", a.passive,
               "the user never steers (rests throughout): what the decoder's errors alone do");
  app.add_option("--anticipation", a.anticipation,
                 "the user's anticipation_s (default: the profile's)");
  app.add_option("--trace", a.trace, "print the user, p and the way-point every this many s");
  app.add_option("--dwell", a.dwell, "decoder.hysteresis.dwell_s")->check(CLI::Range(0.0, 60.0));
  app.add_option("--p-thresh", a.p_thresh, "decoder.hysteresis.p_thresh")
      ->check(CLI::Range(0.5, 0.99))
      ->capture_default_str();
  app.add_option("--tolerance", a.tolerance, "figure6: largest final error per segment, m")
      ->capture_default_str();
  app.add_option("--operator-after", a.operator_after, "figure6: operator's next step after, s")
      ->capture_default_str();
  app.add_option("--time-limit", a.time_limit,
                 "simulated s before a run times out (default: figure6 operator-after + 40, "
                 "figure9 60)");
  auto* real = app.add_option("--real-eeg", a.real_eeg,
                              "eegmmidb folder: the real-EEG user (a subject's runs; 160 Hz) "
                              "instead of the synthetic subject");
  app.add_option("--subject", a.subject, "--real-eeg: the subject, e.g. S001")
      ->check([](const std::string& s) {
        return mindstep::source::is_eegmmidb_subject(s)
                   ? std::string()
                   : "'" + s + "': expected S and three digits (S001)";
      })
      ->needs(real);
  real->needs(app.get_option("--subject"));
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return common::usage_exit_code(app.exit(e));
  }
  const fs::path models = models_folder(a);
  if (!fs::exists(models / "hrp2/robot.yaml")) {
    std::cerr << "mindstep-brain: " << (models / "hrp2/robot.yaml").string()
              << ": not found (--models or MINDSTEP_SOURCE_DIR)\n";
    return common::kExitBadInput;
  }
  if (!a.real_eeg.empty()) {
    try {
      mindstep::eeg::subject_session_files(a.real_eeg, a.subject);  // every run there?
    } catch (const std::invalid_argument& e) {
      std::cerr << "mindstep-brain: --real-eeg: " << e.what() << '\n';
      return common::kExitBadInput;
    }
  }
  return run_all(a, models);
}
