#include "planner/experiment_record.hpp"

#include <cassert>

#include "core/file_format.hpp"
#include "core/version.hpp"
#include "sim/sim_params.hpp"

namespace mmc::planner {
namespace {

nlohmann::ordered_json text_or_null(const std::string& text) {
  return text.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(text);
}

std::string text_or_empty(const JsonReader& in) { return in.json().is_null() ? "" : in.string(); }

nlohmann::ordered_json parameters_json(const InstanceParameters& p) {
  return {{"n", p.cubes},
          {"n_red", p.red},
          {"workspace_width_rc", p.workspace_width},
          {"workspace_height_rc", p.workspace_height},
          {"shape", text_or_null(p.shape)},
          {"colouring", text_or_null(p.colouring)}};
}

InstanceParameters parameters_from_json(const JsonReader& in) {
  in.expect_keys({"n", "n_red", "workspace_width_rc", "workspace_height_rc", "shape", "colouring"});
  InstanceParameters p;
  p.cubes = in.at("n").int32();
  p.red = in.at("n_red").int32();
  p.workspace_width = in.at("workspace_width_rc").positive_number();
  p.workspace_height = in.at("workspace_height_rc").positive_number();
  p.shape = text_or_empty(in.at("shape"));
  p.colouring = text_or_empty(in.at("colouring"));
  return p;
}

std::uint64_t seed_from_json(const JsonReader& in) {
  const std::int64_t v = in.integer();
  if (v < 0) in.fail("a seed must not be negative");
  return static_cast<std::uint64_t>(v);
}

std::size_t size_from_json(const JsonReader& in) { return static_cast<std::size_t>(in.count()); }

int count_from_json(const JsonReader& in) {
  in.count();  // refuses a negative count by name; int32 then refuses one beyond int
  return in.int32();
}

}  // namespace

ExperimentRecord make_record(const Instance& instance, double timeout_s, const InstanceFeatures& features,
                             bool start_in_graph, const GlobalPlan& plan) {
  ExperimentRecord r;
  r.instance = instance;
  r.mmc_version = mmc_version();
  r.timeout_s = timeout_s;
  r.features = features;
  r.start_structures = features.start_structures;
  r.start_in_graph = start_in_graph;
  assert(plan.success == plan.failure.empty() && "a failed plan names its reason");
  r.success = plan.success;
  r.failure = plan.failure;
  r.robust = plan.robust;
  // The planner checks its deadline between steps and stops once it has passed, so a failure
  // that took the whole time limit is the time limit's.
  r.timeout = !plan.success && plan.planning_time_s >= timeout_s;
  r.planning_time_s = plan.planning_time_s;
  r.planning_cpu_s = plan.planning_cpu_s;
  r.cost = plan.cost;
  r.steps = count_steps(plan.motions);
  r.n_local = plan.n_local;
  r.n_config = plan.n_config;
  r.n_plan_stack = static_cast<int>(plan.steps.size());
  r.n_plans = plan.n_plans;
  r.tcsa_nodes = plan.tcsa_nodes;
  r.tcsa_edges = plan.tcsa_edges;
  r.local_outcomes = plan.local_outcomes;
  return r;
}

nlohmann::ordered_json to_json(const ExperimentRecord& r) {
  nlohmann::ordered_json open_loop = nlohmann::ordered_json::array();
  for (const OpenLoopReplays& o : r.open_loop) {
    open_loop.push_back({{"perturbation_rc", o.perturbation_rc}, {"replays", o.replays}, {"assembled", o.assembled}});
  }
  nlohmann::ordered_json outcomes = nlohmann::ordered_json::object();
  for (const auto& [reason, count] : r.local_outcomes) outcomes[reason] = count;
  const Instance& i = r.instance;
  return {{"format", format_tag(formats::kExperimentRecord)},
          {"key", i.key()},
          {"mmc_version", r.mmc_version},
          {"suite", to_string(i.suite)},
          {"point", i.point.label},
          {"point_index", i.point.index},
          {"parameters", parameters_json(i.point.parameters)},
          {"sample", i.sample},
          {"base_seed", i.base_seed},
          {"seed", i.seed},
          {"config_seed", i.config_seed},
          {"perturbation_seed", i.perturbation_seed},
          {"allow_contacts", i.allow_contacts},
          {"strategy", to_string(i.strategy)},
          {"timeout_s", r.timeout_s},
          {"start_structures", r.start_structures},
          {"start_in_graph", r.start_in_graph},
          {"features", to_json(r.features)},
          {"success", r.success},
          {"failure", text_or_null(r.failure)},
          {"robust", r.robust},
          {"timeout", r.timeout},
          {"planning_time_s", r.planning_time_s},
          {"planning_cpu_s", r.planning_cpu_s},
          {"cost", r.cost},
          {"steps", r.steps ? nlohmann::ordered_json{{"rotations", r.steps->rotations}, {"cycles", r.steps->cycles}}
                            : nlohmann::ordered_json(nullptr)},
          {"n_local", r.n_local},
          {"n_config", r.n_config},
          {"n_plan_stack", r.n_plan_stack},
          {"n_plans", r.n_plans},
          {"tcsa_nodes", r.tcsa_nodes},
          {"tcsa_edges", r.tcsa_edges},
          {"local_outcomes", outcomes},
          {"replay", r.replay ? nlohmann::ordered_json{{"exact", r.replay->exact}, {"assembled", r.replay->assembled}}
                              : nlohmann::ordered_json(nullptr)},
          {"open_loop", open_loop},
          {"target", to_json(i.target)},
          {"start", to_json(i.start)}};
}

ExperimentRecord experiment_record_from_json(const JsonReader& in) {
  in.expect_keys({"key", "suite", "point", "point_index", "parameters", "sample", "base_seed", "seed", "config_seed",
                  "perturbation_seed", "allow_contacts", "strategy", "timeout_s", "start_structures", "start_in_graph",
                  "success", "failure", "robust", "timeout", "planning_time_s", "planning_cpu_s", "cost", "n_local", "n_config", "n_plan_stack",
                  "tcsa_nodes", "tcsa_edges", "local_outcomes", "replay", "open_loop", "target", "start"},
                 {"format", "mmc_version", "features", "steps", "n_plans"});
  check_format(in, {formats::kExperimentRecord});
  ExperimentRecord r;
  if (in.has("mmc_version")) r.mmc_version = in.at("mmc_version").string();
  Instance& i = r.instance;
  const std::string suite = in.at("suite").string();
  const auto parsed_suite = parse_suite(suite);
  if (!parsed_suite) in.at("suite").fail("unknown suite \"" + suite + "\" (expected " + suite_names() + ")");
  i.suite = *parsed_suite;
  i.point.label = in.at("point").string();
  i.point.index = count_from_json(in.at("point_index"));
  i.point.parameters = parameters_from_json(in.at("parameters"));
  i.sample = count_from_json(in.at("sample"));
  i.base_seed = seed_from_json(in.at("base_seed"));
  i.seed = seed_from_json(in.at("seed"));
  i.config_seed = seed_from_json(in.at("config_seed"));
  i.perturbation_seed = seed_from_json(in.at("perturbation_seed"));
  i.allow_contacts = in.at("allow_contacts").boolean();
  const std::string strategy = in.at("strategy").string();
  const auto parsed_strategy = parse_strategy(strategy);
  if (!parsed_strategy) {
    in.at("strategy").fail("unknown strategy \"" + strategy + "\" (expected min-dist, grow-largest or grow-smallest)");
  }
  i.strategy = *parsed_strategy;
  i.target = target_from_json(in.at("target"));
  // The parameters describe the target; a report groups and models by them.
  const InstanceParameters& p = i.point.parameters;
  if (static_cast<std::size_t>(std::max(0, p.cubes)) != i.target.shape.size()) {
    in.at("parameters").at("n").fail("the target has " + std::to_string(i.target.shape.size()) + " cubes");
  }
  if (static_cast<std::size_t>(std::max(0, p.red)) != i.target.shape.count(CubeType::kRed) || p.red < 0) {
    in.at("parameters").at("n_red").fail("the target has " + std::to_string(i.target.shape.count(CubeType::kRed)) +
                                         " red cubes");
  }
  i.start = configuration_from_json(in.at("start"));
  const std::string key = in.at("key").string();
  if (key != i.key()) in.at("key").fail("\"" + key + "\" is not the key of the instance the line describes (\"" + i.key() + "\")");
  r.timeout_s = in.at("timeout_s").positive_number();
  r.start_structures = count_from_json(in.at("start_structures"));
  r.start_in_graph = in.at("start_in_graph").boolean();
  if (in.has("features")) {
    r.features = instance_features_from_json(in.at("features"));
  } else {
    const sim::SimParams defaults;
    r.features = instance_features(i.target.shape, i.start, defaults.magnet.critical_distance, defaults.connection);
  }
  r.success = in.at("success").boolean();
  r.failure = text_or_empty(in.at("failure"));
  r.robust = in.at("robust").boolean();
  if (r.success != r.failure.empty()) in.at("failure").fail(r.success ? "a success has no failure" : "a failure needs its reason");
  r.timeout = in.at("timeout").boolean();
  r.planning_time_s = in.at("planning_time_s").non_negative_number();
  r.planning_cpu_s = in.at("planning_cpu_s").non_negative_number();
  r.cost = in.at("cost").non_negative_number();
  if (in.has("steps") && !in.at("steps").json().is_null()) {
    const JsonReader steps = in.at("steps");
    steps.expect_keys({"rotations", "cycles"});
    r.steps = StepCount{count_from_json(steps.at("rotations")), count_from_json(steps.at("cycles"))};
  }
  r.n_local = count_from_json(in.at("n_local"));
  r.n_config = count_from_json(in.at("n_config"));
  r.n_plan_stack = count_from_json(in.at("n_plan_stack"));
  if (in.has("n_plans")) r.n_plans = count_from_json(in.at("n_plans"));
  r.tcsa_nodes = size_from_json(in.at("tcsa_nodes"));
  r.tcsa_edges = size_from_json(in.at("tcsa_edges"));
  const JsonReader outcomes = in.at("local_outcomes");
  if (!outcomes.json().is_object()) outcomes.fail("expected an object of counts");
  for (const auto& [reason, count] : outcomes.json().items()) r.local_outcomes[reason] = count_from_json(outcomes.at(reason));
  const JsonReader replay = in.at("replay");
  if (!replay.json().is_null()) {
    replay.expect_keys({"exact", "assembled"});
    r.replay = PlanTruth{replay.at("exact").boolean(), replay.at("assembled").boolean()};
  }
  if (r.replay.has_value() != r.success) replay.fail(r.success ? "a success needs its replay" : "a failure has no replay");
  for (const JsonReader& o : in.at("open_loop").elements()) {
    o.expect_keys({"perturbation_rc", "replays", "assembled"});
    OpenLoopReplays replays{o.at("perturbation_rc").non_negative_number(), count_from_json(o.at("replays")),
                            count_from_json(o.at("assembled"))};
    if (replays.assembled > replays.replays) o.at("assembled").fail("more assembled than replayed");
    r.open_loop.push_back(replays);
  }
  if (!r.success && !r.open_loop.empty()) in.at("open_loop").fail("a failure has no open-loop replays");
  return r;
}

}  // namespace mmc::planner
