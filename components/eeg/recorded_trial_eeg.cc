#include "eeg/recorded_trial_eeg.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "eeg/eeg_file_reader.h"
#include "eeg/random.h"

namespace mindstep::eeg {

namespace {

std::string join(const std::vector<std::string>& texts) {
  std::string s;
  for (std::size_t i = 0; i < texts.size(); ++i) s += (i == 0 ? "'" : ", '") + texts[i] + "'";
  return s;
}

bool listed(const std::vector<std::string>& texts, const std::string& t) {
  return std::find(texts.begin(), texts.end(), t) != texts.end();
}

// Weight of the incoming signal at step `level` of a crossfade of `steps` (level 1..steps):
// raised cosine, small at the first step, exactly 1 at the last.
double fade_in(Eigen::Index level, Eigen::Index steps) {
  if (level >= steps) return 1.0;
  return 0.5 - 0.5 * std::cos(M_PI * static_cast<double>(level) / static_cast<double>(steps));
}

// Rate and labels of every recording must be the first's: the pool is one stream.
void check_same_stream(const std::vector<Recording>& recs) {
  if (recs.empty()) throw std::invalid_argument("recorded trial EEG: no recording given");
  const Recording& a = recs.front();
  for (const Recording& b : recs) {
    if (b.sample_rate_hz != a.sample_rate_hz) {
      throw std::invalid_argument("recorded trial EEG: " + b.source + " is sampled at " +
                                  std::to_string(b.sample_rate_hz) + " Hz, " + a.source + " at " +
                                  std::to_string(a.sample_rate_hz) + " Hz (expected one rate)");
    }
    if (b.labels.size() != a.labels.size() || b.n_channels() != a.labels.size()) {
      throw std::invalid_argument("recorded trial EEG: " + b.source + " has " +
                                  std::to_string(b.n_channels()) + " channels, " + a.source +
                                  " has " + std::to_string(a.labels.size()) +
                                  " (expected the same channels)");
    }
    for (std::size_t c = 0; c < a.labels.size(); ++c) {
      if (b.labels[c] != a.labels[c]) {
        throw std::invalid_argument("recorded trial EEG: " + b.source + " channel " +
                                    std::to_string(c + 1) + " is '" + b.labels[c] + "', in " +
                                    a.source + " it is '" + a.labels[c] +
                                    "' (expected the same labels in the same order)");
      }
    }
  }
}

// Fisher-Yates with the project's portable generator, so an order is the same everywhere.
template <class T>
void shuffle(std::vector<T>& v, Random& rng) {
  for (std::size_t i = v.size(); i > 1; --i) std::swap(v[i - 1], v[rng.below(i)]);
}

}  // namespace

void validate(const RecordedTrialEegConfig& c) {
  if (!(std::isfinite(c.crossfade_s) && c.crossfade_s > 0 && c.crossfade_s <= 10)) {
    throw std::invalid_argument("recorded_trial_eeg.crossfade_s must be in (0, 10] s, got " +
                                std::to_string(c.crossfade_s));
  }
  if (!(std::isfinite(c.default_duration_s) && c.default_duration_s > 0 &&
        c.default_duration_s <= 3600)) {
    throw std::invalid_argument(
        "recorded_trial_eeg.default_duration_s must be in (0, 3600] s, got " +
        std::to_string(c.default_duration_s));
  }
  const std::pair<const char*, const std::vector<std::string>*> lists[] = {
      {"rest_texts", &c.rest_texts},
      {"left_texts", &c.left_texts},
      {"right_texts", &c.right_texts}};
  for (const auto& [name, texts] : lists) {
    if (texts->empty()) {
      throw std::invalid_argument(std::string("recorded_trial_eeg.") + name +
                                  " must list at least one annotation text");
    }
    for (const auto& [other, other_texts] : lists) {
      if (other == name) continue;
      for (const auto& t : *texts) {
        if (listed(*other_texts, t)) {
          throw std::invalid_argument(std::string("recorded_trial_eeg.") + name + ": '" + t +
                                      "' is also in " + other + " (expected each text once)");
        }
      }
    }
  }
}

RecordedTrialEeg::RecordedTrialEeg(std::vector<Recording> recordings,
                                   const RecordedTrialEegConfig& config)
    : recordings_(std::move(recordings)), config_(config) {
  validate(config_);
  check_same_stream(recordings_);
  rate_hz_ = recordings_.front().sample_rate_hz;
  labels_ = recordings_.front().labels;
  fade_ = std::max<Eigen::Index>(1, std::llround(config_.crossfade_s * rate_hz_));
  const std::vector<std::string>* texts[3] = {&config_.rest_texts, &config_.left_texts,
                                              &config_.right_texts};
  for (std::size_t r = 0; r < recordings_.size(); ++r) {
    const Recording& rec = recordings_[r];
    const auto n = static_cast<Eigen::Index>(rec.n_samples());
    for (std::size_t a = 0; a < rec.annotations.size(); ++a) {
      const Annotation& an = rec.annotations[a];
      double duration = an.duration_s;
      if (!(duration > 0)) {
        const double next =
            a + 1 < rec.annotations.size() ? rec.annotations[a + 1].onset_s - an.onset_s : 1e300;
        duration = std::min(config_.default_duration_s, next);
      }
      const Eigen::Index first = std::llround(an.onset_s * rate_hz_);
      const Eigen::Index rows =
          std::min<Eigen::Index>(std::llround(duration * rate_hz_), n - first);
      // Each end of a segment takes part in a crossfade; shorter segments would overlap them.
      if (first < 0 || rows <= 2 * fade_) continue;
      for (std::size_t k = 0; k < 3; ++k) {
        if (listed(*texts[k], an.text)) streams_[k].pool.push_back({r, first, rows});
      }
    }
  }
  const char* names[3] = {"rest", "left", "right"};
  Random rng(config_.seed);
  for (std::size_t k = 0; k < 3; ++k) {
    if (streams_[k].pool.empty()) {
      std::string files;
      for (const auto& rec : recordings_) files += (files.empty() ? "" : ", ") + rec.source;
      throw std::invalid_argument(std::string("recorded trial EEG: no ") + names[k] +
                                  " segment (annotation " + join(*texts[k]) +
                                  ", longer than twice crossfade_s) in " + files);
    }
    shuffle(streams_[k].pool, rng);
  }
  streams_[index(Intent::Rest)].level = fade_;  // at rest from the first sample, no fade
}

std::string RecordedTrialEeg::description() const {
  std::string files;
  for (const auto& rec : recordings_) files += (files.empty() ? "" : ", ") + rec.source;
  return "recorded trials of " + files + " (" + std::to_string(pool(Intent::Left).size()) +
         " left, " + std::to_string(pool(Intent::Right).size()) + " right, " +
         std::to_string(pool(Intent::Rest).size()) + " rest; seed " + std::to_string(config_.seed) +
         ")";
}

void RecordedTrialEeg::set_intent(Intent intent) { intent_ = intent; }

void RecordedTrialEeg::add_and_advance(Stream& s, double w, Eigen::Ref<Eigen::MatrixXd> out,
                                       Eigen::Index row) {
  if (s.started == 0) s.started = 1;
  const Segment& a = s.pool[s.segment];
  const Eigen::MatrixXd& x = recordings_[a.recording].samples;
  const Eigen::Index ra = a.first_row + s.pos;
  const Eigen::Index tail = a.rows - fade_;
  const Eigen::Index cols = out.cols();
  if (s.pos < tail) {
    for (Eigen::Index c = 0; c < cols; ++c) out(row, c) += w * x(ra, c);
  } else {
    // The last fade_ rows of a segment blend into the first fade_ rows of the next one.
    const Eigen::Index q = s.pos - tail;
    const Segment& b = s.pool[(s.segment + 1) % s.pool.size()];
    const Eigen::MatrixXd& y = recordings_[b.recording].samples;
    const Eigen::Index rb = b.first_row + q;
    const double wb = fade_in(q + 1, fade_);
    for (Eigen::Index c = 0; c < cols; ++c) {
      out(row, c) += w * ((1.0 - wb) * x(ra, c) + wb * y(rb, c));
    }
  }
  if (++s.pos == a.rows) {
    s.segment = (s.segment + 1) % s.pool.size();
    s.pos = fade_;  // the next segment's first fade_ rows were played in the blend
    ++s.started;
  }
}

void RecordedTrialEeg::generate(Eigen::Ref<Eigen::MatrixXd> out) {
  for (Eigen::Index r = 0; r < out.rows(); ++r) {
    // Each stream's fade level moves one step per sample towards full (the intent's stream) or
    // silent (the others); silent streams hold their place, so a trial left off is continued.
    double total = 0.0;
    double gain[3];
    for (std::size_t k = 0; k < 3; ++k) {
      Stream& s = streams_[k];
      if (k == index(intent_)) {
        s.level = std::min(s.level + 1, fade_);
      } else {
        s.level = std::max<Eigen::Index>(s.level - 1, 0);
      }
      gain[k] = s.level == 0 ? 0.0 : fade_in(s.level, fade_);
      total += gain[k];
    }
    out.row(r).setZero();
    for (std::size_t k = 0; k < 3; ++k) {
      if (gain[k] > 0) add_and_advance(streams_[k], gain[k] / total, out, r);
    }
  }
}

SubjectSessionFiles subject_session_files(const std::filesystem::path& folder,
                                          const std::string& subject) {
  SubjectSessionFiles f;
  std::string missing;
  auto find = [&](const char* run) {
    const std::string name = subject + run + ".edf";
    const auto nested = folder / subject / name;
    if (std::filesystem::exists(nested)) return nested;
    const auto flat = folder / name;
    if (!std::filesystem::exists(flat)) {
      missing += (missing.empty() ? "" : ", ") + flat.string() + " (nor " + nested.string() + ")";
    }
    return flat;
  };
  for (const char* run : {"R04", "R08"}) f.calibration.push_back(find(run));
  for (const char* run : {"R03", "R07", "R11"}) f.train_only.push_back(find(run));
  f.online.push_back(find("R12"));
  if (!missing.empty()) {
    throw std::invalid_argument("subject " + subject + " session: missing " + missing);
  }
  return f;
}

SubjectSession read_subject_session(const std::filesystem::path& folder,
                                    const std::string& subject) {
  const SubjectSessionFiles f = subject_session_files(folder, subject);
  SubjectSession s;
  for (const auto& p : f.calibration) s.calibration.push_back(read_recording(p));
  for (const auto& p : f.train_only) s.train_only.push_back(read_recording(p));
  for (const auto& p : f.online) s.online.push_back(read_recording(p));
  return s;
}

}  // namespace mindstep::eeg
