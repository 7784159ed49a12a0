#pragma once
// EEG whose content follows an intent chosen while it streams: what a brain-in-the-loop source
// publishes. The simulated user (eeg/bmi_user.h) decides, sample block by sample block, what it
// imagines; a LiveEeg turns that into samples. Two kinds: the synthetic motor-imagery subject
// (SyntheticLiveEeg, below) and real recorded trials assembled in the order the user intends
// (eeg/recorded_trial_eeg.h). DDS-free.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "eeg/intent.h"
#include "eeg/synthetic_eeg.h"

namespace mindstep::eeg {

class LiveEeg {
 public:
  virtual ~LiveEeg() = default;
  virtual double sample_rate_hz() const = 0;
  /// Channel labels, in output column order.
  virtual const std::vector<std::string>& labels() const = 0;
  /// Short text for logs and stream descriptions ("synthetic subject, seed 7", "S001 R12").
  virtual std::string description() const = 0;
  /// The intent expressed from the next generated sample on.
  virtual void set_intent(Intent intent) = 0;
  /// Strength of the user's motor imagery from the next sample on, 1 = as calibrated (fatigue
  /// lowers it). A recording cannot be made weaker: recorded sources ignore it.
  virtual void set_imagery_strength(double /*factor*/) {}
  /// Fills `out` (rows = samples, cols = labels().size(), microvolts) with the next samples.
  /// Endless; called at the chunk rate, must not allocate.
  virtual void generate(Eigen::Ref<Eigen::MatrixXd> out) = 0;
};

/// The synthetic subject of eeg/synthetic_eeg.h as a LiveEeg.
class SyntheticLiveEeg final : public LiveEeg {
 public:
  explicit SyntheticLiveEeg(const SyntheticEegConfig& config) : eeg_(config) {}
  double sample_rate_hz() const override { return eeg_.sample_rate_hz(); }
  const std::vector<std::string>& labels() const override { return eeg_.config().labels; }
  std::string description() const override {
    return "synthetic motor-imagery subject, seed " + std::to_string(eeg_.config().seed);
  }
  void set_intent(Intent intent) override { eeg_.set_intent(intent); }
  void set_imagery_strength(double factor) override { eeg_.set_erd_scale(factor); }
  void generate(Eigen::Ref<Eigen::MatrixXd> out) override { eeg_.generate(out); }
  const SyntheticEeg& eeg() const { return eeg_; }

 private:
  SyntheticEeg eeg_;
};

}  // namespace mindstep::eeg
