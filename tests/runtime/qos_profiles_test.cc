// Every topic has writer and reader profiles in deploy/qos, they load, each pair is compatible,
// and the properties the design relies on hold (reliability, durability, history, deadlines).

#include "runtime/qos_profiles.h"

#include <gtest/gtest.h>

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "runtime/participant.h"
#include "runtime/topics.h"
#include "support/shared_data.h"

namespace fdds = eprosima::fastdds::dds;
using namespace mindstep::runtime;

namespace {

std::filesystem::path qos_file() {
  return mindstep::test::source_dir() / "deploy/qos/mindstep_qos.xml";
}

class QosProfiles : public ::testing::Test {
 protected:
  void SetUp() override {
    DdsSettings s;
    s.domain_id = 201;
    s.qos_file = qos_file();
    participant_ = std::make_unique<Participant>(s, "qos-test");
  }
  fdds::DataWriterQos writer(std::string_view profile) {
    fdds::DataWriterQos q;
    EXPECT_EQ(participant_->publisher()->get_datawriter_qos_from_profile(std::string(profile), q),
              ReturnCode_t::RETCODE_OK)
        << profile;
    return q;
  }
  fdds::DataReaderQos reader(std::string_view profile) {
    fdds::DataReaderQos q;
    EXPECT_EQ(participant_->subscriber()->get_datareader_qos_from_profile(std::string(profile), q),
              ReturnCode_t::RETCODE_OK)
        << profile;
    return q;
  }
  std::unique_ptr<Participant> participant_;
};

double seconds(const eprosima::fastrtps::Duration_t& d) { return d.seconds + d.nanosec * 1e-9; }

}  // namespace

TEST_F(QosProfiles, EveryTopicHasCompatibleProfiles) {
  for (const auto& t : topics::kAll) {
    SCOPED_TRACE(std::string(t.name) + " " + std::string(t.writer_profile));
    const auto w = writer(t.writer_profile);
    const auto r = reader(t.reader_profile);
    // RxO: a reliable reader needs a reliable writer; a transient-local reader a durable writer.
    if (r.reliability().kind == fdds::RELIABLE_RELIABILITY_QOS) {
      EXPECT_EQ(w.reliability().kind, fdds::RELIABLE_RELIABILITY_QOS);
    }
    EXPECT_GE(w.durability().kind, r.durability().kind);
    EXPECT_LE(seconds(w.deadline().period), seconds(r.deadline().period));
    EXPECT_LE(seconds(w.liveliness().lease_duration), seconds(r.liveliness().lease_duration));
  }
}

// The decoder output's two variants meet in one deployment: a monitor's real-time reader on a
// stream-clock decoder, a stream-clock controller on the scripted decoder. Each writer matches
// each reader. (Robot state and torques are meant not to: a lockstep plant and a real-time
// controller must not half-connect.)
TEST_F(QosProfiles, TheDecoderOutputVariantsMatchEachOther) {
  for (const auto& tw : {topics::kDecoderOutput, topics::kDecoderOutputStream}) {
    for (const auto& tr : {topics::kDecoderOutput, topics::kDecoderOutputStream}) {
      SCOPED_TRACE(std::string(tw.writer_profile) + " -> " + std::string(tr.reader_profile));
      const auto w = writer(tw.writer_profile);
      const auto r = reader(tr.reader_profile);
      EXPECT_EQ(w.reliability().kind, fdds::RELIABLE_RELIABILITY_QOS);
      EXPECT_GE(w.durability().kind, r.durability().kind);
      EXPECT_LE(seconds(w.deadline().period), seconds(r.deadline().period));
      EXPECT_LE(seconds(w.liveliness().lease_duration), seconds(r.liveliness().lease_duration));
    }
  }
}

