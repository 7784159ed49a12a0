#include "runtime/heartbeat.h"

#include <unistd.h>

#include <chrono>

#include "common/clock.h"

namespace mindstep::runtime {

std::string instance_name() {
  char host[256] = {0};
  if (gethostname(host, sizeof(host) - 1) != 0) host[0] = '\0';
  std::string h(host);
  if (h.size() > 40) h.resize(40);
  return h + "-" + std::to_string(getpid());
}

HeartbeatPublisher::HeartbeatPublisher(Participant& participant, std::string component,
                                       Health& health, double rate_hz)
    : writer_(participant, topics::kHeartbeat),
      component_(std::move(component)),
      instance_(instance_name()),
      health_(health),
      rate_hz_(rate_hz) {
  thread_ = std::thread([this] { run(); });
}

HeartbeatPublisher::~HeartbeatPublisher() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
  publish_now();
}

void HeartbeatPublisher::publish_now() {
  const HealthSnapshot s = health_.snapshot_and_reset_periods();
  msg::Heartbeat hb;
  hb.component_name(component_);
  hb.instance_name(instance_);
  hb.state(static_cast<msg::ComponentState>(static_cast<int>(s.state)));
  hb.publish_time_ns(common::wall_time_ns());
  hb.loop_rate_hz(s.loop_rate_hz);
  hb.period_mean_us(s.period_mean_us);
  hb.period_jitter_us(s.period_jitter_us);
  hb.period_max_us(s.period_max_us);
  hb.overruns(s.overruns);
  hb.deadline_misses(s.deadline_misses);
  hb.samples_in(s.samples_in);
  hb.samples_out(s.samples_out);
  hb.message(s.message.substr(0, 255));
  writer_.write(hb);
}

void HeartbeatPublisher::run() {
  using namespace std::chrono;
  const auto period = duration_cast<nanoseconds>(duration<double>(1.0 / rate_hz_));
  auto next = steady_clock::now();
  while (!stop_) {
    next += period;
    while (!stop_ && steady_clock::now() < next) std::this_thread::sleep_for(milliseconds(10));
    if (!stop_) publish_now();
  }
}

}  // namespace mindstep::runtime
