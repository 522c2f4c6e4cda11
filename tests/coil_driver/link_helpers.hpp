#pragma once
// Running a host link against emulators in real time, for the end-to-end tests.

#include <chrono>
#include <functional>
#include <thread>

#include "coil_driver/firmware_link.hpp"
#include "coil_driver/pty_emulator.hpp"

namespace mmc::coil::testing {

inline double seconds_now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

/// Services `emulator` (if any) and `link` about every millisecond, handing each round's link
/// event to `each`, until `done` holds; false if it did not within `timeout_s` (a hang guard,
/// not a speed requirement).
inline bool pump_until(PtyEmulator* emulator, FirmwareLink& link, const std::function<bool()>& done,
                       double timeout_s = 10.0,
                       const std::function<void(LinkEvent)>& each = [](LinkEvent) {}) {
  const double deadline = seconds_now() + timeout_s;
  while (seconds_now() < deadline) {
    if (emulator != nullptr) emulator->service(seconds_now());
    each(link.service(seconds_now()));
    if (done()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return false;
}

}  // namespace mmc::coil::testing
