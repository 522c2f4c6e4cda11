#include "tools/analysis/report/log_timeline.hpp"

#include <cmath>
#include <limits>
#include <map>
#include <set>

#include <fmt/format.h>
#include <mmc/coil_cmd_t.hpp>
#include <mmc/coil_status_t.hpp>
#include <mmc/field_cmd_t.hpp>
#include <mmc/goal_t.hpp>
#include <mmc/plan_t.hpp>
#include <mmc/separation_request_t.hpp>
#include <mmc/sim_truth_t.hpp>
#include <mmc/workspace_state_t.hpp>

#include "coil_driver/faults.hpp"
#include "coil_driver/field_command.hpp"
#include "core/geometry.hpp"
#include "tools/lab/lcm_log/event_log.hpp"

namespace mmc::tools {
namespace {

constexpr std::size_t kMaxPoints = 3000;
constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
const char* const kColours[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd",
                                "#8c564b", "#e377c2", "#17becf", "#bcbd22", "#7f7f7f"};

// Every k-th point, so that at most kMaxPoints remain.
void thin(TimelineSeries& s) {
  const std::size_t k = (s.t.size() + kMaxPoints - 1) / kMaxPoints;
  if (k <= 1) return;
  TimelineSeries out;
  for (std::size_t i = 0; i < s.t.size(); i += k) {
    out.t.push_back(s.t[i]);
    out.y.push_back(s.y[i]);
  }
  s.t = std::move(out.t);
  s.y = std::move(out.y);
}

// An angle in degrees, (-180, 180]; a NaN point first where it wrapped, so the line breaks.
void add_angle(TimelineSeries& s, double t, double radians_value) {
  const double deg = degrees(wrap_angle(radians_value));
  if (!s.y.empty() && std::isfinite(s.y.back()) && std::abs(deg - s.y.back()) > 180.0) {
    s.t.push_back(t);
    s.y.push_back(kNan);
  }
  s.t.push_back(t);
  s.y.push_back(deg);
}

void add(TimelineSeries& s, double t, double y) {
  s.t.push_back(t);
  s.y.push_back(y);
}

std::vector<TimelineSeries> channels(const std::string& what, bool dashed) {
  std::vector<TimelineSeries> out;
  for (int k = 0; k < 3; ++k) out.push_back({fmt::format("{} {}", what, "xyz"[k]), kColours[k], dashed, {}, {}});
  return out;
}

}  // namespace

Timeline log_timeline(const std::filesystem::path& log, const LogTimelineOptions& options) {
  lcm_log::EventLogReader reader(log);
  TimelineSeries commanded{"commanded", kColours[0], false, {}, {}};
  TimelineSeries made{"coil field (model)", kColours[1], true, {}, {}};
  TimelineSeries estimated{"vision estimate", kColours[2], false, {}, {}};
  TimelineSeries elevation{"commanded", kColours[0], false, {}, {}};
  TimelineSeries made_tilt{"coil field (model)", kColours[1], true, {}, {}};
  std::vector<TimelineSeries> measured = channels("measured", false);
  std::vector<TimelineSeries> setpoint = channels("set-point", true);
  std::vector<TimelineSeries> temperature = channels("coil", false);
  std::map<int, TimelineSeries> tracked_x, tracked_y, true_x, true_y;  // by cube id
  std::vector<TimelineMarker> markers;
  std::optional<std::int64_t> first;
  const auto cube_series = [&](std::map<int, TimelineSeries>& series, int id, bool truth) -> TimelineSeries* {
    if (id < 0 || id >= options.max_cubes) return nullptr;
    auto [it, inserted] = series.try_emplace(id);
    if (inserted) it->second = {fmt::format("cube {} {}", id, truth ? "true" : "tracked"), kColours[id % 10], truth, {}, {}};
    return &it->second;
  };
  std::uint32_t coil_faults = 0;
  std::set<std::int64_t> planned_goals;
  while (const std::optional<lcm_log::LogEvent> e = reader.next()) {
    if (!first) first = e->timestamp;
    const double t = 1e-6 * static_cast<double>(e->timestamp - *first);
    if (e->channel == "MMC_FIELD_CMD") {
      if (const auto m = lcm_log::decode_event<field_cmd_t>(*e)) {
        add_angle(commanded, t, m->azimuth);
        add(elevation, t, m->elevation);
      }
    } else if (e->channel == "MMC_COIL_CMD") {
      // Its azimuth in the commands' convention (coil_driver/field_command.hpp); a field with no
      // in-plane part has none.
      if (const auto m = lcm_log::decode_event<coil_cmd_t>(*e); m && (m->field[0] != 0.0 || m->field[1] != 0.0)) {
        add_angle(made, t, coil::field_command_of(coil::Vec3(m->field[0], m->field[1], m->field[2])).azimuth);
        add(made_tilt, t, degrees(std::atan2(m->field[2], std::hypot(m->field[0], m->field[1]))));
      }
    } else if (e->channel == "MMC_COIL_STATUS") {
      if (const auto m = lcm_log::decode_event<coil_status_t>(*e)) {
        for (int k = 0; k < 3; ++k) {
          add(measured[k], t, m->current[k]);
          add(setpoint[k], t, m->setpoint[k]);
          add(temperature[k], t, m->temperature[k]);
        }
        // The faults that stop the coils or limit them; saturation and a refused command come
        // and go with single commands.
        const auto faults = static_cast<std::uint32_t>(m->faults) & (coil::fault::kLatching | coil::fault::kDerated);
        if (faults != coil_faults) {
          markers.push_back({t, faults != 0 ? "coil faults: " + coil::fault::describe(faults) : "coil faults cleared", "#9467bd"});
          coil_faults = faults;
        }
      }
    } else if (e->channel == "MMC_STATE" || e->channel == "MMC_SIM_TRUTH") {
      const bool truth = e->channel == "MMC_SIM_TRUTH";
      std::optional<workspace_state_t> state;
      if (truth) {
        if (const auto m = lcm_log::decode_event<sim_truth_t>(*e)) state = m->state;
      } else {
        state = lcm_log::decode_event<workspace_state_t>(*e);
        if (state) add_angle(estimated, t, state->field_azimuth);
      }
      if (!state) continue;
      for (const cube_state_t& c : state->cubes) {
        if (TimelineSeries* x = cube_series(truth ? true_x : tracked_x, c.id, truth)) add(*x, t, 1e3 * c.x);
        if (TimelineSeries* y = cube_series(truth ? true_y : tracked_y, c.id, truth)) add(*y, t, 1e3 * c.y);
      }
    } else if (e->channel == "MMC_PLAN") {
      if (const auto m = lcm_log::decode_event<plan_t>(*e)) {
        // A plan for a goal that was planned before is a replan: after a departure, a hand's
        // separation or a failed plan.
        const char* what = planned_goals.insert(m->goal_seq).second ? "plan" : "replan";
        markers.push_back({t,
                           m->success ? fmt::format("{} {}: {} motions, cost {:.1f} rad", what, m->seq, m->num_motions, m->cost)
                                      : fmt::format("{} {} failed: {}", what, m->seq, m->failure),
                           m->success ? "#2ca02c" : "#d62728"});
      }
    } else if (e->channel == "MMC_SEPARATE") {
      if (const auto m = lcm_log::decode_event<separation_request_t>(*e)) {
        markers.push_back({t, fmt::format("separate {} cubes by hand", m->num_cubes), "#ff7f0e"});
      }
    } else if (e->channel == "MMC_GOAL") {
      if (const auto m = lcm_log::decode_event<goal_t>(*e)) markers.push_back({t, "goal " + m->name, "#1f77b4"});
    }
  }

  Timeline timeline;
  timeline.title = log.filename().string() + ": a recorded run";
  timeline.t_label = "time since the log's first message (s)";
  timeline.markers = std::move(markers);
  TimelinePanel azimuth{"field azimuth", "azimuth (deg)", {commanded, made, estimated}, {}};
  TimelinePanel tilt{"field elevation", "code (0 level, 1 S up, 2 N up)", {elevation}, {}};
  TimelinePanel made_tilt_panel{"field tilt made by the coils", "tilt out of the table (deg)", {made_tilt}, {}};
  TimelinePanel currents{"coil currents", "current (A)", {}, {}};
  TimelinePanel heat{"coil temperatures", "temperature (°C)", temperature, {}};
  for (int k = 0; k < 3; ++k) {
    currents.series.push_back(measured[k]);
    currents.series.push_back(setpoint[k]);
  }
  if (options.coils) {
    const auto& limits = options.coils->controller.limits.max_current;
    for (int k = 0; k < 3; ++k) {
      currents.levels.push_back({limits[k], fmt::format("limit {} {:.3g} A", "xyz"[k], limits[k])});
      currents.levels.push_back({-limits[k], ""});
    }
    const auto& thermal = options.coils->controller.thermal[0];
    heat.levels.push_back({thermal.derate_temperature, fmt::format("derate {:.0f} °C", thermal.derate_temperature)});
    heat.levels.push_back({thermal.trip_temperature, fmt::format("trip {:.0f} °C", thermal.trip_temperature)});
  }
  TimelinePanel xs{"cube x: tracked (solid) and true (dashed)", "x (mm)", {}, {}};
  TimelinePanel ys{"cube y: tracked (solid) and true (dashed)", "y (mm)", {}, {}};
  for (auto* pair : {&tracked_x, &true_x}) {
    for (auto& [id, s] : *pair) xs.series.push_back(std::move(s));
  }
  for (auto* pair : {&tracked_y, &true_y}) {
    for (auto& [id, s] : *pair) ys.series.push_back(std::move(s));
  }
  timeline.panels = {azimuth, tilt, made_tilt_panel, currents, heat, xs, ys};
  for (TimelinePanel& p : timeline.panels) {
    for (TimelineSeries& s : p.series) thin(s);
  }
  return timeline;
}

}  // namespace mmc::tools
