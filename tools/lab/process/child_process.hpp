#pragma once
// A child process owned by an object: started in the constructor, stopped (SIGTERM, then
// SIGKILL) and reaped in the destructor, so no node outlives the daemon or test that started
// it, and no zombie is left behind.
//
//   ChildProcess vision({"/usr/bin/mmc", "vision", "--config", "vision.json"},
//                       {.own_process_group = true, .parent_death_signal = SIGTERM});
//   if (const std::optional<int> code = vision.poll()) ... it exited with *code ...
//   vision.stop(SIGTERM, 10.0);
//
// The child starts with no blocked signals (a parent's StopSignal blocks SIGINT and SIGTERM,
// and a blocked mask would otherwise be inherited across exec).

#include <sys/types.h>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace mmc::process {

struct SpawnOptions {
  /// Start the child in a process group of its own: a terminal's Ctrl-C then reaches only the
  /// parent, which stops its children in the order it chooses.
  bool own_process_group = false;
  /// Signal the child receives when the thread that started it dies (0: none), so children
  /// of a killed parent stop too. Start children from a thread that lives as long as they do.
  int parent_death_signal = 0;
  /// Append the child's stdout and stderr to this file (inherited when empty).
  std::filesystem::path log_file;
};

class ChildProcess {
 public:
  /// Starts argv[0] (a path) with arguments. Throws std::runtime_error, naming the program,
  /// when it cannot be started (no such file, not executable, log file not writable).
  explicit ChildProcess(const std::vector<std::string>& argv, const SpawnOptions& options = {});
  /// Stops the child like stop(SIGTERM, 5.0) if it still runs.
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  pid_t pid() const { return pid_; }
  /// Whether the child has not been seen to exit yet (poll() to find out).
  bool running() const { return pid_ > 0; }
  /// The exit code once the child has exited (128 + signal when a signal killed it), without
  /// waiting; nullopt while it runs.
  std::optional<int> poll();
  /// Sends `signal` to the child, if it runs.
  void signal(int signal);
  /// Sends `signal` (0: none, only wait) and waits up to `timeout_s` for the exit; returns the
  /// exit code, or −1 on timeout (the child is then killed with SIGKILL and reaped).
  int stop(int signal, double timeout_s);

 private:
  pid_t pid_ = -1;
  int exit_code_ = -1;
};

}  // namespace mmc::process
