#include "tools/lab/daemon/daemon.hpp"

#include <cmath>
#include <string>

#include <fmt/format.h>
#include <lcm/lcm-cpp.hpp>
#include <mmc/coil_status_t.hpp>
#include <mmc/field_cmd_t.hpp>
#include <mmc/goal_t.hpp>
#include <mmc/heartbeat_t.hpp>
#include <mmc/lab_clock_t.hpp>
#include <mmc/separation_request_t.hpp>
#include <mmc/workspace_state_t.hpp>
#include <nlohmann/json.hpp>

#include "coil_driver/faults.hpp"
#include "core/file_format.hpp"
#include "core/json_reader.hpp"
#include "core/version.hpp"
#include "sim/sim_params.hpp"
#include "tools/lab/config/lab_bundle.hpp"
#include "tools/lab/config/lab_clock.hpp"
#include "tools/lab/lcm_bridge/convert.hpp"
#include "tools/lab/lcm_bridge/subscription.hpp"
#include "tools/lab/daemon/node_supervisor.hpp"
#include "tools/lab/daemon/plan_executor.hpp"
#include "tools/lab/daemon/plan_message.hpp"
#include "tools/lab/daemon/run_key.hpp"
#include "tools/lab/node/node_bus.hpp"
#include "tools/lab/node/node_loop.hpp"

