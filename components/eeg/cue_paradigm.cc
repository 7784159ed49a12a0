#include "eeg/cue_paradigm.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "eeg/random.h"

namespace mindstep::eeg {
namespace {

[[noreturn]] void bad(const std::string& field, double value, const std::string& expected) {
  std::ostringstream s;
  s << "CueParadigmConfig." << field << " = " << value << " (expected " << expected << ")";
  throw std::invalid_argument(s.str());
}

[[noreturn]] void bad_count(const std::string& field, int value, int max) {
  throw std::invalid_argument("CueParadigmConfig." + field + " = " + std::to_string(value) +
                              " (expected 1 .. " + std::to_string(max) + ")");
}

}  // namespace

void CueParadigmConfig::validate() const {
  // The schedule holds every cue in memory: 99999999 sessions (found by fuzzing) never finished.
  if (sessions < 1 || sessions > kMaxSessions) {
    bad_count("sessions", sessions, kMaxSessions);
  }
  if (trials_per_class < 1 || trials_per_class > kMaxTrialsPerClass) {
    bad_count("trials_per_class", trials_per_class, kMaxTrialsPerClass);
  }
  const auto duration = [](const char* field, double v, bool zero_allowed) {
    if (!(v >= 0 && v <= kMaxDurationS) || (!zero_allowed && v == 0)) {
      bad(field, v, zero_allowed ? "0 .. 86400 s" : "> 0 and <= 86400 s");
    }
  };
  duration("initial_rest_s", initial_rest_s, true);
  duration("cue_duration_s", cue_duration_s, false);
  duration("rest_duration_s", rest_duration_s, true);
  duration("rest_jitter_s", rest_jitter_s, true);
  duration("inter_session_rest_s", inter_session_rest_s, true);
}

CueParadigm::CueParadigm(const CueParadigmConfig& config) : config_(config) {
  config_.validate();
  Random rng(config_.seed);
  double t = 0;
  auto add = [&](double duration, Intent intent, int session, int trial) {
    if (duration <= 0) return;
    cues_.push_back({t, duration, intent, to_string(intent), session, trial});
    t += duration;
  };
  for (int s = 0; s < config_.sessions; ++s) {
    if (s > 0) add(config_.inter_session_rest_s, Intent::Rest, s, -1);
    add(config_.initial_rest_s, Intent::Rest, s, -1);
    std::vector<Intent> order(static_cast<std::size_t>(2 * config_.trials_per_class), Intent::Left);
    std::fill(order.begin() + config_.trials_per_class, order.end(), Intent::Right);
    for (std::size_t i = order.size() - 1; i > 0; --i) {  // Fisher-Yates
      std::swap(order[i], order[rng.below(i + 1)]);
    }
    for (std::size_t k = 0; k < order.size(); ++k) {
      add(config_.cue_duration_s, order[k], s, static_cast<int>(k));
      add(config_.rest_duration_s + config_.rest_jitter_s * rng.uniform(), Intent::Rest, s, -1);
    }
  }
  duration_s_ = t;
}

Intent CueParadigm::intent_at(double t_s) const {
  if (!(t_s >= 0) || t_s >= duration_s_) return Intent::Rest;
  // Last cue with onset <= t; the cues tile the schedule, so it contains t.
  auto it = std::upper_bound(cues_.begin(), cues_.end(), t_s,
                             [](double t, const Cue& c) { return t < c.onset_s; });
  return it == cues_.begin() ? Intent::Rest : std::prev(it)->intent;
}

std::vector<Annotation> CueParadigm::annotations() const {
  std::vector<Annotation> out;
  out.reserve(cues_.size());
  for (const Cue& c : cues_) out.push_back({c.onset_s, c.duration_s, c.text});
  return out;
}

}  // namespace mindstep::eeg
