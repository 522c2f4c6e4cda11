#pragma once
// Running the `mmc` command line from tests, and where its example files are.

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "tests/support/subprocess.hpp"

namespace mmc::testing {

/// tools/examples/targets in the source tree.
inline std::filesystem::path example_targets() {
  return std::filesystem::path(MMC_SOURCE_DIR) / "tools/examples/targets";
}

/// Runs `mmc args...` (the build's binary) and waits for it.
inline ProcessResult run_mmc(std::vector<std::string> args) {
  args.insert(args.begin(), MMC_BINARY);
  return run_process(args);
}

}  // namespace mmc::testing
