#include "source/source_config.h"

#include <cmath>

#include "eeg/intent_script.h"
#include "source/recorded_user_session.h"
#include "source/synthetic_backend.h"

namespace mindstep::source {

namespace {

template <typename F>
void checked(const common::ConfigNode& node, F&& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    throw common::ConfigError(node.where() + e.what());
  }
}

/// Calibration (cued) first, then the intent script, then rest until duration_s.
void make_schedule(SourceConfig& c, common::ConfigNode& syn) {
  const SyntheticSchedule& w = c.synthetic;
  double t = 0.0;
  if (w.calibration) {
    std::optional<eeg::CueParadigm> paradigm;
    checked(syn.child("calibration"), [&] { paradigm.emplace(*w.calibration); });
    for (const auto& cue : paradigm->cues()) {
      c.schedule.push_back({cue.onset_s, cue.onset_s + cue.duration_s, cue.intent, cue.text, true});
    }
    t = paradigm->duration_s();
    // Tells a calibrating decoder that the cued part is over.
    c.schedule.push_back({t, t + 1.0, eeg::Intent::Rest, "calibration_end", true});
    t += 1.0;
  }
  if (w.realtime_after_calibration) c.realtime_from_s = t;
  if (!w.script.empty() && !w.script_file.empty()) {
    throw common::ConfigError(syn.where("script") + "give either script or script_file, not both");
  }
  if (!w.script.empty() || !w.script_file.empty()) {
    std::optional<eeg::IntentScript> is;
    checked(syn, [&] {
      is.emplace(w.script_file.empty() ? eeg::IntentScript::parse(w.script, syn.where("script"))
                                       : eeg::IntentScript::load(w.script_file));
    });
    const auto& segs = is->segments();
    for (std::size_t i = 0; i < segs.size(); ++i) {
      const double start = t + segs[i].start_s;
      double end = i + 1 < segs.size() ? t + segs[i + 1].start_s
                                       : (is->end_s() ? t + *is->end_s() : start + 1e9);
      c.schedule.push_back({start, end, segs[i].intent,
                            std::string("intent:") + eeg::to_string(segs[i].intent), true});
    }
    if (is->end_s())
      t += *is->end_s();
    else
      t = 0;  // open-ended script: no natural end
  }
  if (w.duration_s > 0) {
    c.duration_s = w.duration_s;
  } else if (t > 0) {
    c.duration_s = t;
  }
}

// The user backend: its cues come from source.synthetic.calibration (the schedule built above
// is the synthetic backend's and is not used), its profile sets the subject's ERD depth.
void read_user(SourceConfig& c, common::ConfigNode& s) {
  common::ConfigNode u = s.child("user");
  const UserSourceConfig& w = c.user;
  if (w.eeg != "synthetic" && w.eeg != "recorded") {
    throw common::ConfigError(u.where("eeg") + "'" + w.eeg + "': expected synthetic or recorded");
  }
  if (w.goal != "height_profile" && w.goal != "clear_obstacle") {
    throw common::ConfigError(u.where("goal") + "'" + w.goal +
                              "': expected height_profile or clear_obstacle");
  }
  if (w.eeg == "recorded" && w.recorded_folder.empty()) {
    throw common::ConfigError(u.where("recorded_folder") +
                              "the recorded user needs an EEGMMIDB folder");
  }
  if (w.eeg == "recorded" && !is_eegmmidb_subject(w.recorded_subject)) {
    throw common::ConfigError(u.where("recorded_subject") + "'" + w.recorded_subject +
                              "': expected an EEGMMIDB subject, S and three digits (S001)");
  }
  if (w.lead_s > w.visual_latency_s) {
    throw common::ConfigError(u.where("lead_s") + std::to_string(w.lead_s) +
                              ": must be at most visual_latency_s (" +
                              std::to_string(w.visual_latency_s) +
                              "): the user would need a status that has not come yet");
  }
  try {
    eeg::user_profile(w.profile);
  } catch (const std::invalid_argument& e) {
    throw common::ConfigError(u.where("profile") + e.what());
  }
  try {
    make_user_goal(w).validate();
  } catch (const std::invalid_argument& e) {
    throw common::ConfigError(u.where("profile_heights") + e.what());
  }
  c.subject.erd_depth = eeg::user_profile(w.profile).erd_depth;
  c.schedule.clear();
  c.calibration_cues.clear();
  c.calibration_s = 0.0;
  if (c.synthetic.calibration && w.eeg == "synthetic") {
    std::optional<eeg::CueParadigm> paradigm;
    checked(s.child("synthetic").child("calibration"),
            [&] { paradigm.emplace(*c.synthetic.calibration); });
    for (const auto& cue : paradigm->cues()) {
      c.calibration_cues.push_back(
          {cue.onset_s, cue.onset_s + cue.duration_s, cue.intent, cue.text, true});
    }
    c.calibration_s = paradigm->duration_s() + 1.0;  // and 1 s of rest, as the synthetic backend
  }
}

}  // namespace

