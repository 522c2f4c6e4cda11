#pragma once
// One line of a hardware-in-the-loop results file (JSON Lines): a closed-loop run and how it
// ended, judged by the simulator's truth.
//
//   {"key": "hil/sim_lab_lab_like/n=6/3/seed=1", "kind": "hil", "profile": "sim_lab_lab_like",
//    "n": 6, "sample": 3, "base_seed": 1, "seed": ..., "timeout_s": 900,
//    "assembled": true,               the last MMC_SIM_TRUTH holds the target
//    "truth_structures": "1x[...]", "believed_assembled": true,   what mmcd believed
//    "lab_time_s": 320.5, "wall_time_s": 110.2, "plans": 2, "replans": 1, "local_replans": 4,
//    "separations": 0,                times cubes were pulled apart by the table's emulated hand
//                                     (optional when read: 0 in files from before it existed)
//    "stale_plans": 0, "messages": 12000, "exit_code": 0, "failure": null, "target": {...}}
//
// `failure` says why a run did not assemble: mmcd's own reason, "the true table does not hold
// the target" when mmcd believed otherwise, or how the run ended (time limit, a node failed).

#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "core/json_reader.hpp"
#include "tools/analysis/hil/hil_suite.hpp"

namespace mmc::hil {

struct HilRecord {
  HilInstance instance;  // its key() is the line's "key"
  double timeout_s = 0.0;
  bool assembled = false;
  std::string truth_structures;
  bool believed_assembled = false;
  double lab_time_s = 0.0;
  double wall_time_s = 0.0;
  int plans = 0;
  int replans = 0;
  int local_replans = 0;
  int separations = 0;
  int stale_plans = 0;
  std::int64_t messages = 0;
  int exit_code = 0;
  std::string failure;  // empty when assembled
  std::string mmc_version;  // of the mmcd that ran it (core/version.hpp); "" in older files
  /// mmcd was stopped from outside (a signal) before the run ended: no verdict on the loop, so
  /// the run is not recorded and a resumed suite runs it again. Not written.
  bool interrupted = false;
  bool operator==(const HilRecord&) const = default;
};

nlohmann::ordered_json to_json(const HilRecord& record);
/// Reads a record; the instance's lab file is not needed (its profile name is).
HilRecord hil_record_from_json(const JsonReader& in);
/// Whether a results line is a hardware-in-the-loop record.
bool is_hil_record(const nlohmann::json& line);

}  // namespace mmc::hil
