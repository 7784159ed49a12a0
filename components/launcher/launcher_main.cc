// mindstep-launcher: starts a deployment's components, supervises them (exit codes and
// heartbeats), and stops them cleanly. Headless; the exit code says how the run ended:
// 0 the run ended as planned (or was interrupted), 1 a required component failed, 2 bad deployment.

#include <signal.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <map>
#include <mutex>
#include <thread>

#include "common/clock.h"
#include "launcher/deployment.h"
#include "launcher/process_supervisor.h"
#include "mindstep/msg/HeartbeatPubSubTypes.h"
#include "runtime/component_main.h"
#include "runtime/reader.h"
#include "runtime/shutdown.h"

using namespace mindstep;

namespace {

struct HeartbeatView {
  std::int64_t last_ns = 0;
  msg::Heartbeat last;
};

std::filesystem::path self_dir() {
  char buf[4096];
  const ssize_t n = readlink("/proc/self/exe", buf, sizeof(buf) - 1);
  if (n <= 0) return {};
  buf[n] = '\0';
  return std::filesystem::path(buf).parent_path();
}

int run(const std::string& deployment_file, runtime::ComponentContext& ctx) {
  ctx.config.finish();
  const launcher::Deployment dep = launcher::load_deployment(deployment_file);
  runtime::DdsSettings dds = ctx.dds;
  dds.domain_id = dep.domain_id;

  // Heartbeats of the deployment's components, to report health and notice silent ones.
  std::mutex mutex;
  std::map<std::string, HeartbeatView> beats;
  runtime::Participant participant(dds, "launcher");
  runtime::Reader<msg::HeartbeatPubSubType> heartbeats(
      participant, runtime::topics::kHeartbeat,
      {[&](const msg::Heartbeat& hb, const auto&) {
         std::lock_guard lock(mutex);
         auto& v = beats[hb.component_name().to_string()];
         v.last_ns = common::monotonic_ns();
         v.last = hb;
       },
       {},
       {}});

  launcher::ProcessSupervisor supervisor;
  const auto here = self_dir();
  std::map<std::size_t, const launcher::ComponentSpec*> spec_of;
  for (const auto& c : dep.components) {
    if (c.start_delay_s > 0 &&
        runtime::Shutdown::wait_for(std::chrono::duration_cast<std::chrono::nanoseconds>(
            std::chrono::duration<double>(c.start_delay_s)))) {
      break;
    }
    const auto exe = launcher::find_executable(c.executable, here);
    if (!exe) {
      spdlog::error("{}: executable '{}' not found next to the launcher or on PATH", c.name,
                    c.executable);
      supervisor.stop_all(std::chrono::milliseconds(int(dep.stop_timeout_s * 1000)));
      return 2;
    }
    std::vector<std::string> argv{exe->string(), "--domain", std::to_string(dep.domain_id)};
    if (!c.config.empty()) {
      argv.push_back("--config");
      argv.push_back(c.config.string());
    }
    argv.insert(argv.end(), c.args.begin(), c.args.end());
    const auto idx = supervisor.start(c.name, argv);
    spec_of[idx] = &c;
    spdlog::info("started {} (pid {})", c.name, supervisor.pid(idx));
  }

  int rc = 0;
  bool done = false;
  const auto t0 = std::chrono::steady_clock::now();
  auto next_report = t0 + std::chrono::seconds(5);
  while (!done && !runtime::Shutdown::requested()) {
    for (const auto& e : supervisor.poll()) {
      const auto* spec = spec_of.at(e.index);
      if (e.exit_code == 0) {
        spdlog::info("{} finished", spec->name);
        if (spec->ends_run) done = true;
      } else {
        if (spec->required) {
          spdlog::error("{} exited with code {}", spec->name, e.exit_code);
          rc = 1;
          done = true;
        } else {
          spdlog::warn("{} exited with code {}", spec->name, e.exit_code);
        }
      }
    }
    if (supervisor.running_count() == 0) done = true;
    const auto now = std::chrono::steady_clock::now();
    if (dep.max_duration_s > 0 && now - t0 > std::chrono::duration<double>(dep.max_duration_s)) {
      spdlog::info("max_duration_s = {} reached, stopping", dep.max_duration_s);
      done = true;
    }
    if (now >= next_report) {
      next_report += std::chrono::seconds(5);
      std::lock_guard lock(mutex);
      for (const auto& [name, v] : beats) {
        const double age = (common::monotonic_ns() - v.last_ns) * 1e-9;
        spdlog::info(
            "health {}: period {:.1f} us (jitter {:.1f}, max {:.1f}), overruns {}, deadline misses "
            "{}, in {}, out {}{}{}",
            name, v.last.period_mean_us(), v.last.period_jitter_us(), v.last.period_max_us(),
            v.last.overruns(), v.last.deadline_misses(), v.last.samples_in(), v.last.samples_out(),
            age > 3.0 ? fmt::format(", SILENT for {:.1f} s", age) : "",
            v.last.message().size() == 0 ? "" : ", last message: " + v.last.message().to_string());
      }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  for (const auto& e :
       supervisor.stop_all(std::chrono::milliseconds(int(dep.stop_timeout_s * 1000)))) {
    const auto* spec = spec_of.at(e.index);
    // 143 = SIGTERM delivered before the component installed its handler; 0 = clean shutdown.
    if (e.exit_code != 0 && e.exit_code != 128 + SIGTERM) {
      spdlog::warn("{} stopped with code {}", spec->name, e.exit_code);
    }
  }
  spdlog::info("deployment {} ended ({})", dep.name,
               rc == 0 ? "ok" : "a required component failed");
  return rc;
}

}  // namespace

int main(int argc, char** argv) {
  auto deployment = std::make_shared<std::string>();
  runtime::ComponentMain main{
      "launcher", "Starts, supervises and stops a mindstep deployment",
      [deployment](CLI::App& app) {
        app.add_option("deployment", *deployment, "deployment YAML (deploy/*.yaml)")
            ->required()
            ->check(CLI::ExistingFile);
        app.footer("Deployment file keys (key = default):\n" + launcher::deployment_keys());
      },
      [deployment](runtime::ComponentContext& ctx) { return run(*deployment, ctx); }};
  return runtime::run_component(main, argc, argv);
}
