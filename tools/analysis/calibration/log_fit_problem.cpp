#include "tools/analysis/calibration/log_fit_problem.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>

#include <mmc/field_cmd_t.hpp>
#include <mmc/lab_clock_t.hpp>
#include <mmc/workspace_state_t.hpp>

#include "core/error.hpp"
#include "tools/lab/lcm_bridge/convert.hpp"
#include "tools/lab/lcm_log/event_log.hpp"
#include "tools/lab/daemon/tracked_state.hpp"

namespace mmc::calibration {
namespace {

struct Seen {
  double time = 0.0;  // lab s since the log began
  Configuration config;
  bool complete = false;
};

struct Stamped {
  std::int64_t utime;  // the message's own stamp
  double lab_time;     // a command's, 0 when unknown
};

}  // namespace

FitProblem fit_problem_from_log(const std::filesystem::path& log, double time_scale) {
  if (!(time_scale > 0.0)) throw UserError("calibration: the time scale must be positive");
  lcm_log::EventLogReader reader(log);
  std::optional<lab_clock_t> first_tick;
  std::vector<std::pair<Stamped, FieldState>> sent;
  std::vector<std::pair<std::int64_t, mmcd::TrackedState>> tracked;
  while (const std::optional<lcm_log::LogEvent> e = reader.next()) {
    if (e->channel == "MMC_FIELD_CMD") {
      // Pivoting commands only: elevation_from_lcm refuses an explicit elevation as it does a damaged code.
      const auto command = lcm_log::convert_event<field_cmd_t>(*e, [](const field_cmd_t& c) {
        return std::pair{Stamped{c.utime, c.lab_time}, FieldState{c.azimuth, lcm_bridge::elevation_from_lcm(c.elevation)}};
      });
      if (command) sent.push_back(*command);
    } else if (e->channel == "MMC_STATE") {
      const auto state = lcm_log::convert_event<workspace_state_t>(*e, [](const workspace_state_t& m) {
        std::size_t cubes = 0;
        for (const cube_state_t& c : m.cubes) {
          if (c.id >= static_cast<int>(kMaxCubes)) throw std::invalid_argument("cube id out of range");
          cubes = std::max(cubes, static_cast<std::size_t>(std::max(0, c.id + 1)));
        }
        return std::pair{m.utime, mmcd::tracked_state(m, cubes)};
      });
      if (state) tracked.push_back(*state);
    } else if (e->channel == "MMC_LAB_CLOCK" && !first_tick) {
      if (const auto m = lcm_log::decode_event<lab_clock_t>(*e); m && std::isfinite(m->lab_time) && m->time_scale > 0.0) first_tick = *m;
    }
  }
  // Lab times. A simulated table publishes its clock: commands are for the lab time they carry,
  // and its camera stamps a frame at the table's start plus the frame's lab time (tools/sim_node),
  // the start being where the first clock tick puts it (to within one tick). A real table's
  // stamps are wall time: capture time for states, send time for commands.
  const std::int64_t origin = tracked.empty() ? 0 : tracked.front().first;
  const auto command_time = [&](const Stamped& s) {
    if (first_tick && s.lab_time > 0.0) return s.lab_time;
    return time_scale * 1e-6 * static_cast<double>(s.utime - origin);
  };
  const auto state_time = [&](std::int64_t utime) {
    if (first_tick) {
      const double epoch = static_cast<double>(first_tick->utime) - 1e6 * first_tick->lab_time / first_tick->time_scale;
      return 1e-6 * (static_cast<double>(utime) - epoch);
    }
    return time_scale * 1e-6 * static_cast<double>(utime - origin);
  };
  std::vector<CommandedField> commands;
  for (const auto& [stamp, field] : sent) commands.push_back({command_time(stamp), field});
  std::stable_sort(commands.begin(), commands.end(), [](const auto& a, const auto& b) { return a.time < b.time; });
  std::vector<Seen> states;
  for (const auto& [utime, state] : tracked) states.push_back({state_time(utime), state.config, state.complete});
  std::stable_sort(states.begin(), states.end(), [](const auto& a, const auto& b) { return a.time < b.time; });
  if (commands.empty()) throw UserError(log.string() + ": no field commands (MMC_FIELD_CMD) to fit against");
  // The motions begin with the first command that changes the field.
  std::size_t begin = 1;
  while (begin < commands.size() && commands[begin].field == commands[0].field) ++begin;
  if (begin == commands.size()) throw UserError(log.string() + ": the field never moves: nothing to fit");
  const double t0 = commands[begin].time;
  const Seen* start = nullptr;
  for (const Seen& s : states) {
    if (s.time > t0) break;
    if (s.complete) {
      start = &s;
      break;
    }
  }
  if (!start) throw UserError(log.string() + ": no complete tracked state (MMC_STATE) before the motions began");
  FitProblem problem;
  problem.start = start->config;
  problem.start.field = commands[begin - 1].field;
  for (CubeState& c : problem.start.cubes) c.velocity.reset();
  for (std::size_t k = begin; k < commands.size(); ++k) problem.commands.push_back({commands[k].time - start->time, commands[k].field});
  const std::size_t n = problem.start.cubes.size();
  for (const Seen& s : states) {
    if (s.time <= start->time || s.config.cubes.size() != n) continue;
    TrackedPoses poses{s.time - start->time, std::vector<std::optional<Vec2>>(n)};
    for (std::size_t i = 0; i < n; ++i) poses.cubes[i] = s.config.cubes[i].pose.position;
    problem.observations.push_back(std::move(poses));
  }
  if (problem.observations.empty()) throw UserError(log.string() + ": no tracked state (MMC_STATE) after the motions began");
  return problem;
}

}  // namespace mmc::calibration
