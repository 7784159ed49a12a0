#include "eeg/intent.h"

#include <algorithm>
#include <cctype>

namespace mindstep::eeg {

std::string to_string(Intent intent) {
  switch (intent) {
    case Intent::Rest:
      return "rest";
    case Intent::Left:
      return "left";
    case Intent::Right:
      return "right";
  }
  return "intent(" + std::to_string(static_cast<int>(intent)) + ")";
}

std::optional<Intent> parse_intent(std::string_view text) {
  std::string lower(text);
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (lower == "rest") return Intent::Rest;
  if (lower == "left") return Intent::Left;
  if (lower == "right") return Intent::Right;
  return std::nullopt;
}

}  // namespace mindstep::eeg
