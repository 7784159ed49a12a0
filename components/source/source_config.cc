#include "source/source_config.h"

#include <cmath>

#include "eeg/cue_paradigm.h"
#include "eeg/intent_script.h"
#include "source/synthetic_backend.h"

namespace mindstep::source {

namespace {

std::filesystem::path resolve(const common::ConfigNode& node, const std::string& p) {
  std::filesystem::path path(p);
  if (path.is_relative() && !node.file().empty() && node.file().front() != '<' && node.file() != "cli") {
    path = std::filesystem::path(node.file()).parent_path() / path;
  }
  return path;
}

template <typename F>
void checked(const common::ConfigNode& node, F&& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    throw common::ConfigError(node.where() + e.what());
  }
}

}  // namespace

eeg::SyntheticEegConfig read_subject(common::ConfigNode s) {
  eeg::SyntheticEegConfig c;
  s.get("sample_rate_hz", c.sample_rate_hz);
  s.get("labels", c.labels);
  s.get("seed", c.seed);
  s.get("background_sources", c.background_sources);
  s.get("background_uV", c.background_uV);
  s.get("background_spread_rad", c.background_spread_rad);
  s.get("alpha_hz", c.alpha_hz);
  s.get("alpha_uV", c.alpha_uV);
  s.get("mu_hz", c.mu_hz);
  s.get("mu_uV", c.mu_uV);
  s.get("beta_hz", c.beta_hz);
  s.get("beta_uV", c.beta_uV);
  s.get("rhythm_bandwidth_hz", c.rhythm_bandwidth_hz);
  s.get("rhythm_spread_rad", c.rhythm_spread_rad);
  s.get("erd_depth", c.erd_depth);
  s.get("ers_fraction", c.ers_fraction);
  s.get("erd_time_constant_s", c.erd_time_constant_s);
  s.get("sensor_noise_uV", c.sensor_noise_uV);
  s.get("blink_rate_per_min", c.blink_rate_per_min);
  s.get("blink_uV", c.blink_uV);
  s.get("blink_duration_s", c.blink_duration_s);
  s.get("emg_burst_rate_per_min", c.emg_burst_rate_per_min);
  s.get("emg_uV", c.emg_uV);
  s.get("emg_burst_duration_s", c.emg_burst_duration_s);
  s.get("line_noise_uV", c.line_noise_uV);
  s.get("line_hz", c.line_hz);
  s.get("flat_channel", c.flat_channel);
  s.get("popping_channel", c.popping_channel);
  s.get("popping_rate_per_min", c.popping_rate_per_min);
  s.get("popping_uV", c.popping_uV);
  s.get("popping_decay_s", c.popping_decay_s);
  s.finish();
  checked(s, [&] { c.validate(); });
  return c;
}

