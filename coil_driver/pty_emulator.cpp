#include "coil_driver/pty_emulator.hpp"

#include <vector>

namespace mmc::coil {

PtyEmulator::PtyEmulator(EmulatorSettings settings, std::filesystem::path link, double now)
    : terminal_(std::move(link)), device_(std::move(settings), now) {}

void PtyEmulator::service(double now) {
  std::vector<std::uint8_t> received;
  // The terminal keeps its own slave open, so the master never reads "gone"; whatever it
  // reports, the emulator goes on like firmware with nobody listening.
  terminal_.master().read_available(received);
  device_.receive(received, now);
  device_.advance(now);
  const std::vector<std::uint8_t> answer = device_.take_output();
  terminal_.master().write(answer);
}

}  // namespace mmc::coil
