#include "tools/lab/live_view/live_snapshot.hpp"

#include <cmath>

#include "core/configuration.hpp"
#include "tools/lab/lcm_bridge/convert.hpp"

namespace mmc::live_view {
namespace {

// NaN and infinities (a coil current while the link is down) become null: JSON has no NaN.
nlohmann::json number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

nlohmann::json triple(const double (&v)[3]) { return {number(v[0]), number(v[1]), number(v[2])}; }

nlohmann::json cubes_of(const workspace_state_t& s) {
  nlohmann::json cubes = nlohmann::json::array();
  for (const cube_state_t& c : s.cubes) {
    cubes.push_back({{"id", c.id},
                     {"type", c.type == cube_state_t::TYPE_RED ? "red" : "blue"},
                     {"x", number(c.x)},
                     {"y", number(c.y)},
                     {"theta", number(c.theta)},
                     {"misses", c.misses}});
  }
  return cubes;
}

std::string elevation_text(std::int8_t code) {
  if (code == field_cmd_t::ELEVATION_EXPLICIT) return "explicit";
  if (code < 0 || code > field_cmd_t::ELEVATION_EXPLICIT) return "unknown";
  return std::string(to_string(lcm_bridge::elevation_from_lcm(code)));
}

}  // namespace

LiveSnapshot::LiveSnapshot(const LabFacts& facts) {
  view_ = {{"workspace", {{"width", facts.width}, {"height", facts.height}, {"cube_radius", facts.cube_radius}}},
           {"tracked", nullptr}, {"truth", nullptr}, {"plan", nullptr}, {"field", nullptr}, {"coils", nullptr}, {"mmcd", nullptr},
           {"max_current", facts.max_current ? nlohmann::json(*facts.max_current) : nlohmann::json(nullptr)}};
}

void LiveSnapshot::on_state(const workspace_state_t& s) {
  changed("tracked", {{"seq", s.seq}, {"cubes", cubes_of(s)}, {"structures", s.num_structures}});
}

void LiveSnapshot::on_truth(const sim_truth_t& t) {
  changed("truth", {{"seq", t.seq}, {"sim_time", number(t.sim_time)}, {"cubes", cubes_of(t.state)},
                    {"structures", t.state.num_structures}});
}

void LiveSnapshot::on_plan(const plan_t& p) {
  // goal_seq −1: the goal mmcd was started with (--goal).
  changed("plan", {{"seq", p.seq}, {"goal_seq", p.goal_seq}, {"success", static_cast<bool>(p.success)}, {"failure", p.failure},
                   {"cost", number(p.cost)}, {"motions", p.num_motions}, {"planning_time_s", number(p.planning_time_s)}});
}

void LiveSnapshot::on_field(const field_cmd_t& f) {
  changed("field", {{"seq", f.seq}, {"azimuth", number(f.azimuth)}, {"elevation", elevation_text(f.elevation)},
                    {"magnitude", number(f.magnitude)}, {"lab_time", number(f.lab_time)}});
}

void LiveSnapshot::on_coils(const coil_status_t& c) {
  changed("coils", {{"backend", c.backend}, {"link_ok", static_cast<bool>(c.link_ok)}, {"current", triple(c.current)},
                    {"setpoint", triple(c.setpoint)}, {"temperature", triple(c.temperature)}, {"faults", c.faults},
                    {"message", c.message}});
}

void LiveSnapshot::on_heartbeat(const heartbeat_t& beat) {
  if (beat.node != "mmcd") return;
  const char* status = beat.status == heartbeat_t::STATUS_OK     ? "ok"
                       : beat.status == heartbeat_t::STATUS_WARN ? "warn"
                       : beat.status == heartbeat_t::STATUS_ERROR ? "error"
                                                                  : "unknown";
  changed("mmcd", {{"seq", beat.seq}, {"status", status}, {"doing", beat.message}});
}

void LiveSnapshot::changed(const char* key, nlohmann::json value) {
  {
    const std::lock_guard lock(mutex_);
    view_[key] = std::move(value);
    ++version_;
  }
  cv_.notify_all();
}

std::string LiveSnapshot::json() const {
  const std::lock_guard lock(mutex_);
  nlohmann::json out = view_;
  out["version"] = version_;
  // Text from the bus may hold any bytes; replace what is not UTF-8 rather than fail.
  return out.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

std::uint64_t LiveSnapshot::version() const {
  const std::lock_guard lock(mutex_);
  return version_;
}

bool LiveSnapshot::wait_newer(std::uint64_t seen, std::chrono::milliseconds timeout) const {
  std::unique_lock lock(mutex_);
  cv_.wait_for(lock, timeout, [&] { return stopped_ || version_ > seen; });
  return !stopped_ && version_ > seen;
}

void LiveSnapshot::stop() {
  {
    const std::lock_guard lock(mutex_);
    stopped_ = true;
  }
  cv_.notify_all();
}

bool LiveSnapshot::stopped() const {
  const std::lock_guard lock(mutex_);
  return stopped_;
}

}  // namespace mmc::live_view
