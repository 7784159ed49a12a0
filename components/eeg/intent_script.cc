#include "eeg/intent_script.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "eeg/number_text.h"

namespace mindstep::eeg {

IntentScript::IntentScript(std::vector<Segment> segments, std::optional<double> end_s)
    : segments_(std::move(segments)), end_s_(end_s) {
  if (segments_.empty()) throw std::invalid_argument("IntentScript: no segments");
  for (std::size_t i = 0; i < segments_.size(); ++i) {
    const double t = segments_[i].start_s;
    if (!std::isfinite(t) || t < 0) {
      throw std::invalid_argument("IntentScript: segment " + std::to_string(i) + " starts at " +
                                  number_text(t) + " s (expected a finite time >= 0)");
    }
    if (i > 0 && t <= segments_[i - 1].start_s) {
      throw std::invalid_argument("IntentScript: segment " + std::to_string(i) + " starts at " +
                                  number_text(t) + " s, not after the previous one (" +
                                  number_text(segments_[i - 1].start_s) + " s)");
    }
  }
  if (end_s_ && !(std::isfinite(*end_s_) && *end_s_ > segments_.back().start_s)) {
    throw std::invalid_argument("IntentScript: end at " + number_text(*end_s_) +
                                " s is not after the last segment (" +
                                number_text(segments_.back().start_s) + " s)");
  }
}

IntentScript IntentScript::parse(std::string_view text, const std::string& source) {
  std::vector<Segment> segments;
  std::optional<double> end;
  std::istringstream in{std::string(text)};
  std::string line;
  int line_no = 0;
  auto fail = [&](const std::string& what) -> void {
    throw std::invalid_argument(source + " line " + std::to_string(line_no) + ": " + what);
  };
  while (std::getline(in, line)) {
    ++line_no;
    if (const auto hash = line.find('#'); hash != std::string::npos) line.erase(hash);
    std::istringstream words(line);
    std::string time_token, intent_token, extra;
    if (!(words >> time_token)) continue;  // blank or comment-only line
    if (end) fail("'" + time_token + "' after 'end' (the script is closed)");
    double t = 0;
    std::size_t used = 0;
    try {
      t = std::stod(time_token, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != time_token.size() || !std::isfinite(t) || t < 0) {
      fail("bad time '" + time_token + "' (expected seconds >= 0, e.g. 5.0)");
    }
    if (!(words >> intent_token)) fail("missing intent after time " + time_token);
    if (words >> extra) fail("unexpected token '" + extra + "' (expected '<time> <intent>')");
    const double previous = segments.empty() ? -1.0 : segments.back().start_s;
    if (t <= previous) {
      fail("time " + time_token + " s is not after the previous line's " + number_text(previous) +
           " s");
    }
    std::string lower = intent_token;
    std::transform(lower.begin(), lower.end(), lower.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (lower == "end") {
      if (segments.empty()) fail("'end' before any intent");
      end = t;
      continue;
    }
    const auto intent = parse_intent(intent_token);
    if (!intent) fail("bad intent '" + intent_token + "' (expected rest, left, right or end)");
    segments.push_back({t, *intent});
  }
  if (segments.empty()) throw std::invalid_argument(source + ": no intents (empty script)");
  return IntentScript(std::move(segments), end);
}

IntentScript IntentScript::load(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::invalid_argument("intent script '" + file.string() + "' cannot be opened");
  std::stringstream buf;
  buf << in.rdbuf();
  return parse(buf.str(), "intent script '" + file.string() + "'");
}

Intent IntentScript::intent_at(double t_s) const {
  if (end_s_ && t_s >= *end_s_) return Intent::Rest;
  auto it = std::upper_bound(segments_.begin(), segments_.end(), t_s,
                             [](double t, const Segment& s) { return t < s.start_s; });
  return it == segments_.begin() ? Intent::Rest : std::prev(it)->intent;
}

}  // namespace mindstep::eeg
