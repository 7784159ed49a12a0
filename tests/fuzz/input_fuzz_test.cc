// Input fuzzing (issue 12, item 5): seeded mutations of real EEG files, of an EDF this test
// writes, and of every configuration file under deploy/, fed to the public readers. Property:
// each input loads or throws a std::exception with a non-empty message; never a crash, a hang
// (watchdog), std::bad_alloc, a non-std exception, or NaN in what was loaded. Built twice: as a
// regular test and, with -DMINDSTEP_SANITIZE_INPUTS=ON, under AddressSanitizer + UBSan.
// MINDSTEP_FUZZ_ITERATIONS scales the mutations per input (default in kDefaultIterations).

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <map>
#include <mutex>
#include <new>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "common/config.h"
#include "decoder/node/decoder_config.h"
#include "eeg/eeg_file_reader.h"
#include "eeg/eeg_limits.h"
#include "fuzz/mutator.h"
#include "source/source_config.h"
#include "support/edf_writer.h"
#include "support/shared_data.h"
#ifdef MINDSTEP_FUZZ_SCRIPTED_DECODER
#include "scripted_decoder/node/scripted_decoder_config.h"
#endif
#ifdef MINDSTEP_FUZZ_LAUNCHER
#include "launcher/deployment.h"
#endif
#ifdef MINDSTEP_FUZZ_PLANT
#include "plant/node/plant_node_config.h"
#endif
#ifdef MINDSTEP_FUZZ_CONTROLLER
#include "controller/node/controller_node_config.h"
#endif
#ifdef MINDSTEP_FUZZ_PLANNER
#include "planner/node/planner_node_config.h"
#endif

namespace mindstep::fuzz {
namespace {

namespace fs = std::filesystem;

constexpr int kDefaultIterations = 60;
// One input taking longer than this is a hang (a valid 2.5-MB EDF reads in ~20 ms).
constexpr double kHangS = 20.0;

int iterations() {
  if (const char* e = std::getenv("MINDSTEP_FUZZ_ITERATIONS")) {
    const int n = std::atoi(e);
    if (n > 0) return n;
  }
  return kDefaultIterations;
}

// Aborts the process with the case's description when one input runs longer than kHangS: a hang
// must not wait for CTest's timeout, which would not say which mutation hung.
class Watchdog {
 public:
  Watchdog() : thread_([this] { watch(); }) {}
  ~Watchdog() {
    stop_ = true;
    thread_.join();
  }
  void start(const std::string& what) {
    std::lock_guard lock(mutex_);
    what_ = what;
    started_ = std::chrono::steady_clock::now();
    running_ = true;
  }
  void done() {
    std::lock_guard lock(mutex_);
    running_ = false;
  }

