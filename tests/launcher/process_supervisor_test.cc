#include "launcher/process_supervisor.h"

#include <gtest/gtest.h>

#include <thread>

using namespace mindstep::launcher;
using namespace std::chrono_literals;

TEST(ProcessSupervisor, ReportsExitCodes) {
  ProcessSupervisor s;
  const auto i = s.start("three", {"/bin/sh", "-c", "exit 3"});
  std::vector<ChildExit> exits;
  for (int k = 0; k < 500 && exits.empty(); ++k) {
    exits = s.poll();
    std::this_thread::sleep_for(10ms);
  }
  ASSERT_EQ(exits.size(), 1u);
  EXPECT_EQ(exits[0].index, i);
  EXPECT_EQ(exits[0].exit_code, 3);
  EXPECT_FALSE(s.running(i));
}

TEST(ProcessSupervisor, StopsWithSigtermThenSigkill) {
  ProcessSupervisor s;
  // One child ends on SIGTERM; one ignores it and must be killed after the timeout.
  s.start("polite", {"/bin/sleep", "30"});
  s.start("stubborn", {"/bin/sh", "-c", "trap '' TERM; sleep 30"});
  std::this_thread::sleep_for(200ms);
  const auto t0 = std::chrono::steady_clock::now();
  const auto exits = s.stop_all(500ms);
  EXPECT_LT(std::chrono::steady_clock::now() - t0, 5s);
  EXPECT_EQ(s.running_count(), 0u);
  ASSERT_EQ(exits.size(), 2u);
  for (const auto& e : exits) {
    EXPECT_EQ(e.exit_code, s.name(e.index) == "polite" ? 128 + 15 : 128 + 9) << s.name(e.index);
  }
}

TEST(ProcessSupervisor, MissingExecutableIsNamed) {
  ProcessSupervisor s;
  try {
    s.start("ghost", {"/nonexistent/mindstep-ghost"});
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/mindstep-ghost"), std::string::npos);
  }
  EXPECT_FALSE(find_executable("mindstep-surely-not-here", {}).has_value());
  EXPECT_TRUE(find_executable("sh", {}).has_value());
}
