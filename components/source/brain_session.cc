#include "source/brain_session.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "eeg/montage.h"

namespace mindstep::source {

namespace {

std::uint64_t samples_of(double seconds, double fs) {
  return static_cast<std::uint64_t>(std::llround(seconds * fs));
}

}  // namespace

BrainSession::BrainSession(std::unique_ptr<eeg::LiveEeg> eeg, std::vector<IntentSegment> cues,
                           double calibration_s, eeg::BmiUser user, BrainSessionConfig config)
    : eeg_(std::move(eeg)),
      config_(config),
      fs_(eeg_->sample_rate_hz()),
      cues_(std::move(cues)),
      user_(std::move(user)) {
  validate_schedule(cues_);
  if (!(calibration_s >= 0.0) || (!cues_.empty() && cues_.back().end_s > calibration_s + 1e-9)) {
    throw std::invalid_argument("brain session: the calibration (" + std::to_string(calibration_s) +
                                " s) must hold every cue");
  }
  if (!(config_.decision_period_s > 0.0) || !(config_.visual_latency_s >= 0.0)) {
    throw std::invalid_argument(
        "brain session: decision_period_s must be > 0 and visual_latency_s >= 0");
  }
  calibration_samples_ = samples_of(calibration_s, fs_);
  if (calibration_samples_ > 0) {
    cues_.push_back({calibration_s, calibration_s, eeg::Intent::Rest, "calibration_end", true});
  }
  wanted_.reserve(1 << 16);
  seen_.reserve(1 << 16);
}

BrainSession::BrainSession(std::unique_ptr<eeg::LiveEeg> eeg, eeg::Recording calibration,
                           eeg::BmiUser user, BrainSessionConfig config)
    : BrainSession(std::move(eeg), {}, 0.0, std::move(user), config) {
  if (calibration.sample_rate_hz != fs_ || calibration.labels != eeg_->labels()) {
    throw std::invalid_argument("brain session: the calibration recording '" + calibration.source +
                                "' (" + std::to_string(calibration.sample_rate_hz) + " Hz, " +
                                std::to_string(calibration.labels.size()) +
                                " channels) does not match the live EEG (" + std::to_string(fs_) +
                                " Hz, " + std::to_string(eeg_->labels().size()) + " channels)");
  }
  calibration_samples_ = calibration.n_samples();
  const double end_s = static_cast<double>(calibration_samples_) / fs_;
  recording_ = std::move(calibration);
  cues_.push_back({end_s, end_s, eeg::Intent::Rest, "calibration_end", true});
}

StreamDescription BrainSession::description() const {
  StreamDescription d;
  d.kind = "user";
  d.description = "simulated BMI user (" + user_.profile().name + ") on " + eeg_->description();
  d.sample_rate_hz = fs_;
  d.labels = eeg_->labels();
  d.units.assign(d.labels.size(), "uV");
  for (const auto& l : d.labels)
    d.positions.push_back(eeg::position_10_10(eeg::canonical_label(l)));
  return d;
}

double BrainSession::next_sample_time() const {
  return (static_cast<double>(sample_) - static_cast<double>(calibration_samples_)) / fs_;
}

void BrainSession::generate(Eigen::Ref<Eigen::MatrixXd> out) {
  Eigen::Index done = 0;
  if (sample_ < calibration_samples_) {
    const auto n = static_cast<Eigen::Index>(std::min<std::uint64_t>(
        static_cast<std::uint64_t>(out.rows()), calibration_samples_ - sample_));
    generate_calibration(out.topRows(n));
    done = n;
  }
  if (done < out.rows()) generate_online(out.bottomRows(out.rows() - done));
}

// The cues set the intent at their exact samples (as the synthetic backend does); a recording is
// copied as it is.
void BrainSession::generate_calibration(Eigen::Ref<Eigen::MatrixXd> out) {
  if (recording_) {
    out = recording_->samples.middleRows(static_cast<Eigen::Index>(sample_), out.rows());
    sample_ += static_cast<std::uint64_t>(out.rows());
    return;
  }
  Eigen::Index done = 0;
  while (done < out.rows()) {
    eeg::Intent intent = eeg::Intent::Rest;
    const auto n = static_cast<Eigen::Index>(samples_with_intent(
        cues_, sample_, fs_, static_cast<std::size_t>(out.rows() - done), intent));
    eeg_->set_intent(intent);
    eeg_->generate(out.middleRows(done, n));
    done += n;
    sample_ += static_cast<std::uint64_t>(n);
  }
}

// Decision j takes effect at the online sample nearest to its time j * decision_period_s.
void BrainSession::generate_online(Eigen::Ref<Eigen::MatrixXd> out) {
  Eigen::Index done = 0;
  while (done < out.rows()) {
    const double decision_t = static_cast<double>(next_decision_) * config_.decision_period_s;
    const std::uint64_t decision_sample = calibration_samples_ + samples_of(decision_t, fs_);
    if (sample_ >= decision_sample) {
      const eeg::UserView& v = view_at(decision_t - config_.visual_latency_s);
      eeg_->set_intent(user_.step(decision_t, v));
      eeg_->set_imagery_strength(user_.imagery_strength());
      if (!std::isnan(user_.wanted_height()) && wanted_.size() < wanted_.capacity())
        wanted_.push_back({decision_t, user_.wanted_height()});
      ++next_decision_;
      continue;
    }
    const Eigen::Index n = std::min<Eigen::Index>(
        out.rows() - done, static_cast<Eigen::Index>(decision_sample - sample_));
    eeg_->generate(out.middleRows(done, n));
    done += n;
    sample_ += static_cast<std::uint64_t>(n);
  }
}

const eeg::UserView& BrainSession::view_at(double t) {
  while (!views_.empty() && views_.front().first <= t) {
    current_view_ = views_.front().second;
    views_.pop_front();
  }
  return current_view_;
}

void BrainSession::take_events(double until_stream_s, std::vector<SourceEvent>& out) {
  if (recording_) {
    // Every annotation of the recording, then the end marker.
    for (; next_event_ < recording_->annotations.size(); ++next_event_) {
      const auto& a = recording_->annotations[next_event_];
      if (a.onset_s >= until_stream_s) return;
      out.push_back({a.onset_s, a.duration_s, a.text, -1});
    }
    const auto& end = cues_.back();
    if (next_event_ == recording_->annotations.size() && end.start_s < until_stream_s) {
      out.push_back({end.start_s, 0.0, end.label, -1});
      ++next_event_;
    }
    return;
  }
  while (next_event_ < cues_.size() && cues_[next_event_].start_s < until_stream_s) {
    const auto& s = cues_[next_event_++];
    if (!s.marker) continue;
    out.push_back({s.start_s, s.end_s - s.start_s, s.label, intent_code(s.intent)});
  }
}

void BrainSession::add_view(double seen_at, const eeg::UserView& view) {
  views_.emplace_back(seen_at, view);
  if (view.moving && seen_.size() < seen_.capacity())
    seen_.push_back({seen_at, view.waypoint_height});
}

BrainSessionReport BrainSession::report() const {
  BrainSessionReport r;
  r.user = user_.counters();
  r.up_s = r.user.up_s;
  r.down_s = r.user.down_s;
  if (wanted_.empty()) return r;
  r.steered_start_s = wanted_.front().t;
  r.steered_end_s = wanted_.back().t;
  const auto& profile = user_.goal().profile;
  // The steered phase began when the first wanted height appeared, less the first target's delay.
  const double phase_start = r.steered_start_s - profile.front().after_s;
  const auto height_at = [this](double t) {
    double h = std::numeric_limits<double>::quiet_NaN();
    for (const auto& s : seen_) {
      if (s.t > t) break;
      h = s.height;
    }
    return h;
  };
  double previous = height_at(r.steered_start_s);
  for (std::size_t i = 0; i < profile.size(); ++i) {
    BrainSessionReport::Segment seg;
    seg.start_s = phase_start + profile[i].after_s;
    if (seg.start_s > r.steered_end_s) break;
    seg.end_s = std::min(r.steered_end_s,
                         i + 1 < profile.size() ? phase_start + profile[i + 1].after_s : 1e300);
    seg.wanted_m = profile[i].height_m;
    seg.final_m = height_at(seg.end_s);
    double sum = 0.0;
    int n = 0;
    for (const auto& s : seen_) {
      if (s.t >= 0.5 * (seg.start_s + seg.end_s) && s.t < seg.end_s) {
        sum += std::abs(s.height - seg.wanted_m);
        ++n;
      }
    }
    seg.mean_abs_error_m = n > 0 ? sum / n : std::abs(seg.final_m - seg.wanted_m);
    if (!std::isnan(previous)) r.intended_change_m += std::abs(seg.wanted_m - previous);
    previous = seg.wanted_m;
    r.max_final_error_m = std::max(r.max_final_error_m, std::abs(seg.final_m - seg.wanted_m));
    r.segments.push_back(seg);
  }
  return r;
}

}  // namespace mindstep::source
