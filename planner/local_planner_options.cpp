#include "planner/local_planner_options.hpp"
#include "core/file_format.hpp"

#include <nlohmann/json.hpp>

namespace mmc::planner {

std::string_view to_string(LocalPlannerKind kind) { return kind == LocalPlannerKind::kAwr ? "awr" : "search"; }
std::string_view to_string(LocalObjective objective) { return objective == LocalObjective::kCost ? "cost" : "steps"; }

std::optional<LocalPlannerKind> local_planner_kind_from(std::string_view text) {
  for (const LocalPlannerKind k : {LocalPlannerKind::kAwr, LocalPlannerKind::kSearch}) {
    if (text == to_string(k)) return k;
  }
  return std::nullopt;
}

std::optional<LocalObjective> local_objective_from(std::string_view text) {
  for (const LocalObjective o : {LocalObjective::kCost, LocalObjective::kSteps}) {
    if (text == to_string(o)) return o;
  }
  return std::nullopt;
}

LocalPlannerOptions local_planner_options_from_json(const JsonReader& in) {
  LocalPlannerOptions o;
  in.expect_keys({}, {"planner", "objective", "opening_cycles", "opening_turns", "opening_offsets",
                      "critical_distance", "offset", "passing_offset", "alpha_far", "alpha_near",
                      "steps_alpha_far", "steps_alpha_near", "wait_near", "join_hold",
                      "walk_fraction", "max_cycles_per_walk", "min_rotation", "stuck_window", "stuck_distance", "stuck_wait",
                      "budget_factor", "max_rounds", "parallel"});
  if (const auto v = in.find("planner")) {
    const auto kind = local_planner_kind_from(v->string());
    if (!kind) v->fail("the local planner must be \"awr\" or \"search\"");
    o.planner = *kind;
  }
  if (const auto v = in.find("objective")) {
    const auto objective = local_objective_from(v->string());
    if (!objective) v->fail("the objective must be \"cost\" or \"steps\"");
    o.objective = *objective;
  }
  if (const auto v = in.find("opening_cycles")) {
    o.opening_cycles.clear();
    for (const JsonReader& e : v->elements()) {
      const int cycles = e.int32();
      if (cycles < 1 || cycles > 1000) e.fail("an opening walk has 1 to 1000 cycles");
      o.opening_cycles.push_back(cycles);
    }
  }
  if (const auto v = in.find("opening_turns")) {
    o.opening_turns.clear();
    for (const JsonReader& e : v->elements()) o.opening_turns.push_back(e.number_in(0.0, kPi, "rad"));
  }
  if (const auto v = in.find("opening_offsets")) {
    o.opening_offsets.clear();
    for (const JsonReader& e : v->elements()) o.opening_offsets.push_back(e.number_in(2.0, 10.0, "r_C"));
  }
  read_optional_positive(in, "critical_distance", o.critical_distance);
  read_optional_positive(in, "offset", o.offset);
  read_optional_range(in, "passing_offset", o.passing_offset, 2.0, 10.0, "r_C");
  read_optional_positive(in, "alpha_far", o.alpha_far);
  read_optional_positive(in, "alpha_near", o.alpha_near);
  read_optional_positive(in, "steps_alpha_far", o.steps_alpha_far);
  read_optional_positive(in, "steps_alpha_near", o.steps_alpha_near);
  read_optional_range(in, "wait_near", o.wait_near, 0.0, 3600.0, "s");  // a plan's longest wait
  read_optional_range(in, "join_hold", o.join_hold, 0.0, 60.0, "s");
  read_optional_positive(in, "walk_fraction", o.walk_fraction);
  read_optional_int(in, "max_cycles_per_walk", o.max_cycles_per_walk, 1, 1000000);
  read_optional_non_negative(in, "min_rotation", o.min_rotation);
  read_optional_int(in, "stuck_window", o.stuck_window, 1, 1000000);
  read_optional_positive(in, "stuck_distance", o.stuck_distance);
  read_optional_non_negative(in, "stuck_wait", o.stuck_wait);
  read_optional_positive(in, "budget_factor", o.budget_factor);
  read_optional_int(in, "max_rounds", o.max_rounds, 1, 1000000);
  read_optional_bool(in, "parallel", o.parallel);
  for (const char* key : {"alpha_far", "alpha_near", "steps_alpha_far", "steps_alpha_near"}) {
    if (const auto v = in.find(key); v && v->number() >= kPi) v->fail("a pivot-walking angle must be below pi");
  }
  return o;
}

LocalPlannerOptions read_local_planner_options_file(const std::filesystem::path& path) {
  const nlohmann::json doc = read_json_document(path, {formats::kLocalOptions});
  return local_planner_options_from_json(JsonReader(doc, path.string()));
}

nlohmann::json to_json(const LocalPlannerOptions& o) {
  return {{"planner", to_string(o.planner)},            {"objective", to_string(o.objective)},
          {"opening_cycles", o.opening_cycles},          {"opening_turns", o.opening_turns},
          {"opening_offsets", o.opening_offsets},
          {"critical_distance", o.critical_distance}, {"offset", o.offset},
          {"passing_offset", o.passing_offset},
          {"alpha_far", o.alpha_far},                 {"alpha_near", o.alpha_near},
          {"steps_alpha_far", o.steps_alpha_far},     {"steps_alpha_near", o.steps_alpha_near},
          {"wait_near", o.wait_near},                 {"join_hold", o.join_hold},
          {"walk_fraction", o.walk_fraction},
          {"max_cycles_per_walk", o.max_cycles_per_walk}, {"min_rotation", o.min_rotation},
          {"stuck_window", o.stuck_window},           {"stuck_distance", o.stuck_distance},
          {"stuck_wait", o.stuck_wait},               {"budget_factor", o.budget_factor},
          {"max_rounds", o.max_rounds},               {"parallel", o.parallel}};
}

}  // namespace mmc::planner
