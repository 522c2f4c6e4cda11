#pragma once
// Running the project's executables from tests: capture their output and exit code, or keep
// one running in the background for the length of a test.

#include <sys/types.h>

#include <string>
#include <vector>

namespace mmc::testing {

struct ProcessResult {
  int exit_code = -1;  // 128 + signal when killed by a signal
  std::string out;
  std::string err;
};

/// Runs argv[0] with arguments, feeding `input` on stdin, and waits for it.
ProcessResult run_process(const std::vector<std::string>& argv, const std::string& input = "");

/// A background process, killed (SIGTERM, then SIGKILL) when the object is destroyed.
class ChildProcess {
 public:
  explicit ChildProcess(const std::vector<std::string>& argv);
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  pid_t pid() const { return pid_; }
  /// Sends `signal` (0: none, only wait) and waits up to `timeout_s` for the exit; returns the
  /// exit code, or −1 on timeout (the process is then killed).
  int stop(int signal, double timeout_s);

 private:
  pid_t pid_ = -1;
  int exit_code_ = -1;
};

}  // namespace mmc::testing