// The stream-clock decoder output holds a decoded backlog whole: 64 s of 128-Hz outputs, and
// resource limits that do not cap the history below its depth (Fast DDS's defaults would: 400
// samples per instance).
TEST_F(QosProfiles, TheStreamClockDecoderOutputHoldsABacklog) {
  for (const bool is_writer : {true, false}) {
    SCOPED_TRACE(is_writer ? "writer" : "reader");
    const auto& spec = topics::kDecoderOutputStream;
    const auto history =
        is_writer ? writer(spec.writer_profile).history() : reader(spec.reader_profile).history();
    const auto limits = is_writer ? writer(spec.writer_profile).resource_limits()
                                  : reader(spec.reader_profile).resource_limits();
    EXPECT_EQ(history.kind, fdds::KEEP_LAST_HISTORY_QOS);
    EXPECT_GE(history.depth, 64 * 128);
    EXPECT_GE(limits.max_samples_per_instance, history.depth);
    EXPECT_GE(limits.max_samples, history.depth);
  }
  EXPECT_EQ(reader(topics::kDecoderOutputStream.reader_profile).reliability().kind,
            fdds::RELIABLE_RELIABILITY_QOS);
}

TEST_F(QosProfiles, DesignPropertiesHold) {
  EXPECT_EQ(writer("eeg_info.writer").durability().kind, fdds::TRANSIENT_LOCAL_DURABILITY_QOS);
  const auto chunk = writer("eeg_chunk.writer");
  EXPECT_EQ(chunk.reliability().kind, fdds::RELIABLE_RELIABILITY_QOS);
  EXPECT_EQ(chunk.history().kind, fdds::KEEP_LAST_HISTORY_QOS);
  EXPECT_GT(seconds(chunk.deadline().period), 1.0 / 128.0);  // longer than one chunk period
  EXPECT_LT(seconds(chunk.deadline().period), 0.1);
  EXPECT_EQ(writer("marker.writer").history().kind, fdds::KEEP_ALL_HISTORY_QOS);
  const auto out = reader("decoder_output.reader");
  EXPECT_NEAR(seconds(out.deadline().period), 2.0 / 128.0, 0.001);  // ~2 periods
  EXPECT_LT(seconds(out.liveliness().lease_duration), 1.0);
  const auto state_rt = writer("robot_state.realtime.writer");
  EXPECT_EQ(state_rt.reliability().kind, fdds::BEST_EFFORT_RELIABILITY_QOS);
  EXPECT_EQ(state_rt.history().depth, 1);
  EXPECT_EQ(writer("robot_state.lockstep.writer").reliability().kind,
            fdds::RELIABLE_RELIABILITY_QOS);
  EXPECT_EQ(writer("joint_torques.lockstep.writer").reliability().kind,
            fdds::RELIABLE_RELIABILITY_QOS);
  EXPECT_EQ(writer("joint_torques.realtime.writer").history().depth, 1);
  EXPECT_EQ(writer("contact_plan.writer").durability().kind, fdds::TRANSIENT_LOCAL_DURABILITY_QOS);
  EXPECT_EQ(writer("operator_command.writer").durability().kind,
            fdds::TRANSIENT_LOCAL_DURABILITY_QOS);
}

TEST_F(QosProfiles, NoProfileWithoutATopic) {
  std::ifstream in(qos_file());
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string xml = ss.str();
  std::set<std::string> expected{std::string(kParticipantProfile)};
  for (const auto& t : topics::kAll) {
    expected.insert(std::string(t.writer_profile));
    expected.insert(std::string(t.reader_profile));
  }
  const std::regex re("profile_name=\"([^\"]+)\"");
  std::set<std::string> found;
  for (auto it = std::sregex_iterator(xml.begin(), xml.end(), re); it != std::sregex_iterator();
       ++it) {
    found.insert((*it)[1]);
  }
  EXPECT_EQ(found, expected);
}

TEST(QosFile, MissingFileIsNamed) {
  try {
    load_qos_profiles("/nonexistent/qos.xml");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/qos.xml: QoS profiles file not found"),
              std::string::npos);
  }
}

TEST(QosFile, MalformedFileIsRejected) {
  const auto p = std::filesystem::temp_directory_path() / "mindstep_bad_qos.xml";
  std::ofstream(p)
      << "<dds><profiles><data_writer profile_name=\"x\"><qos><reliability><kind>SOMETIMES";
  EXPECT_THROW(load_qos_profiles(p), std::runtime_error);
  std::filesystem::remove(p);
}
