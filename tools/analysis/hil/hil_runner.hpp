#pragma once
// Running the hardware-in-the-loop suite: every instance is one `mmcd --private-network` run
// (its own network namespace, so runs in parallel never hear each other), recorded, then judged
// from its recorded MMC_SIM_TRUTH. Results go to a JSON Lines file that a rerun of the same
// command resumes, as the planning experiments do.

#include <filesystem>
#include <functional>
#include <vector>

#include "tools/analysis/hil/hil_record.hpp"
#include "tools/analysis/hil/hil_suite.hpp"

namespace mmc::hil {

struct HilSettings {
  std::filesystem::path mmcd;      // the daemon's executable
  std::filesystem::path work_dir;  // runs are made and recorded below it
  double timeout_s = 900.0;        // per run, wall clock (mmcd's --timeout)
  bool keep_runs = false;          // keep each run's folder (lab files, log, video)
};

/// Runs one instance and judges it.
HilRecord run_hil_instance(const HilInstance& instance, const HilSettings& settings);

struct HilProgress {
  std::size_t total = 0;
  std::size_t already_done = 0;
  std::size_t run = 0;
  std::size_t assembled = 0;
  std::size_t interrupted = 0;  // runs stopped from outside, not recorded
};

/// Runs the instances not yet in `output` on `jobs` runs at once, appending a record as each
/// ends (an interrupted run is left out, to be run again on resuming). Throws UserError for an unreadable output file.
HilProgress run_hil(const std::vector<HilInstance>& instances, const std::filesystem::path& output, int jobs,
                    const HilSettings& settings, const std::function<void(const HilProgress&)>& on_progress = {});

/// Every record of a results file (UserError "path:line: ..." for a line that is not one).
std::vector<HilRecord> read_hil_results(const std::filesystem::path& path);

}  // namespace mmc::hil
