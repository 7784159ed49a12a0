#include "eeg/intent_script.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

namespace mindstep::eeg {
namespace {

std::string parse_error(const std::string& text) {
  try {
    (void)IntentScript::parse(text, "test.script");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(IntentScript, ParsesSegmentsCommentsAndEnd) {
  const IntentScript s = IntentScript::parse(
      "# demo\n"
      "0.0 rest\n"
      "\n"
      "5.0   LEFT   # imagine the left arm\n"
      "9.0 rest\n"
      "12.5 right\n"
      "20 end\n");
  ASSERT_EQ(s.segments().size(), 4u);
  EXPECT_EQ(s.segments()[1].intent, Intent::Left);
  EXPECT_DOUBLE_EQ(s.segments()[3].start_s, 12.5);
  ASSERT_TRUE(s.end_s());
  EXPECT_DOUBLE_EQ(*s.end_s(), 20.0);
  EXPECT_EQ(s.intent_at(0.0), Intent::Rest);
  EXPECT_EQ(s.intent_at(4.999), Intent::Rest);
  EXPECT_EQ(s.intent_at(5.0), Intent::Left);
  EXPECT_EQ(s.intent_at(8.9), Intent::Left);
  EXPECT_EQ(s.intent_at(9.0), Intent::Rest);
  EXPECT_EQ(s.intent_at(15), Intent::Right);
  EXPECT_EQ(s.intent_at(20), Intent::Rest);
  EXPECT_EQ(s.intent_at(-3), Intent::Rest);
}

TEST(IntentScript, WithoutEndTheLastIntentHolds) {
  const IntentScript s = IntentScript::parse("2 left");
  EXPECT_FALSE(s.end_s());
  EXPECT_EQ(s.intent_at(1), Intent::Rest);  // before the first segment
  EXPECT_EQ(s.intent_at(1e6), Intent::Left);
}

TEST(IntentScript, ErrorsNameLineAndToken) {
  std::string e = parse_error("0 rest\n5 lefty\n");
  EXPECT_NE(e.find("test.script line 2"), std::string::npos) << e;
  EXPECT_NE(e.find("'lefty'"), std::string::npos) << e;
  e = parse_error("0 rest\n5,5 left\n");
  EXPECT_NE(e.find("line 2"), std::string::npos) << e;
  EXPECT_NE(e.find("bad time '5,5'"), std::string::npos) << e;
  e = parse_error("0 rest\n\n# c\n3 left\n2 right\n");
  EXPECT_NE(e.find("line 5"), std::string::npos) << e;
  EXPECT_NE(e.find("not after"), std::string::npos) << e;
  e = parse_error("0 rest extra\n");
  EXPECT_NE(e.find("'extra'"), std::string::npos) << e;
  e = parse_error("0\n");
  EXPECT_NE(e.find("missing intent"), std::string::npos) << e;
  e = parse_error("-1 rest\n");
  EXPECT_NE(e.find("bad time '-1'"), std::string::npos) << e;
  e = parse_error("0 rest\n4 end\n5 left\n");
  EXPECT_NE(e.find("line 3"), std::string::npos) << e;
  EXPECT_NE(e.find("after 'end'"), std::string::npos) << e;
  EXPECT_NE(parse_error("# nothing\n\n").find("empty"), std::string::npos);
  EXPECT_NE(parse_error("3 end\n").find("before any intent"), std::string::npos);
}

TEST(IntentScript, LoadsFileAndNamesItInErrors) {
  const auto dir = std::filesystem::temp_directory_path() / "mindstep_intent_script_test";
  std::filesystem::create_directories(dir);
  const auto good = dir / "good.txt";
  std::ofstream(good) << "0 rest\n1 right\n";
  EXPECT_EQ(IntentScript::load(good).intent_at(1.5), Intent::Right);
  const auto bad = dir / "bad.txt";
  std::ofstream(bad) << "0 rest\nx left\n";
  try {
    (void)IntentScript::load(bad);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("bad.txt' line 2"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)IntentScript::load(dir / "missing.txt"), std::invalid_argument);
  std::filesystem::remove_all(dir);
}

TEST(IntentScript, ConstructorValidatesSegments) {
  using S = IntentScript::Segment;
  EXPECT_THROW(IntentScript({}), std::invalid_argument);
  EXPECT_THROW(IntentScript({S{1, Intent::Left}, S{1, Intent::Rest}}), std::invalid_argument);
  EXPECT_THROW(IntentScript({S{1, Intent::Left}}, 0.5), std::invalid_argument);
  EXPECT_NO_THROW(IntentScript({S{0, Intent::Left}, S{2, Intent::Rest}}, 3.0));
}

}  // namespace
}  // namespace mindstep::eeg
