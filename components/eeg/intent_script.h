#pragma once
// A timed script of intents, to drive the synthetic EEG source without a human, e.g.
//
//   # time_s intent
//   0.0  rest
//   5.0  left
//   9.0  rest
//   20.0 end
//
// One "<time in seconds> <rest|left|right|end>" per line; '#' starts a comment; times strictly
// increase; "end" (optional, last) closes the script.

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "eeg/intent.h"

namespace mindstep::eeg {

class IntentScript {
 public:
  struct Segment {
    double start_s = 0;  ///< the intent holds from here to the next segment's start
    Intent intent = Intent::Rest;
  };

  /// Throws std::invalid_argument if empty, a time is negative/non-finite, times do not strictly
  /// increase, or end_s is not after the last start.
  explicit IntentScript(std::vector<Segment> segments, std::optional<double> end_s = std::nullopt);

  /// Parses the text form; errors (std::invalid_argument) name `source`, the line number and the
  /// offending token.
  static IntentScript parse(std::string_view text, const std::string& source = "intent script");
  /// Reads and parses a file; errors name the file.
  static IntentScript load(const std::filesystem::path& file);

  /// Intent at time t: Rest before the first segment and from end_s() on.
  Intent intent_at(double t_s) const;

  const std::vector<Segment>& segments() const { return segments_; }
  std::optional<double> end_s() const { return end_s_; }

 private:
  std::vector<Segment> segments_;
  std::optional<double> end_s_;
};

}  // namespace mindstep::eeg
