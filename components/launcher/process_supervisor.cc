#include "launcher/process_supervisor.h"

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <stdexcept>
#include <thread>

extern char** environ;

namespace mindstep::launcher {

ProcessSupervisor::~ProcessSupervisor() { stop_all(std::chrono::milliseconds(2000)); }

std::size_t ProcessSupervisor::start(const std::string& name,
                                     const std::vector<std::string>& argv) {
  if (argv.empty()) throw std::invalid_argument("start " + name + ": empty command");
  std::vector<char*> cargv;
  for (const auto& a : argv) cargv.push_back(const_cast<char*>(a.c_str()));
  cargv.push_back(nullptr);
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP | POSIX_SPAWN_SETSIGMASK);
  posix_spawnattr_setpgroup(&attr, 0);
  sigset_t empty;
  sigemptyset(&empty);
  posix_spawnattr_setsigmask(&attr, &empty);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, argv[0].c_str(), nullptr, &attr, cargv.data(), environ);
  posix_spawnattr_destroy(&attr);
  if (rc != 0) {
    throw std::runtime_error("cannot start " + name + " (" + argv[0] + "): " + std::strerror(rc));
  }
  children_.push_back({name, pid, true});
  return children_.size() - 1;
}

namespace {
int decode_status(int status) {
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return 255;
}
}  // namespace

std::vector<ChildExit> ProcessSupervisor::poll() {
  std::vector<ChildExit> out;
  for (std::size_t i = 0; i < children_.size(); ++i) {
    auto& c = children_[i];
    if (!c.running) continue;
    int status = 0;
    const pid_t r = waitpid(c.pid, &status, WNOHANG);
    if (r == c.pid) {
      c.running = false;
      out.push_back({i, decode_status(status)});
    } else if (r < 0 && errno == ECHILD) {
      c.running = false;
      out.push_back({i, 255});
    }
  }
  return out;
}

std::vector<ChildExit> ProcessSupervisor::stop_all(std::chrono::milliseconds timeout) {
  std::vector<ChildExit> exits;
  for (std::size_t i = children_.size(); i-- > 0;) {
    if (children_[i].running) kill(-children_[i].pid, SIGTERM);  // the whole process group
  }
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (running_count() > 0 && std::chrono::steady_clock::now() < end) {
    for (auto& e : poll()) exits.push_back(e);
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  for (auto& c : children_) {
    if (c.running) kill(-c.pid, SIGKILL);
  }
  while (running_count() > 0) {
    for (auto& e : poll()) exits.push_back(e);
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return exits;
}

bool ProcessSupervisor::running(std::size_t index) const { return children_.at(index).running; }

std::size_t ProcessSupervisor::running_count() const {
  std::size_t n = 0;
  for (const auto& c : children_) n += c.running ? 1 : 0;
  return n;
}

std::optional<std::filesystem::path> find_executable(const std::string& name,
                                                     const std::filesystem::path& self_dir) {
  namespace fs = std::filesystem;
  auto ok = [](const fs::path& p) {
    return fs::is_regular_file(p) && access(p.c_str(), X_OK) == 0;
  };
  if (name.find('/') != std::string::npos) {
    if (ok(name)) return fs::path(name);
    return std::nullopt;
  }
  if (!self_dir.empty() && ok(self_dir / name)) return self_dir / name;
  if (const char* path = std::getenv("PATH")) {
    std::stringstream ss(path);
    for (std::string dir; std::getline(ss, dir, ':');) {
      if (!dir.empty() && ok(fs::path(dir) / name)) return fs::path(dir) / name;
    }
  }
  return std::nullopt;
}

}  // namespace mindstep::launcher
