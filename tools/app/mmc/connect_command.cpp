// mmc connect --config C.json --a I:FACE --b J:FACE: plan one join with the local planner.

#include <cstdio>
#include <iostream>

#include <nlohmann/json.hpp>

#include "core/file_format.hpp"
#include "core/json_io.hpp"
#include "planner/local_bound.hpp"
#include "planner/local_planner.hpp"
#include "planner/plan_json.hpp"
#include "tools/app/cli/arg_parser.hpp"
#include "tools/app/mmc/commands.hpp"
#include "tools/app/mmc/recording.hpp"

namespace mmc::tools {
namespace {

// "3:N" → cube 3, north face.
std::pair<int, Face> parse_cube_face(const std::string& text, const std::string& flag, std::size_t cubes) {
  const auto colon = text.find(':');
  const auto face = colon == std::string::npos ? std::nullopt : parse_face(text.substr(colon + 1));
  int index = -1;
  try {
    std::size_t used = 0;
    index = std::stoi(text.substr(0, colon), &used);
    if (used != colon) index = -1;
  } catch (const std::exception&) {
    index = -1;
  }
  if (!face || index < 0) throw cli::UsageError("mmc connect: " + flag + " expects CUBE:FACE such as 3:N, got \"" + text + "\"");
  if (static_cast<std::size_t>(index) >= cubes) {
    throw cli::UsageError("mmc connect: " + flag + " names cube " + std::to_string(index) + ", but the configuration has " +
                          std::to_string(cubes) + " cubes");
  }
  return {index, *face};
}

}  // namespace

int run_connect(const Args& args) {
  cli::ArgParser p("mmc connect", "Join face FACE of cube I to face FACE of cube J with the local planner "
                                  "(Align-Walk-Realign, or the search that builds on it), and print the outcome, cost, steps, their lower bound and planning time.");
  p.add_option("--config", "C.json", "the configuration (metres, radians)");
  p.add_option("--a", "I:FACE", "cube index and face (N, E, S, W) of structure A");
  p.add_option("--b", "J:FACE", "cube index and face of structure B");
  p.add_option("--options", "LOCAL.json", "local planner options (planner/local_planner_options.hpp)");
  p.add_option("--planner", "awr|search", "Align-Walk-Realign, or the search over opening moves (overrides --options)");
  p.add_option("--objective", "cost|steps", "what the best plan minimises first (overrides --options)");
  p.add_option("--params", "SIM.json", "simulator parameters");
  p.add_option("--out", "PLAN.json", "write the plan: success, failure, cost, planning_time_s, start, motions, final");
  add_media_options(p, "video of the plan, with the paths of cubes I and J", "4");
  p.add_flag("--serial", "run the variants one after another (same result, slower)");
  if (!p.parse(args, std::cout)) return cli::kExitOk;

  const Configuration start = read_configuration_file(p.get("--config"));
  const auto [cube_a, face_a] = parse_cube_face(p.get("--a"), "--a", start.cubes.size());
  const auto [cube_b, face_b] = parse_cube_face(p.get("--b"), "--b", start.cubes.size());
  if (cube_a == cube_b) {
    throw cli::UsageError("mmc connect: --a and --b name the same cube, " + std::to_string(cube_a) + "; a join needs two");
  }
  planner::LocalPlannerOptions options =
      p.has("--options") ? planner::read_local_planner_options_file(p.get("--options")) : planner::LocalPlannerOptions{};
  if (p.flag("--serial")) options.parallel = false;
  if (p.has("--planner")) {
    const auto kind = planner::local_planner_kind_from(p.get("--planner"));
    if (!kind) throw cli::UsageError("mmc connect: --planner expects awr or search, got \"" + p.get("--planner") + "\"");
    options.planner = *kind;
  }
  if (p.has("--objective")) {
    const auto objective = planner::local_objective_from(p.get("--objective"));
    if (!objective) throw cli::UsageError("mmc connect: --objective expects cost or steps, got \"" + p.get("--objective") + "\"");
    options.objective = *objective;
  }
  const sim::SimParams params = p.has("--params") ? sim::read_sim_params_file(p.get("--params")) : sim::SimParams{};

  const MediaRequest media = media_request(p);
  const planner::LocalPlan plan = planner::plan_local(start, {cube_a, face_a, cube_b, face_b}, options, params);
  if (p.has("--out")) write_json_document(p.get("--out"), formats::kLocalPlan, planner::to_json(plan, start));
  const std::string title = "join " + p.get("--a") + " to " + p.get("--b");
  if (media.png) write_picture(*media.png, plan.final_state, title, plan.cost);
  if (media.video) {
    RunRecorder recorder(*media.video, media.speedup, start, params, title);
    recorder.play(plan.motions, {cube_a, cube_b});
    recorder.finish();
  }
  std::printf("%s  cost %.3f rad  planning %.1f ms  %zu motions  %lld sim steps (%lld over %d variants, %d openings)\n",
              plan.success() ? "success" : plan.failure_reason().c_str(), plan.cost, plan.stats.wall_time_s * 1e3,
              plan.motions.size(), static_cast<long long>(plan.stats.sim_steps),
              static_cast<long long>(plan.stats.sim_steps_total), plan.stats.variants, plan.stats.openings);
  const StepCount steps = count_steps(plan.motions);
  const planner::LocalBound bound = planner::local_lower_bound(
      start, {cube_a, face_a, cube_b, face_b}, options.max_alpha(), params);
  std::printf("steps %d (%d rotations, %d cycles)  lower bound: cost %.3f rad, %d steps\n", steps.total(),
              steps.rotations, steps.cycles, bound.cost, bound.steps);
  return plan.success() ? cli::kExitOk : cli::kExitFailure;
}

}  // namespace mmc::tools
