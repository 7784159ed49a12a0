// The command script: exact command sequences for given controller status sequences.

#include "scripted_decoder/command_script.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace mindstep::scripted_decoder {
namespace {

using F = ControllerFsm;

CommandRule on_stall(int command, int count) { return {Trigger::kOnStall, 0.0, command, count}; }
CommandRule on_move(int command, int count) { return {Trigger::kOnMove, 0.0, command, count}; }
CommandRule at(double t, int command, int count) { return {Trigger::kAtTime, t, command, count}; }

// Ticks `n` times and returns what came out.
std::vector<int> ticks(CommandScript& s, int n) {
  std::vector<int> out;
  for (int i = 0; i < n; ++i) out.push_back(s.tick());
  return out;
}

std::vector<int> repeat(int value, int n) {
  return std::vector<int>(static_cast<std::size_t>(n), value);
}

std::vector<int> concat(std::vector<int> a, const std::vector<int>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

TEST(CommandScript, WithoutReportsNothingFires) {
  CommandScript s({on_stall(+1, 3), at(0.0, -1, 2)});
  EXPECT_EQ(ticks(s, 5), repeat(0, 5));
  EXPECT_EQ(s.pending(), 0u);
}

TEST(CommandScript, EachNewStallQueuesItsCommandsOnePerTick) {
  CommandScript s({on_stall(+1, 3)});
  EXPECT_TRUE(s.observe({1.0, F::kMoveToWaypoint, 2}).empty());
  EXPECT_EQ(s.tick(), 0);
  const auto bursts = s.observe({2.0, F::kStalled, 2});
  ASSERT_EQ(bursts.size(), 1u);
  EXPECT_EQ(bursts[0].rule, 0u);
  EXPECT_EQ(bursts[0].count, 3);
  EXPECT_EQ(bursts[0].command, +1);
  EXPECT_DOUBLE_EQ(bursts[0].robot_time_s, 2.0);
  EXPECT_EQ(s.pending(), 3u);
  // Still stalled: the same stall, no new commands.
  EXPECT_TRUE(s.observe({2.01, F::kStalled, 2}).empty());
  EXPECT_TRUE(s.observe({2.02, F::kStalled, 2}).empty());
  EXPECT_EQ(ticks(s, 5), (std::vector<int>{+1, +1, +1, 0, 0}));
  // The stall clears, then a second one (e.g. the other foot): 3 more.
  s.observe({3.0, F::kMoveToWaypoint, 2});
  s.observe({4.0, F::kMoveToWaypoint, 4});
  EXPECT_EQ(s.tick(), 0);
  EXPECT_EQ(s.observe({5.0, F::kStalled, 4}).size(), 1u);
  EXPECT_EQ(ticks(s, 4), (std::vector<int>{+1, +1, +1, 0}));
}

TEST(CommandScript, AStallOnTheVeryFirstReportIsARisingEdge) {
  CommandScript s({on_stall(-1, 2)});
  EXPECT_EQ(s.observe({0.5, F::kStalled, 1}).size(), 1u);
  EXPECT_EQ(ticks(s, 3), (std::vector<int>{-1, -1, 0}));
}

TEST(CommandScript, StallsBetweenTwoTicksAreAllCounted) {
  // Reports arrive faster than the 128-Hz ticks: two stalls before the next tick queue both.
  CommandScript s({on_stall(+1, 2)});
  s.observe({1.0, F::kStalled, 2});
  s.observe({1.01, F::kMoveToWaypoint, 2});
  s.observe({1.02, F::kStalled, 2});
  EXPECT_EQ(s.pending(), 4u);
  EXPECT_EQ(ticks(s, 5), (std::vector<int>{+1, +1, +1, +1, 0}));
}

TEST(CommandScript, AStallDuringABurstQueuesBehindIt) {
  CommandScript s({on_stall(+1, 3)});
  s.observe({1.0, F::kStalled, 2});
  EXPECT_EQ(s.tick(), +1);
  s.observe({1.1, F::kMoveToWaypoint, 2});
  s.observe({1.2, F::kStalled, 2});
  EXPECT_EQ(ticks(s, 6), (std::vector<int>{+1, +1, +1, +1, +1, 0}));
}

TEST(CommandScript, AtTimeFiresOnceFromItsRobotTimeOn) {
  CommandScript s({at(2.0, -1, 2), at(1.0, +1, 3)});
  EXPECT_TRUE(s.observe({0.5, F::kShiftCom, 1}).empty());
  EXPECT_EQ(s.tick(), 0);
  const auto first = s.observe({1.0, F::kShiftCom, 1});
  ASSERT_EQ(first.size(), 1u);
  EXPECT_EQ(first[0].rule, 1u);
  EXPECT_EQ(ticks(s, 2), (std::vector<int>{+1, +1}));
  // A report that skips past 2.0 s fires the second rule behind what is still queued.
  const auto second = s.observe({2.7, F::kShiftCom, 1});
  ASSERT_EQ(second.size(), 1u);
  EXPECT_EQ(second[0].rule, 0u);
  EXPECT_TRUE(s.observe({3.0, F::kShiftCom, 1}).empty());
  EXPECT_TRUE(s.observe({10.0, F::kShiftCom, 1}).empty());
  EXPECT_EQ(ticks(s, 5), (std::vector<int>{+1, -1, -1, 0, 0}));
}

TEST(CommandScript, RulesFiringOnTheSameReportQueueInRuleOrder) {
  CommandScript s({on_stall(+1, 2), at(1.0, -1, 1), on_stall(0, 2), on_stall(-1, 1)});
  const auto b = s.observe({1.5, F::kStalled, 2});
  ASSERT_EQ(b.size(), 4u);
  for (std::size_t i = 0; i < b.size(); ++i) EXPECT_EQ(b[i].rule, i);
  // A rule of command 0 queues ticks without a command: a pause inside the burst.
  EXPECT_EQ(ticks(s, 8), (std::vector<int>{+1, +1, -1, 0, 0, -1, 0, 0}));
  EXPECT_EQ(s.pending(), 0u);
}

TEST(CommandScript, MoveFiresAtTheStartOfEachMoveContactLinkOnly) {
  CommandScript s({on_move(+1, 2)});
  s.observe({0.1, F::kShiftCom, 1});
  EXPECT_EQ(s.observe({1.0, F::kMoveToWaypoint, 2}).size(), 1u);
  // The same move: more reports, a stall that clears, a pause and its resume do not restart it.
  EXPECT_TRUE(s.observe({1.1, F::kMoveToWaypoint, 2}).empty());
  EXPECT_TRUE(s.observe({2.0, F::kStalled, 2}).empty());
  EXPECT_TRUE(s.observe({2.5, F::kMoveToWaypoint, 2}).empty());
  EXPECT_TRUE(s.observe({2.6, F::kHold, 2}).empty());
  EXPECT_TRUE(s.observe({2.7, F::kMoveToWaypoint, 2}).empty());
  EXPECT_TRUE(s.observe({3.0, F::kMoveToGoal, 2}).empty());
  EXPECT_TRUE(s.observe({4.0, F::kShiftCom, 3}).empty());
  // The next foot's move.
  EXPECT_EQ(s.observe({5.0, F::kMoveToWaypoint, 4}).size(), 1u);
  EXPECT_EQ(ticks(s, 5), (std::vector<int>{+1, +1, +1, +1, 0}));
}

// Figure 9 as the integration test drives it: two stalls (one per foot), 32 "up" each.
TEST(CommandScript, FigureNineStatusSequenceGivesTwoBurstsOf32) {
  CommandScript s({on_stall(+1, 32)});
  std::vector<int> out;
  auto feed = [&](double t, F f, std::uint32_t state, int n_ticks) {
    s.observe({t, f, state});
    const auto o = ticks(s, n_ticks);
    out.insert(out.end(), o.begin(), o.end());
  };
  feed(0.0, F::kShiftCom, 1, 10);
  feed(2.0, F::kMoveToWaypoint, 2, 10);
  feed(3.47, F::kStalled, 2, 20);  // the first 20 of the burst
  feed(3.6, F::kStalled, 2, 20);   // the last 12, then 8 without
  feed(4.0, F::kMoveToWaypoint, 2, 5);
  feed(5.0, F::kMoveToGoal, 2, 5);
  feed(6.0, F::kShiftCom, 3, 5);
  feed(8.0, F::kMoveToWaypoint, 4, 5);
  feed(9.0, F::kStalled, 4, 40);
  feed(12.0, F::kMoveToGoal, 4, 5);
  feed(14.1, F::kDone, 4, 5);
  const auto expected =
      concat(concat(concat(repeat(0, 20), repeat(+1, 32)), repeat(0, 8 + 5 + 5 + 5 + 5)),
             concat(repeat(+1, 32), repeat(0, 8 + 5 + 5)));
  EXPECT_EQ(out, expected);
  EXPECT_TRUE(s.done_reported());
}

TEST(CommandScript, LargeCountsAreHandedOutExactly) {
  CommandScript s({at(0.0, +1, 100000)});
  s.observe({0.0, F::kIdle, 0});
  EXPECT_EQ(s.pending(), 100000u);
  int sum = 0;
  for (int i = 0; i < 100001; ++i) sum += s.tick();
  EXPECT_EQ(sum, 100000);
  EXPECT_EQ(s.pending(), 0u);
}

std::string error_of(const std::vector<CommandRule>& rules) {
  try {
    CommandScript s(rules);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(CommandScript, ValidationNamesTheRuleIndexAndField) {
  EXPECT_EQ(error_of({on_stall(+1, 1), on_stall(2, 1)}),
            "rules[1].command: 2: expected -1, 0 or +1");
  EXPECT_EQ(error_of({on_stall(+1, 0)}), "rules[0].count: 0: expected >= 1");
  EXPECT_EQ(error_of({on_move(+1, 1), on_move(-1, 1), at(-0.5, +1, 1)}),
            "rules[2].at_s: -0.5: expected a robot time >= 0 s");
  EXPECT_EQ(error_of({at(std::nan(""), +1, 1)}),
            "rules[0].at_s: nan: expected a robot time >= 0 s");
  EXPECT_EQ(error_of({on_stall(+1, 1), at(0.0, -1, 5)}), "");
  EXPECT_EQ(error_of({}), "");
}

}  // namespace
}  // namespace mindstep::scripted_decoder
