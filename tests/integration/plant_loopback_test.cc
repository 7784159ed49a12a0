// The plant and a test torque publisher (mindstep-hold) as separate processes over DDS:
// - real time: 30 s at 1 kHz, the robot stays standing, missed torque samples and the loop's
//   period jitter are measured (reported as test properties);
// - lockstep: the same 5-s run twice gives bit-identical final states.

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "support/child_process.h"
#include "support/shared_data.h"

namespace {

// Runs plant + hold; returns the plant's final-state file lines keyed by their first word.
std::map<std::string, std::string> run(const std::string& mode, double duration, int domain,
                                       const std::string& tag) {
  const auto root = mindstep::test::source_dir();
  const std::string cfg = (root / "deploy/config").string();
  const std::string qos = (root / "deploy/qos/mindstep_qos.xml").string();
  const std::string out =
      (std::filesystem::temp_directory_path() / ("mindstep_plant_" + tag + ".txt")).string();
  std::filesystem::remove(out);
  const std::string dom = std::to_string(domain);
  pid_t hold = mindstep::test::spawn({MINDSTEP_HOLD_EXE, "--config", cfg + "/hold_hrp2.yaml",
                                      "--set", "hold.mode=" + mode, "--domain", dom, "--qos", qos,
                                      "--log-level", "warn"});
  mindstep::test::Reaper reap_hold{hold};
  pid_t plant = mindstep::test::spawn(
      {MINDSTEP_PLANT_EXE, "--config", cfg + "/plant_flat_ground.yaml", "--set",
       "plant.mode=" + mode, "--set", "plant.duration_s=" + std::to_string(duration), "--set",
       "plant.final_state_file=" + out, "--domain", dom, "--qos", qos, "--log-level", "warn"});
  EXPECT_EQ(mindstep::test::stop(plant, 0), 0);
  EXPECT_EQ(mindstep::test::stop(hold), 0);
  std::map<std::string, std::string> lines;
  std::ifstream in(out);
  for (std::string line; std::getline(in, line);) {
    const auto sp = line.find(' ');
    lines[line.substr(0, sp)] = line.substr(sp + 1);
  }
  return lines;
}

double field(const std::string& stats, const std::string& key) {
  std::istringstream ss(stats);
  for (std::string k, v; ss >> k >> v;) {
    if (k == key) return std::stod(v);
  }
  ADD_FAILURE() << "no " << key << " in stats: " << stats;
  return -1;
}

}  // namespace

TEST(PlantLoopback, RealTimeThirtySecondsStanding) {
  const auto r = run("realtime", 30.0, 161, "rt");
  ASSERT_TRUE(r.count("step")) << "the plant wrote no final state";
  EXPECT_EQ(r.at("step"), "30000");
  std::istringstream base(r.at("base_position"));
  double x, y, z;
  base >> x >> y >> z;
  EXPECT_GT(z, 0.6) << "the robot fell";
  EXPECT_LT(std::hypot(x, y), 0.05);
  const std::string& st = r.at("stats");
  const double missing = field(st, "missing"), overruns = field(st, "overruns");
  RecordProperty("missing_torque_steps", std::to_string(missing));
  RecordProperty("loop_overruns", std::to_string(overruns));
  RecordProperty("period_jitter_us", std::to_string(field(st, "jitter_us")));
  RecordProperty("max_period_us", std::to_string(field(st, "max_period_us")));
  std::printf("real-time 30 s: %s\n", st.c_str());
  // A non-real-time kernel shared with other tests cannot promise zero. Healthy runs missed
  // 162-256 of 60000 samples (a 60-s run) on an idle machine and 625-716 during a CI
  // build-and-test run (2 cores), about 1 %: 2 % tells those from a broken loop, which misses
  // thousands.
  EXPECT_LT(missing, 600) << st;
  EXPECT_GT(field(st, "torques"), 29500) << st;
}

TEST(PlantLoopback, LockstepIsBitReproducible) {
  const auto a = run("lockstep", 5.0, 162, "ls_a");
  const auto b = run("lockstep", 5.0, 163, "ls_b");
  ASSERT_TRUE(a.count("joint_position") && b.count("joint_position"));
  for (const char* key :
       {"step", "time", "base_position", "base_orientation", "joint_position", "joint_velocity"}) {
    EXPECT_EQ(a.at(key), b.at(key)) << key;
  }
  EXPECT_EQ(field(a.at("stats"), "missing"), 0);
  EXPECT_EQ(field(a.at("stats"), "torques"), 5000);
}
