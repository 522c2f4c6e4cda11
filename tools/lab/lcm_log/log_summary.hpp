#pragma once
// What happened in a recorded lab run, from its event log (`mmc log-summary`): messages, bytes
// and rates per channel; every plan on MMC_PLAN; how the tracked workspace on MMC_STATE changed
// (each change of its structures or of the cubes tracked); the structures of the true table at
// the end (MMC_SIM_TRUTH, a simulated table only: how a run is judged); the last word of each
// node's heartbeat; the last coil currents measured.

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/polyomino_multiset.hpp"

namespace mmc::lcm_log {

struct ChannelStats {
  std::string channel;
  std::int64_t messages = 0;
  std::int64_t bytes = 0;
  std::int64_t first_utime = 0;
  std::int64_t last_utime = 0;
  /// Messages per second between the first and the last (0 for fewer than two).
  double rate_hz() const;
};

struct PlanRecord {
  double at_s = 0.0;  // since the start of the log
  std::int64_t seq = 0;
  std::int64_t goal_seq = 0;
  std::int64_t state_seq = 0;
  bool success = false;
  std::string failure;
  double cost = 0.0;
  double planning_time_s = 0.0;
  int n_local = 0;
  int motions = 0;
};

struct StateChange {
  double at_s = 0.0;
  std::int64_t seq = 0;
  int cubes = 0;  // tracked
  PolyominoMultiset shapes;
};

struct HeartbeatRecord {
  int status = 0;  // heartbeat_t::STATUS_*
  std::string message;
  std::int64_t beats = 0;
};

struct LogSummary {
  std::int64_t events = 0;
  std::int64_t first_utime = 0;
  std::int64_t last_utime = 0;
  std::vector<ChannelStats> channels;  // by channel name
  std::vector<PlanRecord> plans;
  std::vector<StateChange> state_changes;  // the first state, then every change
  std::int64_t states = 0;
  std::optional<PolyominoMultiset> last_truth;  // the true table's structures in its last MMC_SIM_TRUTH
  std::int64_t truths = 0;
  std::map<std::string, HeartbeatRecord> nodes;  // by node name, the last heartbeat
  std::optional<std::vector<double>> last_coil_currents;  // A, measured
  std::int64_t undecodable = 0;  // MMC_* messages that did not decode as their type
  std::uint64_t skipped_bytes = 0;  // of the file, not events (event_log.hpp)
  std::uint64_t skipped_places = 0;

  double duration_s() const { return 1e-6 * static_cast<double>(last_utime - first_utime); }
};

/// Reads the whole log, skipping what is not an event. Throws UserError when the file cannot be
/// opened or holds no event.
LogSummary summarize_log(const std::filesystem::path& path);

/// The summary as one JSON object (`mmc log-summary --json`): "events", "duration_s",
/// "channels" [{"channel", "messages", "bytes", "rate_hz"}], "plans" [{"at_s", "seq", "goal_seq",
/// "state_seq", "success", "failure", "cost_rad", "planning_time_s", "n_local", "motions"}],
/// "state_changes" [{"at_s", "seq", "cubes", "structures"}] (all of them), "states", "truths",
/// "last_truth" (structures as text, or null), "nodes" {name: {"status", "message", "beats"}},
/// "last_coil_currents_A" (or null), "undecodable", "skipped_bytes", "skipped_places".
nlohmann::ordered_json to_json(const LogSummary& summary);

/// The summary as text; at most `max_changes` state changes are listed (the first and the
/// last ones, with how many were left out).
void print_summary(std::ostream& out, const LogSummary& summary, std::size_t max_changes = 20);

}  // namespace mmc::lcm_log
