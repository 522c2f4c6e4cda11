#include "planner/plan_json.hpp"

#include <initializer_list>
#include <string_view>
#include <tuple>

#include "core/file_format.hpp"
#include "core/json_io.hpp"
#include "core/version.hpp"
#include "planner/join_checks.hpp"

namespace mmc::planner {
namespace {

nlohmann::json motions_json(const std::vector<Motion>& motions) { return mmc::to_json(motions)["motions"]; }

std::vector<Motion> read_motion_list(const JsonReader& list) {
  std::vector<Motion> motions;
  for (const JsonReader& m : list.elements()) motions.push_back(motion_from_json(m));
  return motions;
}

// {"a": {"cube": 3, "face": "N"}, "b": {...}}
LocalRequest read_connection(const JsonReader& in) {
  in.expect_keys({"a", "b"});
  const auto side = [&](const char* key) {
    const JsonReader s = in.at(key);
    s.expect_keys({"cube", "face"});
    const std::string text = s.at("face").string();
    const auto face = parse_face(text);
    if (!face) s.at("face").fail("unknown face \"" + text + "\" (expected N, E, S or W)");
    return std::pair{s.at("cube").int32(), *face};
  };
  LocalRequest r;
  std::tie(r.cube_a, r.face_a) = side("a");
  std::tie(r.cube_b, r.face_b) = side("b");
  return r;
}

// A plan's account of itself (success, cost, times, counts) does not replay, but it is read as
// its type all the same: a file that mmc check refuses is refused by every command.
void read_failure(const JsonReader& in) {
  const JsonReader failure = in.at("failure");
  if (!failure.json().is_null()) failure.string();
}

void read_amounts(const JsonReader& in, std::initializer_list<std::string_view> keys) {
  for (const std::string_view key : keys) in.at(key).non_negative_number();
}

void read_counts(const JsonReader& in, std::initializer_list<std::string_view> keys) {
  for (const std::string_view key : keys) in.at(key).count();
}

void read_version(const JsonReader& in) {
  if (const auto version = in.find("mmc_version")) version->string();
}

void read_global_account(const JsonReader& in) {
  in.at("success").boolean();
  in.at("robust").boolean();
  read_failure(in);
  const std::string strategy = in.at("strategy").string();
  if (!parse_strategy(strategy)) in.at("strategy").fail("unknown strategy \"" + strategy + "\"");
  read_amounts(in, {"planning_time_s", "planning_cpu_s", "cost"});
  read_counts(in, {"n_local", "n_config", "n_plan_stack"});
  const JsonReader tcsa = in.at("tcsa");
  tcsa.expect_keys({"nodes", "edges"});
  read_counts(tcsa, {"nodes", "edges"});
  const JsonReader outcomes = in.at("local_outcomes");
  if (!outcomes.json().is_object()) outcomes.fail("must be an object of counts");
  for (const auto& item : outcomes.json().items()) read_counts(outcomes, {item.key()});
  if (const auto open_loop = in.find("open_loop")) {
    for (const JsonReader& check : open_loop->elements()) {
      check.expect_keys({"perturbation_rc", "replays", "assembled"});
      read_amounts(check, {"perturbation_rc"});
      read_counts(check, {"replays", "assembled"});
    }
  }
  read_version(in);
}

void read_local_account(const JsonReader& in) {
  in.at("success").boolean();
  in.at("toward").boolean();
  read_failure(in);
  read_amounts(in, {"cost", "planning_time_s", "distance_walked"});
  read_counts(in, {"sim_steps", "sim_steps_total", "variants"});
  const std::string slide_in = in.at("slide_in").string();
  if (!parse_slide_in(slide_in)) in.at("slide_in").fail("unknown way in \"" + slide_in + "\"");
  read_version(in);
}

}  // namespace

nlohmann::json to_json(const LocalPlan& plan, const Configuration& start) {
  return {{"mmc_version", mmc_version()},
          {"success", plan.success()},
          {"failure", plan.success() ? nlohmann::json(nullptr) : nlohmann::json(plan.failure_reason())},
          {"cost", plan.cost},
          {"planning_time_s", plan.stats.wall_time_s},
          {"sim_steps", plan.stats.sim_steps},
          {"sim_steps_total", plan.stats.sim_steps_total},
          {"variants", plan.stats.variants},
          {"distance_walked", plan.stats.distance_walked},
          {"slide_in", to_string(plan.slide_in)},
          {"toward", plan.toward},
          {"start", mmc::to_json(start)},
          {"motions", motions_json(plan.motions)},
          {"final", mmc::to_json(plan.final_state)}};
}

nlohmann::json to_json(const GlobalPlan& plan, const Configuration& start, Strategy strategy,
                       const std::vector<RobustnessCheck>& open_loop) {
  nlohmann::json steps = nlohmann::json::array();
  for (const PlanStep& s : plan.steps) {
    const LocalRequest& r = s.option.request;
    steps.push_back({{"connection",
                      {{"a", {{"cube", r.cube_a}, {"face", to_string(r.face_a)}}},
                       {"b", {{"cube", r.cube_b}, {"face", to_string(r.face_b)}}}}},
                     {"outcome", s.plan.success() ? "success" : s.plan.failure_reason()},
                     {"motions", motions_json(s.plan.motions)},
                     {"cost", s.plan.cost},
                     {"planning_time_s", s.plan.stats.wall_time_s},
                     {"final", mmc::to_json(s.plan.final_state)}});
  }
  nlohmann::json outcomes = nlohmann::json::object();
  for (const auto& [reason, count] : plan.local_outcomes) outcomes[reason] = count;
  nlohmann::json j = {{"success", plan.success},
                      {"failure", plan.success ? nlohmann::json(nullptr) : nlohmann::json(plan.failure)},
                      {"robust", plan.robust},
                      {"strategy", to_string(strategy)},
                      {"planning_time_s", plan.planning_time_s},
                      {"planning_cpu_s", plan.planning_cpu_s},
                      {"cost", plan.cost},
                      {"n_local", plan.n_local},
                      {"n_config", plan.n_config},
                      {"n_plan_stack", plan.steps.size()},
                      {"tcsa", {{"nodes", plan.tcsa_nodes}, {"edges", plan.tcsa_edges}}},
                      {"local_outcomes", outcomes},
                      {"start", mmc::to_json(start)},
                      {"settle", motions_json(plan.settle)},
                      {"motions", motions_json(plan.motions)},
                      {"local_plans", steps},
                      {"final", mmc::to_json(plan.final_state)}};
  if (!plan.settle.empty()) j["settled"] = mmc::to_json(plan.settled_state);
  j["mmc_version"] = mmc_version();
  nlohmann::json replays = nlohmann::json::array();
  for (const RobustnessCheck& c : open_loop) {
    replays.push_back({{"perturbation_rc", c.perturbation / start.cube_radius}, {"replays", c.replays}, {"assembled", c.assembled}});
  }
  j["open_loop"] = replays;
  return j;
}

ReplayableFile replayable_from_json(const JsonReader& in) {
  ReplayableFile file;
  if (in.find("local_plans")) {
    in.expect_keys({"success", "failure", "robust", "strategy", "planning_time_s", "planning_cpu_s", "cost", "n_local",
                    "n_config", "n_plan_stack", "tcsa", "local_outcomes", "start", "settle", "motions",
                    "local_plans", "final"},
                   {"settled", "open_loop", "mmc_version"});
    read_global_account(in);
    file.is_plan = true;
    file.start = configuration_from_json(in.at("start"));
    const std::vector<Motion> settle = read_motion_list(in.at("settle"));
    if (!settle.empty()) {
      const auto settled = in.find("settled");
      if (!settled) in.fail("a plan with a settling wait needs \"settled\", the state after it");
      file.segments.push_back({"settling", settle, configuration_from_json(*settled)});
    }
    const std::vector<JsonReader> steps = in.at("local_plans").elements();
    for (std::size_t k = 0; k < steps.size(); ++k) {
      const JsonReader& step = steps[k];
      step.expect_keys({"connection", "outcome", "motions", "cost", "planning_time_s", "final"});
      step.at("outcome").string();
      read_amounts(step, {"cost", "planning_time_s"});
      const std::string label = step_label(read_connection(step.at("connection")), k, steps.size());
      file.segments.push_back({label, read_motion_list(step.at("motions")), configuration_from_json(step.at("final"))});
    }
    // A successful plan's list is its segments' motions in order: one plan, not two. A failed
    // plan has none (its settling wait stays a segment of its own).
    std::vector<Motion> joined;
    if (in.at("success").boolean()) {
      for (const PlanSegment& s : file.segments) joined.insert(joined.end(), s.motions.begin(), s.motions.end());
    }
    if (read_motion_list(in.at("motions")) != joined) {
      in.at("motions").fail(joined.empty() ? "a failed plan has no motions"
                                           : "the plan's motions are not its settling wait and local plans in order");
    }
    return file;
  }
  if (in.find("final")) {
    in.expect_keys({"success", "failure", "cost", "planning_time_s", "sim_steps", "sim_steps_total", "variants",
                    "distance_walked", "slide_in", "toward", "start", "motions", "final"},
                   {"mmc_version"});
    read_local_account(in);
    file.is_plan = true;
    file.start = configuration_from_json(in.at("start"));
    file.segments.push_back({"local plan", read_motion_list(in.at("motions")), configuration_from_json(in.at("final"))});
    return file;
  }
  file.segments.push_back({"motions", motions_from_json(in), std::nullopt});
  return file;
}

ReplayableFile read_replayable_file(const std::filesystem::path& path) {
  const nlohmann::json doc = read_json_document(path, {formats::kPlan, formats::kLocalPlan, formats::kMotions});
  return replayable_from_json(JsonReader(doc, path.string()));
}

}  // namespace mmc::planner
