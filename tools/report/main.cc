// mindstep-brain-report: the summary of a brain-steered run, read from the files its components
// wrote in the run folder — the controller's run summary, the decoder's, the simulated user's
// and the plant's final state — with the paper's timing table measured in this run next to the
// paper's own figures (§6; Xeon E5-2687W, real time at 200 Hz control).
//   mindstep-brain-report RUN_DIR [--prefix brain_stair]
// Exit codes as every mindstep program: 0 when the plan was done, 1 when it was not, 2 when a
// summary is missing or unreadable (the message names the file), 3 bad command line.

#include <yaml-cpp/yaml.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include "common/exit_code.h"

namespace {

namespace fs = std::filesystem;

struct MissingFile : std::runtime_error {
  using std::runtime_error::runtime_error;
};

YAML::Node load(const fs::path& file) {
  if (!fs::exists(file)) throw MissingFile(file.string() + ": not found (did the component run?)");
  try {
    return YAML::LoadFile(file.string());
  } catch (const YAML::Exception& e) {
    throw MissingFile(file.string() + ": " + e.what());
  }
}

template <class T>
T get(const YAML::Node& n, const char* key, T fallback) {
  return n && n[key] ? n[key].as<T>(fallback) : fallback;
}

// "stats ... step_mean_us X ..." of the plant's final state file.
double plant_stat(const fs::path& file, const std::string& key) {
  std::ifstream in(file);
  if (!in) throw MissingFile(file.string() + ": not found (did the plant run?)");
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("stats ", 0) != 0) continue;
    std::istringstream words(line);
    for (std::string w; words >> w;) {
      if (w == key && words >> w) return std::stod(w);
    }
  }
  return -1.0;
}

std::string us_or_ms(double us) {
  char text[32];
  if (us < 1000.0)
    std::snprintf(text, sizeof text, "%.2f us", us);
  else
    std::snprintf(text, sizeof text, "%.3f ms", us * 1e-3);
  return text;
}

void print_user(const YAML::Node& user, double step_m) {
  std::printf("user (%s, %s): ", get<std::string>(user, "profile", "?").c_str(),
              get<std::string>(user, "goal", "?").c_str());
  std::printf("imagined up %.1f s, down %.1f s; %d lapses, %d pushes\n",
              get<double>(user, "imagined_up_s", 0), get<double>(user, "imagined_down_s", 0),
              get<int>(user, "lapses", 0), get<int>(user, "pushes", 0));
  const YAML::Node segs = user["segments"];
  if (!segs || segs.size() == 0) return;
  std::printf("way-point height, wanted -> reached (mean error over each part's second half):\n");
  for (const auto& s : segs) {
    std::printf("  %6.1f-%6.1f s: %.3f -> %.3f m (%.1f cm)\n", s["start_s"].as<double>(),
                s["end_s"].as<double>(), s["wanted_m"].as<double>(), s["final_m"].as<double>(),
                s["mean_abs_error_m"].as<double>() * 100.0);
  }
  const double change = get<double>(user, "intended_change_m", 0.0);
  std::printf("  intended change %.3f m = %.0f commands of %.0f mm; largest final error %.1f cm\n",
              change, change / step_m, step_m * 1e3,
              get<double>(user, "max_final_error_m", 0.0) * 100.0);
}

