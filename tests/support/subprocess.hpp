#pragma once
// Running the project's executables from tests: capture their output and exit code, or keep
// one running in the background for the length of a test.

#include <string>
#include <vector>

#include "tools/lab/process/child_process.hpp"

namespace mmc::testing {

struct ProcessResult {
  int exit_code = -1;  // 128 + signal when killed by a signal
  std::string out;
  std::string err;
};

/// Runs argv[0] with arguments, feeding `input` on stdin, and waits for it.
ProcessResult run_process(const std::vector<std::string>& argv, const std::string& input = "");

/// A background process, stopped (SIGTERM, then SIGKILL) when the object is destroyed.
using ChildProcess = process::ChildProcess;

}  // namespace mmc::testing
