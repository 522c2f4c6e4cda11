#pragma once
// The daemon's nodes as child processes: started in order, watched, restarted when they die
// (a bounded number of times), and stopped in reverse order — SIGTERM, then SIGKILL after the
// stop timeout — so the coil driver ramps the coils down while the simulated table still runs.
//
// Nodes run in process groups of their own (a terminal's Ctrl-C reaches only the daemon,
// which stops them in order) and receive SIGTERM should the daemon die. Their output goes to
// <log_dir>/<name>.log when a log folder is given, else to the daemon's own stderr.

#include <filesystem>
#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "tools/lab/process/child_process.hpp"

namespace mmc::mmcd {

struct NodeSpec {
  std::string name;               // "sim-node", "coil-driver", "vision", "record"
  std::vector<std::string> argv;  // argv[0] is the executable's path
  /// False for a node whose state a restart would lose (the simulated table's world).
  bool restartable = true;
};

class NodeSupervisor {
 public:
  NodeSupervisor(std::optional<std::filesystem::path> log_dir, int max_restarts, double stop_timeout,
                 std::ostream& log);
  /// Stops whatever still runs.
  ~NodeSupervisor();
  NodeSupervisor(const NodeSupervisor&) = delete;
  NodeSupervisor& operator=(const NodeSupervisor&) = delete;

  /// Starts a node. Throws UserError when it cannot be started.
  void start(NodeSpec spec);
  /// Looks after every node: one that died is restarted while it has restarts left (never
  /// after a configuration error, exit code 2). Returns why the lab cannot go on, once a node
  /// is gone for good.
  std::optional<std::string> check();
  /// Stops every node, the last started first. Returns true when each exited with 0.
  bool stop_all();

 private:
  struct Node {
    NodeSpec spec;
    std::unique_ptr<process::ChildProcess> process;
    int restarts = 0;
  };
  std::unique_ptr<process::ChildProcess> spawn(const NodeSpec& spec) const;

  std::optional<std::filesystem::path> log_dir_;
  int max_restarts_;
  double stop_timeout_;
  std::ostream& log_;
  std::vector<Node> nodes_;
};

}  // namespace mmc::mmcd
