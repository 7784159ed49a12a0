#include "source/source_config.h"

#include <cmath>

#include "eeg/intent_script.h"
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

}  // namespace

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
  if (c.backend != "synthetic" && c.backend != "file") {
    throw common::ConfigError(s.where("backend") + "'" + c.backend +
                              "': expected synthetic or file");
  }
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