namespace mmc::mmcd {
namespace {

// The nodes of the lab, in start order (they stop in reverse).
std::vector<NodeSpec> lab_nodes(const lab::LabConfig& lab, const DaemonOptions& options, const RunKey& key) {
  const std::string mmc = options.mmc_binary.string();
  std::vector<NodeSpec> nodes;
  if (options.record_dir) {
    // Appending: a recorder restarted by the supervisor continues the run's log.
    nodes.push_back({"record",
                     {mmc, "record", "--out", (*options.record_dir / "lab.lcm").string(), "--append", "--lcm-url", lab.lcm_url}});
  }
  if (lab.sim) {
    NodeSpec sim{"sim-node", {mmc, "sim-node", "--config", lab.file.string(), "--auth-key", key.file().string()}, false};
    if (options.seed) sim.argv.insert(sim.argv.end(), {"--seed", std::to_string(*options.seed)});
    if (options.record_dir) sim.argv.insert(sim.argv.end(), {"--video", (*options.record_dir / "truth.mp4").string()});
    nodes.push_back(std::move(sim));
  }
  if (lab.coils_file) {
    nodes.push_back({"coil-driver",
                     {mmc, "coil-driver", "--config", lab.coils_file->string(), "--lcm-url", lab.lcm_url, "--auth-key",
                      key.file().string()}});
  }
  nodes.push_back({"vision", {mmc, "vision", "--config", lab.vision_file.string(), "--lcm-url", lab.lcm_url}});
  return nodes;
}

field_cmd_t field_command(const FieldState& field, double magnitude, lcm_bridge::Stamp stamp) {
  field_cmd_t m{};
  m.utime = stamp.utime;
  m.seq = stamp.seq;
  m.azimuth = field.azimuth;
  m.elevation = lcm_bridge::to_lcm(field.elevation);
  m.elevation_angle = 0.0;
  m.magnitude = magnitude;
  return m;
}

separation_request_t separation_request(const std::string& goal, const HandRequest& request, lcm_bridge::Stamp stamp) {
  separation_request_t m{};
  m.utime = stamp.utime;
  m.seq = stamp.seq;
  m.goal = goal;
  m.whole = request.whole;
  m.cubes.assign(request.cubes.begin(), request.cubes.end());
  m.num_cubes = static_cast<std::int32_t>(m.cubes.size());
  return m;
}

// Why the daemon stopped.
struct Ending {
  int signal = 0;
  bool timed_out = false;
  std::string node_failure;
};

void print_summary(std::ostream& out, const GoalResult& r, const Ending& ending, double wall_s, double time_scale,
                   const std::optional<std::filesystem::path>& record_dir, bool sim) {
  out << "mmcd: goal \"" << r.goal << "\": ";
  if (r.goal.empty() && !r.finished) {
    out << "none was given\n";
  } else if (r.finished) {
    out << (r.played ? "played" : r.assembled ? "assembled" : "not assembled: " + r.failure) << "\n";
  } else if (!ending.node_failure.empty()) {
    out << "stopped: a node failed: " << ending.node_failure << "\n";
  } else {
    out << (ending.timed_out ? "stopped at the time limit" : "stopped by signal " + std::to_string(ending.signal))
        << " before the end\n";
  }
  out << fmt::format("  plans {} (replans after departures: {}), joins planned again after a drift: {}, structures "
                     "pulled apart by hand: {}, executed plan cost {:.1f} rad\n",
                     r.plans, r.replans, r.local_replans, r.separations, r.executed_cost);
  if (r.finished) {
    out << fmt::format("  goal time {:.1f} s wall, {:.1f} s lab time (time scale {:g})\n", r.wall_time_s, r.lab_time_s,
                       time_scale);
    out << "  tracked structures at the end: " << r.final_shapes.to_string() << "\n";
  }
  out << fmt::format("  mmcd ran {:.1f} s wall\n", wall_s);
  if (record_dir) {
    out << "  files: " << (*record_dir / "lab.lcm").string() << " (LCM log), "
        << (sim ? (*record_dir / "truth.mp4").string() + " (video of the true table), " : "")
        << (*record_dir / "result.json").string() << ", logs in " << (*record_dir / "logs").string() << "/\n";
  }
  out << std::flush;
}

// DIR/config/: the lab and every file it names (tools/lab/config/lab_bundle.hpp), the goal given
// on the command line (goal.json, or the motions of a run, motions.json), and the physics the
// planner (sim_params.json) and a simulated table (table_physics.json) ran with;
// DIR/provenance.json: the version and where each file came from. Written before any node
// starts, so a run that crashes still says what it ran.
void write_provenance(const lab::LabConfig& lab, const std::optional<Goal>& goal, const std::filesystem::path& dir) {
  const std::filesystem::path config = dir / "config";
  const nlohmann::json sources = lab::copy_lab_bundle(lab.file, config);
  if (goal && !goal->run.empty()) write_json_document(config / "motions.json", formats::kMotions, to_json(goal->run));
  if (goal && goal->run.empty()) write_json_document(config / "goal.json", formats::kTarget, to_json(goal->target));
  write_json_document(config / "sim_params.json", formats::kSimParams, sim::to_json(lab.sim_params));
  if (lab.sim) write_json_document(config / "table_physics.json", formats::kSimParams, sim::to_json(lab.sim->physics.value_or(lab.sim_params)));
  write_json_document(dir / "provenance.json", formats::kProvenance, {{"mmc_version", mmc_version()}, {"config", sources}});
}

nlohmann::json result_json(const GoalResult& r, const Ending& ending, double wall_s) {
  return {{"mmc_version", mmc_version()},
          {"goal", r.goal},
          {"finished", r.finished},
          {"assembled", r.assembled},
          {"played", r.played},
          {"failure", r.finished && !r.assembled && !r.played ? nlohmann::json(r.failure) : nlohmann::json(nullptr)},
          {"plans", r.plans},
          {"replans", r.replans},
          {"local_replans", r.local_replans},
          {"separations", r.separations},
          {"stale_plans", r.stale_plans},
          {"executed_cost", r.executed_cost},
          {"goal_wall_time_s", r.wall_time_s},
          {"goal_lab_time_s", r.lab_time_s},
          {"final_structures", r.final_shapes.to_string()},
          {"mmcd_wall_time_s", wall_s},
          {"stopped_by_signal", ending.signal},
          {"timed_out", ending.timed_out},
          {"node_failure", ending.node_failure}};
}

}  // namespace

int run_daemon(const lab::LabConfig& lab, const DaemonOptions& options, std::ostream& out, std::ostream& log) {
  if (options.goal && options.goal->run.empty()) {
    if (const auto why = goal_problem(options.goal->target.shape, lab.cube_types())) {
      throw UserError("mmcd: goal \"" + options.goal->target.name + "\": " + *why + " (" + lab.vision_file.string() + ")");
    }
  }
  if (lab.sim) lab::initial_configuration(lab, options.seed);  // a bad seed or start fails here, not in a node
  const double started = lab::LabClock::wall_seconds();
  std::optional<std::filesystem::path> log_dir;
  if (options.record_dir) {
    if (std::filesystem::exists(*options.record_dir / "lab.lcm")) {
      throw UserError("mmcd: " + options.record_dir->string() + " already holds a recorded run (lab.lcm); choose another --record folder");
    }
    write_provenance(lab, options.goal, *options.record_dir);
    log_dir = *options.record_dir / "logs";
    std::error_code error;
    std::filesystem::create_directories(*log_dir, error);
    if (error) throw UserError("mmcd: cannot make " + log_dir->string() + ": " + error.message());
  }
  const RunKey key(lab.auth_key_file);  // outlives the nodes that read it
  node::NodeBus bus("mmcd", lab.lcm_url);
  lcm::LCM& lcm = bus.lcm();
  NodeSupervisor nodes(log_dir, lab.supervision.max_restarts, lab.supervision.stop_timeout, log);
  for (NodeSpec& spec : lab_nodes(lab, options, key)) nodes.start(std::move(spec));

  // Its heartbeat says what it does (the live view shows it), so it goes out four times a second.
  constexpr double kStatusPeriod = 0.25;
  node::NodeLoop loop(lcm, bus.stop(), "mmcd", kStatusPeriod);
  PlanExecutor executor(lab, log);
  if (options.goal) executor.set_goal(*options.goal);
  lcm_bridge::Rejections rejections(log, "mmcd");
  std::optional<lcm_bridge::MessageVerifier> goal_verifier(key.key());
  lcm_bridge::Subscription<workspace_state_t> states(
      lcm, "MMC_STATE", [&](const workspace_state_t& m) { executor.on_state(m); }, &rejections);
  // A simulated table sets the lab's time (tools/lab/config/lab_clock.hpp).
  lcm_bridge::Subscription<lab_clock_t> table_clock(
      lcm, "MMC_LAB_CLOCK",
      [&](const lab_clock_t& m) {
        if (lab.sim && std::isfinite(m.lab_time)) executor.follow_table_clock(m.lab_time);
      },
      &rejections);
  // A latched fault stops the coils; faults of the link are left out, as the status shows them
  // until the link first comes up.
  lcm_bridge::Subscription<coil_status_t> coil_status(
      lcm, "MMC_COIL_STATUS",
      [&](const coil_status_t& m) {
        const auto latched = static_cast<std::uint32_t>(m.faults) & (coil::fault::kLatching & ~coil::fault::kLink);
        if (latched != 0) executor.on_coil_fault(coil::fault::describe(latched));
      },
      &rejections);
  lcm_bridge::Subscription<goal_t> goals(
      lcm, "MMC_GOAL",
      lcm_bridge::authenticated<goal_t>(goal_verifier, [&](const goal_t& m) { executor.set_goal(goal_from_lcm(m, lab.planner)); }),
      &rejections);

  Ending ending;
  node::Sequence field_seq;
  node::Sequence plan_seq;
  node::Sequence separate_seq;
  loop.every(1.0 / lab.executor.command_rate, [&] {
    if (const std::optional<FieldState> field = executor.tick()) {
      field_cmd_t m = field_command(*field, lab.executor.field_magnitude, {node::now_utime(), field_seq.next()});
      m.lab_time = executor.lab_time();
      lcm_bridge::sign(m, key.key());
      lcm.publish("MMC_FIELD_CMD", &m);
    }
    for (const PlanReport& report : executor.take_plans()) {
      const plan_t m = to_lcm(report, {node::now_utime(), plan_seq.next()});
      lcm.publish("MMC_PLAN", &m);
    }
    for (const HandRequest& request : executor.take_hand_requests()) {
      separation_request_t m = separation_request(executor.result().goal, request, {node::now_utime(), separate_seq.next()});
      lcm_bridge::sign(m, key.key());
      lcm.publish("MMC_SEPARATE", &m);
    }
    if (options.exit_when_done && executor.result().finished) loop.request_stop();
  });
  loop.every(0.2, [&] {
    if (const std::optional<std::string> why = nodes.check()) {
      ending.node_failure = *why;
      log << "mmcd: " << *why << ": stopping the lab" << std::endl;
      loop.request_stop();
    }
  });
  if (options.timeout_s) {
    loop.every(0.5, [&] {
      if (lab::LabClock::wall_seconds() - started < *options.timeout_s) return;
      ending.timed_out = true;
      log << "mmcd: time limit of " << *options.timeout_s << " s reached" << std::endl;
      loop.request_stop();
    });
  }
  loop.every(kStatusPeriod, [&] {
    const GoalResult& r = executor.result();
    loop.set_status(r.finished && !r.assembled && !r.played ? heartbeat_t::STATUS_ERROR : heartbeat_t::STATUS_OK, executor.status());
  });

  ending.signal = loop.run();
  log << "mmcd: stopping: " << executor.status() << std::endl;
  // No more field commands from here; the coil driver ramps down on its SIGTERM.
  const bool clean = nodes.stop_all();
  const double wall_s = lab::LabClock::wall_seconds() - started;
  const GoalResult& result = executor.result();
  print_summary(out, result, ending, wall_s, lab.time_scale, options.record_dir, lab.sim.has_value());
  if (options.record_dir) write_json_document(*options.record_dir / "result.json", formats::kResult, result_json(result, ending, wall_s));

  if (!ending.node_failure.empty() || ending.timed_out || !clean) return 1;
  const bool done = result.assembled || result.played;
  if (result.finished && !done) return 1;
  if (ending.signal != 0) return 0;
  return done ? 0 : 1;
}

}  // namespace mmc::mmcd