eeg::UserGoal make_user_goal(const UserSourceConfig& u) {
  eeg::UserGoal g;
  g.kind = u.goal == "clear_obstacle" ? eeg::GoalKind::ClearObstacle : eeg::GoalKind::HeightProfile;
  g.plan_state = u.plan_state;
  g.profile = u.profile_heights;
  g.clear_rise_m = u.clear_rise_m;
  g.max_push_s = u.max_push_s;
  g.hold_start_height = u.hold_start_height;
  return g;
}

eeg::SyntheticEegConfig read_subject(common::ConfigNode s) {
  eeg::SyntheticEegConfig c;
  common::load_fields(s, [&](auto* a) { Serialize(a, c); });
  checked(s, [&] { c.validate(); });
  return c;
}

SourceConfig read_source_config(common::ConfigNode& root) {
  SourceConfig c;
  common::ConfigNode s = root.child("source");
  common::load_fields(s, [&](auto* a) { c.Serialize(a); });
  common::ConfigNode syn = s.child("synthetic");
  checked(syn.child("subject"), [&] { c.subject.validate(); });
  make_schedule(c, syn);
  for (const auto& [k, v] : c.file.class_labels) {
    if (v != "rest" && v != "left" && v != "right") {
      throw common::ConfigError(s.child("file").where("class_labels") + k + ": '" + v +
                                "': expected rest, left or right");
    }
  }
  if (c.backend == "file" && c.file.path.empty()) {
    throw common::ConfigError(s.child("file").where("path") +
                              "the file backend needs a recording path");
  }
  if (c.backend != "synthetic" && c.backend != "file" && c.backend != "user") {
    throw common::ConfigError(s.where("backend") + "'" + c.backend +
                              "': expected synthetic, file or user");
  }
  if (c.pace == Pace::Lockstep && c.backend != "user") {
    throw common::ConfigError(s.where("pace") +
                              "lockstep needs backend user (the simulated user follows the "
                              "robot's clock); other backends stream fast or in real time");
  }
  if (c.backend == "user") read_user(c, s);
  return c;
}

std::string source_config_keys() {
  return common::list_fields("source", [](auto* a) {
    SourceConfig c;
    c.Serialize(a);
  });
}

YAML::Node dump_source_config(const SourceConfig& config) {
  SourceConfig c = config;
  return common::dump_fields(
      [&](auto* a) { a->Section("source", "", [&](auto* s) { c.Serialize(s); }); });
}

std::unique_ptr<EegBackend> make_backend(const SourceConfig& config) {
  if (config.backend == "file") return std::make_unique<FileBackend>(config.file);
  return std::make_unique<SyntheticBackend>(config.subject, config.schedule, config.duration_s);
}

}  // namespace mindstep::source
