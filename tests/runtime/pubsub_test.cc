// Writers and readers created from profiles talk to each other; transient-local samples reach a
// late joiner; liveliness reports a writer that goes away.

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "mindstep/msg/DecoderOutputPubSubTypes.h"
#include "mindstep/msg/EegStreamInfoPubSubTypes.h"
#include "runtime/participant.h"
#include "runtime/reader.h"
#include "runtime/writer.h"
#include "support/shared_data.h"

using namespace mindstep;
using namespace mindstep::runtime;
using namespace std::chrono_literals;

namespace {
DdsSettings settings(int domain) {
  DdsSettings s;
  s.domain_id = domain;
  s.qos_file = test::source_dir() / "deploy/qos/mindstep_qos.xml";
  return s;
}
template <typename F>
bool eventually(F&& f, std::chrono::milliseconds timeout = 5000ms) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < end) {
    if (f()) return true;
    std::this_thread::sleep_for(5ms);
  }
  return f();
}
}  // namespace

TEST(PubSub, ReliableSamplesArriveInOrder) {
  Participant a(settings(202), "a"), b(settings(202), "b");
  std::vector<std::uint64_t> got;
  std::mutex m;
  Reader<msg::DecoderOutputPubSubType> reader(b, topics::kDecoderOutput,
                                              {[&](const msg::DecoderOutput& s, const auto&) {
                                                 std::lock_guard l(m);
                                                 got.push_back(s.sequence_number());
                                               },
                                               {},
                                               {}});
  Writer<msg::DecoderOutputPubSubType> writer(a, topics::kDecoderOutput);
  ASSERT_TRUE(eventually([&] { return writer.matched() == 1 && reader.matched() == 1; }));
  for (std::uint64_t i = 0; i < 200; ++i) {
    msg::DecoderOutput o;
    o.decoder_id("d");
    o.sequence_number(i);
    ASSERT_TRUE(writer.write(o));
    std::this_thread::sleep_for(200us);  // below the keep-last-8 history's burst limit
  }
  ASSERT_TRUE(eventually([&] {
    std::lock_guard l(m);
    return got.size() == 200;
  }));
  for (std::uint64_t i = 0; i < 200; ++i) EXPECT_EQ(got[i], i);
}

TEST(PubSub, TransientLocalReachesLateJoiner) {
  Participant a(settings(203), "a");
  Writer<msg::EegStreamInfoPubSubType> writer(a, topics::kEegInfo);
  msg::EegStreamInfo info;
  info.stream_id("s1");
  info.sample_rate_hz(2048);
  ASSERT_TRUE(writer.write(info));
  Participant b(settings(203), "b");
  Reader<msg::EegStreamInfoPubSubType> reader(b, topics::kEegInfo);
  msg::EegStreamInfo got;
  ASSERT_TRUE(reader.wait_take(got, 5s));
  EXPECT_EQ(got.stream_id(), "s1");
  EXPECT_DOUBLE_EQ(got.sample_rate_hz(), 2048);
}

TEST(PubSub, LivelinessReportsAWriterThatGoesAway) {
  Participant b(settings(204), "b");
  std::atomic<int> alive{-1};
  Reader<msg::DecoderOutputPubSubType> reader(b, topics::kDecoderOutput,
                                              {{}, [&](int n) { alive = n; }, {}});
  {
    Participant a(settings(204), "a");
    Writer<msg::DecoderOutputPubSubType> writer(a, topics::kDecoderOutput);
    msg::DecoderOutput o;
    ASSERT_TRUE(eventually([&] { return writer.matched() == 1; }));
    writer.write(o);
    ASSERT_TRUE(eventually([&] { return alive.load() == 1; }));
  }
  EXPECT_TRUE(eventually([&] { return alive.load() == 0; }));
}