int report(const fs::path& dir, const std::string& prefix) {
  const YAML::Node ctl = load(dir / (prefix + "_summary.yaml"));
  const YAML::Node dec = load(dir / "brain_decoder_summary.yaml")["decoder_run"];
  const YAML::Node user = load(dir / (prefix + "_user.yaml"));
  const fs::path plant = dir / (prefix + "_final_state.txt");
  const std::string outcome = get<std::string>(ctl, "outcome", "?");
  std::printf("=== brain-steered run: %s ===\n", prefix.c_str());
  std::printf("outcome: %s", outcome.c_str());
  if (get<double>(ctl, "done_time", -1) >= 0)
    std::printf(" (plan done at t = %.2f s)", get<double>(ctl, "done_time", 0));
  std::printf("\n");
  if (ctl["fall"]) std::printf("fall: %s\n", ctl["fall"].as<std::string>().c_str());
  const YAML::Node cal = dec["calibration"];
  std::printf("decoder: %s chose %s; calibration CV AUC %.3f, accuracy %.3f\n",
              get<std::string>(cal, "method", "?").c_str(),
              get<std::string>(cal, "chosen", "?").c_str(), get<double>(cal, "cv_auc", 0),
              get<double>(cal, "cv_accuracy", 0));
  std::printf(
      "commands: applied up %d / down %d (decoder sent +%d / -%d; the rest came while no "
      "link moved)\n",
      get<int>(ctl, "commands_up", 0), get<int>(ctl, "commands_down", 0),
      get<int>(dec, "commands_plus", 0), get<int>(dec, "commands_minus", 0));
  print_user(user, 0.005);
  std::printf("FSM transitions:\n");
  for (const auto& t : ctl["transitions"]) std::printf("  %s\n", t.as<std::string>().c_str());
  const YAML::Node tm = dec["timing"];
  std::printf("timing, this run (2 cores, lockstep) | paper (Xeon E5-2687W, real time):\n");
  if (ctl["plan_report"]) {
    // The planner's report ends with its time: "..., 0.24404 s".
    const std::string r = ctl["plan_report"].as<std::string>();
    const auto comma = r.rfind(", ");
    std::printf("  planning (the planner process)          %s | 2.7 s\n",
                comma == std::string::npos ? r.c_str() : r.substr(comma + 2).c_str());
  } else
    std::printf("  planning                                (plan from a file) | 2.7 s\n");
  std::printf("  whole-body control tick (QP and all)    %s | 2.661 ms at 200 Hz\n",
              us_or_ms(get<double>(ctl, "tick_mean_us", 0)).c_str());
  std::printf("  simulation step (1 kHz)                 %s | 0.389 ms\n",
              us_or_ms(plant_stat(plant, "step_mean_us")).c_str());
  std::printf("  BCI buffering per EEG sample            %s | 0.137 ms\n",
              us_or_ms(get<double>(tm, "buffering_us_per_sample", 0)).c_str());
  std::printf("  classification at 128 Hz, c_t = 0      %s | 0.204 ms\n",
              us_or_ms(get<double>(tm, "classification_us_no_command", 0)).c_str());
  std::printf("  classification at 128 Hz, c_t = +-1    %s | 6.20 ms\n",
              us_or_ms(get<double>(tm, "classification_us_command", 0)).c_str());
  std::printf("  decoder training (with selection)       %.2f s | ~30 min session\n",
              get<double>(cal, "training_s", 0));
  std::printf(
      "  EEG chunk -> answering torque, median / p99 %s / %s (lockstep: includes the "
      "waits of the simulated clock)\n",
      us_or_ms(get<double>(ctl, "command_latency_median_us", 0)).c_str(),
      us_or_ms(get<double>(ctl, "command_latency_p99_us", 0)).c_str());
  return outcome == "done" ? mindstep::common::kExitOk : mindstep::common::kExitRuntime;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Summary of a brain-steered run from its component summaries"};
  std::string dir, prefix = "brain_stair";
  app.add_option("run_dir", dir, "run folder (the components' working directory)")->required();
  app.add_option("--prefix", prefix, "summary file prefix: brain_stair, brain_kerb")
      ->capture_default_str();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return mindstep::common::usage_exit_code(app.exit(e));
  }
  try {
    return report(dir, prefix);
  } catch (const MissingFile& e) {
    std::cerr << "mindstep-brain-report: " << e.what() << "\n";
    return mindstep::common::kExitBadInput;
  } catch (const YAML::Exception& e) {
    std::cerr << "mindstep-brain-report: " << dir << ": " << e.what() << "\n";
    return mindstep::common::kExitBadInput;
  }
}
