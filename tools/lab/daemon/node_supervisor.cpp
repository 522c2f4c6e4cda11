#include "tools/lab/daemon/node_supervisor.hpp"

#include <signal.h>

#include <stdexcept>

#include "core/error.hpp"

namespace mmc::mmcd {
namespace {

constexpr int kConfigurationError = 2;  // the exit code of a node that rejected its input

}  // namespace

NodeSupervisor::NodeSupervisor(std::optional<std::filesystem::path> log_dir, int max_restarts, double stop_timeout,
                               std::ostream& log)
    : log_dir_(std::move(log_dir)), max_restarts_(max_restarts), stop_timeout_(stop_timeout), log_(log) {}

NodeSupervisor::~NodeSupervisor() { stop_all(); }

std::unique_ptr<process::ChildProcess> NodeSupervisor::spawn(const NodeSpec& spec) const {
  process::SpawnOptions options;
  options.own_process_group = true;
  options.parent_death_signal = SIGTERM;
  if (log_dir_) options.log_file = *log_dir_ / (spec.name + ".log");
  try {
    return std::make_unique<process::ChildProcess>(spec.argv, options);
  } catch (const std::runtime_error& e) {
    throw UserError("mmcd: node " + spec.name + ": " + e.what());
  }
}

void NodeSupervisor::start(NodeSpec spec) {
  Node node{std::move(spec), nullptr, 0};
  node.process = spawn(node.spec);
  log_ << "mmcd: started " << node.spec.name << " (pid " << node.process->pid() << ")" << std::endl;
  nodes_.push_back(std::move(node));
}

std::optional<std::string> NodeSupervisor::check() {
  for (Node& node : nodes_) {
    if (!node.process) continue;
    const std::optional<int> code = node.process->poll();
    if (!code) continue;
    const std::string died = node.spec.name + " exited with code " + std::to_string(*code);
    node.process.reset();
    if (!node.spec.restartable || *code == kConfigurationError || node.restarts >= max_restarts_) {
      const std::string why = !node.spec.restartable   ? " (it cannot be restarted without losing its state)"
                              : *code == kConfigurationError ? " (a configuration error: see its log)"
                                                             : " (no restarts left)";
      return died + why;
    }
    ++node.restarts;
    log_ << "mmcd: " << died << "; restart " << node.restarts << " of " << max_restarts_ << std::endl;
    node.process = spawn(node.spec);
  }
  return std::nullopt;
}

bool NodeSupervisor::stop_all() {
  bool clean = true;
  for (auto it = nodes_.rbegin(); it != nodes_.rend(); ++it) {
    if (!it->process) continue;
    const int code = it->process->stop(SIGTERM, stop_timeout_);
    if (code == -1) {
      log_ << "mmcd: " << it->spec.name << " did not stop within " << stop_timeout_ << " s: killed" << std::endl;
    } else {
      log_ << "mmcd: " << it->spec.name << " stopped (exit code " << code << ")" << std::endl;
    }
    clean = clean && code == 0;
    it->process.reset();
  }
  nodes_.clear();
  return clean;
}

}  // namespace mmc::mmcd