SourceConfig read_source_config(common::ConfigNode& root) {
  SourceConfig c;
  auto s = root.child("source");
  s.get("stream_id", c.stream_id);
  s.get("backend", c.backend);
  s.get("chunk_duration_s", c.chunk_duration_s);
  std::string pace = "realtime";
  s.get("pace", pace);
  if (pace == "realtime") {
    c.pace = Pace::RealTime;
  } else if (pace == "fast") {
    c.pace = Pace::Fast;
  } else {
    throw common::ConfigError(s.where("pace") + "'" + pace + "': expected realtime or fast");
  }
  s.get("realtime_from_s", c.realtime_from_s);
  s.get("wait_for_readers", c.wait_for_readers);
  s.get("wait_timeout_s", c.wait_timeout_s);
  s.get("exit_at_end", c.exit_at_end);
  if (!(c.chunk_duration_s > 0 && c.chunk_duration_s <= 1.0)) {
    throw common::ConfigError(s.where("chunk_duration_s") + std::to_string(c.chunk_duration_s) +
                              ": expected 0 < chunk_duration_s <= 1 s");
  }
  if (c.wait_for_readers < 0) throw common::ConfigError(s.where("wait_for_readers") + "expected >= 0");

  auto syn = s.child("synthetic");
  c.subject = read_subject(syn.child("subject"));
  // Calibration (cued) first, then the intent script, then rest until duration_s.
  double t = 0.0;
  if (syn.has("calibration")) {
    auto cal = syn.child("calibration");
    eeg::CueParadigmConfig pc;
    cal.get("sessions", pc.sessions);
    cal.get("trials_per_class", pc.trials_per_class);
    cal.get("initial_rest_s", pc.initial_rest_s);
    cal.get("cue_duration_s", pc.cue_duration_s);
    cal.get("rest_duration_s", pc.rest_duration_s);
    cal.get("rest_jitter_s", pc.rest_jitter_s);
    cal.get("inter_session_rest_s", pc.inter_session_rest_s);
    cal.get("seed", pc.seed);
    cal.finish();
    std::optional<eeg::CueParadigm> paradigm;
    checked(cal, [&] { paradigm.emplace(pc); });
    for (const auto& cue : paradigm->cues()) {
      c.schedule.push_back({cue.onset_s, cue.onset_s + cue.duration_s, cue.intent, cue.text, true});
    }
    t = paradigm->duration_s();
    // Tells a calibrating decoder that the cued part is over.
    c.schedule.push_back({t, t + 1.0, eeg::Intent::Rest, "calibration_end", true});
    t += 1.0;
  }
  bool realtime_after_calibration = false;
  syn.get("realtime_after_calibration", realtime_after_calibration);
  if (realtime_after_calibration) c.realtime_from_s = t;
  std::string script;
  syn.get("script", script);
  std::string script_file;
  syn.get("script_file", script_file);
  if (!script.empty() && !script_file.empty()) {
    throw common::ConfigError(syn.where("script") + "give either script or script_file, not both");
  }
  if (!script.empty() || !script_file.empty()) {
    std::optional<eeg::IntentScript> is;
    checked(syn, [&] {
      is.emplace(script_file.empty() ? eeg::IntentScript::parse(script, syn.where("script"))
                                     : eeg::IntentScript::load(resolve(syn, script_file)));
    });
    const auto& segs = is->segments();
    for (std::size_t i = 0; i < segs.size(); ++i) {
      const double start = t + segs[i].start_s;
      double end = i + 1 < segs.size() ? t + segs[i + 1].start_s : (is->end_s() ? t + *is->end_s() : start + 1e9);
      c.schedule.push_back({start, end, segs[i].intent, std::string("intent:") + eeg::to_string(segs[i].intent), true});
    }
    if (is->end_s()) t += *is->end_s();
    else t = 0;  // open-ended script: no natural end
  }
  double duration = 0.0;
  syn.get("duration_s", duration);
  syn.finish();
  if (duration < 0) throw common::ConfigError(syn.where("duration_s") + "expected >= 0 (0: end of the schedule, or endless)");
  if (duration > 0) {
    c.duration_s = duration;
  } else if (t > 0) {
    c.duration_s = t;
  }

  auto f = s.child("file");
  std::string path;
  f.get("path", path);
  if (!path.empty()) c.file.path = resolve(f, path);
  f.get("loop", c.file.loop);
  if (f.has("class_labels")) {
    c.file.class_labels.clear();
    f.get("class_labels", c.file.class_labels);
    for (const auto& [k, v] : c.file.class_labels) {
      if (v != "rest" && v != "left" && v != "right") {
        throw common::ConfigError(f.where("class_labels") + k + ": '" + v + "': expected rest, left or right");
      }
    }
  }
  f.finish();
  if (c.backend == "file" && c.file.path.empty()) {
    throw common::ConfigError(f.where("path") + "the file backend needs a recording path");
  }
  if (c.backend != "synthetic" && c.backend != "file") {
    throw common::ConfigError(s.where("backend") + "'" + c.backend + "': expected synthetic or file");
  }
  s.finish();
  return c;
}

std::unique_ptr<EegBackend> make_backend(const SourceConfig& config) {
  if (config.backend == "file") return std::make_unique<FileBackend>(config.file);
  return std::make_unique<SyntheticBackend>(config.subject, config.schedule, config.duration_s);
}

}  // namespace mindstep::source
