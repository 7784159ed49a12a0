#include "scripted_decoder/command_script.h"

#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

namespace mindstep::scripted_decoder {

namespace {

std::string number(double v) {
  std::ostringstream os;
  os << v;  // shortest form: "-3", "0.5", "nan"
  return os.str();
}

}  // namespace

const char* trigger_name(Trigger trigger) {
  switch (trigger) {
    case Trigger::kAtTime:
      return "at time";
    case Trigger::kOnStall:
      return "on stall";
    case Trigger::kOnMove:
      return "on move";
  }
  return "?";
}

void validate(const std::vector<CommandRule>& rules) {
  for (std::size_t i = 0; i < rules.size(); ++i) {
    const CommandRule& r = rules[i];
    const std::string at = "rules[" + std::to_string(i) + "].";
    if (r.command < -1 || r.command > 1) {
      throw std::invalid_argument(at + "command: " + std::to_string(r.command) +
                                  ": expected -1, 0 or +1");
    }
    if (r.count < 1) {
      throw std::invalid_argument(at + "count: " + std::to_string(r.count) + ": expected >= 1");
    }
    // NaN fails this test too.
    if (r.trigger == Trigger::kAtTime && !(r.at_s >= 0.0)) {
      throw std::invalid_argument(at + "at_s: " + number(r.at_s) +
                                  ": expected a robot time >= 0 s");
    }
  }
}

CommandScript::CommandScript(std::vector<CommandRule> rules) : rules_(std::move(rules)) {
  validate(rules_);
  at_time_fired_.assign(rules_.size(), false);
}

std::vector<Burst> CommandScript::observe(const ControllerReport& report) {
  const bool stall_edge = report.fsm == ControllerFsm::kStalled &&
                          (!last_fsm_ || *last_fsm_ != ControllerFsm::kStalled);
  // A "Move contact link" is known by its target plan state: a stall that clears returns to
  // "to way-point" of the same move, which must not count as a new one.
  const bool move_start = report.fsm == ControllerFsm::kMoveToWaypoint &&
                          (!last_move_plan_state_ || *last_move_plan_state_ != report.plan_state);
  if (move_start) last_move_plan_state_ = report.plan_state;
  last_fsm_ = report.fsm;
  if (report.fsm == ControllerFsm::kDone) done_reported_ = true;

  std::vector<Burst> fired;
  for (std::size_t i = 0; i < rules_.size(); ++i) {
    const CommandRule& r = rules_[i];
    bool fire = false;
    switch (r.trigger) {
      case Trigger::kAtTime:
        fire = !at_time_fired_[i] && report.robot_time_s >= r.at_s;
        if (fire) at_time_fired_[i] = true;
        break;
      case Trigger::kOnStall:
        fire = stall_edge;
        break;
      case Trigger::kOnMove:
        fire = move_start;
        break;
    }
    if (!fire) continue;
    if (!queue_.empty() && queue_.back().command == r.command) {
      queue_.back().remaining += r.count;
    } else {
      queue_.push_back({r.command, r.count});
    }
    fired.push_back({i, r.trigger, r.command, r.count, report.robot_time_s});
  }
  return fired;
}

int CommandScript::tick() {
  if (queue_.empty()) return 0;
  Segment& s = queue_.front();
  const int command = s.command;
  if (--s.remaining == 0) queue_.pop_front();
  return command;
}

std::size_t CommandScript::pending() const {
  std::size_t n = 0;
  for (const Segment& s : queue_) n += static_cast<std::size_t>(s.remaining);
  return n;
}

}  // namespace mindstep::scripted_decoder
