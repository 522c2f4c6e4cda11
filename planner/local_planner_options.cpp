#include "planner/local_planner_options.hpp"

#include <nlohmann/json.hpp>

namespace mmc::planner {

LocalPlannerOptions local_planner_options_from_json(const JsonReader& in) {
  LocalPlannerOptions o;
  in.expect_keys({}, {"critical_distance", "offset", "alpha_far", "alpha_near", "wait_near", "walk_fraction",
                      "max_cycles_per_walk", "min_rotation", "stuck_window", "stuck_distance", "stuck_wait",
                      "budget_factor", "max_rounds", "parallel"});
  const auto positive = [&](const char* key, double& v) {
    if (const auto r = in.find(key)) v = r->positive_number();
  };
  const auto non_negative = [&](const char* key, double& v) {
    if (const auto r = in.find(key)) v = r->non_negative_number();
  };
  const auto count = [&](const char* key, int& v) {
    if (const auto r = in.find(key)) {
      v = r->int32();
      if (v < 1) r->fail("expected an integer >= 1");
    }
  };
  positive("critical_distance", o.critical_distance);
  positive("offset", o.offset);
  positive("alpha_far", o.alpha_far);
  positive("alpha_near", o.alpha_near);
  non_negative("wait_near", o.wait_near);
  positive("walk_fraction", o.walk_fraction);
  count("max_cycles_per_walk", o.max_cycles_per_walk);
  non_negative("min_rotation", o.min_rotation);
  count("stuck_window", o.stuck_window);
  positive("stuck_distance", o.stuck_distance);
  non_negative("stuck_wait", o.stuck_wait);
  positive("budget_factor", o.budget_factor);
  count("max_rounds", o.max_rounds);
  if (const auto r = in.find("parallel")) o.parallel = r->boolean();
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
          {"wait_near", o.wait_near},                 {"walk_fraction", o.walk_fraction},
          {"max_cycles_per_walk", o.max_cycles_per_walk}, {"min_rotation", o.min_rotation},
          {"stuck_window", o.stuck_window},           {"stuck_distance", o.stuck_distance},
          {"stuck_wait", o.stuck_wait},               {"budget_factor", o.budget_factor},
          {"max_rounds", o.max_rounds},               {"parallel", o.parallel}};
}

}  // namespace mmc::planner
