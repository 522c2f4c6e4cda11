// A tiny LCM peer for the multi-process tests:
//   lcm_probe send URL CHANNEL COUNT        publishes COUNT heartbeats, 20 ms apart
//   lcm_probe receive URL CHANNEL TIMEOUT_MS exits 0 on the first heartbeat from a probe

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>

#include <lcm/lcm-cpp.hpp>
#include <mmc/heartbeat_t.hpp>
#include <unistd.h>

#include "tools/lab/lcm_bridge/subscription.hpp"

int main(int argc, char** argv) {
  if (argc != 5) {
    std::fprintf(stderr, "usage: lcm_probe send|receive URL CHANNEL COUNT|TIMEOUT_MS\n");
    return 2;
  }
  const std::string mode = argv[1];
  lcm::LCM lcm(argv[2]);
  if (!lcm.good()) {
    std::fprintf(stderr, "lcm_probe: cannot open %s\n", argv[2]);
    return 3;
  }
  const std::string channel = argv[3];
  const long n = std::strtol(argv[4], nullptr, 10);
  if (mode == "send") {
    for (long i = 0; i < n; ++i) {
      mmc::heartbeat_t hb;
      hb.utime = i;
      hb.seq = i;
      hb.node = "probe";
      hb.pid = static_cast<int32_t>(getpid());
      hb.status = mmc::heartbeat_t::STATUS_OK;
      hb.message = "probe " + std::to_string(i);
      lcm.publish(channel, &hb);
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return 0;
  }
  bool received = false;
  mmc::lcm_bridge::Subscription<mmc::heartbeat_t> sub(lcm, channel, [&](const mmc::heartbeat_t& hb) {
    if (hb.node == "probe" && hb.message == "probe " + std::to_string(hb.seq)) {
      received = true;
      std::printf("received seq %lld from pid %d\n", static_cast<long long>(hb.seq), hb.pid);
    }
  });
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(n);
  while (!received && std::chrono::steady_clock::now() < deadline) lcm.handleTimeout(50);
  return received ? 0 : 1;
}
