#pragma once
// The user's motor-imagery intent: what the synthetic EEG expresses and what cues ask for.

#include <optional>
#include <string>
#include <string_view>

namespace mindstep::eeg {

/// Imagined movement: none, left arm, right arm (the paper's two classes plus rest).
enum class Intent : int { Rest = 0, Left = 1, Right = 2 };

/// "rest", "left", "right".
std::string to_string(Intent intent);

/// Parses "rest", "left", "right" (any capitalisation); nullopt otherwise.
std::optional<Intent> parse_intent(std::string_view text);

}  // namespace mindstep::eeg
