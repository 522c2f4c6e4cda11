// mmc plan --target T.json (--config C.json | --random-config SEED --workspace WxH): assemble a
// target with the global planner.

#include <chrono>
#include <cstdio>
#include <optional>
#include <iostream>

#include <nlohmann/json.hpp>

#include "core/file_format.hpp"
#include "core/json_io.hpp"
#include "planner/global_planner.hpp"
#include "planner/instance_generators.hpp"
#include "planner/plan_json.hpp"
#include "planner/plan_robustness.hpp"
#include "tools/app/cli/arg_parser.hpp"
#include "tools/app/cli/progress_line.hpp"
#include "tools/app/mmc/commands.hpp"
#include "tools/app/mmc/robustness_options.hpp"
#include "tools/app/mmc/recording.hpp"

namespace mmc::tools {

int run_plan(const Args& args) {
  cli::ArgParser p("mmc plan", "Plan the field motions that assemble a target polyomino from a configuration "
                               "(global planner over the two-cut sub-assembly graph).");
  p.add_option("--target", "T.json", "the target polyomino");
  p.add_option("--config", "C.json", "the initial configuration (metres, radians)");
  p.add_option("--random-config", "SEED", "instead of --config: a random initial configuration with this seed");
  p.add_option("--workspace", "WxH", "workspace of --random-config, in cube radii", "50x50");
  p.add_option("--cube-radius", "M", "cube radius of --random-config, m", "0.0005",
               cli::Range::between(kMinCubeRadius, kMaxCubeRadius));
  p.add_flag("--contacts", "let --random-config place cubes touching (sub-assemblies at the start)");
  p.add_option("--strategy", "NAME", "option order: min-dist, grow-largest or grow-smallest", "min-dist");
  p.add_option("--timeout", "S", "planning time limit, wall-clock seconds", "600", cli::Range::above_up_to(0, 1e6));
  p.add_option("--params", "SIM.json", "simulator parameters");
  p.add_option("--local-options", "LOCAL.json", "local planner options");
  add_search_effort_options(p);
  add_robustness_options(p);
  add_open_loop_options(p, "default: 10 replays at 0.05,0.2");
  p.add_option("--out", "PLAN.json", "write the plan result (docs/formats.md)");
  add_media_options(p, "video of the whole assembly", "8");
  p.add_flag("--verbose", "print every local plan the search tries (on stderr)");
  p.add_flag("--quiet", "print nothing but errors");
  if (!p.parse(args, std::cout)) return cli::kExitOk;

  const Target target = read_target_file(p.get("--target"));
  if (p.has("--config") == p.has("--random-config")) {
    throw cli::UsageError("mmc plan: give exactly one of --config and --random-config");
  }
  Configuration start;
  if (p.has("--config")) {
    start = read_configuration_file(p.get("--config"));
  } else {
    const auto [w, h] = cli::parse_size(p.get("--workspace"), "--workspace", kMaxWorkspace);
    const double r = p.get_double("--cube-radius");
    planner::RandomConfigurationOptions o;
    o.workspace = {w * r, h * r};
    o.cube_radius = r;
    o.allow_contacts = p.flag("--contacts");
    const long long seed = p.get_int("--random-config");
    if (seed < 0) throw cli::UsageError("mmc plan: --random-config expects a seed >= 0");
    start = planner::random_configuration(target.shape, o, static_cast<std::uint64_t>(seed));
  }
  planner::GlobalPlannerOptions options;
  const auto strategy = planner::parse_strategy(p.get("--strategy"));
  if (!strategy) throw cli::UsageError("mmc plan: unknown --strategy \"" + p.get("--strategy") + "\"");
  options.strategy = *strategy;
  options.timeout_s = p.get_double("--timeout");
  options.effort = search_effort(p);
  if (p.has("--local-options")) options.local = planner::read_local_planner_options_file(p.get("--local-options"));
  options.robustness = robustness_options(p);
  const OpenLoopRequest open_loop = open_loop_request(p, 10, "0.05,0.2");
  const sim::SimParams params = p.has("--params") ? sim::read_sim_params_file(p.get("--params")) : sim::SimParams{};
  const MediaRequest media = media_request(p);
  const bool quiet = p.flag("--quiet");
  std::optional<cli::ProgressLine> progress;
  if (!quiet && !p.flag("--verbose")) progress.emplace();
  int local_plans = 0;
  const auto began = std::chrono::steady_clock::now();
  options.on_local_plan = [&](const planner::SearchEvent& e) {
    ++local_plans;
    if (progress) {
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
      progress->show("planning: " + std::to_string(local_plans) + " local plans, " + std::to_string(e.depth + e.kept) +
                     " of " + std::to_string(target.shape.size() - 1) + " joins on the stack, " + cli::duration_text(s));
    } else if (p.flag("--verbose")) {
      std::fprintf(stderr, "  depth %zu  option %zu/%zu  %s  cost %.1f  %.0f ms%s\n", e.depth, e.option + 1, e.options,
                   e.plan->success() ? "success" : e.plan->failure_reason().c_str(), e.plan->cost,
                   e.plan->stats.wall_time_s * 1e3, e.kept ? "  (kept)" : "");
    }
  };

  const planner::GlobalPlan plan = planner::plan_global(start, target.shape, options, params);
  std::vector<planner::RobustnessCheck> replays;
  if (plan.success) {
    for (std::size_t k = 0; k < open_loop.perturbations_rc.size(); ++k) {
      if (progress) progress->show("open-loop replays " + std::to_string(k + 1) + "/" + std::to_string(open_loop.perturbations_rc.size()));
      replays.push_back(planner::check_robustness(start, plan.motions, target.shape, open_loop.perturbations_rc[k] * start.cube_radius,
                                                  open_loop.replays, 1 + k, params, options.jobs));
    }
  }
  progress.reset();
  if (p.has("--out")) write_json_document(p.get("--out"), formats::kPlan, planner::to_json(plan, start, options.strategy, replays));
  const std::string title = target.name.empty() ? p.get("--target") : target.name;
  if (media.png) write_picture(*media.png, plan.final_state, title, plan.cost);
  if (media.video) {
    // The plan replayed in one world: the video is what its motions do.
    RunRecorder recorder(*media.video, media.speedup, start, params, title);
    recorder.play(plan.settle);
    for (const planner::PlanStep& s : plan.steps) recorder.play(s.plan.motions, {s.option.request.cube_a, s.option.request.cube_b});
    recorder.finish();
  }
  if (!quiet) {
    std::printf("%s  %zu cubes  planning %.2f s  cost %.1f rad  n_local %d  n_config %d  stack %zu\n",
                plan.success ? "success" : ("failure: " + plan.failure).c_str(), start.cubes.size(), plan.planning_time_s,
                plan.cost, plan.n_local, plan.n_config, plan.steps.size());
    for (const planner::RobustnessCheck& c : replays) {
      std::printf("open loop from starts moved by up to %.2f r_C: %d of %d replays assemble\n", c.perturbation / start.cube_radius,
                  c.assembled, c.replays);
    }
  }
  return plan.success ? cli::kExitOk : cli::kExitFailure;
}

}  // namespace mmc::tools
