#include "runtime/shutdown.h"

#include <csignal>
#include <thread>

namespace mindstep::runtime {

std::atomic<bool>& Shutdown::flag() {
  static std::atomic<bool> f{false};
  return f;
}

namespace {
void on_signal(int) { Shutdown::request(); }
}  // namespace

void Shutdown::install_signal_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;  // no SA_RESTART: blocking calls return so loops notice the flag
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

bool Shutdown::wait_for(std::chrono::nanoseconds d) {
  using namespace std::chrono;
  const auto end = steady_clock::now() + d;
  while (!requested()) {
    const auto now = steady_clock::now();
    if (now >= end) return false;
    std::this_thread::sleep_for(std::min<nanoseconds>(end - now, milliseconds(10)));
  }
  return true;
}

}  // namespace mindstep::runtime
