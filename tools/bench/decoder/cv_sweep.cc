// Cross-validation sweep used to choose the decoder's defaults (lambda, N, trial score) on the
// PhysioNet eegmmidb subjects S001-S006, and the full-length synthetic figure.
//   decoder_cv_sweep physionet [R04,R08,R12] [lambda,...] [N,...] [max_iterations] [stride]
//   decoder_cv_sweep synthetic
// Prints tables; the shared data folder is $MINDSTEP_SHARED_DIR or the build's default.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "decoder/evaluation.h"
#include "decoder/online_decoder.h"
#include "decoder/symmetric_features.h"
#include "eeg/eeg_file_reader.h"
#include "eeg/synthetic_eeg.h"

using namespace mindstep;
using namespace mindstep::decoder;

namespace {

std::string shared_dir() {
  const char* env = std::getenv("MINDSTEP_SHARED_DIR");
  return env && *env ? env : MINDSTEP_DEFAULT_SHARED_DIR;
}

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  for (std::string item; std::getline(ss, item, ',');) out.push_back(item);
  return out;
}

int physionet(const std::vector<std::string>& runs, const std::vector<double>& lambdas,
              const std::vector<double>& windows, std::size_t max_iterations, std::size_t stride) {
  TrainerConfig tc;
  tc.solver.max_iterations = max_iterations;
  tc.dataset.sample_stride = stride;
  tc.dataset.epoch_start_s = 0.0;
  tc.dataset.epoch_length_s = 3.0;
  EvaluationConfig ec;
  ec.seed = 2024;
  struct Subject {
    std::vector<PreprocessedSignal> signals;
    std::vector<CalibrationTrial> trials;
    std::vector<std::string> channels;
  };
  std::vector<Subject> subjects;
  for (int s = 1; s <= 6; ++s) {
    char id[8];
    std::snprintf(id, sizeof id, "S%03d", s);
    std::vector<eeg::Recording> recs;
    for (const auto& r : runs) {
      recs.push_back(eeg::read_recording(shared_dir() + "/data/eeg/eegmmidb/" + id + r + ".edf"));
    }
    Subject sub;
    sub.channels = training_channels(recs, tc);
    for (std::size_t i = 0; i < recs.size(); ++i) {
      sub.signals.push_back(preprocess_recording(tc.preprocessing, sub.channels, recs[i]));
      auto t = calibration_trials(recs[i], tc.labels, i);
      sub.trials.insert(sub.trials.end(), t.begin(), t.end());
    }
    subjects.push_back(std::move(sub));
  }
  std::printf(
      "N      lambda   AUC mean-logit  end-logit  epoch-C   (mean over S001-S006; per subject "
      "mean-logit)\n");
  for (const double n : windows) {
    tc.dataset.covariance_window = n;
    std::vector<CovarianceDataset> ds;
    for (const auto& s : subjects)
      ds.push_back(build_dataset(s.signals, s.trials, s.channels, tc.dataset));
    for (const double lambda : lambdas) {
      tc.lambda = lambda;
      double m = 0, e = 0, c = 0, pooled = 0, rank = 0;
      std::string per;
      const auto t0 = std::chrono::steady_clock::now();
      for (std::size_t i = 0; i < subjects.size(); ++i) {
        const auto rep = cross_validate(ds[i], subjects[i].signals, tc, ec);
        m += rep.mean_logit.auc / 6;
        e += rep.end_logit.auc / 6;
        c += rep.epoch_covariance.auc / 6;
        pooled += rep.mean_logit.pooled_auc / 6;
        rank += rep.mean_rank / 6;
        char buf[16];
        std::snprintf(buf, sizeof buf, " %.3f", rep.mean_logit.auc);
        per += buf;
      }
      const double secs =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::printf(
          "%-6g %-8g %.3f           %.3f      %.3f    |%s  pooled %.3f rank %.1f (%.1f s)\n", n,
          lambda, m, e, c, per.c_str(), pooled, rank, secs);
      std::fflush(stdout);
    }
  }
  return 0;
}

eeg::Recording cued_session(eeg::SyntheticEeg& gen, int trials, std::mt19937& rng) {
  eeg::Recording rec;
  rec.source = "synthetic";
  rec.sample_rate_hz = gen.sample_rate_hz();
  rec.labels = gen.montage().labels();
  rec.units.assign(rec.labels.size(), "uV");
  const auto fs = gen.sample_rate_hz();
  const auto rest = static_cast<Eigen::Index>(2 * fs), cue = static_cast<Eigen::Index>(4 * fs);
  rec.samples.resize(trials * (rest + cue), static_cast<Eigen::Index>(gen.n_channels()));
  Eigen::Index row = 0;
  for (int i = 0; i < trials; ++i) {
    gen.set_intent(eeg::Intent::Rest);
    gen.generate(rec.samples.middleRows(row, rest));
    row += rest;
    const bool left = rng() % 2 == 0;
    rec.annotations.push_back({row / fs, 4.0, left ? "left" : "right"});
    gen.set_intent(left ? eeg::Intent::Left : eeg::Intent::Right);
    gen.generate(rec.samples.middleRows(row, cue));
    row += cue;
  }
  return rec;
}

