#include "coil_driver/coil_backend.hpp"

#include "coil_driver/firmware_link.hpp"
#include "coil_driver/pty_emulator.hpp"

namespace mmc::coil {
namespace {

class SimBackend final : public CoilBackend {
 public:
  std::string_view name() const override { return "sim"; }
  BackendReading exchange(const Vec3& setpoint, double) override {
    BackendReading r;
    r.link_ok = true;
    r.current = setpoint;
    r.last_seq_seen = sent_++;
    return r;
  }
  void reset_faults() override {}

 private:
  std::int64_t sent_ = 0;
};

class LinkBackend final : public CoilBackend {
 public:
  LinkBackend(std::string_view name, LinkSettings settings, std::unique_ptr<PtyEmulator> emulator)
      : name_(name), emulator_(std::move(emulator)), link_(std::move(settings)) {}

  std::string_view name() const override { return name_; }

  BackendReading exchange(const Vec3& setpoint, double now) override {
    if (emulator_) emulator_->service(now);
    BackendReading r;
    r.lost = link_.service(now) == LinkEvent::kLost;
    link_.send_setpoint(setpoint);
    r.link_ok = link_.up() && link_.telemetry().has_value();
    r.problem = link_.problem();
    if (const auto& t = link_.telemetry()) {
      r.current = t->current;
      r.temperature = t->temperature;
      r.device_faults = t->faults;
      r.last_seq_seen = t->last_seq;
    }
    return r;
  }

  void reset_faults() override { link_.send_reset(); }

 private:
  std::string_view name_;
  std::unique_ptr<PtyEmulator> emulator_;  // declared before the link: it outlives it
  FirmwareLink link_;
};

}  // namespace

std::unique_ptr<CoilBackend> make_backend(const CoilDriverConfig& config, double now) {
  switch (config.backend.kind) {
    case BackendKind::kSim: return std::make_unique<SimBackend>();
    case BackendKind::kSerial:
      return std::make_unique<LinkBackend>("serial", config.backend.link, nullptr);
    case BackendKind::kEmulator: {
      auto emulator = std::make_unique<PtyEmulator>(config.emulator, std::filesystem::path(), now);
      LinkSettings link = config.backend.link;
      link.device = emulator->device_path();
      return std::make_unique<LinkBackend>("emulator", link, std::move(emulator));
    }
  }
  return nullptr;
}

}  // namespace mmc::coil