 private:
  void watch() {
    while (!stop_) {
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
      std::lock_guard lock(mutex_);
      if (running_ &&
          std::chrono::steady_clock::now() - started_ > std::chrono::duration<double>(kHangS)) {
        std::fprintf(stderr, "input fuzz: HANG (> %g s) on %s\n", kHangS, what_.c_str());
        std::abort();
      }
    }
  }
  std::mutex mutex_;
  std::string what_;
  std::chrono::steady_clock::time_point started_;
  bool running_ = false;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

struct Tally {
  int loaded = 0, rejected = 0;
};

// Runs one input through a loader; returns true if it loaded. Failures of the property are
// reported with the case's description (enough to replay it: file, seed, mutation).
bool run_case(Watchdog& dog, const std::string& what, const std::function<void()>& load,
              Tally& tally) {
  dog.start(what);
  bool ok = false;
  try {
    load();
    ok = true;
  } catch (const std::bad_alloc&) {
    ADD_FAILURE() << what << ": std::bad_alloc reached the caller";
  } catch (const std::exception& e) {
    if (std::strlen(e.what()) == 0) ADD_FAILURE() << what << ": exception with an empty message";
  } catch (...) {
    ADD_FAILURE() << what << ": an exception not derived from std::exception";
  }
  dog.done();
  (ok ? tally.loaded : tally.rejected) += 1;
  return ok;
}

std::vector<char> slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// What a loaded recording must satisfy: finite, in-bounds rate, consistent shapes, finite data.
void check_recording(const eeg::Recording& r, const std::string& what) {
  if (!(r.sample_rate_hz >= eeg::kMinSampleRateHz && r.sample_rate_hz <= eeg::kMaxSampleRateHz)) {
    ADD_FAILURE() << what << ": loaded with sample rate " << r.sample_rate_hz << " Hz";
  }
  if (r.labels.size() != r.n_channels() || r.units.size() != r.n_channels()) {
    ADD_FAILURE() << what << ": " << r.labels.size() << " labels, " << r.units.size() << " units, "
                  << r.n_channels() << " channels";
  }
  if (!r.samples.allFinite()) ADD_FAILURE() << what << ": non-finite samples loaded";
  for (const auto& a : r.annotations) {
    if (!std::isfinite(a.onset_s) || !std::isfinite(a.duration_s)) {
      ADD_FAILURE() << what << ": annotation '" << a.text << "' at " << a.onset_s << " s lasting "
                    << a.duration_s << " s";
    }
  }
}

void fuzz_eeg_file(const std::vector<char>& original, const std::string& name,
                   const fs::path& scratch, std::uint64_t seed0, Watchdog& dog, Tally& tally) {
  const std::vector<HeaderField> fields = edf_header_fields(original);
  std::size_t header_bytes = 256;
  if (original.size() >= 256) {
    const long h = std::strtol(std::string(original.data() + 184, 8).c_str(), nullptr, 10);
    if (h > 0) header_bytes = static_cast<std::size_t>(h);
  }
  const fs::path file = scratch / ("fuzz_" + fs::path(name).filename().string());
  for (int i = 0; i < iterations(); ++i) {
    const std::uint64_t seed = seed0 + static_cast<std::uint64_t>(i);
    Mutator m(seed);
    Mutation mu;
    test::write_file(file, m.mutate_binary(original, fields, header_bytes, mu));
    const std::string what = name + " seed " + std::to_string(seed) + ": " + mu.description;
    run_case(
        dog, what, [&] { check_recording(eeg::read_recording(file), what); }, tally);
  }
  fs::remove(file);
}

fs::path scratch_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("mindstep_input_fuzz_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

TEST(InputFuzz, SelfWrittenEdf) {
  test::EdfSpec spec;
  spec.signals = {{"C3", 32}, {"Cz", 32}, {"C4", 32}};
  spec.records = 8;
  spec.record_duration = "0.25";
  const std::vector<char> original = test::edf_bytes(spec);
  const fs::path dir = scratch_dir("edf");
  Watchdog dog;
  Tally tally;
  // The unmutated file loads: the mutations start from an accepted input.
  test::write_file(dir / "plain.edf", original);
  ASSERT_TRUE(run_case(
      dog, "plain.edf", [&] { check_recording(eeg::read_recording(dir / "plain.edf"), "plain"); },
      tally));
  fuzz_eeg_file(original, "self-written.edf", dir, 1, dog, tally);
  RecordProperty("loaded", tally.loaded);
  std::printf("self-written EDF: %d mutations loaded, %d rejected\n", tally.loaded - 1,
              tally.rejected);
  // Both outcomes occur: mutations neither all fail the first check nor all miss the header.
  EXPECT_GT(tally.loaded, 1);
  EXPECT_GT(tally.rejected, iterations() / 4);
  fs::remove_all(dir);
}

TEST(InputFuzz, RealEegFiles) {
  MINDSTEP_REQUIRE_SHARED(eeg_dir, "data/eeg");
  // The fixtures (BDF, BDF+, stim channel, a CR-LF-damaged EDF+) and one PhysioNet EDF+ run: one
  // file per layout the reader handles, so the test stays within seconds.
  const std::vector<std::string> files = {
      "fixtures/Newtest17-256.bdf", "fixtures/test_bdf_stim_channel.bdf",
      "fixtures/test_generator_2.bdf", "fixtures/corrupted_crlf_S001R04.edf",
      "eegmmidb/S001R04.edf"};
  const fs::path dir = scratch_dir("real");
  Watchdog dog;
  Tally tally;
  std::uint64_t seed = 100000;
  for (const auto& f : files) {
    const fs::path p = eeg_dir / f;
    if (!fs::exists(p)) {
      ADD_FAILURE() << "shared EEG file missing: " << p;
      continue;
    }
    fuzz_eeg_file(slurp(p), f, dir, seed, dog, tally);
    seed += 100000;
  }
  std::printf("real EEG files: %d mutations loaded, %d rejected\n", tally.loaded, tally.rejected);
  EXPECT_GT(tally.loaded, 0);
  EXPECT_GT(tally.rejected, 0);
  fs::remove_all(dir);
}

// ---- configuration files ----

using Loader = std::function<void(const fs::path&)>;

// The public load entry point of each process, keyed by the top-level section it reads.
std::map<std::string, Loader> config_loaders() {
  std::map<std::string, Loader> l;
  l["source"] = [](const fs::path& p) {
    auto root = common::ConfigNode::load_file(p);
    const source::SourceConfig c = source::read_source_config(root);
    (void)source::make_backend(c);
  };
  l["decoder"] = [](const fs::path& p) {
    auto root = common::ConfigNode::load_file(p);
    (void)decoder::read_decoder_config(root);
  };
#ifdef MINDSTEP_FUZZ_SCRIPTED_DECODER
  l["scripted_decoder"] = [](const fs::path& p) {
    auto root = common::ConfigNode::load_file(p);
    (void)scripted_decoder::read_scripted_decoder_config(root);
  };
#endif
#ifdef MINDSTEP_FUZZ_LAUNCHER
  l["deployment"] = [](const fs::path& p) { (void)launcher::load_deployment(p); };
#endif
#ifdef MINDSTEP_FUZZ_PLANT
  for (const char* section : {"plant", "hold"}) {
    l[section] = [section](const fs::path& p) {
      auto root = common::ConfigNode::load_file(p);
      (void)plant::read_plant_node_config(root, section);
    };
  }
#endif
#ifdef MINDSTEP_FUZZ_CONTROLLER
  l["controller"] = [](const fs::path& p) {
    auto root = common::ConfigNode::load_file(p);
    (void)controller::read_controller_node_config(root);
  };
#endif
#ifdef MINDSTEP_FUZZ_PLANNER
  l["planner"] = [](const fs::path& p) {
    auto root = common::ConfigNode::load_file(p);
    (void)planner::read_planner_node_config(root);
  };
#endif
  return l;
}

std::string top_level_key(const std::string& text) {
  std::istringstream s(text);
  for (std::string l; std::getline(s, l);) {
    if (l.empty() || l[0] == '#' || l[0] == ' ') continue;
    const auto colon = l.find(':');
    if (colon != std::string::npos) return l.substr(0, colon);
  }
  return "";
}

std::string key_of(const std::string& line) {
  const auto b = line.find_first_not_of(' ');
  const auto colon = line.find(':');
  return b == std::string::npos || colon == std::string::npos ? line : line.substr(b, colon - b);
}

TEST(InputFuzz, DeployConfigFiles) {
  const fs::path deploy = test::source_dir() / "deploy";
  ASSERT_TRUE(fs::is_directory(deploy)) << deploy;
  // A copy of deploy/ beside a link to models/, so relative paths in the files still resolve.
  const fs::path dir = scratch_dir("config");
  fs::copy(deploy, dir / "deploy", fs::copy_options::recursive);
  fs::create_directory_symlink(test::source_dir() / "models", dir / "models");
  const auto loaders = config_loaders();
  Watchdog dog;
  Tally tally;
  std::vector<std::string> without_loader;
  std::uint64_t seed = 1000000;
  int files = 0;
  for (const auto& entry : fs::recursive_directory_iterator(deploy)) {
    if (entry.path().extension() != ".yaml") continue;
    ++files;
    const fs::path rel = fs::relative(entry.path(), deploy);
    const fs::path copy = dir / "deploy" / rel;
    const std::vector<char> bytes = slurp(entry.path());
    const std::string original(bytes.begin(), bytes.end());
    const std::string section = top_level_key(original);
    const auto it = loaders.find(section);
    const Loader load = it != loaders.end() ? it->second : [](const fs::path& p) {
      (void)common::ConfigNode::load_file(p);
    };
    if (it == loaders.end()) without_loader.push_back(rel.string() + " (" + section + ")");
    EXPECT_TRUE(run_case(
        dog, rel.string() + " as shipped", [&] { load(copy); }, tally))
        << rel << " as shipped does not load";
    for (int i = 0; i < iterations(); ++i, ++seed) {
      Mutator m(seed);
      Mutation mu;
      const std::string text = m.mutate_text(original, mu);
      test::write_file(copy, std::vector<char>(text.begin(), text.end()));
      const std::string what =
          rel.string() + " seed " + std::to_string(seed) + ": " + mu.description;
      const bool loaded = run_case(
          dog, what, [&] { load(copy); }, tally);
      // Only a process's own loader validates values; the bare YAML reader has no field types.
      if (loaded && mu.numeric_value_made_nan && it != loaders.end()) {
        // Every reader rejects NaN (common/config_archive); the decoder.stale_after_s,
        // plant.duration_s and plant.torque_timeout_s, and deployment.max_duration_s that this
        // test found, used to pass.
        ADD_FAILURE() << what << ": NaN accepted for " << section << "." << key_of(mu.edited_line)
                      << " (" << mu.edited_line << ")";
      }
    }
    test::write_file(copy, bytes);
  }
  EXPECT_GE(files, 10) << "deploy/ holds fewer configuration files than expected";
  for (const auto& f : without_loader) {
    std::printf("no loader in this build (only the YAML reader fuzzed): %s\n", f.c_str());
  }
  std::printf("configuration files: %d files, %d mutations loaded, %d rejected\n", files,
              tally.loaded, tally.rejected);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace mindstep::fuzz
