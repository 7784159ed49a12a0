#include "brain/brain_run.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deque>
#include <memory>
#include <utility>

#include "climb/closed_loop.h"
#include "decoder/online_decoder.h"
#include "decoder/trial_trainer.h"
#include "eeg/live_eeg.h"
#include "eeg/recorded_trial_eeg.h"
#include "source/recorded_user_session.h"

namespace mindstep::brain {

namespace {

// What the user sees of the controller's tick: the fields of its ControllerStatus.
eeg::UserView view_of(const controller::WholeBodyControllerOutput& out, double t) {
  const controller::FsmOutput& f = out.fsm;
  eeg::UserView v;
  v.time = t;
  v.moving = f.moving_surface >= 0;
  v.touching_down = f.phase == controller::FsmPhase::MoveToGoal;
  v.stalled = f.stalled;
  v.done = f.phase == controller::FsmPhase::Done;
  v.plan_state = f.target_state;
  v.waypoint_height = f.waypoint_height;
  v.link_position = f.moving_position;
  return v;
}

// The calibration as the decoder process records it: every sample and cue up to the end marker.
eeg::Recording record_calibration(source::BrainSession& session) {
  eeg::Recording rec;
  rec.source = "calibration";
  rec.sample_rate_hz = session.sample_rate_hz();
  rec.labels = session.description().labels;
  rec.units.assign(rec.labels.size(), "uV");
  rec.samples.resize(static_cast<Eigen::Index>(session.calibration_samples()),
                     static_cast<Eigen::Index>(rec.labels.size()));
  session.generate(rec.samples);
  std::vector<source::SourceEvent> events;
  session.take_events(rec.duration_s() + 1.0, events);
  for (const auto& e : events) rec.annotations.push_back({e.onset_s, e.duration_s, e.label});
  return rec;
}

struct Timed {
  double time;
  int command;
};

// The session after its calibration, and the decoder trained on that calibration.
struct Calibrated {
  std::unique_ptr<source::BrainSession> session;
  decoder::TrialTraining training;
};

// The synthetic subject: its cued calibration streamed and recorded as the decoder process does.
Calibrated calibrate_synthetic(const BrainRunConfig& c, decoder::TrialTrainerConfig tc) {
  eeg::SyntheticEegConfig subject = c.subject;
  subject.erd_depth = c.profile.erd_depth;
  const eeg::CueParadigm paradigm(c.calibration);
  std::vector<source::IntentSegment> cues;
  for (const auto& cue : paradigm.cues())
    cues.push_back({cue.onset_s, cue.onset_s + cue.duration_s, cue.intent, cue.text, true});
  Calibrated out;
  out.session = std::make_unique<source::BrainSession>(
      std::make_unique<eeg::SyntheticLiveEeg>(subject), std::move(cues),
      paradigm.duration_s() + 1.0, eeg::BmiUser(c.goal, c.profile, c.user_seed), c.session);
  tc.epochs.labels.plus_texts = {"left"};
  tc.epochs.labels.minus_texts = {"right"};
  out.training = decoder::train_trial_decoder({record_calibration(*out.session)}, tc);
  return out;
}

// The real subject: trained on its runs as they are (the executed ones train-only, so the CV AUC
// is over imagery trials alone), online from R12's trials in the order the user intends; the
// session has no calibration phase.
Calibrated calibrate_real(const BrainRunConfig& c, decoder::TrialTrainerConfig tc) {
  eeg::SubjectSession runs = eeg::read_subject_session(c.real_eeg->folder, c.real_eeg->subject);
  tc.epochs.labels.plus_texts = {"T1"};  // left fist: up
  tc.epochs.labels.minus_texts = {"T2"};
  Calibrated out;
  out.training = decoder::train_trial_decoder(runs.calibration, tc, runs.train_only);
  out.session = std::make_unique<source::BrainSession>(
      source::online_trials(std::move(runs.online), c.user_seed),
      std::vector<source::IntentSegment>{}, 0.0, eeg::BmiUser(c.goal, c.profile, c.user_seed),
      c.session);
  return out;
}

Calibrated calibrate(const BrainRunConfig& c) {
  decoder::TrialTrainerConfig tc;
  tc.method = c.decoder_method;
  tc.centre_on_rest = c.centre_on_rest;
  tc.covariance_window = c.covariance_window;
  return c.real_eeg ? calibrate_real(c, tc) : calibrate_synthetic(c, tc);
}

}  // namespace

BrainRunResult run_brain(const BrainRunConfig& c) {
  BrainRunResult r;
  Calibrated cal = calibrate(c);
  auto& session = cal.session;
  const decoder::TrialTraining& training = cal.training;
  const double fs = session->sample_rate_hz();
  r.decoder = training.description;
  r.calibration_auc = training.model.calibration_cv_auc;
  if (r.calibration_auc < c.min_calibration_auc) {
    r.steered = false;
    r.detail = "not steered: calibration CV AUC below " + std::to_string(c.min_calibration_auc);
    return r;
  }
  decoder::OnlineDecoderConfig oc;
  oc.hysteresis = c.hysteresis;
  decoder::OnlineDecoder dec(training.model, session->description().labels, fs, oc);

  climb::ClosedLoop loop(c.models_dir, c.scene, c.plan, c.controller);
  const double d = 1.0 / 128;
  const auto status_every = static_cast<std::uint64_t>(std::llround(c.status_period_s * 1000));
  Eigen::MatrixXd chunk(static_cast<Eigen::Index>(std::ceil(d * fs)) + 1,
                        static_cast<Eigen::Index>(session->description().labels.size()));
  std::deque<Timed> commands;
  std::uint64_t j = 0;  // online chunks generated
  double status_time = 0.0, done_at = -1.0, last_p = 0.5;
  const auto trace_every = static_cast<std::uint64_t>(std::llround(c.trace_period_s * 1000));
  for (std::uint64_t k = 0;; ++k) {
    const double t = loop.sim.state().time;
    // The EEG (and with it the decoder) runs up to lead_s ahead of the newest status.
    while (static_cast<double>(j + 1) * d <= status_time + c.lead_s + 1e-12) {
      const auto begin = static_cast<std::uint64_t>(std::floor(j * d * fs + 1e-9));
      const auto end = static_cast<std::uint64_t>(std::floor((j + 1) * d * fs + 1e-9));
      auto block = chunk.topRows(static_cast<Eigen::Index>(end - begin));
      session->generate(block);
      for (const auto& o : dec.process(block, static_cast<double>(begin) / fs).outputs) {
        if (o.valid && o.command != 0) commands.push_back({o.source_time_s, o.command});
        last_p = o.p_plus;
      }
      ++j;
    }
    int command = 0;
    if (!commands.empty() && commands.front().time <= t + 1e-12) {
      command = commands.front().command;
      commands.pop_front();
    }
    const plant::StepStatus status = loop.step(command);
    const controller::FsmOutput& f = loop.out.fsm;
    if (f.command == controller::CommandResult::Applied)
      ++(command > 0 ? r.commands_up : r.commands_down);
    if (f.stall_detected) ++r.stalls;
    if (f.moving_surface >= 0)
      r.max_waypoint_height = std::max(r.max_waypoint_height, f.waypoint_height);
    if (k % status_every == 0) {
      status_time = t;
      session->add_view(t, view_of(loop.out, t));
    }
    r.time = loop.sim.state().time;
    if (trace_every > 0 && k % trace_every == 0) {
      std::printf("t %7.3f  intent %-5s  wanted %6.3f  height %6.3f  p %.2f  up %d down %d\n", t,
                  eeg::to_string(session->user().intent()).c_str(), session->user().wanted_height(),
                  f.waypoint_height, last_p, r.commands_up, r.commands_down);
    }
    if (status == plant::StepStatus::Diverged) {
      r.outcome = climb::ClimbOutcome::Diverged;
      break;
    }
    if (loop.out.balance.lost()) {
      r.outcome = climb::ClimbOutcome::Fell;
      r.detail = controller::describe(loop.out.balance, loop.robot);
      break;
    }
    if (f.phase == controller::FsmPhase::Done && done_at < 0.0) done_at = r.time;
    if (done_at >= 0.0 && r.time >= done_at + c.judge.hold_time) {
      r.detail = climb::final_contact_problems(loop, c.judge);
      r.outcome =
          r.detail.empty() ? climb::ClimbOutcome::Climbed : climb::ClimbOutcome::BadFinalState;
      break;
    }
    if (r.time >= c.time_limit) {
      r.outcome = climb::ClimbOutcome::TimedOut;
      r.detail = std::string(controller::fsm_phase_name(f.phase)) + " of plan state " +
                 std::to_string(f.target_state) + (f.stalled ? ", stalled" : "");
      break;
    }
  }
  r.user = session->report();
  const auto& s = loop.sim.state().robot;
  r.final_state.assign(s.joint_positions.data(),
                       s.joint_positions.data() + s.joint_positions.size());
  for (int i = 0; i < 3; ++i) r.final_state.push_back(s.base_position[i]);
  r.final_state.insert(r.final_state.end(), s.joint_velocities.data(),
                       s.joint_velocities.data() + s.joint_velocities.size());
  return r;
}

namespace {

BrainRunConfig shipped(const std::filesystem::path& models, int seed) {
  BrainRunConfig c;
  c.models_dir = models;
  c.profile = eeg::user_profile("average");
  c.user_seed = static_cast<std::uint64_t>(seed);
  c.subject.sample_rate_hz = 512.0;
  c.subject.seed = static_cast<std::uint64_t>(1000 + seed);
  c.calibration.sessions = 1;
  c.calibration.trials_per_class = 20;
  c.calibration.seed = static_cast<std::uint64_t>(seed);
  // The decoder node's defaults (decoder/node/decoder_config.h).
  c.hysteresis.refractory_s = 0.5;
  c.hysteresis.dwell_s = 0.5;
  return c;
}

}  // namespace

BrainRunConfig figure6_config(const std::filesystem::path& models, int seed) {
  BrainRunConfig c = shipped(models, seed);
  c.scene = "stair";
  c.plan = plans::load_contact_plan(models / "plans/stair.yaml");
  c.goal.kind = eeg::GoalKind::HeightProfile;
  c.goal.plan_state = 2;
  c.goal.profile = {{0.0, 0.10}, {6.0, 0.16}, {18.0, 0.08}, {30.0, 0.14}};
  c.controller.fsm.operator_state = 2;
  c.controller.fsm.operator_after_s = 40.0;
  c.time_limit = 80.0;
  return c;
}

BrainRunConfig figure9_config(const std::filesystem::path& models, int seed) {
  BrainRunConfig c = shipped(models, seed);
  c.scene = "stair_kerb";
  c.plan = plans::load_contact_plan(models / "plans/stair_kerb.yaml");
  c.goal.kind = eeg::GoalKind::ClearObstacle;
  c.time_limit = 60.0;
  return c;
}

}  // namespace mindstep::brain