int synthetic() {
  eeg::SyntheticEeg gen(eeg::SyntheticEegConfig{});
  std::mt19937 rng(4);
  std::vector<eeg::Recording> calib;
  for (int s = 0; s < 3; ++s) calib.push_back(cued_session(gen, 50, rng));  // 3 x 5 min
  TrainerConfig tc;
  tc.labels.plus_texts = {"left"};
  tc.labels.minus_texts = {"right"};
  tc.dataset.epoch_start_s = 1.0;
  tc.dataset.epoch_length_s = 3.0;
  const auto t0 = std::chrono::steady_clock::now();
  const DecoderModel model = train(calib, tc);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf(
      "synthetic 3 x 5 min calibration: trained in %.2f s, %zu samples, rank %zu, %zu "
      "iterations, training accuracy %.4f\n",
      secs, model.training.n_samples, model.training.rank, model.training.iterations,
      model.training.training_accuracy);
  const eeg::Recording test = cued_session(gen, 100, rng);
  const auto sig = preprocess_recording(model.preprocessing, model.channels, test);
  const auto ds =
      build_dataset({sig}, calibration_trials(test, tc.labels), model.channels, tc.dataset);
  std::size_t ok = 0;
  std::vector<double> sc;
  std::vector<int> lb;
  for (Eigen::Index i = 0; i < ds.trial_mean_cov.rows(); ++i) {
    const double a =
        model.logit(from_svec(ds.trial_mean_cov.row(i).transpose(), model.channels.size()));
    const int l = ds.trials[static_cast<std::size_t>(i)].trial.label;
    ok += (a > 0) == (l > 0) ? 1 : 0;
    sc.push_back(a);
    lb.push_back(l);
  }
  std::printf("held-out: %zu trials, accuracy %.4f, AUC %.4f\n", ds.trials.size(),
              static_cast<double>(ok) / static_cast<double>(ds.trials.size()), roc_auc(sc, lb));
  // Online over the held-out session: commands per minute and wrong-direction commands.
  OnlineDecoder dec(model, test.labels, test.sample_rate_hz);
  std::size_t cmds = 0, wrong = 0, rest_cmds = 0;
  std::vector<int> expected(static_cast<std::size_t>(test.samples.rows()), 0);
  for (const auto& a : test.annotations) {
    const int want = a.text == "left" ? 1 : -1;
    for (auto i = static_cast<std::size_t>((a.onset_s + 1.0) * 2048);
         i < static_cast<std::size_t>((a.onset_s + 4.0) * 2048); ++i)
      expected[i] = want;
  }
  std::vector<char> in_cue(static_cast<std::size_t>(test.samples.rows()), 0);
  for (const auto& a : test.annotations) {
    for (auto i = static_cast<std::size_t>(a.onset_s * 2048);
         i < static_cast<std::size_t>((a.onset_s + 4.0) * 2048); ++i)
      in_cue[i] = 1;
  }
  for (Eigen::Index r = 0; r + 16 <= test.samples.rows(); r += 16) {
    const auto res = dec.process(test.samples.middleRows(r, 16), r / 2048.0);
    for (const auto& o : res.outputs) {
      if (o.command == 0) continue;
      const auto idx = static_cast<std::size_t>(o.source_time_s * 2048 + 0.5);
      const int e = expected[idx];
      if (e != 0) {
        ++cmds;
        wrong += o.command != e ? 1 : 0;
      } else if (!in_cue[idx]) {
        ++rest_cmds;
      }
    }
  }
  std::printf(
      "online on held-out session: %zu commands in cue windows (1-4 s), %zu wrong "
      "direction, %zu commands during rest\n",
      cmds, wrong, rest_cmds);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string mode = argc > 1 ? argv[1] : "physionet";
  if (mode == "synthetic") return synthetic();
  const auto runs = split(argc > 2 ? argv[2] : "R04,R08,R12");
  std::vector<double> lambdas, windows;
  for (const auto& s : split(argc > 3 ? argv[3] : "14")) lambdas.push_back(std::stod(s));
  for (const auto& s : split(argc > 4 ? argv[4] : "128")) windows.push_back(std::stod(s));
  const std::size_t max_iterations = argc > 5 ? std::stoul(argv[5]) : SolverConfig{}.max_iterations;
  const std::size_t stride = argc > 6 ? std::stoul(argv[6]) : DatasetConfig{}.sample_stride;
  return physionet(runs, lambdas, windows, max_iterations, stride);
}
