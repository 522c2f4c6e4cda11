#pragma once
// What the live view shows, kept up to date from the bus: the latest tracked state, simulator
// truth, plan, field command, coil status and what mmcd is doing (its heartbeat's message: the
// plan step it executes), as one JSON document (docs/formats.md, "Live view").
//
// LCM handlers update it on the node's thread; the HTTP server reads it from its own threads.
// Every update raises a version number, so a page's event stream sends only what is new.

#include <array>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <optional>
#include <string>

#include <mmc/coil_status_t.hpp>
#include <mmc/field_cmd_t.hpp>
#include <mmc/heartbeat_t.hpp>
#include <mmc/plan_t.hpp>
#include <mmc/sim_truth_t.hpp>
#include <mmc/workspace_state_t.hpp>
#include <nlohmann/json.hpp>

namespace mmc::live_view {

/// The lab's fixed facts the page draws against.
struct LabFacts {
  double width = 0.0;        // m, inside the walls
  double height = 0.0;
  double cube_radius = 0.0;  // m
  std::optional<std::array<double, 3>> max_current;  // A per coil, when the lab has coils
};

class LiveSnapshot {
 public:
  explicit LiveSnapshot(const LabFacts& facts);
  LiveSnapshot(const LiveSnapshot&) = delete;
  LiveSnapshot& operator=(const LiveSnapshot&) = delete;

  void on_state(const workspace_state_t& state);
  void on_truth(const sim_truth_t& truth);
  void on_plan(const plan_t& plan);
  void on_field(const field_cmd_t& field);
  void on_coils(const coil_status_t& status);
  /// Only mmcd's heartbeats; the other nodes' are left out.
  void on_heartbeat(const heartbeat_t& beat);

  /// The whole view as JSON text, with its version as "version".
  std::string json() const;
  std::uint64_t version() const;
  /// Waits up to `timeout` for a version above `seen`, or until stop(); true when there is one.
  bool wait_newer(std::uint64_t seen, std::chrono::milliseconds timeout) const;
  /// Wakes every waiter for good (the server is stopping).
  void stop();
  bool stopped() const;

 private:
  void changed(const char* key, nlohmann::json value);

  mutable std::mutex mutex_;
  mutable std::condition_variable cv_;
  nlohmann::json view_;
  std::uint64_t version_ = 0;
  bool stopped_ = false;
};

}  // namespace mmc::live_view
