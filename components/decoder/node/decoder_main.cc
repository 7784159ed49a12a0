// mindstep-decoder: the motor-imagery decoder process (paper §4). Online (decoder_node.h):
// subscribes an EEG stream, publishes P(k=+1), the logit and the command c_t at 128 Hz. With
// decoder.clock wall, when the EEG source disappears (liveliness lost, or no chunk for
// stale_after_s) it keeps publishing at 128 Hz with c_t = 0 and status NO_INPUT, and resumes
// without a restart when data returns; with clock stream it is driven by the EEG alone.
// Mode calibrate_then_online records a cued calibration from the stream, trains
// (decoder.training.method), saves the model and goes online on the same stream.
// Offline: `train` and `evaluate` on recordings (below).

#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <cstdio>

#include "common/clock.h"
#include "decoder/decoder_model.h"
#include "decoder/evaluation.h"
#include "decoder/moabb_evaluation.h"
#include "decoder/node/decoder_config.h"
#include "decoder/node/decoder_node.h"
#include "decoder/trainer.h"
#include "decoder/trial_trainer.h"
#include "eeg/eeg_file_reader.h"
#include "runtime/component_main.h"
#include "runtime/shutdown.h"

using namespace mindstep;

namespace {

// Offline modes: `train` fits W, b (eq. 4-5) on calibration recordings and saves the model;
// `evaluate` cross-validates the paper's classifier on a recording set. Both use the same
// "decoder.training" settings as the online process.
std::vector<eeg::Recording> read_all(const std::vector<std::string>& files) {
  std::vector<eeg::Recording> out;
  for (const auto& f : files) {
    if (runtime::Shutdown::requested()) decoder::StopCheck::throw_stopped("reading " + f);
    out.push_back(eeg::read_recording(f));
  }
  return out;
}

int train_files(decoder::DecoderNodeConfig& cfg, const std::vector<std::string>& inputs,
                const std::string& output) {
  const auto recs = read_all(inputs);
  const auto t0 = common::monotonic_ns();
  auto model = decoder::train(recs, cfg.trainer);
  model.training.source_files.clear();
  for (const auto& f : inputs)
    model.training.source_files.push_back(std::filesystem::path(f).filename().string());
  decoder::save_model(model, output);
  std::printf(
      "trained on %zu recording(s) in %.2f s: %zu + / %zu - trials, %zu pairs, training accuracy "
      "%.3f, "
      "rank %zu, lambda %g -> %s\n",
      recs.size(), (common::monotonic_ns() - t0) * 1e-9, model.training.n_plus_trials,
      model.training.n_minus_trials, model.training.n_samples, model.training.training_accuracy,
      model.training.rank, model.training.lambda, output.c_str());
  return 0;
}

// `train --method M` (M other than paper): a selectable decoder on fixed epochs (MOABB's 8-32 Hz,
// [0, 3] s), exported to the online model; selected-online says what it chose and its CV AUC.
int train_trial_files(decoder::DecoderNodeConfig& cfg, const std::vector<std::string>& inputs,
                      const std::vector<std::string>& train_only_files, const std::string& method,
                      const std::string& output) {
  const auto recs = read_all(inputs);
  const auto train_only = read_all(train_only_files);
  decoder::TrialTrainerConfig tc;
  tc.method = method;
  tc.covariance_window = cfg.trainer.dataset.covariance_window;
  tc.centre_on_rest = cfg.trainer.centre_on_rest;
  const auto t0 = common::monotonic_ns();
  auto t = decoder::train_trial_decoder(recs, tc, train_only, cfg.trainer.stop);
  for (const auto& f : inputs) {
    t.model.training.source_files.push_back(std::filesystem::path(f).filename().string());
  }
  decoder::save_model(t.model, output);
  std::printf(
      "trained %s on %zu recording(s) (+%zu train-only) in %.2f s: %zu + / %zu - trials; %s -> "
      "%s\n",
      method.c_str(), recs.size(), train_only.size(), (common::monotonic_ns() - t0) * 1e-9,
      t.model.training.n_plus_trials, t.model.training.n_minus_trials, t.description.c_str(),
      output.c_str());
  return 0;
}

int evaluate_files(decoder::DecoderNodeConfig& cfg, const std::vector<std::string>& inputs,
                   std::size_t folds, std::uint64_t seed) {
  const auto recs = read_all(inputs);
  decoder::EvaluationConfig ec;
  ec.folds = folds;
  ec.seed = seed;
  ec.hysteresis = cfg.online.hysteresis;
  const auto data = decoder::prepare_calibration(recs, cfg.trainer);
  if (data.dataset.dropped_trials > 0) {
    std::printf(
        "warning: %zu cue(s) dropped: their epoch runs past the end of the recording (set "
        "decoder.training.epoch_length_s, e.g. 3, or use --protocol moabb)\n",
        data.dataset.dropped_trials);
  }
  const auto r = decoder::cross_validate(data.dataset, data.signals, cfg.trainer, ec);
  std::printf("%zu-fold CV over %zu trials (%zu +, %zu -) of %zu recording(s)\n", folds, r.n_trials,
              r.n_plus, r.n_minus, recs.size());
  std::printf(
      "trial-wise ROC AUC / accuracy: epoch covariance %.3f / %.3f, mean logit %.3f / %.3f, end "
      "logit %.3f / %.3f\n",
      r.epoch_covariance.auc, r.epoch_covariance.accuracy, r.mean_logit.auc, r.mean_logit.accuracy,
      r.end_logit.auc, r.end_logit.accuracy);
  std::printf(
      "(each AUC is the mean over the test folds; the trial-wise figure comparable with MOABB is "
      "the epoch covariance one; --protocol moabb runs the community protocol itself)\n");
  std::printf(
      "sample-wise accuracy %.3f; commands at P_thresh %.2f: %.1f per minute, %zu of %zu in the "
      "wrong direction\n",
      r.sample_accuracy, ec.hysteresis.p_thresh, r.commands_per_minute, r.wrong_direction_commands,
      r.commands);
  return 0;
}

// `evaluate --protocol moabb`: every listed decoder on the same epochs and folds; the figure that
// counts is the AUC (mean over the test folds of the AUC within each fold, as MOABB scores).
int evaluate_moabb_files(const std::vector<std::string>& inputs, std::size_t folds,
                         std::uint64_t seed, const std::vector<std::string>& decoders,
                         const std::vector<std::string>& train_only_files) {
  const auto recs = read_all(inputs);
  const auto train_only = read_all(train_only_files);
  decoder::MoabbConfig mc;
  mc.folds = folds;
  mc.seed = seed;
  if (!decoders.empty()) mc.decoders = decoders;
  decoder::StopCheck stop;
  stop.requested = &runtime::Shutdown::requested;
  const auto r = decoder::evaluate_moabb(recs, mc, stop, train_only);
  std::printf(
      "MOABB within-session: %zu-fold stratified shuffled CV (seed %llu) over %zu trials (%zu +, "
      "%zu -) of %zu recording(s); epochs [%g, %g] s after the cue (+%.3f s filter delay), "
      "%g-%g Hz\n",
      folds, static_cast<unsigned long long>(seed), r.trials, r.plus, r.minus, recs.size(),
      mc.epochs.start_s, mc.epochs.start_s + mc.epochs.length_s, r.delay_s,
      mc.epochs.preprocessing.band.low_hz, mc.epochs.preprocessing.band.high_hz);
  if (r.train_only_trials > 0) {
    std::printf("plus %zu train-only trials from %zu recording(s) in every training fold\n",
                r.train_only_trials, train_only.size());
  }
  if (r.dropped > 0) {
    std::printf("warning: %zu of %zu cues dropped (epoch past the end of the recording)\n",
                r.dropped, r.cues);
  }
  std::printf("decoder          AUC    accuracy  seconds   (AUC = mean of the per-fold ROC AUC)\n");
  for (const auto& d : r.decoders) {
    std::printf("%-15s  %.3f  %.3f     %6.2f\n", d.decoder.c_str(), d.figures.auc,
                d.figures.accuracy, d.seconds);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  struct Offline {
    std::vector<std::string> inputs;
    std::string output;
    std::size_t folds = 5;
    std::uint64_t seed = 1;
    std::string protocol = "paper";
    std::string method = "paper";
    std::vector<std::string> decoders;
    std::vector<std::string> train_only;
    CLI::App* train = nullptr;
    CLI::App* evaluate = nullptr;
  };
  auto off = std::make_shared<Offline>();
  runtime::ComponentMain main{
      "decoder", "Motor-imagery EEG decoder (paper section 4): online, train, evaluate",
      [off](CLI::App& app) {
        off->train = app.add_subcommand(
            "train", "fit W, b (eq. 4-5) on calibration recordings and save the model");
        off->train
            ->fallthrough();  // --config/--set after the subcommand still reach the main options
        off->train->add_option("inputs", off->inputs, "EDF/BDF/GDF recordings with cue annotations")
            ->required()
            ->check(CLI::ExistingFile);
        off->train->add_option("-o,--output", off->output, "model file to write")->required();
        off->train
            ->add_option("--method", off->method,
                         "paper: eq. 4-5 on the decoder.training settings; paper-literal, "
                         "paper-whitened, csp-lda, selected-online: on [0, 3] s epochs at 8-32 Hz")
            ->check(CLI::IsMember(
                {"paper", "paper-literal", "paper-whitened", "csp-lda", "selected-online"}));
        off->train
            ->add_option("--train-only", off->train_only,
                         "with --method other than paper: more calibration recordings (e.g. the "
                         "executed-movement runs)")
            ->check(CLI::ExistingFile);
        off->evaluate =
            app.add_subcommand("evaluate", "cross-validate the classifier on recordings");
        off->evaluate->fallthrough();
        off->evaluate
            ->add_option("inputs", off->inputs, "EDF/BDF/GDF recordings with cue annotations")
            ->required()
            ->check(CLI::ExistingFile);
        off->evaluate->add_option("--folds", off->folds, "number of folds")
            ->check(CLI::Range(2, 100));
        off->evaluate->add_option("--seed", off->seed, "seed of the fold assignment");
        off->evaluate
            ->add_option("--protocol", off->protocol,
                         "paper: the eq. 4 trainer on its own settings (three trial scores); "
                         "moabb: every --decoders entry on fixed epochs, one AUC each")
            ->check(CLI::IsMember({"paper", "moabb"}));
        off->evaluate
            ->add_option("--decoders", off->decoders,
                         "with --protocol moabb: paper-literal, paper-trace, paper-whitened, "
                         "paper-tangent, ts-lr, csp-lda, mdm, selected")
            ->delimiter(',');
        off->evaluate
            ->add_option("--train-only", off->train_only,
                         "with --protocol moabb: recordings whose cued trials join every training "
                         "fold and are never tested (e.g. the executed-movement runs)")
            ->check(CLI::ExistingFile);
      },
      [off](runtime::ComponentContext& ctx) {
        auto cfg = decoder::read_decoder_config(
            ctx.config, /*model_required=*/!(*off->train || *off->evaluate));
        ctx.config.finish();
        cfg.trainer.stop.requested = &runtime::Shutdown::requested;
        if (*off->train && off->method != "paper") {
          return train_trial_files(cfg, off->inputs, off->train_only, off->method, off->output);
        }
        if (*off->train) return train_files(cfg, off->inputs, off->output);
        if (*off->evaluate && off->protocol == "moabb") {
          return evaluate_moabb_files(off->inputs, off->folds, off->seed, off->decoders,
                                      off->train_only);
        }
        if (*off->evaluate) return evaluate_files(cfg, off->inputs, off->folds, off->seed);
        decoder::DecoderNode node(ctx, std::move(cfg));
        return node.run();
      }};
  main.config_keys = decoder::decoder_config_keys;
  main.effective_config = [off](common::ConfigNode& root) {
    return decoder::dump_decoder_config(
        decoder::read_decoder_config(root, !(*off->train || *off->evaluate)));
  };
  return runtime::run_component(main, argc, argv);
}
