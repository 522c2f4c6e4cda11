#include "planner/local_planner_options.hpp"

#include <nlohmann/json.hpp>

namespace mmc::planner {

LocalPlannerOptions local_planner_options_from_json(const JsonReader& in) {
  LocalPlannerOptions o;
  in.expect_keys({}, {"critical_distance", "offset", "alpha_far", "alpha_near", "wait_near", "join_hold", "walk_fraction",
                      "max_cycles_per_walk", "min_rotation", "stuck_window", "stuck_distance", "stuck_wait",
                      "budget_factor", "max_rounds", "parallel"});
  read_optional_positive(in, "critical_distance", o.critical_distance);
  read_optional_positive(in, "offset", o.offset);
  read_optional_positive(in, "alpha_far", o.alpha_far);
  read_optional_positive(in, "alpha_near", o.alpha_near);
  read_optional_non_negative(in, "wait_near", o.wait_near);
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
  if (o.alpha_far >= kPi) in.at("alpha_far").fail("a pivot-walking angle must be below pi");
  if (o.alpha_near >= kPi) in.at("alpha_near").fail("a pivot-walking angle must be below pi");
  return o;
}

LocalPlannerOptions read_local_planner_options_file(const std::filesystem::path& path) {
  const nlohmann::json doc = read_json_file(path);
  return local_planner_options_from_json(JsonReader(doc, path.string()));
}

nlohmann::json to_json(const LocalPlannerOptions& o) {
  return {{"critical_distance", o.critical_distance}, {"offset", o.offset},
          {"alpha_far", o.alpha_far},                 {"alpha_near", o.alpha_near},
          {"wait_near", o.wait_near},                 {"join_hold", o.join_hold},
          {"walk_fraction", o.walk_fraction},
          {"max_cycles_per_walk", o.max_cycles_per_walk}, {"min_rotation", o.min_rotation},
          {"stuck_window", o.stuck_window},           {"stuck_distance", o.stuck_distance},
          {"stuck_wait", o.stuck_wait},               {"budget_factor", o.budget_factor},
          {"max_rounds", o.max_rounds},               {"parallel", o.parallel}};
}

}  // namespace mmc::planner
