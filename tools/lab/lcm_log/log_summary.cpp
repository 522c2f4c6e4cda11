#include "tools/lab/lcm_log/log_summary.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <mmc/coil_status_t.hpp>
#include <mmc/heartbeat_t.hpp>
#include <mmc/plan_t.hpp>
#include <mmc/sim_truth_t.hpp>
#include <mmc/workspace_state_t.hpp>

#include "tools/lab/lcm_bridge/convert.hpp"
#include "tools/lab/lcm_log/event_log.hpp"

namespace mmc::lcm_log {
namespace {

const char* status_name(int status) {
  if (status == heartbeat_t::STATUS_OK) return "ok";
  if (status == heartbeat_t::STATUS_WARN) return "warn";
  return "error";
}

class Summarizer {
 public:
  void add(const LogEvent& e) {
    if (summary_.events++ == 0) summary_.first_utime = e.timestamp;
    // Receipt order need not be time order: the latest timestamp ends the log.
    summary_.last_utime = std::max(summary_.last_utime, e.timestamp);
    ChannelStats& c = channels_[e.channel];
    if (c.messages++ == 0) {
      c.channel = e.channel;
      c.first_utime = e.timestamp;
    }
    c.last_utime = std::max(c.last_utime, e.timestamp);
    c.bytes += static_cast<std::int64_t>(e.data.size());
    if (e.channel == "MMC_PLAN") on_plan(e);
    if (e.channel == "MMC_STATE") on_state(e);
    if (e.channel == "MMC_SIM_TRUTH") on_truth(e);
    if (e.channel == "MMC_HEARTBEAT") on_heartbeat(e);
    if (e.channel == "MMC_COIL_STATUS") on_coil_status(e);
  }

  LogSummary finish() {
    for (auto& [name, stats] : channels_) summary_.channels.push_back(stats);
    return std::move(summary_);
  }

 private:
  void count_undecodable() { ++summary_.undecodable; }
  double since_start(const LogEvent& e) const { return 1e-6 * static_cast<double>(e.timestamp - summary_.first_utime); }

  void on_plan(const LogEvent& e) {
    const auto m = decode_event<plan_t>(e);
    if (!m) return count_undecodable();
    summary_.plans.push_back({since_start(e), m->seq, m->goal_seq, m->state_seq, m->success != 0, m->failure, m->cost,
                              m->planning_time_s, m->n_local, m->num_motions});
  }

  void on_state(const LogEvent& e) {
    const auto m = decode_event<workspace_state_t>(e);
    if (!m) return count_undecodable();
    ++summary_.states;
    PolyominoMultiset shapes;
    try {
      shapes = lcm_bridge::shapes_from_lcm(*m);
    } catch (const std::invalid_argument&) {
      return count_undecodable();
    }
    std::vector<StateChange>& changes = summary_.state_changes;
    if (!changes.empty() && changes.back().cubes == m->num_cubes && changes.back().shapes == shapes) return;
    changes.push_back({since_start(e), m->seq, m->num_cubes, std::move(shapes)});
  }

  void on_truth(const LogEvent& e) {
    const auto m = decode_event<sim_truth_t>(e);
    if (!m) return count_undecodable();
    try {
      summary_.last_truth = lcm_bridge::shapes_from_lcm(m->state);
      ++summary_.truths;
    } catch (const std::invalid_argument&) {
      count_undecodable();
    }
  }

  void on_heartbeat(const LogEvent& e) {
    const auto m = decode_event<heartbeat_t>(e);
    if (!m) return count_undecodable();
    HeartbeatRecord& node = summary_.nodes[m->node];
    node.status = m->status;
    node.message = m->message;
    ++node.beats;
  }

  void on_coil_status(const LogEvent& e) {
    const auto m = decode_event<coil_status_t>(e);
    if (!m) return count_undecodable();
    summary_.last_coil_currents = std::vector<double>{m->current[0], m->current[1], m->current[2]};
  }

  LogSummary summary_;
  std::map<std::string, ChannelStats> channels_;
};

void print_change(std::ostream& out, const StateChange& c) {
  out << fmt::format("  {:8.2f} s  state {:<6} {:2} cubes  ", c.at_s, c.seq, c.cubes) << c.shapes.to_string() << "\n";
}

}  // namespace

double ChannelStats::rate_hz() const {
  if (messages < 2 || last_utime == first_utime) return 0.0;
  return static_cast<double>(messages - 1) / (1e-6 * static_cast<double>(last_utime - first_utime));
}

LogSummary summarize_log(const std::filesystem::path& path) {
  EventLogReader log(path);
  Summarizer summarizer;
  while (const std::optional<LogEvent> event = log.next()) summarizer.add(*event);
  LogSummary summary = summarizer.finish();
  summary.skipped_bytes = log.skipped_bytes();
  summary.skipped_places = log.skipped_places();
  return summary;
}

nlohmann::ordered_json to_json(const LogSummary& s) {
  nlohmann::ordered_json channels = nlohmann::ordered_json::array();
  for (const ChannelStats& c : s.channels) {
    channels.push_back({{"channel", c.channel}, {"messages", c.messages}, {"bytes", c.bytes}, {"rate_hz", c.rate_hz()}});
  }
  nlohmann::ordered_json plans = nlohmann::ordered_json::array();
  for (const PlanRecord& p : s.plans) {
    plans.push_back({{"at_s", p.at_s}, {"seq", p.seq}, {"goal_seq", p.goal_seq}, {"state_seq", p.state_seq},
                     {"success", p.success}, {"failure", p.failure}, {"cost_rad", p.cost},
                     {"planning_time_s", p.planning_time_s}, {"n_local", p.n_local}, {"motions", p.motions}});
  }
  nlohmann::ordered_json changes = nlohmann::ordered_json::array();
  for (const StateChange& c : s.state_changes) {
    changes.push_back({{"at_s", c.at_s}, {"seq", c.seq}, {"cubes", c.cubes}, {"structures", c.shapes.to_string()}});
  }
  nlohmann::ordered_json nodes = nlohmann::ordered_json::object();
  for (const auto& [name, h] : s.nodes) nodes[name] = {{"status", h.status}, {"message", h.message}, {"beats", h.beats}};
  return {{"events", s.events},
          {"duration_s", s.duration_s()},
          {"channels", channels},
          {"plans", plans},
          {"state_changes", changes},
          {"states", s.states},
          {"truths", s.truths},
          {"last_truth", s.last_truth ? nlohmann::ordered_json(s.last_truth->to_string()) : nullptr},
          {"nodes", nodes},
          {"last_coil_currents_A", s.last_coil_currents ? nlohmann::ordered_json(*s.last_coil_currents) : nullptr},
          {"undecodable", s.undecodable},
          {"skipped_bytes", s.skipped_bytes},
          {"skipped_places", s.skipped_places}};
}

void print_summary(std::ostream& out, const LogSummary& s, std::size_t max_changes) {
  out << fmt::format("{} messages over {:.1f} s\n", s.events, s.duration_s());
  out << "\nchannel                  messages      rate       bytes\n";
  for (const ChannelStats& c : s.channels) {
    out << fmt::format("{:<22} {:10} {:7.1f} Hz {:11}\n", c.channel, c.messages, c.rate_hz(), c.bytes);
  }
  out << "\nplans (MMC_PLAN): " << s.plans.size() << "\n";
  for (const PlanRecord& p : s.plans) {
    out << fmt::format("  {:8.2f} s  plan {} for goal {} from state {}: {}, cost {:.1f} rad, {} motions, "
                       "planned in {:.2f} s (n_local {})\n",
                       p.at_s, p.seq, p.goal_seq, p.state_seq, p.success ? "success" : "failure: " + p.failure, p.cost,
                       p.motions, p.planning_time_s, p.n_local);
  }
  out << "\ntracked workspace (MMC_STATE): " << s.states << " states, " << s.state_changes.size()
      << " distinct in a row (cubes tracked, structures)\n";
  const std::size_t n = s.state_changes.size();
  const std::size_t head = n <= max_changes ? n : max_changes / 2;
  for (std::size_t k = 0; k < head; ++k) print_change(out, s.state_changes[k]);
  if (n > max_changes) {
    out << "  ... " << n - max_changes << " more ...\n";
    for (std::size_t k = n - (max_changes - head); k < n; ++k) print_change(out, s.state_changes[k]);
  }
  if (s.last_truth) {
    out << "\ntrue table (MMC_SIM_TRUTH): " << s.truths << " states, the last: " << s.last_truth->to_string() << "\n";
  }
  if (!s.nodes.empty()) {
    out << "\nnodes (last MMC_HEARTBEAT)\n";
    for (const auto& [name, node] : s.nodes) {
      out << fmt::format("  {:<12} {:5} beats  {:<5} ", name, node.beats, status_name(node.status)) << node.message << "\n";
    }
  }
  if (s.last_coil_currents) {
    const std::vector<double>& i = *s.last_coil_currents;
    out << fmt::format("\nlast measured coil currents (MMC_COIL_STATUS): {:.4f} {:.4f} {:.4f} A\n", i[0], i[1], i[2]);
  }
  if (s.undecodable > 0) out << "\n" << s.undecodable << " messages did not decode as their channel's type\n";
  if (s.skipped_bytes > 0) {
    out << "\n" << s.skipped_bytes << " bytes in " << s.skipped_places
        << " places were not events (damaged, or cut off) and were skipped\n";
  }
}

}  // namespace mmc::lcm_log
